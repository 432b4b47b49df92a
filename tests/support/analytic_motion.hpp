#pragma once
// A smooth platform motion with every derivative in closed form, for tests of the trajectory
// core: each Euler angle and offset a sinusoid, w and w' from Eq 83 and its time derivative.

#include <cmath>

#include <Eigen/Core>

#include "tmbs/model/pose.hpp"
#include "tmbs/motion/inverse_dynamics.hpp"

namespace tmbs::testing {

/// dof_k(t) = centre_k + amplitude_k sin(omega_k t + phase_k), k over (EUx, EUy, EUz, X, Y, Z).
struct AnalyticMotion {
  Vector6d centre = Vector6d::Zero();
  Vector6d amplitude = (Vector6d() << 0.2, 0.15, 0.25, 12.0, 9.0, 7.0).finished();
  Vector6d omega_rad_s = (Vector6d() << 1.3, 2.1, 0.9, 1.7, 2.6, 3.1).finished();
  Vector6d phase_rad = (Vector6d() << 0.3, 1.1, -0.4, 2.0, -1.2, 0.7).finished();

  Vector6d value(double t) const {
    Vector6d x;
    for (int k = 0; k < 6; ++k) {
      x(k) = centre(k) + amplitude(k) * std::sin(omega_rad_s(k) * t + phase_rad(k));
    }
    return x;
  }
  Vector6d rate(double t) const {
    Vector6d x;
    for (int k = 0; k < 6; ++k) {
      x(k) = amplitude(k) * omega_rad_s(k) * std::cos(omega_rad_s(k) * t + phase_rad(k));
    }
    return x;
  }
  Vector6d accel(double t) const {
    Vector6d x;
    for (int k = 0; k < 6; ++k) {
      x(k) = -amplitude(k) * omega_rad_s(k) * omega_rad_s(k) *
             std::sin(omega_rad_s(k) * t + phase_rad(k));
    }
    return x;
  }

  /// The pose, w, v, w' and a at time t: w by Eq 83 and w' by its derivative, both written out.
  PlatformMotion at(double t) const {
    const Vector6d x = value(t);
    const Vector6d xd = rate(t);
    const Vector6d xdd = accel(t);
    const double cx = std::cos(x(0));
    const double sx = std::sin(x(0));
    const double cy = std::cos(x(1));
    const double sy = std::sin(x(1));
    const double ex = xd(0);
    const double ey = xd(1);
    const double ez = xd(2);
    PlatformMotion motion;
    motion.pose = Pose::from_vector(x);
    // Eq 83: w = (EUx' - sy EUz', cx EUy' + cy sx EUz', -sx EUy' + cy cx EUz').
    motion.w_BP_P = Eigen::Vector3d(ex - sy * ez, cx * ey + cy * sx * ez, -sx * ey + cy * cx * ez);
    motion.wd_BP_P = Eigen::Vector3d(
        xdd(0) - cy * ey * ez - sy * xdd(2),
        -sx * ex * ey + cx * xdd(1) + (-sy * ey * sx + cy * cx * ex) * ez + cy * sx * xdd(2),
        -cx * ex * ey - sx * xdd(1) + (-sy * ey * cx - cy * sx * ex) * ez + cy * cx * xdd(2));
    motion.v_BPo_B = xd.tail<3>();
    motion.a_BPo_B = xdd.tail<3>();
    return motion;
  }
};

}  // namespace tmbs::testing
