// The listing's arithmetic for the menu's numbers (report Appendices B and D; see
// listing_arithmetic.hpp). Each function follows one subroutine or passage of the listing as
// tests/listing/fortran/tmbs_kinematics.f and subroutines.f rebuild it: the same operations in
// the same order, each sum from 0. where the listing starts one there (MULT3X3_3X1, RATES, ...),
// CROSS's Y component as -1. * (...), TMATRIX's VERT - HGT added back to HGT.
// This file: INVERSE_MATRIX with LUDCMP and LUBKSB (Numerical Recipes, 1986), DMATRIX with
// MATRIX_MULT_6X6, RATES.

#include <cmath>

#include "listing_arithmetic.hpp"

namespace tmbs::menu::listing {
namespace {

/// LUDCMP(A, N, NP, INDX, D) for N = 6; true when a pivot was zero (TINY put in its place) or a
/// row was zero.
bool ludcmp(double a[6][6], int indx[6]) {
  constexpr int n = 6;
  constexpr double kTiny = 1.0e-20;
  bool zero_pivot = false;
  double vv[n];
  for (int i = 0; i < n; ++i) {
    double aamax = 0.0;
    for (int j = 0; j < n; ++j) {
      if (std::abs(a[i][j]) > aamax) {
        aamax = std::abs(a[i][j]);
      }
    }
    if (aamax == 0.0) {
      zero_pivot = true;  // PAUSE 'Singular matrix.'
    }
    vv[i] = 1.0 / aamax;
  }
  // IMAX is not set where every DUM is NaN; the listing then keeps a stale value. The menu
  // never gets there (a non-finite T gives a non-finite update, which tmbs does not make).
  int imax = 0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < j; ++i) {
      double sum = a[i][j];
      if (i > 0) {
        for (int k = 0; k < i; ++k) {
          sum = sum - a[i][k] * a[k][j];
        }
        a[i][j] = sum;
      }
    }
    double aamax = 0.0;
    for (int i = j; i < n; ++i) {
      double sum = a[i][j];
      if (j > 0) {
        for (int k = 0; k < j; ++k) {
          sum = sum - a[i][k] * a[k][j];
        }
        a[i][j] = sum;
      }
      const double dum = vv[i] * std::abs(sum);
      if (dum >= aamax) {
        imax = i;
        aamax = dum;
      }
    }
    if (j != imax) {
      for (int k = 0; k < n; ++k) {
        const double dum = a[imax][k];
        a[imax][k] = a[j][k];
        a[j][k] = dum;
      }
      vv[imax] = vv[j];
    }
    indx[j] = imax;
    if (j != n - 1) {
      if (a[j][j] == 0.0) {
        a[j][j] = kTiny;
        zero_pivot = true;
      }
      const double dum = 1.0 / a[j][j];
      for (int i = j + 1; i < n; ++i) {
        a[i][j] = a[i][j] * dum;
      }
    }
  }
  if (a[n - 1][n - 1] == 0.0) {
    a[n - 1][n - 1] = kTiny;
    zero_pivot = true;
  }
  return zero_pivot;
}

/// LUBKSB(A, N, NP, INDX, B) for N = 6: B <- A^-1 B from LUDCMP's factors.
void lubksb(const double a[6][6], const int indx[6], double b[6]) {
  constexpr int n = 6;
  int ii = -1;  // the listing's II = 0: no non-zero element of B yet
  for (int i = 0; i < n; ++i) {
    const int ll = indx[i];
    double sum = b[ll];
    b[ll] = b[i];
    if (ii >= 0) {
      for (int j = ii; j < i; ++j) {
        sum = sum - a[i][j] * b[j];
      }
    } else if (sum != 0.0) {
      ii = i;
    }
    b[i] = sum;
  }
  for (int i = n - 1; i >= 0; --i) {
    double sum = b[i];
    for (int j = i + 1; j < n; ++j) {
      sum = sum - a[i][j] * b[j];
    }
    b[i] = sum / a[i][i];
  }
}

/// MATRIX_MULT_6X6: PROD = A B, each element's sum from 0.
Matrix6d matrix_mult_6x6(const Matrix6d& a, const Matrix6d& b) {
  Matrix6d product;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      double sum = 0.0;
      for (int k = 0; k < 6; ++k) {
        sum = sum + a(i, k) * b(k, j);
      }
      product(i, j) = sum;
    }
  }
  return product;
}

}  // namespace

Inverse inverse_matrix(const Matrix6d& A) {
  double a[6][6];
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      a[i][j] = A(i, j);
    }
  }
  int indx[6];
  Inverse result;
  result.zero_pivot = ludcmp(a, indx);
  for (int column = 0; column < 6; ++column) {
    double b[6];
    for (int i = 0; i < 6; ++i) {
      b[i] = i == column ? 1.0 : 0.0;
    }
    lubksb(a, indx, b);
    for (int i = 0; i < 6; ++i) {
      result.inverse(i, column) = b[i];
    }
  }
  return result;
}

Matrix6d dmatrix(const Matrix6d& S_inv, const Eigen::Vector3d& inertia_P, double mass) {
  Matrix6d amat = Matrix6d::Zero();
  amat(0, 0) = inertia_P(0);
  amat(1, 1) = inertia_P(1);
  amat(2, 2) = inertia_P(2);
  amat(3, 3) = mass;
  amat(4, 4) = mass;
  amat(5, 5) = mass;
  const Matrix6d a_sinmat = matrix_mult_6x6(amat, S_inv);
  return matrix_mult_6x6(S_inv.transpose(), a_sinmat);
}

Vector6d degree_rates(const Matrix6d& S_inv, const Vector6d& length_rate) {
  Vector6d rate;
  for (int row = 0; row < 6; ++row) {
    rate(row) = 0.0;
    for (int col = 0; col < 6; ++col) {
      rate(row) = rate(row) + S_inv(row, col) * length_rate(col);
    }
  }
  return rate;
}

Vector6d actuator_rates(const Matrix6d& S, const Vector6d& platform_rates) {
  Vector6d ld;
  for (int row = 0; row < 6; ++row) {
    ld(row) = 0.0;
    for (int col = 0; col < 6; ++col) {
      ld(row) = ld(row) + S(row, col) * platform_rates(col);
    }
  }
  return ld;
}

}  // namespace tmbs::menu::listing
