// The workspace's excursions, speeds and pure wrenches against independent references.

#include "workspace_support.hpp"

namespace tmbs {
namespace {

using namespace workspace_testing;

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

}  // namespace
}  // namespace tmbs
