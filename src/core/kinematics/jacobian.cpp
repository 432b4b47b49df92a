#include "tmbs/kinematics/jacobian.hpp"

#include <Eigen/Geometry>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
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

double reciprocal_condition(const Matrix6d& matrix) {
  const double estimate = Eigen::PartialPivLU<Matrix6d>(matrix).rcond();
  // A zero pivot makes the estimate NaN: report it as 0, exactly singular.
  return std::isfinite(estimate) ? estimate : 0.0;
}

RateMatrices rate_matrices(const Geometry& geometry, const ActuatorState& state,
                           const Eigen::Vector3d& inertia_P, double mass) {
  RateMatrices matrices;
  matrices.S = rate_matrix(geometry, state);
  const Eigen::PartialPivLU<Matrix6d> lu(matrices.S);
  const double reciprocal_condition = lu.rcond();
  // A zero pivot makes the estimate NaN: report it as 0, exactly singular (as
  // tmbs::reciprocal_condition, without a second factorization).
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

namespace {
// The 15 pairs of six columns in five rounds of three disjoint pairs (a round-robin order).
constexpr std::array<std::array<int, 6>, 5> kRounds = {{{0, 5, 1, 4, 2, 3},
                                                        {0, 4, 3, 5, 1, 2},
                                                        {0, 3, 2, 4, 1, 5},
                                                        {0, 2, 1, 3, 4, 5},
                                                        {0, 1, 2, 5, 3, 4}}};
}  // namespace

double condition_number_by_rotations(const Matrix6d& matrix) {
  if (!matrix.allFinite()) {
    return std::numeric_limits<double>::infinity();
  }
  double a[6][6];  // a[j] is column j
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < 6; ++i) {
      a[j][i] = matrix(i, j);
    }
  }
  const auto dot = [&](int p, int q) {
    double sum = 0.0;
    for (int i = 0; i < 6; ++i) {
      sum += a[p][i] * a[q][i];
    }
    return sum;
  };
  // Five or six sweeps at the assembly modes; 30 bounds a matrix that would not converge.
  for (int sweep = 0; sweep < 30; ++sweep) {
    double norm[6];
    for (int j = 0; j < 6; ++j) {
      norm[j] = dot(j, j);
    }
    bool rotated = false;
    // The 15 pairs in five rounds of three disjoint pairs (a round-robin ordering): the
    // rotations of a round touch distinct columns, so that the processor overlaps their
    // divisions and square roots instead of waiting on a chain through column 0.
    for (const auto& round : kRounds) {
      for (int pair = 0; pair < 3; ++pair) {
        const int p = round[static_cast<std::size_t>(2 * pair)];
        const int q = round[static_cast<std::size_t>(2 * pair + 1)];
        const double gamma = dot(p, q);
        if (!(std::abs(gamma) > 1e-15 * std::sqrt(norm[p] * norm[q]))) {
          continue;
        }
        rotated = true;
        // The rotation that makes columns p and q orthogonal (the smaller of its angles).
        const double zeta = (norm[q] - norm[p]) / (2.0 * gamma);
        // sqrt(1 + zeta^2) without hypot's call (within an ulp of it); |zeta| above 1e150
        // would overflow its square, and there sqrt(1 + zeta^2) is |zeta| to round-off.
        const double magnitude = std::abs(zeta);
        const double root = magnitude < 1e150 ? std::sqrt(1.0 + zeta * zeta) : magnitude;
        const double t = std::copysign(1.0, zeta) / (magnitude + root);
        const double c = 1.0 / std::sqrt(1.0 + t * t);
        const double s = c * t;
        for (int i = 0; i < 6; ++i) {
          const double x = a[p][i];
          const double y = a[q][i];
          a[p][i] = c * x - s * y;
          a[q][i] = s * x + c * y;
        }
        norm[p] -= t * gamma;
        norm[q] += t * gamma;
      }
    }
    if (!rotated) {
      break;
    }
  }
  double largest = 0.0;
  double smallest = std::numeric_limits<double>::infinity();
  for (int j = 0; j < 6; ++j) {
    const double norm = dot(j, j);
    largest = std::max(largest, norm);
    smallest = std::min(smallest, norm);
  }
  if (!(smallest > 0.0)) {
    return std::numeric_limits<double>::infinity();
  }
  return std::sqrt(largest) / std::sqrt(smallest);
}

Vector6d actuator_rates_from_platform_rates(const Matrix6d& S, const Vector6d& platform_rates) {
  return S * platform_rates;
}

Vector6d platform_rates_from_actuator_rates(const Matrix6d& S_inv, const Vector6d& length_rate) {
  return S_inv * length_rate;
}

}  // namespace tmbs
