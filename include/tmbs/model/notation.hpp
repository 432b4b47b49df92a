#pragma once
/// \file
/// Notation of the tmbs core, with the report's names beside ours. docs/equations.md maps every
/// equation of the report (Eq 1-84) to the function that implements it.
///
/// Frames: B is the base (ground, "global") frame, P the platform ("body") frame.
/// Points: Bo and Po are the frame origins, Bi and Pi the base and platform swivel joints of
/// actuator i (i = 1..6, stored as column i-1).
///
///   p_BoBi_B   vector from Bo to Bi, expressed in B              report BASBAS, Bb_i
///   p_PoPi_P   vector from Po to Pi, expressed in P              report PLAPLA, Pp_i
///   R_BP       rotates P vectors into B (Rz Ry Rx, Eq 4)         report TRANS, R
///   p_BoPo_B   platform origin in B, (X, Y, HGT + Z)             report P_b
///   p_BoPi_B   platform swivel point in B (Eq 6)                 report BS_i, swivel point vectors
///   l_BiPi_B   actuator vector Bi -> Pi in B (Eq 7, 8)           report ACTVEC, L_i
///   u_BiPi_B   actuator unit vector in B (Eq 10)                 report UL_i
///   w_BP_P     platform angular velocity, expressed in P         report w_p (ANGVEL)
///   v_BPo_B    platform origin linear velocity, in B             report V_b (LINVEL)
///   S          actuator rates from [w_BP_P; v_BPo_B] (Eq 35-38)  report Smat
///   D          decoupling matrix S^-T A S^-1 (Eq 40-43)           report Dmat
///   T          Jacobian of the Newton-Raphson residuals (Eq 53-76) report Tmat
///
/// Units: inches [in], seconds [s], pounds force [lb], radians [rad].

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products and rotations: without it, cross() does not link
#include <Eigen/LU>        // inverse(), determinant(), PartialPivLU

namespace tmbs {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix36d = Eigen::Matrix<double, 3, 6>;

/// Number of actuators of a Stewart platform.
inline constexpr int kActuatorCount = 6;

}  // namespace tmbs
