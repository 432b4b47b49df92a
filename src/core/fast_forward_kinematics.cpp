#include "tmbs/fast_forward_kinematics.hpp"

#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "sin_cos_kernel.hpp"

namespace tmbs {
namespace {

constexpr int kN = kActuatorCount;

/// The Newton system at w: residuals F (Eq 52) and T = dF/dw (Eq 53-76), from one evaluation
/// of the sines and cosines, the rotation and the actuator vectors.
struct NewtonSystem {
  double T[kN][kN];  // row i = 2 [L_i . dR/dEU Pp_i, L_i^T]
  double F[kN];      // |L_i|^2 - L_i^2 [in^2]
};

void sin_cos(double angle_rad, double& sin_angle, double& cos_angle) {
  if (std::abs(angle_rad) <= detail::kSinCosReducedLimit) {
    detail::sin_cos_reduced(angle_rad, sin_angle, cos_angle);
  } else {
    sin_angle = std::sin(angle_rad);
    cos_angle = std::cos(angle_rad);
  }
}

/// Fills F, and T when `with_jacobian`, at w = (EUx, EUy, EUz, X, Y, VERT).
void evaluate(const Geometry& geometry, const Vector6d& w, const Vector6d& length,
              bool with_jacobian, NewtonSystem& system) {
  double sx = 0.0;
  double cx = 0.0;
  double sy = 0.0;
  double cy = 0.0;
  double sz = 0.0;
  double cz = 0.0;
  sin_cos(w(0), sx, cx);
  sin_cos(w(1), sy, cy);
  sin_cos(w(2), sz, cz);
  // R_BP = Rz Ry Rx (Eq 4), as rotation_BP.
  const double r00 = cz * cy;
  const double r01 = -sz * cx + sy * cz * sx;
  const double r02 = sz * sx + sy * cz * cx;
  const double r10 = cy * sz;
  const double r11 = cz * cx + sz * sy * sx;
  const double r12 = -cz * sx + sz * sy * cx;
  const double r20 = -sy;
  const double r21 = cy * sx;
  const double r22 = cy * cx;
  for (int i = 0; i < kN; ++i) {
    const double px = geometry.p_PoPi_P(0, i);
    const double py = geometry.p_PoPi_P(1, i);
    const double pz = geometry.p_PoPi_P(2, i);
    // q_i = R Pp_i, L_i = q_i + P_b - Bb_i (Eq 46).
    const double qx = r00 * px + r01 * py + r02 * pz;
    const double qy = r10 * px + r11 * py + r12 * pz;
    const double qz = r20 * px + r21 * py + r22 * pz;
    const double lx = qx + w(3) - geometry.p_BoBi_B(0, i);
    const double ly = qy + w(4) - geometry.p_BoBi_B(1, i);
    const double lz = qz + w(5) - geometry.p_BoBi_B(2, i);
    system.F[i] = (lx * lx + ly * ly + lz * lz) - length(i) * length(i);
    if (!with_jacobian) {
      continue;
    }
    // dR/dEUx Pp = R Mx Pp = R (0, -pz, py); dR/dEUy Pp = (Rz My Rz^T) q = (cz qz, sz qz,
    // -(sz qy + cz qx)); dR/dEUz Pp = Mz q = (-qy, qx, 0) (Eq 62-69).
    const double ax = r02 * py - r01 * pz;
    const double ay = r12 * py - r11 * pz;
    const double az = r22 * py - r21 * pz;
    system.T[i][0] = 2.0 * (lx * ax + ly * ay + lz * az);
    system.T[i][1] = 2.0 * (lx * (cz * qz) + ly * (sz * qz) - lz * (sz * qy + cz * qx));
    system.T[i][2] = 2.0 * (ly * qx - lx * qy);
    system.T[i][3] = 2.0 * lx;
    system.T[i][4] = 2.0 * ly;
    system.T[i][5] = 2.0 * lz;
  }
}

/// LU of T with partial pivoting (the pivot rule of Eigen's PartialPivLU), in place.
struct Lu6 {
  double a[kN][kN];  // L below the diagonal (unit diagonal implied), U on and above
  int row[kN];       // row[k] = the row of T in position k
};

void factor(const double (&T)[kN][kN], Lu6& lu) {
  for (int i = 0; i < kN; ++i) {
    lu.row[i] = i;
    for (int j = 0; j < kN; ++j) {
      lu.a[i][j] = T[i][j];
    }
  }
  for (int k = 0; k < kN; ++k) {
    int pivot = k;
    double pivot_abs = std::abs(lu.a[k][k]);
    for (int i = k + 1; i < kN; ++i) {
      if (std::abs(lu.a[i][k]) > pivot_abs) {
        pivot = i;
        pivot_abs = std::abs(lu.a[i][k]);
      }
    }
    if (pivot != k) {
      for (int j = 0; j < kN; ++j) {
        const double swapped = lu.a[k][j];
        lu.a[k][j] = lu.a[pivot][j];
        lu.a[pivot][j] = swapped;
      }
      const int swapped_row = lu.row[k];
      lu.row[k] = lu.row[pivot];
      lu.row[pivot] = swapped_row;
    }
    for (int i = k + 1; i < kN; ++i) {
      lu.a[i][k] /= lu.a[k][k];
      for (int j = k + 1; j < kN; ++j) {
        lu.a[i][j] -= lu.a[i][k] * lu.a[k][j];
      }
    }
  }
}

/// x = T^-1 b from the LU.
void solve(const Lu6& lu, const double (&b)[kN], double (&x)[kN]) {
  double y[kN];
  for (int i = 0; i < kN; ++i) {
    double sum = b[lu.row[i]];
    for (int k = 0; k < i; ++k) {
      sum -= lu.a[i][k] * y[k];
    }
    y[i] = sum;
  }
  for (int i = kN - 1; i >= 0; --i) {
    double sum = y[i];
    for (int k = i + 1; k < kN; ++k) {
      sum -= lu.a[i][k] * x[k];
    }
    x[i] = sum / lu.a[i][i];
  }
}

/// A lower bound of the reciprocal 1-norm condition number of T = P^T L U:
/// 1 / (|T|_1 |U^-1|_1 |L^-1|_1) <= 1 / (|T|_1 |T^-1|_1) (NaN or 0 when a pivot is 0).
double reciprocal_condition_lower_bound(const double (&T)[kN][kN], const Lu6& lu) {
  double T_norm = 0.0;
  for (int j = 0; j < kN; ++j) {
    double column_sum = 0.0;
    for (int i = 0; i < kN; ++i) {
      column_sum += std::abs(T[i][j]);
    }
    T_norm = column_sum > T_norm ? column_sum : T_norm;
  }
  // Column j of L^-1 and of U^-1 by substitution on e_j.
  double L_inv_norm = 0.0;
  double U_inv_norm = 0.0;
  for (int j = 0; j < kN; ++j) {
    double x[kN] = {};
    x[j] = 1.0;
    double column_sum = 1.0;
    for (int i = j + 1; i < kN; ++i) {
      double sum = 0.0;
      for (int k = j; k < i; ++k) {
        sum -= lu.a[i][k] * x[k];
      }
      x[i] = sum;
      column_sum += std::abs(sum);
    }
    L_inv_norm = column_sum > L_inv_norm ? column_sum : L_inv_norm;

    double u[kN] = {};
    u[j] = 1.0 / lu.a[j][j];
    column_sum = std::abs(u[j]);
    for (int i = j - 1; i >= 0; --i) {
      double sum = 0.0;
      for (int k = i + 1; k <= j; ++k) {
        sum -= lu.a[i][k] * u[k];
      }
      u[i] = sum / lu.a[i][i];
      column_sum += std::abs(u[i]);
    }
    U_inv_norm = column_sum > U_inv_norm ? column_sum : U_inv_norm;
  }
  return 1.0 / (T_norm * U_inv_norm * L_inv_norm);
}

/// One Newton step -T^-1 F; false when T is refused as singular (as the faithful solver would).
bool newton_step(const NewtonSystem& system, Vector6d& step) {
  Lu6 lu;
  factor(system.T, lu);
  // The bound is below the faithful solver's LU estimate; a factor of 2 covers the round-off
  // of both, so above it the faithful solver accepts T too.
  if (reciprocal_condition_lower_bound(system.T, lu) >= 2.0 * kMinResidualJacobianRcond) {
    double x[kN];
    solve(lu, system.F, x);
    for (int i = 0; i < kN; ++i) {
      step(i) = -x[i];
    }
    return true;
  }
  // Near singular (or not finite): decide, and step, exactly as the faithful solver does.
  Matrix6d T;
  Vector6d F;
  for (int i = 0; i < kN; ++i) {
    F(i) = system.F[i];
    for (int j = 0; j < kN; ++j) {
      T(i, j) = system.T[i][j];
    }
  }
  const Eigen::PartialPivLU<Matrix6d> eigen_lu(T);
  if (!(eigen_lu.rcond() >= kMinResidualJacobianRcond)) {
    return false;
  }
  step = -eigen_lu.solve(F);
  return true;
}

Vector6d residual_vector(const NewtonSystem& system) {
  return Eigen::Map<const Vector6d>(system.F);
}

}  // namespace

ForwardKinematicsResult solve_forward_kinematics_fast(const Geometry& geometry,
                                                      const Vector6d& length,
                                                      const Vector6d& initial_w,
                                                      const ForwardKinematicsOptions& options) {
  ForwardKinematicsResult result;
  result.w = initial_w;
  result.last_step.setZero();
  const bool tolerance_mode = options.mode == IterationMode::kTolerance;
  if (!length.allFinite() || !initial_w.allFinite() ||
      (tolerance_mode && !options.epsilon.allFinite())) {
    result.status = Status::kNonFinite;
    result.pose = pose_from_unknowns(geometry, result.w);
    result.residual.setConstant(std::numeric_limits<double>::quiet_NaN());
    return result;
  }
  NewtonSystem system;
  if ((!tolerance_mode && options.iteration_count < 0) ||
      (tolerance_mode && (options.max_iterations < 1 || !(options.epsilon.array() > 0.0).all()))) {
    result.status = Status::kInvalidArgument;
    result.pose = pose_from_unknowns(geometry, result.w);
    evaluate(geometry, result.w, length, false, system);
    result.residual = residual_vector(system);
    return result;
  }
  if (options.record_iterates) {
    result.iterates.reserve(static_cast<std::size_t>(
        (tolerance_mode ? options.max_iterations : options.iteration_count) + 1));
    result.iterates.push_back(result.w);
  }

  const int limit = tolerance_mode ? options.max_iterations : options.iteration_count;
  result.status = tolerance_mode ? Status::kNotConverged : Status::kOk;
  evaluate(geometry, result.w, length, limit > 0, system);
  while (result.iterations < limit) {
    Vector6d step;
    if (!newton_step(system, step)) {
      result.status = Status::kSingularMatrix;
      break;
    }
    const Vector6d next_w = result.w + step;  // Eq 50: w <- w - T^-1 F
    if (!next_w.allFinite()) {
      result.status = Status::kNonFinite;
      break;
    }
    result.w = next_w;
    result.last_step = step;
    ++result.iterations;
    if (options.record_iterates) {
      result.iterates.push_back(result.w);
    }
    const bool converged = tolerance_mode && (step.array().abs() < options.epsilon.array()).all();
    const bool last = converged || result.iterations == limit;
    evaluate(geometry, result.w, length, !last, system);
    if (converged) {
      result.status = Status::kOk;
    }
    if (last) {
      break;
    }
  }
  result.pose = pose_from_unknowns(geometry, result.w);
  result.residual = residual_vector(system);
  return result;
}

ForwardKinematicsResult solve_forward_kinematics_fast(const Geometry& geometry,
                                                      const Vector6d& length,
                                                      const ForwardKinematicsOptions& options) {
  return solve_forward_kinematics_fast(geometry, length, original_initial_guess(length), options);
}

}  // namespace tmbs
