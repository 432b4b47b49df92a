#pragma once
/// \file
/// T = dF/dw at a row's solved unknowns and its LU factors, made once for both of the row's
/// uses of them: the sign of det S in its branch test (pose_solve.hpp) and Krawczyk's Y in its
/// certificate (certification.hpp). The same bits as each use makes on its own.

#include <cmath>
#include <cstring>

#include <Eigen/LU>

#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"

namespace tmbs {

struct JacobianFactors {
  Vector6d w = kNanVector;  // the unknowns they are of (NaN: none yet)
  Matrix6d T = Matrix6d::Zero();
  Eigen::PartialPivLU<Matrix6d> lu;

  /// T at these unknowns (residual_jacobian, report Eq 53-76), and its LU.
  void factor(const Geometry& geometry, const Vector6d& at_w) {
    w = at_w;
    T = residual_jacobian(geometry, at_w);
    lu.compute(T);
  }
  /// Whether they are those of these unknowns, bit for bit.
  bool at(const Vector6d& unknowns) const {
    return std::memcmp(w.data(), unknowns.data(), sizeof(double) * 6) == 0;
  }
};

/// The sign of det S at the factors' unknowns, as determinant_sign (pose_solve.hpp) gives it.
inline int determinant_sign(const JacobianFactors& factors) {
  const double det = factors.lu.determinant() * std::cos(factors.w(1));
  return det > 0.0 ? 1 : (det < 0.0 ? -1 : 0);
}

}  // namespace tmbs
