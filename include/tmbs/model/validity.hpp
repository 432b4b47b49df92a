#pragma once
/// \file
/// Whether a platform and the intermediate values of a pose are within what double precision
/// can carry: the physical range of the mass properties, the conditioning of S at the neutral
/// pose (report Eq 35-38), and finite swivel points, lengths and unit vectors (Eq 6-10).

#include <string_view>

#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/status.hpp"

namespace tmbs {

/// The largest condition number accepted for S at the neutral pose and for the ratio of the
/// largest to the smallest diagonal entry of A = diag(Ix, Iy, Iz, m r^2) (r the platform's
/// RMS joint radius). Below 1/sqrt(eps) = 6.7e7, so that solves through S and D keep at least
/// half of double's digits; the TMBS has 141 (S) and 79 (A, mass_menu).
inline constexpr double kMaxPlatformCondition = 1e7;

/// What makes a platform unusable.
enum class RangeDefect {
  kNone,
  kInertiaNotNormal,   ///< a principal moment is not a positive normal double
  kMassNotNormal,      ///< mass_menu or mass_dynamics is not a positive normal double
  kGravityNotFinite,   ///< gravity is not a finite number
  kMassRatio,          ///< max/min of diag(Ix, Iy, Iz, m r^2) beyond kMaxPlatformCondition
  kZeroNeutralLength,  ///< an actuator has zero (or non-finite) length at the neutral pose
  kNeutralCondition,   ///< cond_2(S) at the neutral pose beyond kMaxPlatformCondition
};

/// The first defect found, which entry (0-2 for the moments; 0 mass_menu, 1 mass_dynamics)
/// and the offending value (the ratio or the condition number for those defects).
struct RangeCheck {
  RangeDefect defect = RangeDefect::kNone;
  int index = 0;
  double value = 0.0;
};

/// Mass properties within the physical range: positive normal doubles whose ratio, with the
/// masses as m r^2 at the platform's joint radius, is at most kMaxPlatformCondition (Eq 40-43).
RangeCheck check_mass_properties(const Geometry& geometry, const MassProperties& mass);

/// Nonzero finite lengths and cond_2(S) at most kMaxPlatformCondition at the neutral pose
/// (report Eq 9, 35-38).
RangeCheck check_neutral_pose(const Geometry& geometry);

/// kNonFinite unless the rotation, swivel points, lengths, unit vectors and leg commands of
/// the state are finite and every length is nonzero (report Eq 4, 6-10); kOk otherwise. Every
/// result computed from an ActuatorState passes through this check first.
Status actuator_state_status(const ActuatorState& state);

/// A short English description of a defect, for messages.
constexpr std::string_view describe(RangeDefect defect) {
  switch (defect) {
    case RangeDefect::kNone:
      return "ok";
    case RangeDefect::kInertiaNotNormal:
      return "a principal moment of inertia must be a positive normal number";
    case RangeDefect::kMassNotNormal:
      return "the mass must be a positive normal number";
    case RangeDefect::kGravityNotFinite:
      return "gravity must be a finite number";
    case RangeDefect::kMassRatio:
      return "the moments of inertia and the masses (as m r^2) differ by more than the factor "
             "1e7 that double precision can carry through D";
    case RangeDefect::kZeroNeutralLength:
      return "an actuator has zero length at the neutral pose";
    case RangeDefect::kNeutralCondition:
      return "the rate matrix S at the neutral pose has a condition number above 1e7 (the "
             "geometry is nearly singular)";
  }
  return "unknown defect";
}

}  // namespace tmbs
