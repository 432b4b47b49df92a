// The parts of the tmbs Python module and their docstrings (units as the commands have them).
#pragma once

#include <stdexcept>

#include <pybind11/pybind11.h>

namespace tmbs::python {

namespace py = pybind11;

/// A configuration file that could not be read (raised to Python as tmbs.ConfigError).
class ConfigFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void bind_platform(py::module_& module);
void bind_kinematics(py::module_& module);
void bind_statics(py::module_& module);
void bind_dynamics(py::module_& module);

inline constexpr const char* kLengthsDoc =
    R"(Actuator lengths at poses (report Eq 6-9), as `tmbs lengths`.

poses: (N, 6) or (6,) array of EUx, EUy, EUz [rad], X, Y, Z [in] (Euler angles with
R = Rz(EUz) Ry(EUy) Rx(EUx), offsets of the platform origin from neutral, base frame); float64
arrays of any layout are read without a copy.
platform: a tmbs.Platform (default: the report's TMBS).
Returns (N, 6) or (6,) lengths L1..L6 [in]. A non-finite pose gives non-finite lengths.

Example: tmbs.lengths([0.349, 0, 0, 0, 0, 0]) -> [136.6019..., 137.9424..., ...])";

inline constexpr const char* kForwardDoc =
    R"(Poses from actuator lengths by Newton-Raphson (report Eq 45-76), as `tmbs pose`.

lengths: (N, 6) or (6,) array of L1..L6 [in], in order (a trajectory, or any rows).
platform: a tmbs.Platform (default: the report's TMBS).
warm: solve each row first from the previous row's pose and keep that result only when the
Kantorovich test proves it the solution nearest the previous pose (a trajectory); otherwise,
and for the first row and a row after a failed one, solve from the initial guess (cold).
warm=False is `tmbs pose --cold`. Either way a row's pose is the cold one unless the rows
are a trajectory.
tolerance: one number or six (EUx, EUy, EUz [rad], X, Y, VERT [in]): stop when every update
is below it (default 1e-12). max_iterations: the cap in that mode (default 100).
iterations: exactly this many updates instead (the menu's mode 1); a row is still ok only
when it converged.
solver: "fast" (default) or "faithful" (the menu's, update for update; the same pose to 1e-12).
initial_guess: (6,) pose [rad, in] of every cold solve (default: zero angles and offsets with
VERT the mean length).
certify: run Krawczyk's interval test on every pose (default True, as the command does; it
costs about 4 us a row, several times the solve along a trajectory); False leaves out
certified and certified_radius.
Returns a dict, one entry per row (scalars for a (6,) input):
  pose (N, 6) EUx, EUy, EUz [rad] (canonical: EUx, EUz in (-pi, pi], EUy in [-pi/2, pi/2]),
    X, Y, Z [in]; NaN where the row has no pose;
  iterations (int64: the updates of every solve of the row); residual (max |F_i| [in^2]);
  converged (bool: the last update and the next both below the tolerance);
  certified (bool: Krawczyk's interval test proves the only solution in a box around the
    pose); certified_radius (the box's half-width [in] in X, Y, Z, divided by the platform's
    joint radius in the angles [rad]; NaN when not certified);
  start (list of "cold", "warm" or "restarted"); status (list of "ok" or why the row has no
    pose, as the command's status column).

Example: tmbs.forward(tmbs.lengths([0.349, 0, 0, 0, 0, 0]))["pose"] -> [0.349, 0, 0, 0, 0, 0]
(to 1e-12).)";

inline constexpr const char* kAssembliesDoc =
    R"(Every real assembly mode for six lengths, as `tmbs assemblies`.

lengths: (6,) or (N, 6) array of L1..L6 [in]. platform: a tmbs.Platform (default: the TMBS).
Returns, for a (6,) input, a list of dicts, one per real mode sorted by distance from the
neutral pose: mode (1..n), pose (6,) EUx, EUy, EUz [rad] (canonical angles), X, Y, Z [in],
residual (max |L_i - L| [in]), cond_S, above_base (HGT + Z > 0), certified and
certified_radius [in] (Krawczyk's test of `tmbs assemblies`; radius 0 when not certified),
nearest (the mode tmbs.forward reaches from its default initial guess), distance (the sort key,
|(X, Y, Z)| + r_P * rotation angle [in]) and status ("ok" when every homotopy path was
tracked, else the command's message). Lengths that no pose can have, or without a real mode,
give, as the command does, one entry with mode 0, a NaN pose and the message in status. For
(N, 6), a list of such lists. The geometry's start system (about 0.1 s) is computed once per
thread and geometry.)";

inline constexpr const char* kWrenchDoc =
    R"(Net force and torque from actuator forces (report Eq 11-15), as `tmbs wrench`.

poses: (N, 6) or (6,) [rad, in]; forces: (N, 6) or (6,) Q1..Q6 [lb] (one row for every pose,
or one row per pose). weight: subtract mass_dynamics * gravity from FZ (Eq 12).
Returns a dict: force (N, 3) FX, FY, FZ [lb] in the base frame, torque (N, 3) TX, TY, TZ
[in lb] in the platform frame, angular_acceleration (N, 3) T / I [rad/s^2], status.)";

inline constexpr const char* kRatesDoc =
    R"(Actuator rates from platform rates (report Eq 16-20), as `tmbs rates`.

poses: (N, 6) or (6,) [rad, in]; rates: (N, 6) or (6,) WX, WY, WZ [rad/s] (platform frame),
VX, VY, VZ [in/s] (base frame).
Returns a dict: swivel_velocity (N, 6, 3) SV1..SV6 [in/s] (base frame), length_rate (N, 6)
LD1..LD6 [in/s], status.)";

inline constexpr const char* kJacobianDoc =
    R"(S, S^-1 and D at poses (report Eq 21-43), as `tmbs jacobian`.

pose: (6,) or (N, 6) [rad, in]. platform: a tmbs.Platform (D uses its mass_menu, as the menu).
Returns a dict: S, S_inv, D ((6, 6) or (N, 6, 6); S_inv and D NaN where S is singular),
cond_S (2-norm condition number of S), D_eigenvalues (ascending), status.)";

inline constexpr const char* kHoldDoc =
    R"(The six forces that hold the platform at rest at a pose (Eq 12-15), as `tmbs hold`.

pose: (6,) [rad, in] (default neutral). platform: a tmbs.Platform (mass_dynamics, gravity).
Returns a dict: Q (6,) [lb], L (6,) [in], DL (6,) = L - DNEUTRAL [in], status.)";

inline constexpr const char* kSimulateDoc =
    R"(The report's dynamics run (section 5.9), as `tmbs simulate`.

Keyword arguments as the command's options: forces (Q1..Q6 [lb], default the report's),
end_time [s] (5), interval [s] (0.05), pose (initial, [rad, in]), rates (initial WX, WY, WZ
[rad/s] platform frame, VX, VY, VZ [in/s] base frame), gyroscopic (True), integrator
("dopri5" or "rk4"), step (rk4's largest step [s], 1e-3), rtol, atol (1e-10), max_euy [deg]
(89.9), stroke ((min, max) [in] or None), d_matrix (False), platform.
Returns a dict of arrays keyed by the CSV column names of `tmbs simulate --format csv`
(T, L1.., EUx.., ...; D_STATUS a list of strings), and status: "ok", or the message of
the stop (the reports before it are returned), with stop_time [s].)";

}  // namespace tmbs::python
