#pragma once
/// \file
/// Euler-angle rates and Euler parameters (report section 5.9; EULERRATE, EULERPARAM).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tmbs {

/// |cos EUy| below which the Euler-angle rates are treated as singular.
inline constexpr double kEulerSingularityCos = 1e-9;

/// Euler-angle rates from the body angular velocity w_BP_P (report Eq 84). Undefined where
/// cos(EUy) = 0; check euler_rates_defined first.
Eigen::Vector3d euler_rates(const Eigen::Vector3d& euler, const Eigen::Vector3d& w_BP_P);

/// Whether the Euler-angle rates are defined at these angles (|cos EUy| > kEulerSingularityCos).
bool euler_rates_defined(const Eigen::Vector3d& euler);

/// Body angular velocity from Euler-angle rates (the inverse of Eq 84; defined everywhere).
Eigen::Vector3d angular_velocity_from_euler_rates(const Eigen::Vector3d& euler,
                                                  const Eigen::Vector3d& euler_rate);

/// Magnitudes of the Euler parameters as EULERPARAM computes them from A = R_BP:
/// e0 = sqrt(|tr + 1| / 4), e_k = sqrt(|1 + 2 A_kk - tr| / 4).
Eigen::Vector4d euler_parameter_magnitudes(const Eigen::Matrix3d& R_BP);

/// The signed unit quaternion (e0 >= 0) of R_BP, as (e0, e1, e2, e3).
Eigen::Vector4d euler_parameters(const Eigen::Matrix3d& R_BP);

}  // namespace tmbs
