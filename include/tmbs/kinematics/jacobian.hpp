#pragma once
/// \file
/// The rate matrix S, its inverse and the decoupling matrix D (report Eq 21-43; SMATRIX,
/// DMATRIX, RATES).

#include <Eigen/Core>

#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"
#include "tmbs/model/status.hpp"

namespace tmbs {

/// Reciprocal condition number of S below which S^-1 and D are refused. S is well scaled
/// (unit-vector rows, angular columns of order the joint radius, 100 in), so 1e-12 is far
/// below any pose the TMBS can reach and far above round-off (6 * eps ~ 1e-15).
inline constexpr double kMinReciprocalCondition = 1e-12;

/// S: actuator rates L' = S [w_BP_P; v_BPo_B] (report Eq 35-38). Row i = [Sa_i | Sb_i] with
/// Sa_i = (Pp_i x V_i) / |L_i|, V_i = R^T (P_b - Bb_i), Sb_i = L_i / |L_i|.
Matrix6d rate_matrix(const Geometry& geometry, const ActuatorState& state);

/// S, S^-1, D and how well S is conditioned.
struct RateMatrices {
  Status status;                // kOk, or kSingularMatrix (then S_inv and D are not valid)
  Matrix6d S;                   // (Eq 35-38)
  Matrix6d S_inv;               // the Jacobian [w_BP_P; v_BPo_B] = S^-1 L' (Eq 39)
  Matrix6d D;                   // S^-T diag(Ix, Iy, Iz, m, m, m) S^-1 (Eq 40-43)
  double reciprocal_condition;  // LU estimate of 1 / cond_1(S); small means nearly singular
};

/// S, its inverse and D at a pose (report Eq 21-43). The menu program uses
/// MassProperties::mass_menu for `mass`, the dynamics MassProperties::mass_dynamics.
RateMatrices rate_matrices(const Geometry& geometry, const ActuatorState& state,
                           const Eigen::Vector3d& inertia_P, double mass);

/// The LU estimate of 1 / cond_1 of a 6x6 matrix, as rate_matrices tests S with it (0 for an
/// exactly singular matrix, whose estimate is NaN).
double reciprocal_condition(const Matrix6d& matrix);

/// The 2-norm condition number sigma_max / sigma_min of a 6x6 matrix (infinity if singular).
double condition_number(const Matrix6d& matrix);

/// The same number by one-sided Jacobi rotations (Hestenes): the columns are rotated in
/// pairs until every pair is orthogonal to 1e-15 of its norms, and the singular values are
/// the column norms. Singular values only, no QR preconditioning: about half the time of
/// condition_number. Both are backward stable, so the two agree to a few eps times the
/// condition number (infinity if singular or not finite).
double condition_number_by_rotations(const Matrix6d& matrix);

/// The decoupling matrix D = S^-T A S^-1 with A = diag(I, m, m, m) (report Eq 40-43).
Matrix6d decoupling_matrix(const Matrix6d& S_inv, const Eigen::Vector3d& inertia_P, double mass);

/// Actuator rates from platform rates through S: L' = S [w_BP_P; v_BPo_B] (Eq 23).
Vector6d actuator_rates_from_platform_rates(const Matrix6d& S, const Vector6d& platform_rates);

/// Platform rates [w_BP_P; v_BPo_B] from actuator rates through S^-1 (Eq 39).
Vector6d platform_rates_from_actuator_rates(const Matrix6d& S_inv, const Vector6d& length_rate);

}  // namespace tmbs
