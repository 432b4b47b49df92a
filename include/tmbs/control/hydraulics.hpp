#pragma once
/// \file
/// The oil columns of a hydraulic platform with its valves blocked: each leg's two chambers,
/// whose volumes follow the piston, make it a spring of stiffness beta A^2 (1/V1 + 1/V2), and
/// the platform on those six springs has six modes (the generalised eigenproblem of
/// K = S^T diag(k) S against M = diag(Ix, Iy, Iz, m, m, m), in the rates S maps: the angular
/// velocity in the platform frame, the linear velocity in the base frame, report Eq 35-38).
/// Eigen only, fixed-size, no I/O.

#include <array>

#include <Eigen/Core>

#include "tmbs/control/servo.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"
#include "tmbs/model/pose.hpp"
#include "tmbs/model/status.hpp"

namespace tmbs {

/// The pressure no load pressure exceeds: HydraulicParameters' relief_pressure_psi when given,
/// else the supply pressure [psi].
double relief_pressure(const HydraulicParameters& hydraulic);

/// The valve's flow at a spool position (unit stroke) and load pressure PL [in^3/s]: the signed
/// square-root law Q = Kv x sqrt(|Ps - sign(x) PL|) sign(Ps - sign(x) PL), which reverses
/// (oil pushed back into the supply) where the load pressure exceeds the supply side.
double valve_flow(const HydraulicParameters& hydraulic, double spool, double load_pressure_psi);

/// The load pressure the relief valves leave of a pressure state: clamped to +/- the relief
/// pressure [psi].
double relieved_load_pressure(const HydraulicParameters& hydraulic, double pressure_state_psi);

/// The rate of the pressure state [psi/s] from the oil's rate 4 beta / Vt (Q - A L' - Ctp PL):
/// at or beyond the relief pressure the relief valve passes the flow that would raise it, and
/// a state beyond it returns to it at the spool's bandwidth.
double relieved_pressure_rate(const HydraulicParameters& hydraulic, double pressure_state_psi,
                              double oil_rate_psi_per_s);

/// Each leg's length with its piston at mid-stroke, L_mid [in]: HydraulicParameters'
/// mid_stroke_length_in when given, else the middle of the geometry's stroke limits, else the
/// leg's length at the neutral pose (Eq 6-9).
Vector6d mid_stroke_lengths(const Geometry& geometry, const HydraulicParameters& hydraulic);

/// The oil of the six legs at a set of lengths.
struct LegOil {
  Status status = Status::kOk;  // kOutsideStroke: a chamber volume <= 0 (an end of stroke)
  Vector6d piston_in;           // L - L_mid, the piston from mid-stroke [in]
  Vector6d volume_a_in3;        // V1 = Vt / 2 + A (L - L_mid), grows as the leg extends [in^3]
  Vector6d volume_b_in3;        // V2 = Vt / 2 - A (L - L_mid) [in^3]
  Vector6d k_leg_lb_per_in;     // beta A^2 (1/V1 + 1/V2) (NaN where a chamber is empty) [lb/in]
};

/// The chamber volumes and the oil stiffness of each leg with the valves blocked: the two
/// chambers in series, each a spring beta A^2 / V (4 beta A^2 / Vt at mid-stroke).
LegOil leg_oil(const HydraulicParameters& hydraulic, const Vector6d& mid_stroke_length_in,
               const Vector6d& length_in);

/// The six oil-column modes at a pose.
struct OilColumnModes {
  Status status = Status::kOk;  // kOutsideStroke (an end of stroke), kSingularMatrix (S),
                                // kNonFinite (the lengths), kNotConverged (the eigensolver)
  LegOil legs;                  // the chambers and stiffness at the pose
  Vector6d length_in;           // L (Eq 6-9) [in]
  Vector6d frequency_hz;        // sqrt(eigenvalue) / 2 pi, ascending [Hz]
  Matrix6d shape;               // column j: mode j in (wx, wy, wz, VX, VY, VZ), phi^T M phi = 1
  Matrix6d energy_share;        // column j: M_ii phi_i^2, signed as phi_i, largest positive
};

/// The modes of the platform on its oil columns (K phi = omega^2 M phi, K = S^T diag(k) S,
/// M = diag(I, m) with MassProperties::mass_dynamics). The oil's stiffness alone: the legs'
/// preload (the weight's geometric stiffness, of order Q / L) is left out. A repeated frequency
/// (within 1e-6 of the largest eigenvalue) has no unique modes: its basis is the one whose
/// energy-weighted coordinate index sum_i i M_ii phi_i^2 is stationary, in ascending order.
OilColumnModes oil_column_modes(const Geometry& geometry, const MassProperties& mass,
                                const HydraulicParameters& hydraulic, const Pose& pose);

/// What a sinusoidal motion of each degree of freedom asks of the legs, linearised about a pose
/// at rest: per unit rate and unit acceleration of coordinate j (EUx, EUy, EUz [rad], X, Y, Z
/// [in]; Euler-angle rates through the inverse of Eq 84, leg rates through S, Eq 23), the legs'
/// |dL/dq| and the inverse dynamics' |dQ/dq''| (its velocity products, of order a^2 omega^2,
/// left out), and the forces that hold the platform there.
struct SineDemand {
  Status status = Status::kOk;  // the inverse dynamics' at rest (kSingularMatrix, ...)
  Vector6d length_in = Vector6d::Zero();
  Vector6d hold_force_lb = Vector6d::Zero();
  Matrix6d leg_rate = Matrix6d::Zero();   // column j: |dL_i/dq_j| [in/rad or in/in]
  Matrix6d leg_force = Matrix6d::Zero();  // column j: |dQ_i/dq_j''| [lb s^2/rad or lb s^2/in]
};

SineDemand sine_demand(const Geometry& geometry, const MassProperties& mass, const Pose& pose);

/// What limits a sinusoidal motion of one degree of freedom.
enum class SineLimit {
  kStroke,     ///< the excursion: the cylinder's own (a chamber empties), the stroke limits
  kValveFlow,  ///< the velocity: the valve's rated flow Kv sqrt(Ps) over A |dL/dq| omega
  kForce,      ///< the acceleration: the hold force and the inverse dynamics against min(A Ps,
               ///< force_limit)
};

/// The largest sinusoidal amplitude of each degree of freedom (EUx, EUy, EUz [rad], X, Y, Z
/// [in]) at one frequency, linearised about a pose at rest, and what limits it.
struct SineEnvelope {
  Status status = Status::kOk;  // kOutsideStroke (no excursion left), kSingularMatrix, ...
  Vector6d stroke_amplitude;    // min_i (room_i / |dL_i/dq|)
  Vector6d flow_amplitude;      // min_i (Kv sqrt(Ps) / A) / (|dL_i/dq| omega)
  Vector6d force_amplitude;     // min_i (F_max - |Q_hold_i|) / (|dQ_i/dq''| omega^2)
  Vector6d amplitude;           // the smallest of the three
  std::array<SineLimit, 6> limit{};
};

/// The envelope of q_j(t) = a sin(2 pi f t) about a pose at rest, one degree of freedom j at a
/// time (Euler-angle rates through the inverse of Eq 84, leg rates through S, Eq 23; forces by
/// the inverse dynamics, whose velocity products, of order a^2 omega^2, are left out).
SineEnvelope sine_envelope(const Geometry& geometry, const MassProperties& mass,
                           const HydraulicParameters& hydraulic, const Pose& pose,
                           double frequency_hz);

/// The same from the pose's demand (sine_demand), which does not depend on the frequency: one
/// demand serves every frequency of an envelope.
SineEnvelope sine_envelope(const Geometry& geometry, const HydraulicParameters& hydraulic,
                           const SineDemand& demand, double frequency_hz);

}  // namespace tmbs
