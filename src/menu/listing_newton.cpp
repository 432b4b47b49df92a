// The listing's arithmetic for the menu's numbers (report Appendices B and D; see
// listing_arithmetic.hpp). Each function follows one subroutine or passage of the listing as
// tests/listing/fortran/tmbs_kinematics.f and subroutines.f rebuild it: the same operations in
// the same order, each sum from 0. where the listing starts one there (MULT3X3_3X1, RATES, ...),
// CROSS's Y component as -1. * (...), TMATRIX's VERT - HGT added back to HGT.
// This file: option 5, TMATRIX, the initial guess and the Newton-Raphson iteration.

#include <cmath>

#include "listing_arithmetic.hpp"
#include "listing_internal.hpp"

namespace tmbs::menu::listing {
namespace {

using detail::actuator_arrays;
using detail::ActuatorArrays;
using detail::mult1x3_3x1;
using detail::mult3x3_3x1;
using detail::norm;

/// The generators of the infinitesimal rotations Mx, My, Mz (report Eq 62-64).
Eigen::Matrix3d generator(int axis) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  const int a = (axis + 1) % 3;
  const int b = (axis + 2) % 3;
  m(a, b) = -1.0;
  m(b, a) = 1.0;
  return m;
}

}  // namespace

TMatrix tmatrix(const Geometry& geometry, const Vector6d& length, const Vector6d& w) {
  const double vert = w(5) - geometry.hgt;  // AVOID CONSIDERING HGT TWICE
  ActuatorArrays arrays;
  actuator_arrays(geometry, w.head<3>(), w(3), w(4), vert, arrays);
  const Eigen::Matrix3d& trans = arrays.trans;  // Trans_MAT(PITCH, ROLL, YAW): the same
  const Eigen::Matrix3d mx = generator(0);
  const Eigen::Matrix3d my = generator(1);
  const Eigen::Matrix3d mz = generator(2);
  const double sy = std::sin(w(2));
  const double cy = std::cos(w(2));
  Eigen::Matrix3d my_psi;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      my_psi(r, c) = -(mx(r, c) * sy) + my(r, c) * cy;
    }
  }
  TMatrix result;
  for (int i = 0; i < kActuatorCount; ++i) {
    const double* act_vect = arrays.actvec[i];
    const double* plat = geometry.p_PoPi_P.col(i).data();
    double m_u[3];
    double r_m_u[3];
    mult3x3_3x1(mx, plat, m_u);
    mult3x3_3x1(trans, m_u, r_m_u);
    result.T(i, 0) = 2.0 * mult1x3_3x1(act_vect, r_m_u);
    double r_u[3];
    double m_r_u[3];
    mult3x3_3x1(trans, plat, r_u);
    mult3x3_3x1(my_psi, r_u, m_r_u);
    result.T(i, 1) = 2.0 * mult1x3_3x1(act_vect, m_r_u);
    mult3x3_3x1(mz, r_u, m_r_u);
    result.T(i, 2) = 2.0 * mult1x3_3x1(act_vect, m_r_u);
    for (int k = 0; k < 3; ++k) {
      result.T(i, 3 + k) = 2.0 * act_vect[k];
    }
    const double lguess = norm(act_vect);
    result.Fi(i) = lguess * lguess - length(i) * length(i);
  }
  return result;
}

Vector6d initial_guess(const Vector6d& length) {
  double sum = 0.0;
  for (int i = 0; i < kActuatorCount; ++i) {
    sum = sum + length(i);
  }
  Vector6d w = Vector6d::Zero();
  w(5) = sum / 6.0;  // AVERAGE
  return w;
}

Solve solve(const Geometry& geometry, const Vector6d& length, const SolveRules& rules) {
  Solve result;
  Vector6d w = initial_guess(length);
  result.iterates.push_back(w);
  for (int iteration = 1;; ++iteration) {
    const TMatrix t = tmatrix(geometry, length, w);
    result.Fi = t.Fi;
    const Inverse tinmat = inverse_matrix(t.T);
    Vector6d next_w;
    for (int row = 0; row < 6; ++row) {
      next_w(row) = 0.0;
      for (int col = 0; col < 6; ++col) {
        next_w(row) = next_w(row) - tinmat.inverse(row, col) * t.Fi(col);
      }
      next_w(row) = next_w(row) + w(row);
    }
    if (!next_w.allFinite()) {
      result.status = Status::kNonFinite;  // the listing would print and iterate on NaN
      return result;
    }
    bool go_on = false;
    if (!rules.tolerance_mode) {
      go_on = iteration <= rules.iteration_limit;
    } else {
      for (int k = 0; k < 6; ++k) {
        go_on = go_on || std::abs(next_w(k) - w(k)) >= rules.epsilon(k);
      }
    }
    w = next_w;
    result.iterates.push_back(w);
    result.iterations = iteration;
    if (tinmat.zero_pivot) {
      result.status = Status::kSingularMatrix;
      return result;
    }
    if (!go_on) {
      result.status = Status::kOk;
      return result;
    }
    if (rules.tolerance_mode && iteration >= rules.iteration_cap) {
      result.status = Status::kNotConverged;
      return result;
    }
  }
}

}  // namespace tmbs::menu::listing
