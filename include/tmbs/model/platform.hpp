#pragma once
/// \file
/// The platform a computation works on: joint geometry (subroutine CONFIG) and mass properties
/// (program PARAMETERS), with the physical checks that make it a platform six actuators can
/// hold. The report's TMBS is the default; the configuration file gives others.

#include <string_view>

#include "tmbs/model/geometry.hpp"
#include "tmbs/model/limits.hpp"

namespace tmbs {

/// Everything the kinematics and the dynamics need to know about the platform.
struct Platform {
  Geometry geometry = tmbs_geometry();           // joints, HGT, DNEUTRAL, optional stroke limits
  MassProperties mass = tmbs_mass_properties();  // inertia, the two RMASS, gravity
  ActuatorLimits limits;  // stroke, speed, acceleration, force limits ([limits]; the stroke also
                          // from [geometry.stroke]); none by default
};

/// The report's TMBS (CONFIG and PARAMETERS, report section 5.1 and Table 1).
Platform default_platform();

/// What check_platform found wrong.
enum class PlatformFault {
  kNone,                 ///< a valid platform
  kNonFinite,            ///< a number (or a joint coordinate) is not finite
  kNotPositive,          ///< a length, mass or inertia is zero or negative
  kJointsCoincide,       ///< two joints of one set coincide (joint_a, joint_b)
  kJointsCollinear,      ///< the six joints of one set lie on a line
  kStrokeOrder,          ///< the stroke limits have min_length >= max_length
  kZeroLengthAtNeutral,  ///< an actuator has zero length at the neutral pose (Eq 6-9)
  kSingularAtNeutral,    ///< the rate matrix S is singular at the neutral pose (Eq 35-38)
  kNotNormal,            ///< a mass or inertia is below the normal doubles (denormal)
  kMassRatio,            ///< the inertias and masses (as m r^2) span more than 1e7 (validity.hpp)
  kIllConditionedAtNeutral,  ///< cond_2(S) at the neutral pose beyond kMaxPlatformCondition
  kGravityRange,             ///< gravity outside [kMinGravity, kMaxGravity]
};

/// The gravity a platform may have [in/s^2]: 1 to 1e5 (0.0026 g to 260 g; the TMBS's is
/// 32.2 * 12 = 386.4). Outside it the weight terms are not a motion base's: zero or negative
/// gravity turns the hold forces around, 1e300 makes them overflow.
inline constexpr double kMinGravity = 1.0;
inline constexpr double kMaxGravity = 1e5;

/// Which part of the platform the fault is in.
enum class PlatformField {
  kNone,
  kBaseJoints,
  kPlatformJoints,
  kHgt,
  kDneutral,
  kInertiaX,
  kInertiaY,
  kInertiaZ,
  kMassMenu,
  kMassDynamics,
  kGravity,
  kStrokeMin,
  kStrokeMax,
  kStroke,    // the pair of stroke limits
  kGeometry,  // the geometry as a whole
};

/// The outcome of check_platform: the first fault found and where it is.
struct PlatformCheck {
  PlatformFault fault = PlatformFault::kNone;
  PlatformField field = PlatformField::kNone;
  int joint_a = 0;  // kJointsCoincide: the two joints, 1-based
  int joint_b = 0;
  double value = 0.0;  // the value at fault (kMassRatio: the ratio; kIllConditionedAtNeutral:
                       // cond_2(S); kNotNormal, kNonFinite of gravity: the number)
  constexpr bool ok() const { return fault == PlatformFault::kNone; }
};

/// A short English description of a fault, for messages (without the field it is in).
std::string_view describe(PlatformFault fault);

/// Joints closer than this fraction of the largest joint radius count as coincident, and a
/// joint set whose second singular value (after centring) is below this fraction of its first
/// counts as collinear. 1e-9 is far above round-off (1e-16 relative) and far below any
/// buildable spacing (the TMBS pairs are 18 in apart on 100 in circles).
inline constexpr double kCoincidentJointFraction = 1e-9;

/// Checks a platform, in this order: each joint set finite, no two joints coincident, not
/// collinear; HGT, DNEUTRAL, the inertias and both masses finite and positive; gravity finite;
/// stroke limits positive with min < max; every actuator of non-zero length and S (Eq 35-38)
/// regular at the neutral pose; the masses and inertias normal doubles within the ratio of
/// kMaxPlatformCondition, and cond_2(S) at neutral at most kMaxPlatformCondition
/// (tmbs/model/validity.hpp).
PlatformCheck check_platform(const Platform& platform);

}  // namespace tmbs
