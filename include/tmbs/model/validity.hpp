#pragma once
/// \file
/// Whether a platform and the intermediate values of a pose are within what double precision
/// can carry: the physical range of the mass properties, the conditioning of S at the neutral
/// pose (report Eq 35-38), and finite swivel points, lengths and unit vectors (Eq 6-10).

#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/model/status.hpp"

namespace tmbs {

/// The largest condition number accepted for S at the neutral pose and for the ratio of the
/// largest to the smallest diagonal entry of A = diag(Ix, Iy, Iz, m r^2) (r the platform's
/// RMS joint radius). Below 1/sqrt(eps) = 6.7e7, so that solves through S and D keep at least
/// half of double's digits; the TMBS has 141 (S) and 79 (A, mass_menu).
inline constexpr double kMaxPlatformCondition = 1e7;

/// Mass properties within the physical range: positive normal doubles whose ratio, with the
/// masses as m r^2 at the platform's joint radius, is at most kMaxPlatformCondition (Eq 40-43).
/// The first fault: kNotNormal (field the moment or mass), kNonFinite (kGravity), kMassRatio
/// (value the ratio); PlatformCheck::ok() otherwise.
PlatformCheck check_mass_properties(const Geometry& geometry, const MassProperties& mass);

/// Nonzero finite lengths and cond_2(S) at most kMaxPlatformCondition at the neutral pose
/// (report Eq 9, 35-38): kZeroLengthAtNeutral, or kIllConditionedAtNeutral with the condition
/// number as the value; PlatformCheck::ok() otherwise.
PlatformCheck check_neutral_pose(const Geometry& geometry);

/// kNonFinite unless the rotation, swivel points, lengths, unit vectors and leg commands of
/// the state are finite and every length is nonzero (report Eq 4, 6-10); kOk otherwise. Every
/// result computed from an ActuatorState passes through this check first.
Status actuator_state_status(const ActuatorState& state);

}  // namespace tmbs
