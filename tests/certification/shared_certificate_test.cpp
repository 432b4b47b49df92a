// The certificate shared by neighbouring rows (SharedCertificate): every row it certifies from
// a kept box is certified again by Krawczyk's test on the box reported around it, rows that
// leave the box get a new one, a box never holds a second root, and bad rows are refused.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "dietmaier.hpp"
#include "random_poses.hpp"
#include "tmbs/app/pose_rows.hpp"
#include "tmbs/assembly/assemblies.hpp"
#include "tmbs/certify/certification.hpp"
#include "tmbs/fast/fast_forward_kinematics.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/kinematics.hpp"

namespace tmbs {
namespace {

/// Whether w lies in the certificate's box (closed).
bool box_contains(const Certificate& certificate, const Vector6d& w) {
  return ((w - certificate.center_w).cwiseAbs().array() <= certificate.half_width_w.array()).all();
}

/// Whether w lies in the kept box of `shared` (closed).
bool kept_box_contains(const SharedCertificate& shared, const Vector6d& w) {
  return ((w - shared.box_center()).cwiseAbs().array() <= shared.box_half_width().array()).all();
}

/// A smooth random motion of all six axes sampled at 1 kHz: amplitudes to 0.3 rad and 20 in,
/// frequencies to 2 Hz.
std::vector<Pose> random_trajectory(std::uint64_t seed, int rows) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Vector6d amplitude;
  Vector6d omega;
  Vector6d phase;
  for (int j = 0; j < 6; ++j) {
    amplitude(j) = (j < 3 ? 0.3 : 20.0) * unit(generator);
    omega(j) = 2.0 * 3.141592653589793 * 2.0 * unit(generator);  // [rad/s]
    phase(j) = 6.283185307179586 * unit(generator);
  }
  std::vector<Pose> poses;
  for (int k = 0; k < rows; ++k) {
    const double t = 1e-3 * k;  // [s]
    poses.push_back(Pose::from_vector(
        (amplitude.array() * (omega.array() * t + phase.array()).sin()).matrix()));
  }
  return poses;
}

TEST(SharedCertificate, RowsCertifiedFromAKeptBoxPassKrawczykOnTheirReportedBox) {
  const Geometry geometry = tmbs_geometry();
  const std::uint64_t seed = testing::test_seed();
  for (std::uint64_t run = 0; run < 4; ++run) {
    SharedCertificate shared(geometry);
    const std::vector<Pose> poses = random_trajectory(seed + run, 2000);
    Vector6d w = unknowns_from_pose(geometry, poses.front());
    long from_box = 0;
    for (const Pose& pose : poses) {
      const Vector6d length = actuator_lengths(geometry, pose);
      const ForwardKinematicsResult solved =
          solve_forward_kinematics_fast(geometry, length, w, ForwardKinematicsOptions{});
      ASSERT_EQ(solved.status, Status::kOk);
      w = solved.w;
      const Certificate certificate = shared.certify(length, w);
      ASSERT_TRUE(certificate.certified) << "pose " << pose.to_vector().transpose();
      EXPECT_GT(certificate.radius, 0.0);
      EXPECT_EQ(certificate.center_w, w);
      // The independent check: Krawczyk's own test, centered at w, on the box reported.
      EXPECT_TRUE(krawczyk_contracts(geometry, length, w, certificate.half_width_w))
          << "radius " << certificate.radius;
      // The box holds the root the lengths came from (they were rounded from `pose`, so the
      // root is within ~1e-13 of it; every radius reported is above 1e-3 in: see below).
      EXPECT_TRUE(box_contains(certificate, unknowns_from_pose(geometry, pose)));
      from_box = shared.rows_from_box();
      // A certificate from a kept box has K(X; L) inside the box around w, which is at
      // least the spread of Krawczyk's operator: never a vanishing radius.
      EXPECT_GT(certificate.radius, 1e-3);
    }
    // Most rows reuse a box, and the motion leaves boxes (they are 2 in at most, the motion
    // tens of inches).
    EXPECT_GT(from_box, 1000);
    EXPECT_GE(shared.boxes_built(), 2);
  }
}

TEST(SharedCertificate, ARowOutsideTheKeptBoxGetsANewBoxAtItsPose) {
  const Geometry geometry = tmbs_geometry();
  SharedCertificate shared(geometry);
  const Pose near = Pose::from_vector((Vector6d() << 0.01, 0.02, -0.03, 1.0, 2.0, 3.0).finished());
  const Vector6d w_near = unknowns_from_pose(geometry, near);
  const Certificate first = shared.certify(actuator_lengths(geometry, near), w_near);
  ASSERT_TRUE(first.certified);
  ASSERT_TRUE(shared.has_box());
  EXPECT_EQ(shared.box_center(), w_near);
  EXPECT_EQ(first.half_width_w, shared.box_half_width());
  EXPECT_EQ(shared.boxes_built(), 1);
  // 5 in away: outside any box kept (2 in at most).
  const Pose far = Pose::from_vector((Vector6d() << 0.01, 0.02, -0.03, 6.0, 2.0, 3.0).finished());
  const Vector6d w_far = unknowns_from_pose(geometry, far);
  const Vector6d length_far = actuator_lengths(geometry, far);
  ASSERT_FALSE(kept_box_contains(shared, w_far));
  EXPECT_FALSE(shared.certify_from_box(length_far, w_far).certified);
  const Certificate moved = shared.certify(length_far, w_far);
  ASSERT_TRUE(moved.certified);
  EXPECT_EQ(shared.boxes_built(), 2);
  EXPECT_EQ(shared.rows_from_box(), 0);
  EXPECT_EQ(shared.box_center(), w_far);
  EXPECT_TRUE(krawczyk_contracts(geometry, length_far, w_far, moved.half_width_w));
  // A stale answer: the new lengths with the old pose, which is no solution of them, is not
  // certified from the box at the new pose (their root is 5 in away, outside it).
  EXPECT_FALSE(shared.certify_from_box(actuator_lengths(geometry, near), w_far).certified);
  EXPECT_FALSE(shared.certify_from_box(length_far, w_near).certified);
}

TEST(SharedCertificate, ABoxNeverHoldsAnotherAssemblyMode) {
  // Dietmaier's lengths have 40 real modes. At each mode, a box is tried that reaches past
  // the nearest other mode (1.5 times its scaled distance): it holds two roots, so the test
  // must fail and no box be kept. Then boxes of 0.003 and 0.001 of that distance (Krawczyk's
  // boxes are small in this ill-conditioned geometry): no box kept may hold another mode, and
  // no other mode is certified from it.
  const Geometry geometry = testing::dietmaier_geometry();
  const Vector6d length = testing::dietmaier_lengths();
  const AssemblyModes modes = solve_assemblies(geometry, length);
  ASSERT_EQ(modes.count, 40);
  const double scale = geometry.p_PoPi_P.colwise().norm().maxCoeff();  // r_P
  const auto w_of = [&](int k) {
    return unknowns_from_pose(geometry, modes.modes[static_cast<std::size_t>(k)].pose);
  };
  int kept_small = 0;
  for (int a = 0; a < modes.count; ++a) {
    double nearest = std::numeric_limits<double>::infinity();  // scaled distance [r_P units]
    for (int b = 0; b < modes.count; ++b) {
      if (b != a) {
        const Vector6d d = (w_of(b) - w_of(a)).cwiseAbs();
        nearest =
            std::min(nearest, std::max(d.head<3>().maxCoeff(), d.tail<3>().maxCoeff() / scale));
      }
    }
    for (const double reach : {1.5, 0.003, 0.001}) {
      SharedBoxSizes sizes;
      sizes.first_radius = reach * nearest;
      sizes.tries = 1;
      SharedCertificate shared(geometry, sizes);
      const Certificate certificate = shared.certify(length, w_of(a));
      if (reach > 1.0) {
        // Only certify_solution's small box may certify this mode: the large box holds two.
        EXPECT_FALSE(shared.has_box()) << "mode " << a + 1;
        EXPECT_LT(certificate.radius, 0.5 * nearest * scale) << "mode " << a + 1;
      }
      kept_small += reach < 1.0 && shared.has_box() ? 1 : 0;
      for (int b = 0; b < modes.count; ++b) {
        if (b != a && shared.has_box()) {
          EXPECT_FALSE(kept_box_contains(shared, w_of(b))) << "modes " << a + 1 << ", " << b + 1;
          EXPECT_FALSE(shared.certify_from_box(length, w_of(b)).certified)
              << "modes " << a + 1 << ", " << b + 1;
        }
      }
    }
  }
  // The small boxes pass at most modes (35 of the 80 tries here), so that the other modes
  // are tested against kept boxes; a test that passed every box would fail above.
  EXPECT_GE(kept_small, 20);
}

TEST(SharedCertificate, AnAnswerInTheBoxButFarFromItsRootIsNotCertified) {
  // The root lies in the kept box, and so does the "answer" w, but the box of radius r around
  // w that the box contains (r = h - |w - c|) does not reach the root: w must not be
  // certified, although the kept box's test passes for these lengths. Each axis, both signs,
  // w at 0.9 of the half-width from the root (the box around it then has radius 0.1 h, and
  // the root lies 0.9 h away). Control: w within 1e-9 h of the root is certified.
  const Geometry geometry = tmbs_geometry();
  const std::uint64_t seed = testing::test_seed();
  for (const Pose& pose : testing::random_poses(50, seed, 0.4, 20.0)) {
    SharedCertificate shared(geometry);
    const Vector6d w_root = unknowns_from_pose(geometry, pose);
    const Vector6d length = actuator_lengths(geometry, pose);
    ASSERT_TRUE(shared.certify(length, w_root).certified);
    ASSERT_TRUE(shared.has_box());
    const Vector6d h = shared.box_half_width();
    for (int j = 0; j < 6; ++j) {
      for (const double sign : {-1.0, 1.0}) {
        Vector6d w_off = w_root;
        w_off(j) += sign * 0.9 * h(j);
        ASSERT_TRUE(kept_box_contains(shared, w_off));
        EXPECT_FALSE(shared.certify_from_box(length, w_off).certified) << "axis " << j;
        Vector6d w_near = w_root;
        w_near(j) += sign * 1e-9 * h(j);
        EXPECT_TRUE(shared.certify_from_box(length, w_near).certified) << "axis " << j;
      }
    }
  }
}

TEST(SharedCertificate, LengthsOfADistantRowAreNotCertifiedFromAStaleBox) {
  // Rows that jump: the kept box is from one pose; the next row's lengths are of a pose far
  // away (another assembly mode of the TMBS: the mirror across the base plane, or a jump of
  // 30 in), and the "answer" is a point of the kept box. No certificate.
  const Geometry geometry = tmbs_geometry();
  const std::uint64_t seed = testing::test_seed();
  for (const Pose& pose : testing::random_poses(200, seed, 0.4, 20.0)) {
    SharedCertificate shared(geometry);
    const Vector6d w = unknowns_from_pose(geometry, pose);
    ASSERT_TRUE(shared.certify(actuator_lengths(geometry, pose), w).certified);
    Vector6d jumped = pose.to_vector();
    jumped(3) += 30.0;
    const Vector6d length_jumped = actuator_lengths(geometry, Pose::from_vector(jumped));
    EXPECT_FALSE(shared.certify_from_box(length_jumped, w).certified);
    EXPECT_FALSE(shared.certify_from_box(length_jumped, shared.box_center()).certified);
  }
}

TEST(SharedCertificate, RefusesNonFiniteAndInvalidRows) {
  const Geometry geometry = tmbs_geometry();
  const Pose pose = Pose::from_vector((Vector6d() << 0.1, 0.0, 0.0, 0.0, 0.0, 1.0).finished());
  const Vector6d w = unknowns_from_pose(geometry, pose);
  const Vector6d length = actuator_lengths(geometry, pose);
  SharedCertificate shared(geometry);
  EXPECT_FALSE(shared.certify_from_box(length, w).certified);  // no box yet
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (const double bad : {kNaN, kInf, -1.0, 0.0}) {
    Vector6d bad_length = length;
    bad_length(2) = bad;
    EXPECT_FALSE(shared.certify(bad_length, w).certified) << bad;
    EXPECT_FALSE(shared.has_box());
    Vector6d bad_w = w;
    bad_w(4) = bad == 0.0 ? kInf : bad;
    if (std::isfinite(bad_w(4))) {
      continue;  // -1 is a valid unknown
    }
    EXPECT_FALSE(shared.certify(length, bad_w).certified) << bad;
  }
  ASSERT_TRUE(shared.certify(length, w).certified);
  ASSERT_TRUE(shared.has_box());
  // With a box kept: bad rows are refused and the box stays.
  Vector6d nan_length = length;
  nan_length(0) = kNaN;
  EXPECT_FALSE(shared.certify_from_box(nan_length, w).certified);
  Vector6d nan_w = w;
  nan_w(1) = kNaN;
  EXPECT_FALSE(shared.certify_from_box(length, nan_w).certified);
  EXPECT_TRUE(shared.has_box());
  EXPECT_TRUE(shared.certify_from_box(length, w).certified);
  shared.clear();
  EXPECT_FALSE(shared.has_box());
  EXPECT_FALSE(shared.certify_from_box(length, w).certified);
  // A singular pose (T not invertible): no box, no certificate, no crash.
  SharedCertificate singular(geometry);
  const Vector6d zero_w = Vector6d::Zero();
  const Vector6d far_lengths = Vector6d::Constant(1e-3);
  EXPECT_FALSE(singular.certify(far_lengths, zero_w).certified);
}

TEST(SharedCertificate, PoseRowsShareTheBoxOnlyBetweenWarmRows) {
  // tmbs pose's rows: a warm row's certificate comes from the shared box (a radius of 1e-3 in
  // or more, its box certified by krawczyk_contracts); a cold or restarted row's is
  // certify_solution's own, bit for bit; with warm off every row is.
  const Geometry geometry = tmbs_geometry();
  std::vector<Pose> poses = random_trajectory(testing::test_seed() + 7, 500);
  const std::vector<Pose> jump = testing::random_poses(5, testing::test_seed(), 0.5, 30.0);
  poses.insert(poses.begin() + 250, jump.begin(), jump.end());  // rows that restart
  for (const bool warm : {true, false}) {
    app::PoseRowSolver rows(geometry, ForwardKinematicsOptions{}, &solve_forward_kinematics_fast,
                            warm, std::nullopt, true);
    int warm_rows = 0;
    for (const Pose& pose : poses) {
      const Vector6d length = actuator_lengths(geometry, pose);
      const app::PoseRowAnswer answer = rows.solve(length);
      ASSERT_TRUE(answer.row.solved);
      ASSERT_TRUE(answer.certificate.certified);
      const Vector6d& w = answer.row.result.w;
      if (answer.row.start == SolveStart::kWarm) {
        ++warm_rows;
        EXPECT_GT(answer.certificate.radius, 1e-3);
        EXPECT_TRUE(krawczyk_contracts(geometry, length, w, answer.certificate.half_width_w));
      } else {
        const Certificate own = certify_solution(geometry, length, w);
        EXPECT_EQ(answer.certificate.radius, own.radius);
        EXPECT_EQ(answer.certificate.half_width_w, own.half_width_w);
      }
    }
    EXPECT_EQ(warm_rows > 400, warm);
  }
}

}  // namespace
}  // namespace tmbs
