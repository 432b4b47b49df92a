#pragma once
// The inverse of a 6x6 matrix from its partial-pivoting LU factors (internal to the core).

#include <Eigen/LU>

#include "tmbs/model/notation.hpp"

namespace tmbs::detail {

/// A^-1 = U^-1 L^-1 P from P A = L U (inf or NaN entries when a pivot is zero), by substitution
/// a whole row of the six right-hand sides at a time (row-major, so that each row is one short
/// vector): Eigen's inverse() goes through its blocked solvers, several times slower at 6x6.
inline Matrix6d inverse_from_lu(const Eigen::PartialPivLU<Matrix6d>& lu) {
  const Matrix6d& LU = lu.matrixLU();
  Eigen::Matrix<double, 6, 6, Eigen::RowMajor> X = Matrix6d::Identity();
  for (int i = 1; i < 6; ++i) {  // L Y = I, L unit lower triangular
    for (int k = 0; k < i; ++k) {
      X.row(i) -= LU(i, k) * X.row(k);
    }
  }
  for (int i = 5; i >= 0; --i) {  // U X = Y
    for (int k = i + 1; k < 6; ++k) {
      X.row(i) -= LU(i, k) * X.row(k);
    }
    X.row(i) /= LU(i, i);
  }
  return X * lu.permutationP();
}

}  // namespace tmbs::detail
