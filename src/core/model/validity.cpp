#include "tmbs/model/validity.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/model/pose.hpp"

namespace tmbs {
namespace {

bool positive_normal(double value) { return value > 0.0 && std::isnormal(value); }

}  // namespace

PlatformCheck check_mass_properties(const Geometry& geometry, const MassProperties& mass) {
  constexpr std::array<PlatformField, 3> kMoments = {
      PlatformField::kInertiaX, PlatformField::kInertiaY, PlatformField::kInertiaZ};
  for (int k = 0; k < 3; ++k) {
    if (!positive_normal(mass.inertia_P(k))) {
      return {.fault = PlatformFault::kNotNormal,
              .field = kMoments[static_cast<std::size_t>(k)],
              .value = mass.inertia_P(k)};
    }
  }
  const std::array<double, 2> masses = {mass.mass_menu, mass.mass_dynamics};
  for (int k = 0; k < 2; ++k) {
    if (!positive_normal(masses[static_cast<std::size_t>(k)])) {
      return {.fault = PlatformFault::kNotNormal,
              .field = k == 0 ? PlatformField::kMassMenu : PlatformField::kMassDynamics,
              .value = masses[static_cast<std::size_t>(k)]};
    }
  }
  if (!std::isfinite(mass.gravity)) {
    return {.fault = PlatformFault::kNonFinite,
            .field = PlatformField::kGravity,
            .value = mass.gravity};
  }
  // Eq 40-43: A = diag(Ix, Iy, Iz, m, m, m) meets S^-1, whose angular and linear columns
  // differ by the joint radius r; in the same units the entries are I_k and m r^2.
  const double radius_squared = geometry.p_PoPi_P.colwise().squaredNorm().mean();
  double smallest = mass.inertia_P.minCoeff();
  double largest = mass.inertia_P.maxCoeff();
  for (const double m : masses) {
    // Scaled one factor at a time so that m r^2 overflows to inf only when it must.
    const double scaled = m * radius_squared;
    smallest = std::min(smallest, scaled);
    largest = std::max(largest, scaled);
  }
  const double ratio = largest / smallest;
  if (!(ratio <= kMaxPlatformCondition)) {
    return {.fault = PlatformFault::kMassRatio, .value = ratio};
  }
  return {};
}

PlatformCheck check_neutral_pose(const Geometry& geometry) {
  const ActuatorState neutral = actuator_state(geometry, Pose::neutral());
  if (actuator_state_status(neutral) != Status::kOk) {
    return {.fault = PlatformFault::kZeroLengthAtNeutral, .field = PlatformField::kGeometry};
  }
  const double condition = condition_number(rate_matrix(geometry, neutral));
  if (!(condition <= kMaxPlatformCondition)) {
    return {.fault = PlatformFault::kIllConditionedAtNeutral,
            .field = PlatformField::kGeometry,
            .value = condition};
  }
  return {};
}

Status actuator_state_status(const ActuatorState& state) {
  const bool finite = state.R_BP.allFinite() && state.p_BoPo_B.allFinite() &&
                      state.p_BoPi_B.allFinite() && state.l_BiPi_B.allFinite() &&
                      state.length.allFinite() && state.u_BiPi_B.allFinite() &&
                      state.leg_command.allFinite();
  if (!finite || !(state.length.minCoeff() > 0.0)) {
    return Status::kNonFinite;
  }
  return Status::kOk;
}

}  // namespace tmbs
