#include "tmbs/workspace.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "eigen_testing.hpp"
#include "random_poses.hpp"
#include "reference_kinematics.hpp"
#include "tmbs/dynamics.hpp"
#include "tmbs/jacobian.hpp"

namespace tmbs {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = std::numbers::pi;

// ---------------------------------------------------------------------------------------------
// Independent reference: the lengths from Eigen's angle-axis rotations (not the library's
// Euler matrices), and a plain fixed-step scan followed by bisection.

Eigen::Matrix3d reference_rotation(const Vector6d& q) {
  return (Eigen::AngleAxisd(q(2), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(q(1), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(q(0), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Vector6d reference_lengths(const Geometry& geometry, const Vector6d& q) {
  const Eigen::Vector3d p_BoPo_B(q(3), q(4), geometry.hgt + q(5));
  return testing::lengths_at(geometry, reference_rotation(q), p_BoPo_B);
}

bool reference_inside(const Geometry& geometry, const StrokeLimits& stroke, const Vector6d& q) {
  const Vector6d length = reference_lengths(geometry, q);
  return geometry.hgt + q(5) > 0.0 && (length.array() >= stroke.min_length).all() &&
         (length.array() <= stroke.max_length).all();
}

/// Steps of 1e-3 (rad or in) from q along direction until outside, then 200 halvings.
double reference_first_limit(const Geometry& geometry, const StrokeLimits& stroke,
                             const Vector6d& q, const Vector6d& direction, double t_max) {
  constexpr double kStep = 1e-3;
  double t_in = 0.0;
  while (t_in < t_max && reference_inside(geometry, stroke, q + (t_in + kStep) * direction)) {
    t_in += kStep;
  }
  double t_out = t_in + kStep;
  for (int k = 0; k < 200; ++k) {
    const double t_mid = 0.5 * (t_in + t_out);
    (reference_inside(geometry, stroke, q + t_mid * direction) ? t_in : t_out) = t_mid;
  }
  return t_in;
}

/// A platform other than the TMBS: smaller circles, other pair spacings and start angles.
Geometry other_platform() {
  ConfigParameters parameters;
  parameters.base_radius = 80.0;
  parameters.platform_radius = 45.0;
  parameters.base_half_spacing = 14.0;
  parameters.platform_half_spacing = 6.0;
  parameters.base_start_angle_deg = 10.0;
  parameters.platform_start_angle_deg = -50.0;
  parameters.hgt = 70.0;
  parameters.dneutral = 0.0;
  Geometry geometry = make_geometry(parameters);
  geometry.dneutral = testing::lengths_at(geometry, Eigen::Matrix3d::Identity(),
                                          Eigen::Vector3d(0.0, 0.0, geometry.hgt))(0);
  return geometry;
}

// The largest |dL/dt| along a degree of freedom alone: 1 for an offset, the largest |Pp_i| for
// an angle (a unit Euler rate is a unit angular velocity).
double length_rate_bound(const Geometry& geometry, int dof) {
  return dof < 3 ? geometry.p_PoPi_P.colwise().norm().maxCoeff() : 1.0;
}

/// Checks the reported bound: every length inside the stroke, the limiting actuator within the
/// bisection tolerance of its bound, and that actuator outside just beyond.
void expect_bound_is_tight(const Geometry& geometry, const StrokeLimits& stroke, Vector6d q,
                           int dof, double value, const LimitHit& hit, double sign) {
  q(dof) = value;
  const Vector6d length = reference_lengths(geometry, q);
  ASSERT_TRUE(reference_inside(geometry, stroke, q)) << "dof " << dof << " at " << value;
  if (hit.bound == WorkspaceBound::kBasePlane) {
    EXPECT_NEAR(geometry.hgt + q(5), 0.0, 2 * kWorkspaceTolerance);
    return;
  }
  ASSERT_TRUE(hit.bound == WorkspaceBound::kMinLength || hit.bound == WorkspaceBound::kMaxLength)
      << bound_name(hit.bound);
  ASSERT_GE(hit.actuator, 0);
  const double bound =
      hit.bound == WorkspaceBound::kMinLength ? stroke.min_length : stroke.max_length;
  // Bisection to 1e-9 in t moves a length by at most 1e-9 times its rate bound, plus the
  // rounding of a 200 in length (64 eps).
  const double tolerance =
      kWorkspaceTolerance * length_rate_bound(geometry, dof) + 64 * kEps * 200.0;
  EXPECT_NEAR(length(hit.actuator), bound, tolerance)
      << "dof " << dof << " actuator " << hit.actuator + 1 << " " << bound_name(hit.bound);
  // Just beyond (twice the tolerance in t) the same actuator is past its bound.
  q(dof) = value + sign * 2 * kWorkspaceTolerance;
  const double beyond = reference_lengths(geometry, q)(hit.actuator);
  if (hit.bound == WorkspaceBound::kMinLength) {
    EXPECT_LT(beyond, stroke.min_length);
  } else {
    EXPECT_GT(beyond, stroke.max_length);
  }
}

void check_excursions(const Geometry& geometry, const StrokeLimits& stroke, const Pose& pose) {
  const Excursions result = excursions(geometry, stroke, pose);
  ASSERT_EQ(result.status, Status::kOk);
  const Vector6d q = pose.to_vector();
  for (int dof = 0; dof < 6; ++dof) {
    SCOPED_TRACE(::testing::Message()
                 << "stroke " << stroke.min_length << ".." << stroke.max_length << ", dof " << dof);
    const Excursion& e = result.dof[static_cast<std::size_t>(dof)];
    const double t_max = dof < 3 ? kPi : 1000.0;
    const double reference_max =
        q(dof) + reference_first_limit(geometry, stroke, q, Vector6d::Unit(dof), t_max);
    const double reference_min =
        q(dof) - reference_first_limit(geometry, stroke, q, -Vector6d::Unit(dof), t_max);
    // Both bisections stop within 1e-9 of the same crossing (the reference to 1e-15).
    EXPECT_NEAR(e.max, reference_max, 2 * kWorkspaceTolerance);
    EXPECT_NEAR(e.min, reference_min, 2 * kWorkspaceTolerance);
    EXPECT_LT(e.min, q(dof));
    EXPECT_GT(e.max, q(dof));
    if (e.max_limit.bound != WorkspaceBound::kSearchRange) {
      expect_bound_is_tight(geometry, stroke, q, dof, e.max, e.max_limit, 1.0);
    }
    if (e.min_limit.bound != WorkspaceBound::kSearchRange) {
      expect_bound_is_tight(geometry, stroke, q, dof, e.min, e.min_limit, -1.0);
    }
  }
}

TEST(Excursions, AgreeWithAnIndependentBisectionForSeveralStrokeRanges) {
  const Geometry geometry = tmbs_geometry();
  for (const StrokeLimits stroke : {StrokeLimits{130.0, 190.0}, StrokeLimits{150.0, 170.0},
                                    StrokeLimits{155.0, 200.0}, StrokeLimits{100.0, 162.0}}) {
    check_excursions(geometry, stroke, Pose::neutral());
  }
}

TEST(Excursions, AgreeWithAnIndependentBisectionAtOtherPosesAndOnAnotherPlatform) {
  const StrokeLimits stroke{130.0, 190.0};
  Pose pose;
  pose.euler = Eigen::Vector3d(0.05, -0.08, 0.1);
  pose.offset = Eigen::Vector3d(4.0, -6.0, 5.0);
  check_excursions(tmbs_geometry(), stroke, pose);
  const Geometry other = other_platform();
  const double neutral = other.dneutral;
  check_excursions(other, StrokeLimits{neutral - 15.0, neutral + 25.0}, Pose::neutral());
  pose.offset = Eigen::Vector3d(2.0, 3.0, -4.0);
  check_excursions(other, StrokeLimits{neutral - 15.0, neutral + 25.0}, pose);
}

TEST(Excursions, NamesTheBasePlaneWhenNoStrokeBoundComesFirst) {
  // With a stroke wide open the platform can come down to the base plane.
  const Geometry geometry = tmbs_geometry();
  const Excursions result = excursions(geometry, StrokeLimits{0.0, 1e4}, Pose::neutral());
  ASSERT_EQ(result.status, Status::kOk);
  EXPECT_EQ(result.dof[5].min_limit.bound, WorkspaceBound::kBasePlane);
  EXPECT_NEAR(result.dof[5].min, -geometry.hgt, kWorkspaceTolerance);
  // No stroke limit stops a rotation about z: a whole half turn each way.
  EXPECT_EQ(result.dof[2].max_limit.bound, WorkspaceBound::kSearchRange);
  EXPECT_EQ(result.dof[2].max, kPi);
}

TEST(Excursions, RefuseAPoseOutsideTheStroke) {
  const Excursions result =
      excursions(tmbs_geometry(), StrokeLimits{170.0, 190.0}, Pose::neutral());
  EXPECT_EQ(result.status, Status::kOutsideStroke);
  Pose bad = Pose::neutral();
  bad.offset.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(excursions(tmbs_geometry(), StrokeLimits{130.0, 190.0}, bad).status,
            Status::kNonFinite);
}

// ---------------------------------------------------------------------------------------------

TEST(Speeds, MoveTheFastestActuatorAtExactlyTheMaximumSpeedColumnByColumn) {
  // The actuator rates of the reported speed, by central differences of the lengths along the
  // motion (the platform turned by exp([w] t), independent of S), reach max_speed and no more.
  const Geometry geometry = tmbs_geometry();
  const double max_speed = 12.0;
  const std::uint64_t seed = testing::test_seed();
  std::vector<Pose> poses = testing::random_poses(20, seed, 0.2, 15.0);
  poses.push_back(Pose::neutral());
  for (const Pose& pose : poses) {
    const Speeds result = speeds(geometry, pose, max_speed);
    ASSERT_EQ(result.status, Status::kOk);
    const ActuatorState state = actuator_state(geometry, pose);
    for (int dof = 0; dof < 6; ++dof) {
      const Vector6d rates = result.speed(dof) * Vector6d::Unit(dof);
      constexpr double kStep = 1e-4;  // [s]
      const Vector6d rate = (testing::lengths_after_motion(geometry, state, rates, kStep) -
                             testing::lengths_after_motion(geometry, state, rates, -kStep)) /
                            (2 * kStep);
      // Central differences: error ~ h^2 |L'''| / 6, below 1e-6 in/s at these rates; the
      // lengths' rounding (1e-13 in) over 2h adds 1e-9 in/s.
      EXPECT_NEAR(rate.cwiseAbs().maxCoeff(), max_speed, 1e-6) << "dof " << dof;
      // The named actuator is one that moves at max_speed (at the symmetric neutral pose
      // several do).
      const int named = result.limit[static_cast<std::size_t>(dof)].actuator;
      ASSERT_GE(named, 0);
      EXPECT_NEAR(std::abs(rate(named)), max_speed, 1e-6) << "dof " << dof;
      EXPECT_EQ(result.limit[static_cast<std::size_t>(dof)].bound, WorkspaceBound::kMaxSpeed);
    }
  }
}

TEST(Speeds, ScaleWithTheSpeedLimitAndRefuseABadOne) {
  const Geometry geometry = tmbs_geometry();
  const Speeds one = speeds(geometry, Pose::neutral(), 1.0);
  const Speeds ten = speeds(geometry, Pose::neutral(), 10.0);
  EXPECT_EIGEN_NEAR(ten.speed, 10.0 * one.speed, 10.0 * one.speed.maxCoeff() * 4 * kEps);
  EXPECT_EQ(speeds(geometry, Pose::neutral(), 0.0).status, Status::kInvalidArgument);
  EXPECT_EQ(speeds(geometry, Pose::neutral(), std::nan("")).status, Status::kNonFinite);
}

// ---------------------------------------------------------------------------------------------

/// The wrench map written out again: column i = [u_i; Pp_i x (R^T u_i)] from the reference
/// lengths' geometry.
Matrix6d reference_wrench_map(const Geometry& geometry, const Vector6d& q) {
  const Eigen::Matrix3d R = reference_rotation(q);
  const Eigen::Vector3d p_BoPo_B(q(3), q(4), geometry.hgt + q(5));
  Matrix6d W;
  for (int i = 0; i < kActuatorCount; ++i) {
    const Eigen::Vector3d u =
        (p_BoPo_B + R * geometry.p_PoPi_P.col(i) - geometry.p_BoBi_B.col(i)).normalized();
    W.col(i) << u, geometry.p_PoPi_P.col(i).cross(R.transpose() * u);
  }
  return W;
}

/// The actuator forces of a pure torque (k = 0..2, about x, y, z of P) or force (k = 3..5,
/// along X, Y, Z of B) f, by Householder QR (not the library's LU). W's rows are [force; torque].
Vector6d forces_for(const Matrix6d& W, int k, double f) {
  const int row = k < 3 ? k + 3 : k - 3;
  return W.colPivHouseholderQr().solve(f * Vector6d::Unit(row));
}

void check_pure_wrench(const Matrix6d& W, const ForceLimits& limits, int k, double f,
                       const LimitHit& hit) {
  ASSERT_TRUE(std::isfinite(f));
  const Vector6d Q = forces_for(W, k, f);
  // Two solves of a system with cond(W) ~ 1e2 to 1e3 agree to 1e3 * 16 eps relative.
  const double tolerance = 1e3 * 16 * kEps * std::max(std::abs(limits.min_force), limits.max_force);
  EXPECT_GE(Q.minCoeff(), limits.min_force - tolerance) << "direction " << k;
  EXPECT_LE(Q.maxCoeff(), limits.max_force + tolerance) << "direction " << k;
  ASSERT_GE(hit.actuator, 0);
  const double bound = hit.bound == WorkspaceBound::kMaxForce ? limits.max_force : limits.min_force;
  EXPECT_NEAR(Q(hit.actuator), bound, tolerance) << "direction " << k;
  // A force larger by one part in a million is out of the limits.
  const Vector6d beyond = forces_for(W, k, f * (1.0 + 1e-6));
  EXPECT_TRUE(beyond.minCoeff() < limits.min_force - tolerance ||
              beyond.maxCoeff() > limits.max_force + tolerance)
      << "direction " << k << " f " << f;
}

TEST(PureWrenches, HaveOneActuatorAtItsLimitAndALargerWrenchIsInfeasible) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const std::uint64_t seed = testing::test_seed();
  std::vector<Pose> poses = testing::random_poses(20, seed, 0.2, 15.0);
  poses.push_back(Pose::neutral());
  for (const ForceLimits limits :
       {ForceLimits{-50000.0, 50000.0}, ForceLimits{-30000.0, 80000.0}, ForceLimits{-1e4, 1e5}}) {
    for (const Pose& pose : poses) {
      const PureWrenches result =
          pure_wrenches(geometry, pose, limits, mass.mass_dynamics, mass.gravity);
      ASSERT_EQ(result.status, Status::kOk);
      const Matrix6d W = reference_wrench_map(geometry, pose.to_vector());
      for (int k = 0; k < 6; ++k) {
        const auto index = static_cast<std::size_t>(k);
        EXPECT_GE(result.max(k), 0.0);
        EXPECT_LE(result.min(k), 0.0);
        check_pure_wrench(W, limits, k, result.max(k), result.max_limit[index]);
        if (result.min(k) < 0.0) {
          check_pure_wrench(W, limits, k, result.min(k), result.min_limit[index]);
        }
      }
    }
  }
}

TEST(PureWrenches, AreSymmetricForSymmetricLimits) {
  // With limits +/-F the feasible set is symmetric, so min = -max and f_max = F / max |c_i|.
  const Geometry geometry = tmbs_geometry();
  Pose pose;
  pose.euler = Eigen::Vector3d(0.1, 0.05, -0.1);
  pose.offset = Eigen::Vector3d(3.0, 1.0, -2.0);
  const PureWrenches result = pure_wrenches(geometry, pose, {-4e4, 4e4}, 192.0, 386.4);
  ASSERT_EQ(result.status, Status::kOk);
  EXPECT_EIGEN_NEAR(result.min, -result.max, 0.0);
  const Matrix6d C = reference_wrench_map(geometry, pose.to_vector()).inverse();
  for (int k = 0; k < 6; ++k) {
    const int row = k < 3 ? k + 3 : k - 3;  // W's rows are [force; torque]
    EXPECT_NEAR(result.max(k), 4e4 / C.col(row).cwiseAbs().maxCoeff(), result.max(k) * 1e-12);
  }
}

TEST(PureWrenches, ThePayloadIsWhatHoldCanCarryAtTheForceLimit) {
  // hold_forces for a platform heavier by the payload has an actuator exactly at max_force.
  const Geometry geometry = tmbs_geometry();
  MassProperties mass = tmbs_mass_properties();
  const ForceLimits limits{-60000.0, 60000.0};
  Pose pose = Pose::neutral();
  pose.offset.x() = 10.0;
  const PureWrenches result =
      pure_wrenches(geometry, pose, limits, mass.mass_dynamics, mass.gravity);
  ASSERT_EQ(result.status, Status::kOk);
  ASSERT_GT(result.payload_lb, 0.0);
  mass.mass_dynamics += result.payload_lb / mass.gravity;
  const HoldForces hold = hold_forces(geometry, mass, pose);
  ASSERT_EQ(hold.status, Status::kOk);
  // 6e4 lb to a relative 1e-12 (a 6x6 solve with cond(W) ~ 1e2).
  EXPECT_NEAR(hold.force_lb.cwiseAbs().maxCoeff(), 60000.0, 60000.0 * 1e-12);
  // The actuator named is one at the limit. At this pose (X only) actuators 1 and 6 are mirror
  // images, and CONFIG's joints, computed in degrees, mirror exactly: their forces tie to
  // round-off, and either may be the one named.
  ASSERT_GE(result.payload_limit.actuator, 0);
  ASSERT_LT(result.payload_limit.actuator, 6);
  EXPECT_NEAR(std::abs(hold.force_lb(result.payload_limit.actuator)),
              hold.force_lb.cwiseAbs().maxCoeff(), 60000.0 * 1e-12);
}

TEST(PureWrenches, RefuseBadLimits) {
  const Geometry geometry = tmbs_geometry();
  EXPECT_EQ(pure_wrenches(geometry, Pose::neutral(), {10.0, -10.0}, 1.0, 1.0).status,
            Status::kInvalidArgument);
  EXPECT_EQ(pure_wrenches(geometry, Pose::neutral(), {std::nan(""), 1.0}, 1.0, 1.0).status,
            Status::kNonFinite);
}

// ---------------------------------------------------------------------------------------------
// Volumes and areas against solids with a closed form. With every platform joint at the
// platform origin and the base joints at two points A and B (three each), the constant-
// orientation workspace with lengths <= R is the intersection of two balls of radius R (a
// lens), cut by the base plane through A and B: half the lens.

Geometry lens_platform(double separation, double hgt) {
  Geometry geometry;
  geometry.p_PoPi_P.setZero();
  for (int i = 0; i < kActuatorCount; ++i) {
    geometry.p_BoBi_B.col(i) << (i < 3 ? 0.5 : -0.5) * separation, 0.0, 0.0;
  }
  geometry.hgt = hgt;
  geometry.dneutral = 0.0;
  return geometry;
}

/// The volume of the intersection of two balls of radius R with centres d apart.
double lens_volume(double R, double d) {
  return kPi * (4 * R + d) * (2 * R - d) * (2 * R - d) / 12.0;
}

/// The area of the intersection of two discs of radius r with centres d apart.
double lens_area(double r, double d) {
  return 2 * r * r * std::acos(d / (2 * r)) - 0.5 * d * std::sqrt(4 * r * r - d * d);
}

TEST(WorkspaceVolume, ConvergesToHalfALensAndItsStatedErrorHolds) {
  constexpr double kRadius = 100.0;
  constexpr double kSeparation = 60.0;
  const Geometry geometry = lens_platform(kSeparation, 50.0);
  const StrokeLimits stroke{0.0, kRadius};
  const double exact = 0.5 * lens_volume(kRadius, kSeparation);
  // The rule's error is irregular across the kinks (the lens's rim, its cut by the base
  // plane), so the check is on the stated error: it holds at each resolution and shrinks.
  double previous_stated = std::numeric_limits<double>::infinity();
  double error = 0.0;
  for (const int cells : {8, 16, 32, 48}) {
    const WorkspaceVolume v =
        workspace_volume(geometry, stroke, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), cells);
    ASSERT_EQ(v.status, Status::kOk);
    error = std::abs(v.volume - exact);
    std::cout << "cells " << cells << ": volume " << v.volume << " exact " << exact << " error "
              << error << " stated " << v.volume_error << "\n";
    EXPECT_LE(error, v.volume_error) << "cells " << cells;
    EXPECT_LT(v.volume_error, previous_stated) << "cells " << cells;
    previous_stated = v.volume_error;
  }
  // At 48 cells the stated error is under 0.05 %, the true one within it.
  EXPECT_LT(previous_stated, 5e-4 * exact);
}

TEST(WorkspaceVolume, IsAHemisphereForOneBall) {
  const Geometry geometry = lens_platform(0.0, 30.0);
  const WorkspaceVolume v = workspace_volume(geometry, StrokeLimits{0.0, 80.0},
                                             Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 48);
  ASSERT_EQ(v.status, Status::kOk);
  const double exact = 2.0 / 3.0 * kPi * 80.0 * 80.0 * 80.0;
  EXPECT_LE(std::abs(v.volume - exact), v.volume_error);
  EXPECT_LT(std::abs(v.volume - exact), 5e-3 * exact);  // as above
}

/// Every joint pair at one point 50 in above the base origin: lengths are distances from the
/// platform origin to that point, so the workspace is a spherical shell cut by the base plane.
Geometry shell_platform() {
  Geometry geometry = lens_platform(0.0, 50.0);
  geometry.p_BoBi_B.row(2).setConstant(50.0);
  return geometry;
}

TEST(PathIntervals, FindTheHoleOfASphericalShell) {
  // From 40 in beside the centre along +x: inside for t in [0, 20], in the hole of radius 20
  // for t in (20, 60), inside again up to the outer radius 80 at t = 120.
  const PathIntervals path = inside_intervals_along(shell_platform(), StrokeLimits{20.0, 80.0},
                                                    (Vector6d() << 0, 0, 0, -40, 0, 0).finished(),
                                                    Vector6d::Unit(3), 500.0);
  ASSERT_EQ(path.status, Status::kOk);
  ASSERT_EQ(path.count, 2);
  EXPECT_EQ(path.enter[0], 0.0);
  // Each end within the bisection tolerance of its crossing (the lengths change at 1 in/in).
  EXPECT_NEAR(path.leave[0], 20.0, kWorkspaceTolerance);
  EXPECT_NEAR(path.enter[1], 60.0, kWorkspaceTolerance);
  EXPECT_NEAR(path.leave[1], 120.0, kWorkspaceTolerance);
  EXPECT_EQ(path.leave_limit[0].bound, WorkspaceBound::kMinLength);
  EXPECT_EQ(path.leave_limit[1].bound, WorkspaceBound::kMaxLength);
}

TEST(WorkspaceVolume, CountsWhatTheCentreCannotSeeInACutShell) {
  // The shell 20..80 in about a point 50 in above the base plane, less the cap below the plane
  // (height 30 of the outer sphere), seen from beside the hole: rays through the hole leave and
  // enter again.
  const double exact = 4.0 / 3.0 * kPi * (80.0 * 80.0 * 80.0 - 20.0 * 20.0 * 20.0) -
                       kPi * 30.0 * 30.0 * (3 * 80.0 - 30.0) / 3.0;
  const WorkspaceVolume v =
      workspace_volume(shell_platform(), StrokeLimits{20.0, 80.0}, Eigen::Vector3d::Zero(),
                       Eigen::Vector3d(-40.0, 0.0, 0.0), 32);
  ASSERT_EQ(v.status, Status::kOk);
  std::cout << "shell: volume " << v.volume << " exact " << exact << " stated error "
            << v.volume_error << ", " << v.hidden_rays << " of " << v.rays
            << " rays leave and enter again\n";
  EXPECT_GT(v.hidden_rays, 0);
  EXPECT_LE(std::abs(v.volume - exact), v.volume_error);
  EXPECT_LT(v.volume_error, 1e-2 * exact);
}

TEST(WorkspaceVolume, AgreesWithMonteCarloForTheTmbs) {
  // Uniform points in a box around the TMBS's constant-orientation workspace (stroke 130..190
  // in, neutral orientation): the fraction inside times the box volume, within four standard
  // errors plus the traced volume's stated error (a false alarm about once in 16000 runs).
  // Monte Carlo counts every inside point, the rays only what the centre sees: their
  // agreement also shows that the part hidden from the centre is within that interval.
  const Geometry geometry = tmbs_geometry();
  const StrokeLimits stroke{130.0, 190.0};
  const WorkspaceVolume v =
      workspace_volume(geometry, stroke, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 32);
  ASSERT_EQ(v.status, Status::kOk);
  const Eigen::Vector3d low(-80.0, -80.0, -45.0);
  const Eigen::Vector3d high(80.0, 80.0, 45.0);
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr int kSamples = 1600000;
  int inside = 0;
  Eigen::Vector3d inside_low = high;
  Eigen::Vector3d inside_high = low;
  for (int n = 0; n < kSamples; ++n) {
    Vector6d q = Vector6d::Zero();
    for (int k = 0; k < 3; ++k) {
      q(3 + k) = low(k) + unit(generator) * (high(k) - low(k));
    }
    if (reference_inside(geometry, stroke, q)) {
      ++inside;
      inside_low = inside_low.cwiseMin(q.tail<3>());
      inside_high = inside_high.cwiseMax(q.tail<3>());
    }
  }
  // The box holds the whole workspace: no inside point comes near its faces.
  EXPECT_TRUE(((inside_low - low).array() > 2.0).all()) << inside_low.transpose();
  EXPECT_TRUE(((high - inside_high).array() > 2.0).all()) << inside_high.transpose();
  const double box = (high - low).prod();
  const double fraction = static_cast<double>(inside) / kSamples;
  const double monte_carlo = box * fraction;
  const double standard_error = box * std::sqrt(fraction * (1 - fraction) / kSamples);
  std::cout << "traced " << v.volume << " +/- " << v.volume_error << " in^3, Monte Carlo "
            << monte_carlo << " +/- " << standard_error << " (1 sigma)\n";
  EXPECT_NEAR(v.volume, monte_carlo, 4 * standard_error + v.volume_error);
  // cond S at the sampled points (the centre, the neutral pose, among them): finite inside, and
  // the smallest no larger than the neutral pose's.
  const double neutral_condition =
      condition_number(rate_matrix(geometry, actuator_state(geometry, Pose::neutral())));
  EXPECT_LE(v.min_condition, neutral_condition);
  EXPECT_GE(v.min_condition, 1.0);
  EXPECT_TRUE(std::isfinite(v.max_condition));
  EXPECT_GE(v.max_condition, v.min_condition);
}

TEST(Slices, AreaOfALensSliceConvergesAndItsStatedErrorHolds) {
  constexpr double kRadius = 100.0;
  constexpr double kSeparation = 60.0;
  const Geometry geometry = lens_platform(kSeparation, 50.0);
  const StrokeLimits stroke{0.0, kRadius};
  // At Z = 10 the plane is 60 in above A and B: discs of radius sqrt(100^2 - 60^2) = 80.
  const double exact = lens_area(80.0, kSeparation);
  double previous_error = std::numeric_limits<double>::infinity();
  for (const int rays : {16, 64, 256, 1024}) {
    const Slice slice = trace_slice(geometry, stroke, Eigen::Vector3d::Zero(),
                                    Eigen::Vector3d(0.0, 0.0, 10.0), SlicePlane::kXY, rays);
    ASSERT_EQ(slice.status, Status::kOk);
    const double error = std::abs(slice.area - exact);
    EXPECT_LE(error, slice.area_error) << "rays " << rays;
    EXPECT_LT(error, previous_error) << "rays " << rays;
    previous_error = error;
    // Every traced point is on one of the two circles, to the bisection tolerance.
    for (const Eigen::Vector2d& point : slice.boundary) {
      const double to_a = std::hypot(point.x() - 30.0, point.y());
      const double to_b = std::hypot(point.x() + 30.0, point.y());
      EXPECT_NEAR(std::max(to_a, to_b), 80.0, 2 * kWorkspaceTolerance);
    }
  }
  EXPECT_LT(previous_error, 1e-3 * exact);  // second order at 1024 rays
}

TEST(Slices, TheBoundaryOfTheTmbsHasOneActuatorAtItsLimit) {
  const Geometry geometry = tmbs_geometry();
  const StrokeLimits stroke{130.0, 190.0};
  for (const SlicePlane plane : {SlicePlane::kXY, SlicePlane::kXZ, SlicePlane::kYZ}) {
    const Slice slice = trace_slice(geometry, stroke, Eigen::Vector3d(0.0, 0.0, 0.1),
                                    Eigen::Vector3d(0.0, 0.0, 5.0), plane, 64);
    ASSERT_EQ(slice.status, Status::kOk);
    ASSERT_EQ(slice.boundary.size(), 64u);
    for (std::size_t j = 0; j < slice.boundary.size(); ++j) {
      Vector6d q;
      q << 0.0, 0.0, 0.1, 0.0, 0.0, 5.0;
      const int u = plane == SlicePlane::kYZ ? 4 : 3;
      const int v = plane == SlicePlane::kXY ? 4 : 5;
      q(u) = slice.boundary[j].x();
      q(v) = slice.boundary[j].y();
      ASSERT_TRUE(reference_inside(geometry, stroke, q));
      const LimitHit& hit = slice.limit[j];
      ASSERT_GE(hit.actuator, 0);
      const double bound =
          hit.bound == WorkspaceBound::kMinLength ? stroke.min_length : stroke.max_length;
      // 1e-9 in along a ray moves a length by at most 1e-9 in, plus rounding of 200 in.
      EXPECT_NEAR(reference_lengths(geometry, q)(hit.actuator), bound,
                  kWorkspaceTolerance + 64 * kEps * 200.0);
    }
  }
}

TEST(Slices, TheGridMarksInsideNodesAndTheirConditionNumbers) {
  const Geometry geometry = tmbs_geometry();
  const StrokeLimits stroke{130.0, 190.0};
  const Slice slice = trace_slice(geometry, stroke, Eigen::Vector3d::Zero(),
                                  Eigen::Vector3d::Zero(), SlicePlane::kXY, 64);
  const SliceGrid grid = slice_grid(geometry, stroke, Eigen::Vector3d::Zero(), slice, 21);
  ASSERT_EQ(grid.condition.size(), 21u * 21u);
  int inside = 0;
  for (std::size_t row = 0; row < 21; ++row) {
    for (std::size_t column = 0; column < 21; ++column) {
      Vector6d q = Vector6d::Zero();
      q(3) = grid.u[column];
      q(4) = grid.v[row];
      const double condition = grid.condition[row * 21 + column];
      EXPECT_EQ(reference_inside(geometry, stroke, q), !std::isnan(condition));
      if (!std::isnan(condition)) {
        ++inside;
        EXPECT_GE(condition, grid.min_condition);
      }
    }
  }
  EXPECT_EQ(inside, grid.inside_nodes);
  EXPECT_GT(inside, 100);
  // The grid's nodes fill the bounding box of the traced boundary (2 % wider each way).
  EXPECT_LT(grid.u.front(), slice.boundary[32].x());  // the ray at 180 deg
  EXPECT_GT(grid.u.back(), slice.boundary[0].x());
}

TEST(Slices, RefuseACentreOutsideAndABadRayCount) {
  const Geometry geometry = tmbs_geometry();
  EXPECT_EQ(trace_slice(geometry, {130.0, 190.0}, Eigen::Vector3d::Zero(),
                        Eigen::Vector3d(0.0, 0.0, 80.0), SlicePlane::kXY, 16)
                .status,
            Status::kOutsideStroke);
  EXPECT_EQ(trace_slice(geometry, {130.0, 190.0}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                        SlicePlane::kXY, 7)
                .status,
            Status::kInvalidArgument);
  EXPECT_EQ(workspace_volume(geometry, {130.0, 190.0}, Eigen::Vector3d::Zero(),
                             Eigen::Vector3d::Zero(), 5)
                .status,
            Status::kInvalidArgument);
}

}  // namespace
}  // namespace tmbs
