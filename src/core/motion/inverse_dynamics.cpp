#include "tmbs/motion/inverse_dynamics.hpp"

#include <limits>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "fast/lu_inverse.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/statics.hpp"

namespace tmbs {

ActuatorAccelerations actuator_accelerations(const Geometry& geometry, const ActuatorState& state,
                                             const PlatformMotion& motion) {
  ActuatorAccelerations out;
  for (int i = 0; i < kActuatorCount; ++i) {
    const Eigen::Vector3d p_PoPi_P = geometry.p_PoPi_P.col(i);
    const Eigen::Vector3d w_cross_p_P = motion.w_BP_P.cross(p_PoPi_P);
    // Eq 19: BS'_i = V + R (w x Pp_i).
    const Eigen::Vector3d v_BPi_B = motion.v_BPo_B + state.R_BP * w_cross_p_P;
    // d/dt of Eq 19, with R' = R [w]x (Eq 82 in the platform frame).
    const Eigen::Vector3d a_BPi_B =
        motion.a_BPo_B +
        state.R_BP * (motion.wd_BP_P.cross(p_PoPi_P) + motion.w_BP_P.cross(w_cross_p_P));
    const Eigen::Vector3d u_B = state.u_BiPi_B.col(i);
    const double rate = v_BPi_B.dot(u_B);  // Eq 20
    // UL' = (BS' - UL (UL . BS')) / L: the velocity-product term of LDD.
    out.v_BPi_B.col(i) = v_BPi_B;
    out.length_rate(i) = rate;
    out.length_accel(i) =
        a_BPi_B.dot(u_B) + (v_BPi_B.squaredNorm() - rate * rate) / state.length(i);
  }
  return out;
}

Vector6d required_wrench(const MassProperties& mass, const DynamicsModel& model,
                         const PlatformMotion& motion) {
  const double m = mass.mass_dynamics;
  Eigen::Vector3d force_B = m * motion.a_BPo_B;  // Eq 77: A = FORCE / m
  force_B.z() += m * mass.gravity;               // Eq 12: FORCE = sum Fa - m g e_z
  // Eq 78: TORQ = I w' - (Iy - Iz) wy wz ... = I w' + w x (I w); Eq 79 without the products.
  Eigen::Vector3d torque_P = mass.inertia_P.cwiseProduct(motion.wd_BP_P);
  if (model.gyroscopic) {
    torque_P += motion.w_BP_P.cross(mass.inertia_P.cwiseProduct(motion.w_BP_P));
  }
  Vector6d wrench;
  wrench << force_B, torque_P;
  return wrench;
}

InverseDynamicsResult inverse_dynamics(const Geometry& geometry, const MassProperties& mass,
                                       const DynamicsModel& model, const PlatformMotion& motion) {
  InverseDynamicsResult result;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  result.force_lb.setConstant(kNaN);
  result.power_in_lb_s.setConstant(kNaN);
  result.reciprocal_condition = 0.0;
  result.actuators = actuator_state(geometry, motion.pose);
  const bool finite = motion.pose.to_vector().allFinite() && motion.w_BP_P.allFinite() &&
                      motion.v_BPo_B.allFinite() && motion.wd_BP_P.allFinite() &&
                      motion.a_BPo_B.allFinite();
  if (!finite) {
    result.rates.v_BPi_B.setConstant(kNaN);
    result.rates.length_rate.setConstant(kNaN);
    result.rates.length_accel.setConstant(kNaN);
    result.status = Status::kNonFinite;
    return result;
  }
  result.rates = actuator_accelerations(geometry, result.actuators, motion);
  if (geometry.hgt + motion.pose.offset.z() <= 0.0) {
    result.status = Status::kBelowBase;
    return result;
  }
  const Matrix6d W = wrench_matrix(geometry, result.actuators);  // Eq 11-15: [F; T] = W Q
  const Eigen::PartialPivLU<Matrix6d> lu(W);
  // W^T is S with its two column blocks swapped, so the threshold of rate_matrices applies,
  // as in hold_forces. Its test is Eigen's LU estimate of 1 / cond_1(W), which is never below
  // the exact value (the estimate of |W^-1|_1 is a lower bound of it). The exact value from the
  // computed inverse (detail::inverse_from_lu, a fifth of the estimate's cost) decides first:
  // where it clears twice the threshold -- the factor covers the round-off of the inverse and
  // of the estimate -- the estimate clears the threshold too, so the outcome is the estimate's.
  // Below that the estimate itself decides, and is the number reported.
  const double W_norm = W.cwiseAbs().colwise().sum().maxCoeff();
  const double exact =
      1.0 / (W_norm * detail::inverse_from_lu(lu).cwiseAbs().colwise().sum().maxCoeff());
  result.reciprocal_condition = exact >= 2.0 * kMinReciprocalCondition ? exact : lu.rcond();
  if (!(result.reciprocal_condition >= kMinReciprocalCondition)) {
    result.status = Status::kSingularMatrix;
    return result;
  }
  result.force_lb = lu.solve(required_wrench(mass, model, motion));
  if (!result.force_lb.allFinite()) {
    result.force_lb.setConstant(kNaN);
    result.status = Status::kNonFinite;
    return result;
  }
  result.power_in_lb_s = result.force_lb.cwiseProduct(result.rates.length_rate);
  result.status = Status::kOk;
  return result;
}

double potential_energy(const MassProperties& mass, const Pose& pose) {
  return mass.mass_dynamics * mass.gravity * pose.offset.z();
}

}  // namespace tmbs
