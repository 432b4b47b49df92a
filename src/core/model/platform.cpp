#include "tmbs/model/platform.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/SVD>

#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/validity.hpp"

namespace tmbs {
namespace {

PlatformCheck check_joint_set(const Matrix36d& joints, PlatformField field) {
  if (!joints.allFinite()) {
    return {PlatformFault::kNonFinite, field};
  }
  const double scale = std::max(joints.colwise().norm().maxCoeff(), 1.0);
  for (int i = 0; i < kActuatorCount; ++i) {
    for (int j = i + 1; j < kActuatorCount; ++j) {
      if ((joints.col(i) - joints.col(j)).norm() <= kCoincidentJointFraction * scale) {
        return {PlatformFault::kJointsCoincide, field, i + 1, j + 1};
      }
    }
  }
  const Eigen::Vector3d centroid = joints.rowwise().mean();
  const Matrix36d centred = joints.colwise() - centroid;
  const Eigen::JacobiSVD<Matrix36d> svd(centred);
  if (svd.singularValues()(1) <= kCoincidentJointFraction * svd.singularValues()(0)) {
    return {PlatformFault::kJointsCollinear, field};
  }
  return {};
}

PlatformCheck check_positive(double value, PlatformField field) {
  if (!std::isfinite(value)) {
    return {PlatformFault::kNonFinite, field};
  }
  if (!(value > 0.0)) {
    return {PlatformFault::kNotPositive, field};
  }
  return {};
}

}  // namespace

Platform default_platform() {
  return Platform{tmbs_geometry(), tmbs_mass_properties(), ActuatorLimits{}};
}

/// The joint sets of CONFIG, the parameters of PARAMETERS, and S at neutral (Eq 6-9, 35-38).
PlatformCheck check_platform(const Platform& platform) {
  const Geometry& geometry = platform.geometry;
  const MassProperties& mass = platform.mass;
  if (auto check = check_joint_set(geometry.p_BoBi_B, PlatformField::kBaseJoints); !check.ok()) {
    return check;
  }
  if (auto check = check_joint_set(geometry.p_PoPi_P, PlatformField::kPlatformJoints);
      !check.ok()) {
    return check;
  }
  for (const auto& [value, field] : {std::pair{geometry.hgt, PlatformField::kHgt},
                                     std::pair{geometry.dneutral, PlatformField::kDneutral},
                                     std::pair{mass.inertia_P.x(), PlatformField::kInertiaX},
                                     std::pair{mass.inertia_P.y(), PlatformField::kInertiaY},
                                     std::pair{mass.inertia_P.z(), PlatformField::kInertiaZ},
                                     std::pair{mass.mass_menu, PlatformField::kMassMenu},
                                     std::pair{mass.mass_dynamics, PlatformField::kMassDynamics}}) {
    if (auto check = check_positive(value, field); !check.ok()) {
      return check;
    }
  }
  if (!std::isfinite(mass.gravity)) {
    return {PlatformFault::kNonFinite, PlatformField::kGravity};
  }
  if (!(mass.gravity >= kMinGravity && mass.gravity <= kMaxGravity)) {
    return {PlatformFault::kGravityRange, PlatformField::kGravity};
  }
  if (geometry.stroke) {
    if (auto check = check_positive(geometry.stroke->min_length, PlatformField::kStrokeMin);
        !check.ok()) {
      return check;
    }
    if (auto check = check_positive(geometry.stroke->max_length, PlatformField::kStrokeMax);
        !check.ok()) {
      return check;
    }
    if (!(geometry.stroke->min_length < geometry.stroke->max_length)) {
      return {PlatformFault::kStrokeOrder, PlatformField::kStroke};
    }
  }
  const ActuatorState neutral = actuator_state(geometry, Pose::neutral());
  if (!(neutral.length.minCoeff() > 0.0)) {
    return {PlatformFault::kZeroLengthAtNeutral, PlatformField::kGeometry};
  }
  const RateMatrices matrices = rate_matrices(geometry, neutral, mass.inertia_P, mass.mass_menu);
  if (matrices.status != Status::kOk) {
    return {PlatformFault::kSingularAtNeutral, PlatformField::kGeometry};
  }
  // The physical range (validity.hpp): normal doubles, a bounded ratio, a well-conditioned S.
  if (const PlatformCheck range = check_mass_properties(geometry, mass);
      range.fault == PlatformFault::kNotNormal || range.fault == PlatformFault::kMassRatio) {
    return range;
  }
  if (const PlatformCheck neutral_range = check_neutral_pose(geometry);
      neutral_range.fault == PlatformFault::kIllConditionedAtNeutral) {
    return neutral_range;
  }
  return {};
}

std::string_view describe(PlatformFault fault) {
  switch (fault) {
    case PlatformFault::kNone:
      return "ok";
    case PlatformFault::kNonFinite:
      return "a number is not finite";
    case PlatformFault::kNotPositive:
      return "a length, mass or inertia must be positive";
    case PlatformFault::kJointsCoincide:
      return "two joints coincide";
    case PlatformFault::kJointsCollinear:
      return "the six joints are collinear";
    case PlatformFault::kStrokeOrder:
      return "min_length must be less than max_length";
    case PlatformFault::kZeroLengthAtNeutral:
      return "an actuator has zero length at the neutral pose";
    case PlatformFault::kSingularAtNeutral:
      return "the rate matrix S is singular at the neutral pose";
    case PlatformFault::kNotNormal:
      return "a mass or moment of inertia must be a positive normal number";
    case PlatformFault::kMassRatio:
      return "the moments of inertia and the masses (as m r^2) differ by more than the factor "
             "1e7 that double precision can carry through D";
    case PlatformFault::kIllConditionedAtNeutral:
      return "the rate matrix S at the neutral pose has a condition number above 1e7 (the "
             "geometry is nearly singular)";
    case PlatformFault::kGravityRange:
      return "gravity outside the range a motion base can have";
  }
  return "unknown fault";
}

}  // namespace tmbs
