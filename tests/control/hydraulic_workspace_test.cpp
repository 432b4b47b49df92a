// tmbs hydraulics --workspace through the executable: the lowest oil-column mode over a grid of
// poses, against a brute force written here: every node of the same grid, reachable when each
// length keeps inside the stroke (the cylinders' room L_mid +- Vt / (2A) and the configuration's
// limits), and at each the generalised eigenproblem of K = S^T diag(k) S against
// M = diag(Ix, Iy, Iz, m, m, m), k = beta A^2 (1/V1 + 1/V2), written out again.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "cli_support.hpp"
#include "hydraulic_example.hpp"
#include "text_scan.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"

namespace tmbs::cli::testing {
namespace {

constexpr const char* kDofs[] = {"EUx", "EUy", "EUz", "X", "Y", "Z"};
const std::string kExample = std::string(TMBS_SOURCE_DIR) + "/data/hydraulic-example.toml";

/// The example with stroke limits 140 to 185 in (then L_mid = 162.5 in, the cylinders' room
/// 132.5 to 192.5 in: the limits bind).
std::string limited_example() {
  std::string text = read_file(kExample);
  const std::string commented =
      "# [geometry.stroke]\n# min_length = 130.0            # [in]\n"
      "# max_length = 190.0            # [in]";
  const std::size_t at = text.find(commented);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, commented.size(), "[geometry.stroke]\nmin_length = 140.0\nmax_length = 185.0");
  return write_file("limited-stroke.toml", text);
}

/// The lowest mode at a pose and its shape (mass-normalised), or none where a length is outside
/// [lo, hi] or a chamber is empty.
struct Mode {
  double frequency_hz;
  Vector6d shares;  // M_ii phi_i^2, signed as phi_i, the largest positive
};

std::optional<Mode> lowest_at(const Pose& pose, const HydraulicParameters& h, double l_mid,
                              double lo, double hi) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const ActuatorState state = actuator_state(geometry, pose);
  Vector6d k;
  for (int i = 0; i < 6; ++i) {
    const double length = state.length(i);
    const double v1 = h.total_volume_in3 / 2 + h.piston_area_in2 * (length - l_mid);
    const double v2 = h.total_volume_in3 / 2 - h.piston_area_in2 * (length - l_mid);
    if (!(length >= lo && length <= hi && v1 > 0 && v2 > 0)) {
      return std::nullopt;
    }
    k(i) = h.bulk_modulus_psi * h.piston_area_in2 * h.piston_area_in2 * (1 / v1 + 1 / v2);
  }
  const Matrix6d S = rate_matrix(geometry, state);
  Vector6d m;
  m << mass.inertia_P, Eigen::Vector3d::Constant(mass.mass_dynamics);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix6d> solver(
      S.transpose() * k.asDiagonal() * S, Matrix6d(m.asDiagonal()));
  const Vector6d phi = solver.eigenvectors().col(0);
  Vector6d shares = m.cwiseProduct(phi.cwiseProduct(phi));
  Eigen::Index largest = 0;
  phi.cwiseAbs().maxCoeff(&largest);
  for (int i = 0; i < 6; ++i) {
    shares(i) *= (phi(i) < 0) == (phi(largest) < 0) ? 1.0 : -1.0;
  }
  return Mode{std::sqrt(solver.eigenvalues()(0)) / (2 * std::numbers::pi), shares};
}

struct BruteForce {
  long long reachable = 0;
  double frequency_hz = std::numeric_limits<double>::infinity();
};

/// Every node of the 3^6 grid c + {-1, 0, 1} span.
BruteForce brute_force(const Vector6d& c, const Vector6d& span, double l_mid, double lo,
                       double hi) {
  BruteForce out;
  const HydraulicParameters h = tmbs::testing::example_hydraulics(true);
  for (int index = 0; index < 729; ++index) {
    Vector6d q;
    int rest = index;
    for (int j = 0; j < 6; ++j) {
      q(j) = c(j) + span(j) * (rest % 3 - 1);
      rest /= 3;
    }
    if (const std::optional<Mode> mode = lowest_at(Pose::from_vector(q), h, l_mid, lo, hi)) {
      ++out.reachable;
      out.frequency_hz = std::min(out.frequency_hz, mode->frequency_hz);
    }
  }
  return out;
}

std::string six(const Vector6d& v) {
  return fmt::format("{},{},{},{},{},{}", v(0), v(1), v(2), v(3), v(4), v(5));
}

TEST(HydraulicWorkspace, TheLowestModeIsTheBruteForcesOverTheGrid) {
  const HydraulicParameters h = tmbs::testing::example_hydraulics(true);
  const double l_neutral = actuator_state(tmbs_geometry(), Pose::neutral()).length(0);
  const double room = h.total_volume_in3 / (2 * h.piston_area_in2);  // 30 in
  struct Case {
    std::string config;
    Vector6d center;
    Vector6d span;
    double l_mid, lo, hi;
  };
  const Vector6d tilted = (Vector6d() << 0.03, -0.05, 0.08, 4.0, -3.0, 9.0).finished();
  const Vector6d wide = (Vector6d() << 0.15, 0.15, 0.3, 12.0, 12.0, 20.0).finished();
  for (const Case& c :
       {Case{kExample, tilted, (Vector6d() << 0.02, 0.03, 0.04, 2.0, 3.0, 4.0).finished(),
             l_neutral, l_neutral - room, l_neutral + room},
        Case{kExample, Vector6d::Zero(), wide, l_neutral, l_neutral - room, l_neutral + room},
        Case{limited_example(), Vector6d::Zero(), wide, 162.5, 140.0, 185.0}}) {
    const RunResult run =
        run_tmbs(fmt::format("hydraulics --config '{}' --workspace --grid 3 --pose {} --span {} "
                             "-f csv",
                             c.config, six(c.center), six(c.span)));
    ASSERT_EQ(run.status, 0) << run.err;
    const CsvTable table = parse_csv(run.out);
    ASSERT_EQ(table.rows.size(), 1u);
    const BruteForce expected = brute_force(c.center, c.span, c.l_mid, c.lo, c.hi);
    std::printf("%lld of 729 reachable, lowest %.6f Hz\n", expected.reachable,
                expected.frequency_hz);
    EXPECT_EQ(table.number(0, "checked"), 729.0);
    EXPECT_EQ(table.number(0, "reachable"), static_cast<double>(expected.reachable));
    // Two eigensolvers of the same 6 x 6 problem: 1e-10 relative in the eigenvalue.
    const double f = table.number(0, "frequency");
    EXPECT_NEAR(f, expected.frequency_hz, 1e-10 * expected.frequency_hz);
    // Where it says the lowest mode is: a reachable node whose mode is that frequency.
    Vector6d where;
    for (int j = 0; j < 6; ++j) {
      where(j) = table.number(0, kDofs[j]);
    }
    const std::optional<Mode> there = lowest_at(Pose::from_vector(where), h, c.l_mid, c.lo, c.hi);
    ASSERT_TRUE(there) << six(where);
    EXPECT_NEAR(there->frequency_hz, f, 1e-10 * f);
    const std::string said = fmt::format(
        "the lowest oil-column mode over {} reachable of 729 poses (3 per degree of freedom) is "
        "{:.4f} Hz",
        expected.reachable, expected.frequency_hz);
    EXPECT_NE(run.err.find(said), std::string::npos) << run.err << "\nexpected: " << said;
  }
}

TEST(HydraulicWorkspace, TheShapeIsTheLowestModesAtItsPose) {
  // About a tilted pose no two modes meet: the lowest mode's shape is unique.
  const HydraulicParameters h = tmbs::testing::example_hydraulics(true);
  const double l_neutral = actuator_state(tmbs_geometry(), Pose::neutral()).length(0);
  const RunResult run = run_tmbs("hydraulics --config '" + kExample +
                                 "' --workspace --grid 3 --pose 0.03,-0.05,0.08,4,-3,9 "
                                 "--span 0.02,0.03,0.04,2,3,4 -f csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const CsvTable table = parse_csv(run.out);
  Vector6d where;
  Vector6d shares;
  for (int j = 0; j < 6; ++j) {
    const std::string name = kDofs[j];
    where(j) = table.number(0, name);
    shares(j) = table.number(0, "M_" + name);
  }
  const std::optional<Mode> there =
      lowest_at(Pose::from_vector(where), h, l_neutral, l_neutral - 30, l_neutral + 30);
  ASSERT_TRUE(there);
  for (int j = 0; j < 6; ++j) {
    // Eigenvectors of a simple eigenvalue, mass-normalised, in two solvers: 1e-8 of a share.
    EXPECT_NEAR(shares(j), there->shares(j), 1e-8) << j;
  }
}

TEST(HydraulicWorkspace, TheDefaultGridSpansTheExcursionsAndKeepsThePose) {
  // Five nodes per degree of freedom from each excursion's end through neutral: neutral is a
  // node, so the lowest mode over them is at most neutral's surge mode (the example's
  // 6.9416 Hz, tests/control/hydraulics_command_test.cpp).
  const RunResult neutral = run_tmbs("hydraulics --config '" + kExample + "' -f csv");
  const RunResult grid = run_tmbs("hydraulics --config '" + kExample + "' --workspace -f csv");
  ASSERT_EQ(grid.status, 0) << grid.err;
  const CsvTable modes = parse_csv(neutral.out);
  const CsvTable lowest = parse_csv(grid.out);
  EXPECT_EQ(lowest.number(0, "checked"), 15625.0);
  EXPECT_LE(lowest.number(0, "frequency"), modes.number(0, "f1"));
  EXPECT_GT(lowest.number(0, "reachable"), 0.0);
}

TEST(HydraulicWorkspace, BadGridsAndAPoseOutsideAreSaidSo) {
  const std::string base = "hydraulics --config '" + kExample + "' ";
  const RunResult outside = run_tmbs(base + "--workspace --pose 0,0,0,0,0,40 -f csv");
  EXPECT_EQ(outside.status, 1);
  EXPECT_NE(outside.out.find("the pose is outside the stroke"), std::string::npos) << outside.out;
  const RunResult far = run_tmbs(base +
                                 "--workspace --pose 0,0,0,0,0,40 --span 0,0,0,0,0,1 "
                                 "--grid 3 -f csv");
  EXPECT_EQ(far.status, 1);
  EXPECT_NE(far.out.find("none of the grid's 729 poses is within the stroke"), std::string::npos)
      << far.out;
  const RunResult points = run_tmbs(base + "--workspace --grid 12");
  EXPECT_EQ(points.status, 2);
  EXPECT_NE(points.err.find("--grid must be 1 to 11 nodes per degree of freedom (got 12)"),
            std::string::npos)
      << points.err;
  const RunResult span = run_tmbs(base + "--workspace --span 1,2,3");
  EXPECT_EQ(span.status, 2);
  EXPECT_NE(span.err.find("--span"), std::string::npos) << span.err;
  const RunResult negative = run_tmbs(base + "--workspace --span 0,0,0,0,0,-1");
  EXPECT_EQ(negative.status, 2);
  EXPECT_NE(negative.err.find("--span must be six finite half-widths >= 0"), std::string::npos)
      << negative.err;
  const RunResult alone = run_tmbs(base + "--span 0,0,0,0,0,1");
  EXPECT_EQ(alone.status, 2);
  EXPECT_NE(alone.err.find("--grid and --span are the grid of --workspace"), std::string::npos)
      << alone.err;
  const RunResult with_at = run_tmbs(base + "--workspace --at 5");
  EXPECT_EQ(with_at.status, 2);
  EXPECT_NE(with_at.err.find("--workspace is of the grid about one pose"), std::string::npos)
      << with_at.err;
}

}  // namespace
}  // namespace tmbs::cli::testing
