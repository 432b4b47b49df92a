// The listing's arithmetic for the menu's numbers (report Appendices B and D; see
// listing_arithmetic.hpp). Each function follows one subroutine or passage of the listing as
// tests/listing/fortran/tmbs_kinematics.f and subroutines.f rebuild it: the same operations in
// the same order, each sum from 0. where the listing starts one there (MULT3X3_3X1, RATES, ...),
// CROSS's Y component as -1. * (...), TMATRIX's VERT - HGT added back to HGT.
// This file: TRANS_MAT, ACTUATOR and NORM, option 2's forces and torques, option 3's rates,
// SMATRIX.

#include <cmath>

#include "listing_arithmetic.hpp"
#include "listing_internal.hpp"

namespace tmbs::menu::listing {

using detail::actuator_arrays;
using detail::ActuatorArrays;
using detail::cross;
using detail::norm;

Eigen::Matrix3d trans_mat(const Eigen::Vector3d& euler) {
  const double eux = euler.x();
  const double euy = euler.y();
  const double euz = euler.z();
  Eigen::Matrix3d trans;
  trans(0, 0) = std::cos(euz) * std::cos(euy);
  trans(0, 1) = -(std::sin(euz) * std::cos(eux)) + std::sin(euy) * std::cos(euz) * std::sin(eux);
  trans(0, 2) = std::sin(euz) * std::sin(eux) + std::sin(euy) * std::cos(euz) * std::cos(eux);
  trans(1, 0) = std::cos(euy) * std::sin(euz);
  trans(1, 1) = std::cos(euz) * std::cos(eux) + std::sin(euz) * std::sin(euy) * std::sin(eux);
  trans(1, 2) = -(std::cos(euz) * std::sin(eux)) + std::sin(euz) * std::sin(euy) * std::cos(eux);
  trans(2, 0) = -std::sin(euy);
  trans(2, 1) = std::cos(euy) * std::sin(eux);
  trans(2, 2) = std::cos(euy) * std::cos(eux);
  return trans;
}

ActuatorState actuator(const Geometry& geometry, const Pose& pose) {
  ActuatorArrays arrays;
  actuator_arrays(geometry, pose.euler, pose.offset.x(), pose.offset.y(), pose.offset.z(), arrays);
  ActuatorState state;
  state.R_BP = arrays.trans;
  state.p_BoPo_B = Eigen::Vector3d(arrays.pb[0], arrays.pb[1], arrays.pb[2]);
  for (int i = 0; i < kActuatorCount; ++i) {
    const double length = norm(arrays.actvec[i]);
    state.length(i) = length;
    state.leg_command(i) = length - geometry.dneutral;  // ACT_LEG_COM, option 1
    for (int r = 0; r < 3; ++r) {
      state.p_BoPi_B(r, i) = arrays.bswivb[i][r];
      state.l_BiPi_B(r, i) = arrays.actvec[i][r];
      state.u_BiPi_B(r, i) = arrays.actvec[i][r] / length;
    }
  }
  return state;
}

PlatformWrench wrench(const Geometry& geometry, const ActuatorState& state,
                      const Vector6d& force_lb) {
  PlatformWrench result;
  // FOACTb = Q_i ACTUNI (ACTUNI = ACTVEC / ACTLEN, as NORM), FOACTp = R_TRANS FOACTb, where
  // R_TRANS_MAT's entries are TRANS_MAT's, transposed.
  double foactp[6][3];
  for (int i = 0; i < kActuatorCount; ++i) {
    double foactb[3];
    for (int k = 0; k < 3; ++k) {
      foactb[k] = force_lb(i) * (state.l_BiPi_B(k, i) / state.length(i));
      result.force_B(k, i) = foactb[k];
    }
    for (int r = 0; r < 3; ++r) {
      foactp[i][r] = state.R_BP(0, r) * foactb[0] + state.R_BP(1, r) * foactb[1] +
                     state.R_BP(2, r) * foactb[2];
    }
  }
  double force[3] = {0.0, 0.0, 0.0};
  double torque[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < kActuatorCount; ++i) {
    for (int k = 0; k < 3; ++k) {
      force[k] = force[k] + result.force_B(k, i);
    }
    double toactp[3];
    cross(geometry.p_PoPi_P.col(i).data(), foactp[i], toactp);
    for (int k = 0; k < 3; ++k) {
      result.torque_P(k, i) = toactp[k];
      torque[k] = torque[k] + toactp[k];
    }
  }
  result.net_force_B = Eigen::Vector3d(force[0], force[1], force[2]);
  result.net_torque_P = Eigen::Vector3d(torque[0], torque[1], torque[2]);
  return result;
}

Eigen::Vector3d angular_accelerations(const PlatformWrench& wrench,
                                      const Eigen::Vector3d& inertia_P) {
  Eigen::Vector3d angacp;
  for (int k = 0; k < 3; ++k) {
    angacp(k) = wrench.net_torque_P(k) / inertia_P(k);
  }
  return angacp;
}

ActuatorRates rates(const Geometry& geometry, const ActuatorState& state,
                    const Eigen::Vector3d& w_BP_P, const Eigen::Vector3d& v_BPo_B) {
  ActuatorRates result;
  const double angvlp[3] = {w_BP_P.x(), w_BP_P.y(), w_BP_P.z()};
  for (int i = 0; i < kActuatorCount; ++i) {
    double wxrp[3];
    cross(angvlp, geometry.p_PoPi_P.col(i).data(), wxrp);  // w x r in plat cords.
    double actvel = 0.0;
    for (int r = 0; r < 3; ++r) {
      // FORWARDTRANS, then PVLxyz = PVLb + WXRb.
      const double wxrb =
          state.R_BP(r, 0) * wxrp[0] + state.R_BP(r, 1) * wxrp[1] + state.R_BP(r, 2) * wxrp[2];
      result.v_BPi_B(r, i) = v_BPo_B(r) + wxrb;
    }
    for (int k = 0; k < 3; ++k) {
      actvel = actvel + state.u_BiPi_B(k, i) * result.v_BPi_B(k, i);
    }
    result.length_rate(i) = actvel;
  }
  return result;
}

Matrix6d smatrix(const Geometry& geometry, const Pose& pose, const ActuatorState& state) {
  const double pb[3] = {pose.offset.x(), pose.offset.y(), pose.offset.z() + geometry.hgt};
  const Eigen::Matrix3d& trans = state.R_BP;
  Matrix6d S;
  for (int i = 0; i < kActuatorCount; ++i) {
    double p_minus_xi[3];
    for (int k = 0; k < 3; ++k) {
      p_minus_xi[k] = pb[k] - geometry.p_BoBi_B(k, i);
    }
    double vit[3];  // VIT = P_MINUS_XI o Trans
    for (int k = 0; k < 3; ++k) {
      vit[k] =
          p_minus_xi[0] * trans(0, k) + p_minus_xi[1] * trans(1, k) + p_minus_xi[2] * trans(2, k);
    }
    double compa[3];
    cross(geometry.p_PoPi_P.col(i).data(), vit, compa);
    for (int k = 0; k < 3; ++k) {
      S(i, k) = compa[k] / state.length(i);
      S(i, k + 3) = (state.p_BoPi_B(k, i) - geometry.p_BoBi_B(k, i)) / state.length(i);
    }
  }
  return S;
}

}  // namespace tmbs::menu::listing
