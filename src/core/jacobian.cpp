#include "tmbs/jacobian.hpp"

#include <Eigen/Geometry>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>

namespace tmbs {

Matrix6d rate_matrix(const Geometry& geometry, const ActuatorState& state) {
  Matrix6d S;
  const Eigen::Matrix3d R_PB = state.R_BP.transpose();
  for (int i = 0; i < kActuatorCount; ++i) {
    const double inverse_length = 1.0 / state.length(i);
    // Eq 35-38: V_i = R^T (P_b - Bb_i); Sa_i = (Pp_i x V_i) / |L_i|; Sb_i = L_i / |L_i|.
    const Eigen::Vector3d V_i = R_PB * (state.p_BoPo_B - geometry.p_BoBi_B.col(i));
    S.row(i).head<3>() = geometry.p_PoPi_P.col(i).cross(V_i).transpose() * inverse_length;
    S.row(i).tail<3>() = state.l_BiPi_B.col(i).transpose() * inverse_length;
  }
  return S;
}

Matrix6d decoupling_matrix(const Matrix6d& S_inv, const Eigen::Vector3d& inertia_P, double mass) {
  Vector6d a;
  a << inertia_P, mass, mass, mass;
  return S_inv.transpose() * a.asDiagonal() * S_inv;  // Eq 40-43
}

RateMatrices rate_matrices(const Geometry& geometry, const ActuatorState& state,
                           const Eigen::Vector3d& inertia_P, double mass) {
  RateMatrices matrices;
  matrices.S = rate_matrix(geometry, state);
  const Eigen::PartialPivLU<Matrix6d> lu(matrices.S);
  const double reciprocal_condition = lu.rcond();
  // A zero pivot makes the estimate NaN: report it as 0, exactly singular.
  matrices.reciprocal_condition = std::isfinite(reciprocal_condition) ? reciprocal_condition : 0.0;
  if (!(matrices.reciprocal_condition >= kMinReciprocalCondition)) {
    matrices.status = Status::kSingularMatrix;
    matrices.S_inv.setConstant(std::numeric_limits<double>::quiet_NaN());
    matrices.D.setConstant(std::numeric_limits<double>::quiet_NaN());
    return matrices;
  }
  matrices.status = Status::kOk;
  matrices.S_inv = lu.inverse();
  matrices.D = decoupling_matrix(matrices.S_inv, inertia_P, mass);
  return matrices;
}

double condition_number(const Matrix6d& matrix) {
  const Eigen::JacobiSVD<Matrix6d> svd(matrix);
  const auto& sigma = svd.singularValues();
  if (!(sigma(5) > 0.0)) {
    return std::numeric_limits<double>::infinity();
  }
  return sigma(0) / sigma(5);
}

Vector6d actuator_rates_from_platform_rates(const Matrix6d& S, const Vector6d& platform_rates) {
  return S * platform_rates;
}

Vector6d platform_rates_from_actuator_rates(const Matrix6d& S_inv, const Vector6d& length_rate) {
  return S_inv * length_rate;
}

}  // namespace tmbs
