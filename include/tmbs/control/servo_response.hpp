#pragma once
/// \file
/// The closed loop's frequency response, linearised about a pose at rest: the loop of
/// linearize_servo with the commanded motion as its input, x' = A x + B_q q + B_v q' + B_a q''
/// (q the commanded pose, by central differences of the closed-loop field in the command at the
/// equilibrium), and the response of each degree of freedom to a small sine commanded in it,
/// H_j(i w) = e_j^T (i w I - A)^-1 (B_q + i w B_v - w^2 B_a) e_j. What `servo_sweep` simulates,
/// without the simulation, at any pose. Eigen only, fixed-size, no I/O.

#include <complex>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "tmbs/control/servo.hpp"

namespace tmbs {

/// The closed loop holding a pose at rest, linearised in its state and in its command.
struct ServoCommandLinearization {
  ServoLinearization loop;  // A, its poles and the equilibrium (the states in use)
  using InputMatrix = Eigen::Matrix<double, kServoStateSize, 6>;
  InputMatrix B_pose = InputMatrix::Zero();   // d(x')/d(q_cmd), rows as loop.A's [1/s ...]
  InputMatrix B_rate = InputMatrix::Zero();   // d(x')/d(q_cmd')
  InputMatrix B_accel = InputMatrix::Zero();  // d(x')/d(q_cmd'')
  bool stable = false;  // every pole's real part below zero: a commanded sine settles
};

/// linearize_servo at `pose`, and the closed-loop field's derivatives in the commanded pose,
/// rates and accelerations (EUx, EUy, EUz [rad], X, Y, Z [in]; Euler-angle rates as the command
/// gives them) by central differences at the equilibrium.
ServoCommandLinearization linearize_servo_command(const Geometry& geometry,
                                                  const MassProperties& mass,
                                                  const ServoController& controller,
                                                  const Pose& pose);

/// H_j(2 pi i f) of each degree of freedom j to its own command (NaN when not linearised).
Eigen::Matrix<std::complex<double>, 6, 1> servo_frequency_response(
    const ServoCommandLinearization& lin, double frequency_hz);

/// The closed loop's gain and phase at one frequency, per degree of freedom.
struct ServoGainPhase {
  double frequency_hz = 0.0;
  Vector6d gain_db;    // 20 log10 |H_j|
  Vector6d phase_deg;  // arg H_j, continuous in the frequency from arg H_j(0)
};

/// The gain and phase of a stable linearisation at ascending frequencies [Hz] (NaN otherwise):
/// the phase is followed from 0 Hz (where H is real) through every frequency, the steps
/// shortened until no phase moves by more than 45 deg in one, so that it is unwrapped as a
/// swept sine's is.
std::vector<ServoGainPhase> servo_gain_phase(const ServoCommandLinearization& lin,
                                             std::span<const double> frequencies_hz);

}  // namespace tmbs
