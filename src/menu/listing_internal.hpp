#pragma once
// The listing's small routines shared by the menu's listing arithmetic (listing_arithmetic.cpp,
// listing_inverse.cpp, listing_newton.cpp): CROSS, MULT3X3_3X1, MULT1X3_3X1, NORM and
// ACTUATOR's arrays, each as the listing writes it. Internal to the menu library.

#include <cmath>

#include <Eigen/Core>

#include "listing_arithmetic.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"

namespace tmbs::menu::listing::detail {

/// FORTRAN's A(6,3) of vectors by actuator, A(IACT, ICOMP).
using Rows6x3 = double[6][3];

/// CROSS: PRODUCT = VECT_1 x VECT_2 for one actuator, with the listing's Y.
inline void cross(const double a[3], const double b[3], double product[3]) {
  product[0] = a[1] * b[2] - b[1] * a[2];
  product[1] = -1.0 * (a[0] * b[2] - b[0] * a[2]);
  product[2] = a[0] * b[1] - a[1] * b[0];
}

/// MULT3X3_3X1: MATRIXP = MAT3X3 MAT3X1, each row's sum from 0.
inline void mult3x3_3x1(const Eigen::Matrix3d& m, const double v[3], double product[3]) {
  for (int i = 0; i < 3; ++i) {
    product[i] = 0.0;
    product[i] = product[i] + m(i, 0) * v[0] + m(i, 1) * v[1] + m(i, 2) * v[2];
  }
}

/// MULT1X3_3X1: SCALER = MAT1X3 . MAT3X1, from 0.
inline double mult1x3_3x1(const double a[3], const double b[3]) {
  double scaler = 0.0;
  scaler = scaler + a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return scaler;
}

/// ACTUATOR's arrays at a pose, before NORM.
struct ActuatorArrays {
  Eigen::Matrix3d trans;
  double pb[3];
  Rows6x3 bswivb;
  Rows6x3 actvec;
};

/// ACTUATOR(Pb, BSWIVb, ACTVEC, EUx, EUy, EUz, Y, X, Z, HGT, BASBAS, PLAPLA).
inline void actuator_arrays(const Geometry& geometry, const Eigen::Vector3d& euler, double x,
                            double y, double z, ActuatorArrays& out) {
  out.trans = trans_mat(euler);
  out.pb[1] = y;
  out.pb[0] = x;
  out.pb[2] = geometry.hgt + z;
  for (int i = 0; i < kActuatorCount; ++i) {
    // FORWARDTRANS: PLAb = Trans * PLAPLA, then BSWIVb = PLAb + Pb.
    const double* p = geometry.p_PoPi_P.col(i).data();
    for (int r = 0; r < 3; ++r) {
      const double plab = out.trans(r, 0) * p[0] + out.trans(r, 1) * p[1] + out.trans(r, 2) * p[2];
      out.bswivb[i][r] = plab + out.pb[r];
    }
  }
  for (int i = 0; i < kActuatorCount; ++i) {
    for (int r = 0; r < 3; ++r) {
      out.actvec[i][r] = out.bswivb[i][r] - geometry.p_BoBi_B(r, i);
    }
  }
}

/// NORM: MAG = SQRT(V1**2 + V2**2 + V3**2).
inline double norm(const double v[3]) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

}  // namespace tmbs::menu::listing::detail
