// The rows of `tmbs pose` solved in chains on several threads (PoseRowSolver::solve_rows)
// against the same rows solved one by one (PoseRowSolver::solve): every answer the same bits,
// over rows of every kind the cut rule meets (scattered, a random walk with jumps, trajectories,
// refused and unsolvable rows, rows whose predecessor has no pose, other assembly modes), every
// number of threads and blocks of every size, with and without warm starts.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "random_poses.hpp"
#include "singular_sweeps.hpp"
#include "tmbs/app/pose_rows.hpp"
#include "tmbs/fast/fast_forward_kinematics.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"

namespace tmbs {
namespace {

/// Whether two vectors hold the same bits (NaN equal to NaN, -0 not equal to +0).
bool same_bits(const Vector6d& a, const Vector6d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 6) == 0;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

/// Every field a front end reads of an answer, bit for bit; empty when they agree.
std::string difference(const app::PoseRowAnswer& a, const app::PoseRowAnswer& b) {
  const PoseRow& x = a.row;
  const PoseRow& y = b.row;
  if (!same_bits(x.result.w, y.result.w)) return "w";
  if (!same_bits(x.result.pose.to_vector(), y.result.pose.to_vector())) return "pose";
  if (!same_bits(x.result.residual, y.result.residual)) return "residual";
  if (x.result.status != y.result.status) return "status";
  if (x.iterations != y.iterations || x.result.iterations != y.result.iterations) {
    return "iterations";
  }
  if (x.start != y.start) return "start";
  if (x.branch != y.branch) return "branch";
  if (x.converged != y.converged || x.solved != y.solved) return "converged";
  if (x.check.problem != y.check.problem || x.check.actuator != y.check.actuator) return "check";
  if (x.determinant_sign != y.determinant_sign) return "determinant_sign";
  const Certificate& c = a.certificate;
  const Certificate& d = b.certificate;
  if (c.certified != d.certified || !same_bits(c.radius, d.radius) ||
      !same_bits(c.error_bound, d.error_bound) || !same_bits(c.center_w, d.center_w) ||
      !same_bits(c.half_width_w, d.half_width_w)) {
    return "certificate";
  }
  return {};
}

std::vector<Vector6d> lengths_of(const Geometry& geometry, const std::vector<Pose>& poses) {
  std::vector<Vector6d> lengths;
  for (const Pose& pose : poses) {
    lengths.push_back(actuator_lengths(geometry, pose));
  }
  return lengths;
}

/// Scattered poses, with refused rows (a negative length, a NaN, an unreachable pair) and
/// lengths with no pose (every leg 1000 in) among them.
std::vector<Vector6d> scattered_rows(const Geometry& geometry, std::uint64_t seed) {
  std::vector<Vector6d> rows = lengths_of(geometry, testing::random_poses(600, seed));
  for (std::size_t k = 7; k < rows.size(); k += 41) {
    rows[k](static_cast<Eigen::Index>(k % 6)) = -1.0;
  }
  for (std::size_t k = 19; k < rows.size(); k += 53) {
    rows[k](2) = std::numeric_limits<double>::quiet_NaN();
  }
  for (std::size_t k = 23; k < rows.size(); k += 67) {
    rows[k] << 130.0, 190.0, 130.0, 190.0, 130.0, 190.0;
  }
  for (std::size_t k = 31; k < rows.size(); k += 71) {
    rows[k].setConstant(1000.0);
  }
  return rows;
}

/// A random walk (steps of 0.01 rad and 1 in) with a jump to a random pose every 20 to 120
/// rows, and wide poses (+-1.2 rad) where det S changes sign.
std::vector<Vector6d> walk_rows(const Geometry& geometry, std::uint64_t seed, double max_angle) {
  std::mt19937_64 generator(seed);
  std::uniform_int_distribution<int> run(20, 120);
  const std::vector<Pose> targets = testing::random_poses(40, seed + 1, max_angle, 30.0);
  std::vector<Pose> poses;
  for (const Pose& target : targets) {
    Pose pose = target;
    for (int k = run(generator); k > 0; --k) {
      poses.push_back(pose);
      pose.euler += testing::random_vector<3>(generator, 0.01);
      pose.offset += testing::random_vector<3>(generator, 1.0);
    }
  }
  return lengths_of(geometry, poses);
}

/// A smooth motion at 1 kHz, with a refused row and a jump in the middle.
std::vector<Vector6d> trajectory_rows(const Geometry& geometry) {
  std::vector<Pose> poses;
  for (int k = 0; k < 800; ++k) {
    const double t = 1e-3 * k;
    Pose pose;
    pose.euler = Eigen::Vector3d(0.2 * std::sin(3.0 * t), 0.1 * std::cos(5.0 * t), 0.05 * t);
    pose.offset = Eigen::Vector3d(10.0 * std::sin(2.0 * t), -5.0 * t, 8.0 * std::cos(t));
    poses.push_back(pose);
  }
  std::vector<Vector6d> rows = lengths_of(geometry, poses);
  rows[400](0) = 0.0;
  rows[401](3) += 40.0;
  return rows;
}

/// Rows that cross a singular pose of S back and forth: the poses of a line to a singular pose
/// (det S of one sign) and beyond it (the other), each after a far random pose, solved from
/// the initial guess `initial_w`, the line's last pose (beyond the singular one): the cold
/// solves land in modes of both signs of det S, so far rows are "changed" as well as
/// "unproven", and some far rows find no pose cold and are solved warm.
std::vector<Vector6d> crossing_rows(const Geometry& geometry, std::uint64_t seed,
                                    Vector6d& initial_w) {
  Vector6d start;
  start << 0.1, -0.05, 0.2, 3.0, -2.0, 5.0;
  const std::vector<testing::SingularSweep> sweeps =
      testing::singular_sweeps(geometry, Pose::from_vector(start), 20261224);
  if (sweeps.empty()) {
    return {};
  }
  const testing::SingularSweep& sweep = sweeps.front();
  initial_w = unknowns_from_pose(geometry, sweep.poses.back());
  const std::vector<Pose> far = testing::random_poses(sweep.poses.size(), seed, 0.35, 30.0);
  std::vector<Pose> poses;
  for (std::size_t k = 0; k < sweep.crossing && sweep.crossing + k < sweep.poses.size(); ++k) {
    poses.push_back(sweep.poses[k]);
    poses.push_back(far[k]);
    poses.push_back(sweep.poses[sweep.crossing + k]);
    poses.push_back(far[sweep.poses.size() - 1 - k]);
  }
  return lengths_of(geometry, poses);
}

/// Each row's answer from solve() and from solve_rows over blocks of `block` rows.
void expect_same_answers(const Geometry& geometry, const std::vector<Vector6d>& rows, bool warm,
                         int threads, std::size_t block, const std::string& what,
                         const std::optional<Vector6d>& initial_w = std::nullopt) {
  ForwardKinematicsOptions options;
  options.epsilon = Vector6d::Constant(1e-12);
  app::PoseRowSolver one_by_one(geometry, options, &solve_forward_kinematics_fast, warm, initial_w,
                                true);
  app::PoseRowSolver chains(geometry, options, &solve_forward_kinematics_fast, warm, initial_w,
                            true);
  std::vector<app::PoseRowAnswer> answers(rows.size());
  for (std::size_t begin = 0; begin < rows.size(); begin += block) {
    const std::size_t count = std::min(block, rows.size() - begin);
    chains.solve_rows(std::span(rows).subspan(begin, count),
                      std::span(answers).subspan(begin, count), threads);
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::string differ = difference(one_by_one.solve(rows[r]), answers[r]);
    ASSERT_TRUE(differ.empty()) << what << ": row " << r << " differs in " << differ << " (threads "
                                << threads << ", block " << block << ")";
  }
}

struct RowSet {
  std::string name;
  std::vector<Vector6d> rows;
  std::optional<Vector6d> initial_w;
};

std::vector<RowSet> row_sets(const Geometry& geometry) {
  const std::uint64_t seed = testing::test_seed();
  std::vector<RowSet> sets = {{"scattered", scattered_rows(geometry, seed), std::nullopt},
                              {"walk", walk_rows(geometry, seed, 0.35), std::nullopt},
                              {"wide walk", walk_rows(geometry, seed + 7, 1.2), std::nullopt},
                              {"trajectory", trajectory_rows(geometry), std::nullopt}};
  Vector6d initial_w;
  std::vector<Vector6d> crossing = crossing_rows(geometry, seed, initial_w);
  sets.push_back({"singular crossings", std::move(crossing), initial_w});
  return sets;
}

TEST(PoseRowChains, EveryAnswerIsTheRowByRowAnswer) {
  const Geometry geometry = tmbs_geometry();
  for (const RowSet& set : row_sets(geometry)) {
    for (const bool warm : {true, false}) {
      // Threads and blocks: cuts near every share of a block, blocks shorter than two chains
      // (no cut), and state carried from block to block.
      for (const auto& [threads, block] :
           {std::pair{2, 4096}, std::pair{3, 257}, std::pair{5, 40}, std::pair{8, 1000}}) {
        expect_same_answers(geometry, set.rows, warm, threads, static_cast<std::size_t>(block),
                            set.name + (warm ? "" : " (cold)"), set.initial_w);
      }
    }
  }
}

TEST(PoseRowChains, TheRowSetsMeetEveryCaseOfTheJoin) {
  // The sets above are worth their time only if they hold the cases the join must get right:
  // rows too far from the row before (the cuts), rows after a row with no pose, and branches
  // of both kinds after a cold row.
  const Geometry geometry = tmbs_geometry();
  const PoseRowSetup setup = make_pose_row_setup(geometry);
  int far = 0;
  int changed = 0;  // on rows too far from the row before, where the join sets the branch
  int unproven = 0;
  int after_failed = 0;
  for (const RowSet& set : row_sets(geometry)) {
    ForwardKinematicsOptions options;
    app::PoseRowSolver solver(geometry, options, &solve_forward_kinematics_fast, true,
                              set.initial_w, true);
    bool previous_solved = true;
    for (std::size_t r = 0; r < set.rows.size(); ++r) {
      const app::PoseRowAnswer answer = solver.solve(set.rows[r]);
      far += r > 0 && starts_cold_after(setup, set.rows[r], set.rows[r - 1]) ? 1 : 0;
      const bool is_far = r > 0 && starts_cold_after(setup, set.rows[r], set.rows[r - 1]);
      changed += is_far && answer.row.branch == Branch::kChanged ? 1 : 0;
      unproven += answer.row.branch == Branch::kUnproven ? 1 : 0;
      after_failed += !previous_solved && answer.row.solved ? 1 : 0;
      previous_solved = answer.row.solved;
    }
  }
  EXPECT_GT(far, 500);
  EXPECT_GT(changed, 0);
  EXPECT_GT(unproven, 100);
  EXPECT_GT(after_failed, 20);
}

TEST(PoseRowChains, AChainAfterARowWithoutAPoseNearAnEarlierOneIsSolvedAgain) {
  // A walk whose middle row is refused: the next row is far from the refused row's lengths (a
  // cut) but near the row before that, so it is warm, not cold, and its chain is solved again.
  const Geometry geometry = tmbs_geometry();
  std::mt19937_64 generator(testing::test_seed());
  std::vector<Pose> poses;
  Pose pose = Pose::from_vector(Vector6d::Zero());
  for (int k = 0; k < 200; ++k) {
    poses.push_back(pose);
    pose.euler += testing::random_vector<3>(generator, 0.005);
    pose.offset += testing::random_vector<3>(generator, 0.5);
  }
  std::vector<Vector6d> rows = lengths_of(geometry, poses);
  rows[100](4) = -150.0;
  const PoseRowSetup setup = make_pose_row_setup(geometry);
  ASSERT_TRUE(starts_cold_after(setup, rows[101], rows[100]));
  ASSERT_FALSE(starts_cold_after(setup, rows[101], rows[99]));
  for (const int threads : {2, 4}) {
    expect_same_answers(geometry, rows, true, threads, rows.size(), "refused middle row");
  }
  ForwardKinematicsOptions options;
  app::PoseRowSolver solver(geometry, options, &solve_forward_kinematics_fast, true, std::nullopt,
                            true);
  std::vector<app::PoseRowAnswer> answers(rows.size());
  solver.solve_rows(rows, answers, 2);
  EXPECT_EQ(answers[101].row.start, SolveStart::kWarm);
  EXPECT_EQ(answers[101].row.branch, Branch::kKept);
}

/// What solve_rows did with its `alongside` and `either` in one call: how often each ran, on
/// which thread, and in which order.
struct AsideRuns {
  int alongside = 0;
  int either = 0;
  bool alongside_here = false;
  bool either_here = false;
  bool either_after_alongside = false;
};

/// Solves `rows` in blocks of `block` rows on two threads with an `alongside` that does
/// nothing and an `either` that sleeps `either_sleep`; each block's runs, and every answer
/// checked against the row-by-row one.
std::vector<AsideRuns> solve_with_asides(const std::vector<Vector6d>& rows, std::size_t block,
                                         std::chrono::microseconds either_sleep) {
  const Geometry geometry = tmbs_geometry();
  ForwardKinematicsOptions options;
  options.epsilon = Vector6d::Constant(1e-12);
  app::PoseRowSolver one_by_one(geometry, options, &solve_forward_kinematics_fast, true,
                                std::nullopt, true);
  app::PoseRowSolver chains(geometry, options, &solve_forward_kinematics_fast, true, std::nullopt,
                            true);
  const std::thread::id here = std::this_thread::get_id();
  std::vector<AsideRuns> runs;
  std::vector<app::PoseRowAnswer> answers(block);
  for (std::size_t begin = 0; begin < rows.size(); begin += block) {
    const std::size_t count = std::min(block, rows.size() - begin);
    // `either` may run on this thread while `alongside` runs on the other: the count that
    // both read is atomic; each of the other fields has one writer, read after the call.
    std::atomic<int> alongside_runs = 0;
    AsideRuns run;
    chains.solve_rows(
        std::span(rows).subspan(begin, count), std::span(answers).first(count), 2,
        [&] {
          run.alongside_here = std::this_thread::get_id() == here;
          ++alongside_runs;
        },
        [&] {
          ++run.either;
          run.either_here = std::this_thread::get_id() == here;
          run.either_after_alongside = alongside_runs.load() > 0;
          std::this_thread::sleep_for(either_sleep);
        });
    run.alongside = alongside_runs.load();
    runs.push_back(run);
    for (std::size_t r = 0; r < count; ++r) {
      const std::string differ = difference(one_by_one.solve(rows[begin + r]), answers[r]);
      EXPECT_TRUE(differ.empty()) << "row " << begin + r << " differs in " << differ;
    }
  }
  return runs;
}

TEST(PoseRowChains, EitherRunsOnceOnTheThreadThatIsToFinishFirst) {
  // A trajectory cannot be cut: its rows are solved on the calling thread, so `either` goes
  // after `alongside` on the other thread when the last blocks' times say that thread is done
  // first (here `alongside` does nothing and `either` nearly nothing, against 64 rows' solves of
  // a few microseconds each), and stays on the calling thread when it takes longer than the
  // rows (20 ms against well under 5 ms, even unoptimised and under a sanitizer). The first
  // block has no times yet: `either` runs on the calling thread.
  const Geometry geometry = tmbs_geometry();
  std::vector<Vector6d> smooth = trajectory_rows(geometry);
  smooth.resize(320);  // (before its refused row and its jump)
  const std::vector<AsideRuns> quick = solve_with_asides(smooth, 64, std::chrono::microseconds(0));
  const std::vector<AsideRuns> slow =
      solve_with_asides(smooth, 64, std::chrono::microseconds(20000));
  for (const std::vector<AsideRuns>* runs : {&quick, &slow}) {
    ASSERT_EQ(runs->size(), 5U);
    for (const AsideRuns& run : *runs) {
      EXPECT_EQ(run.alongside, 1);
      EXPECT_EQ(run.either, 1);
      EXPECT_FALSE(run.alongside_here);
    }
    EXPECT_TRUE(runs->front().either_here);
  }
  for (std::size_t b = 1; b < quick.size(); ++b) {
    EXPECT_FALSE(quick[b].either_here) << "block " << b;
    EXPECT_TRUE(quick[b].either_after_alongside) << "block " << b;
  }
  for (std::size_t b = 1; b < slow.size(); ++b) {
    EXPECT_TRUE(slow[b].either_here) << "block " << b;
  }
  // Scattered rows are cut into chains: `either` stays here, after this thread's chain.
  const std::vector<Vector6d> scattered = scattered_rows(geometry, testing::test_seed());
  const std::vector<AsideRuns> cut =
      solve_with_asides(std::vector<Vector6d>(scattered.begin(), scattered.begin() + 256), 128,
                        std::chrono::microseconds(0));
  for (const AsideRuns& run : cut) {
    EXPECT_EQ(run.either, 1);
    EXPECT_TRUE(run.either_here);
    EXPECT_FALSE(run.alongside_here);
  }
}

}  // namespace
}  // namespace tmbs
