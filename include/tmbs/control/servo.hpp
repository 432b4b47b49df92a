#pragma once
/// \file
/// The platform under closed-loop actuator control: the comprehensive model the report began
/// to assemble (section 5.10.1) with the D matrix as the decoupling of the actuator loops
/// (section 5.7, Eq 40-43). Control laws, actuator models (ideal, first-order lag, servo valve
/// and cylinder), the inverse dynamics of a commanded motion, the closed-loop vector field and
/// its linearisation at rest. Eigen only, fixed-size, no I/O.

#include <complex>
#include <limits>
#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"
#include "tmbs/model/pose.hpp"
#include "tmbs/model/status.hpp"
#include "tmbs/motion/dynamics.hpp"
#include "tmbs/motion/inverse_dynamics.hpp"

namespace tmbs {

/// How the six actuator force commands are formed from the length errors.
enum class ControlScheme {
  kDecoupled,      ///< Q = Q_ff + D(L) (Kp e + Kd e' [+ Ki int e]): D of the current pose,
                   ///< the weight's part of Q_ff held at the current pose
  kDecentralized,  ///< Q = Q_w + diag(D at neutral) (Kp e - Kd L' [+ Ki int e])
};

/// What the decoupled law feeds forward.
enum class Feedforward {
  kMotion,  ///< inverse dynamics of the commanded motion; e' = L'_cmd - L'
  kWeight,  ///< the forces that hold the commanded pose at rest; the rate term is -Kd L'
};

/// The actuator between the force command and the force on the platform.
enum class ActuatorType {
  kIdeal,      ///< the force as commanded
  kLag,        ///< first order: Q' = 2 pi f (Q_cmd - Q)
  kHydraulic,  ///< servo valve and cylinder under a force loop
};

/// A servo valve and a double-acting cylinder (textbook model; the report gives no data).
struct HydraulicParameters {
  double piston_area_in2 = 0.0;        // A, effective area of the piston [in^2]
  double supply_pressure_psi = 0.0;    // Ps [psi]
  double bulk_modulus_psi = 0.0;       // beta, effective bulk modulus of the oil [psi]
  double total_volume_in3 = 0.0;       // Vt, both chambers and their lines [in^3]
  double leakage_in3_per_s_psi = 0.0;  // Ctp, total leakage coefficient [in^3/(s psi)]
  double valve_gain = 0.0;             // Kv, flow per unit spool per sqrt(psi) [in^3/(s sqrt(psi))]
  double valve_bandwidth_hz = 0.0;     // the spool's first-order bandwidth [Hz]
  double force_gain_per_lb = 0.0;      // Kf, spool command per lb of force error [1/lb]
  double force_limit_lb = std::numeric_limits<double>::infinity();  // |Q_cmd| limit [lb]
  std::optional<double> mid_stroke_length_in;  // L_mid; none: mid_stroke_lengths' default [in]
  std::optional<double> relief_pressure_psi;   // |PL| limit; none: supply_pressure_psi [psi]
  // The spool command beyond the force loop's Kf (Q_cmd - A PL): - K_dp PL, the load
  // pressure fed back, and + k_v A L' / (Kv sqrt(Ps)), the piston's velocity fed forward as the
  // opening whose rated flow follows it (k_v = 1: the force loop needs no force error to move
  // the piston, and the leg is no longer a damper). Zero: the plain force loop.
  double pressure_feedback_per_psi = 0.0;  // K_dp, spool per psi of load pressure [1/psi]
  double velocity_feedforward = 0.0;       // k_v, share of the piston's flow fed forward
};

/// Everything the closed loop needs besides the platform.
struct ServoParameters {
  ControlScheme scheme = ControlScheme::kDecoupled;
  Feedforward feedforward = Feedforward::kMotion;
  bool integral = false;            // add Ki int e, Ki = 0.1 wn^3
  double natural_frequency_hz = 5;  // wn / 2 pi of every length loop [Hz]
  double damping = 0.7;             // zeta
  ActuatorType actuator = ActuatorType::kIdeal;
  double actuator_bandwidth_hz = 20.0;  // kLag: the corner frequency [Hz]
  HydraulicParameters hydraulic;        // kHydraulic
  double force_min_lb = -std::numeric_limits<double>::infinity();  // saturation [lb]
  double force_max_lb = std::numeric_limits<double>::infinity();   // saturation [lb]
  DynamicsModel model;  // gyroscopic terms of the platform
};

/// What keeps parameters from describing a closed loop.
enum class ServoParameterProblem {
  kNone,                 ///< they describe one
  kLoopFrequency,        ///< natural_frequency_hz not positive and finite
  kDamping,              ///< damping not positive and finite
  kActuatorBandwidth,    ///< a lag actuator's bandwidth not positive and finite
  kForceLimits,          ///< the saturation's MIN not below its MAX (or a NaN)
  kHydraulicParameters,  ///< a hydraulic actuator's area, pressure, oil, volume, valve or gain
  kHydraulicLeakage,     ///< its leakage negative or not finite
  kHydraulicForceLimit,  ///< its force limit not positive
  kReliefPressure,       ///< its relief pressure not finite or below the supply pressure
  kSpoolGains,           ///< its pressure feedback or velocity feedforward negative or not finite
};

/// The first problem of the parameters, or kNone.
ServoParameterProblem servo_parameter_problem(const ServoParameters& parameters);

/// A problem in words, e.g. "the damping ratio must be a positive finite number".
std::string_view describe(ServoParameterProblem problem);

/// Kp = wn^2, Kd = 2 zeta wn, Ki = 0.1 wn^3 (zero without the integral) [1/s^2, 1/s, 1/s^3].
struct ServoGains {
  double kp;
  double kd;
  double ki;
};

/// The gains of the second-order design s^2 + 2 zeta wn s + wn^2 of every length loop.
ServoGains servo_gains(const ServoParameters& parameters);

/// A commanded platform motion: the pose and its first and second time derivatives.
struct CommandedMotion {
  Pose pose;                     // EUx, EUy, EUz [rad]; X, Y, Z [in]
  Eigen::Vector3d euler_rate;    // EUx', EUy', EUz' [rad/s]
  Eigen::Vector3d offset_rate;   // X', Y', Z' [in/s]
  Eigen::Vector3d euler_accel;   // [rad/s^2]
  Eigen::Vector3d offset_accel;  // [in/s^2]

  /// A pose held at rest.
  static CommandedMotion at_rest(const Pose& pose) {
    return {pose, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
            Eigen::Vector3d::Zero()};
  }
};

/// Body angular velocity and acceleration of a commanded motion (the inverse of Eq 84 and its
/// time derivative).
void commanded_angular_motion(const CommandedMotion& motion, Eigen::Vector3d& w_BP_P,
                              Eigen::Vector3d& wd_BP_P);

/// The six length commands of a commanded motion and their feedforward forces.
struct LengthCommand {
  Status status = Status::kOk;  // kSingularMatrix / kNonFinite: no command at this pose
  Vector6d length;              // L_cmd (Eq 6-9) [in]
  Vector6d length_rate;         // L'_cmd = S [w; v] (Eq 23) [in/s]
  Vector6d force_ff_lb;         // Q_ff of the decoupled law [lb]
  Vector6d weight_ff_lb;        // the weight's part of Q_ff: the forces that hold the
                                // commanded pose at rest, S_cmd^-T [0; m g e_z] [lb]
};

/// L_cmd, L'_cmd and Q_ff of a commanded motion (Eq 6-9, 23; inverse_dynamics of
/// inverse_dynamics.hpp, or at rest, the hold forces, with Feedforward::kWeight), and the
/// weight's part of Q_ff, which the decoupled law replaces by the forces that hold the ACTUAL
/// pose (servo_evaluate), so that a pose error does not turn the weight into a force across
/// the other degrees of freedom (a roll error into sway).
LengthCommand length_command(const Geometry& geometry, const MassProperties& mass,
                             const ServoParameters& parameters, const CommandedMotion& motion);

/// The closed-loop state: the platform (to_vector's 12), then six actuator states (lag: the
/// force [lb]; hydraulic: the load pressure PL [psi]), six spool positions (hydraulic, unit
/// stroke), six length-error integrals [in s]. Unused parts stay zero.
inline constexpr int kServoStateSize = 30;
using ServoVector = Eigen::Matrix<double, kServoStateSize, 1>;
inline constexpr int kServoActuatorOffset = 12;
inline constexpr int kServoSpoolOffset = 18;
inline constexpr int kServoIntegralOffset = 24;

/// What is computed once for a closed loop: gains, the effective masses of the decentralized
/// law, the weight at neutral.
struct ServoController {
  Status status = Status::kOk;  // kSingularMatrix when S is singular at neutral
  ServoParameters parameters;
  ServoGains gains{};
  Vector6d effective_mass;   // diag(D) at neutral, mass_dynamics [lb s^2/in]
  Vector6d hold_neutral_lb;  // hold forces at neutral [lb]
};

/// The controller of a platform (D at neutral with mass_dynamics and the inertias, Eq 40-43).
ServoController make_servo_controller(const Geometry& geometry, const MassProperties& mass,
                                      const ServoParameters& parameters);

/// Everything of the closed loop at one instant.
struct ServoEvaluation {
  Status status = Status::kOk;  // kSingularMatrix where S is singular at the actual pose
  Vector6d length;              // L [in]
  Vector6d length_rate;         // L' [in/s]
  Vector6d error;               // e = L_cmd - L [in]
  Vector6d error_rate;          // e' = L'_cmd - L' [in/s]
  Vector6d force_command_lb;    // the law's Q_cmd after saturation [lb]
  Vector6d force_lb;            // the force each actuator applies [lb]
  ServoVector derivative;       // the time derivative of the closed-loop state
};

/// The closed-loop vector field: the control law, the actuators and the platform (Eq 12, 15,
/// 23, 40-43, 77-84).
ServoEvaluation servo_evaluate(const Geometry& geometry, const MassProperties& mass,
                               const ServoController& controller, const LengthCommand& command,
                               const ServoVector& x);

/// The closed-loop state of the platform at rest at a pose with its actuators in balance
/// (hold forces; the hydraulic pressures and spools that give them).
ServoVector servo_rest_state(const Geometry& geometry, const MassProperties& mass,
                             const ServoController& controller, const Pose& pose);

/// The number of closed-loop states in use (12 + actuator states + integrals).
int servo_state_count(const ServoParameters& parameters);

/// The index in ServoVector of the k-th state in use (0 .. servo_state_count - 1), or -1.
int servo_state_index(int k, const ServoParameters& parameters);

/// The equilibrium of the closed loop holding a pose at rest, by Newton's method from
/// servo_rest_state (exactly that state unless the hydraulic leakage needs a force error).
Status servo_equilibrium(const Geometry& geometry, const MassProperties& mass,
                         const ServoController& controller, const Pose& pose, ServoVector& x);

/// The linearised closed loop about an equilibrium.
struct ServoLinearization {
  Status status = Status::kOk;  // kNotConverged when no equilibrium was found
  int size = 0;                 // states in use (servo_state_count)
  ServoVector equilibrium;      // the state linearised about
  Eigen::Matrix<double, kServoStateSize, kServoStateSize> A;      // d(x')/dx, size x size used
  Eigen::Matrix<std::complex<double>, kServoStateSize, 1> poles;  // eigenvalues of A, sorted
  double equilibrium_residual = 0.0;                              // max |x'| at the equilibrium
};

/// The closed loop holding a pose at rest, linearised by central differences of the vector
/// field at its equilibrium (found by Newton from servo_rest_state), and its poles [1/s]
/// sorted by real part, then imaginary part.
ServoLinearization linearize_servo(const Geometry& geometry, const MassProperties& mass,
                                   const ServoController& controller, const Pose& pose);

}  // namespace tmbs
