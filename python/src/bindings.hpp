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
void bind_motion(py::module_& module);
void bind_servo(py::module_& module);

inline constexpr const char* kLengthsDoc =
    R"(Actuator lengths at poses (report Eq 6-9), as `tmbs lengths`.

poses: (N, 6) or (6,) array of EUx, EUy, EUz [rad], X, Y, Z [in] (Euler angles with
R = Rz(EUz) Ry(EUy) Rx(EUx), offsets of the platform origin from neutral, base frame); float64
arrays of any layout are read without a copy.
platform: a tmbs.Platform (default: the report's TMBS).
degrees: True for EUx, EUy, EUz in degrees (as `tmbs lengths --degrees`).
stroke: (MIN, MAX) length limits [in] (or the option's text "130,190"), over the platform's
[limits] or [geometry.stroke], as `tmbs lengths --stroke`.
Returns (N, 6) or (6,) lengths L1..L6 [in] where no length limit applies (no stroke given and
none in the platform). Where one applies, a dict: lengths (that array), within_stroke (bool
per row; a length on its limit is within it) and status (per row "ok", or as the command's
status column: the lengths outside, "outside the stroke: L6 = 190.2 > max_length 190 in", or
that they are not finite). A non-finite pose gives non-finite lengths.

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
degrees: True for the angles of initial_guess and of the returned pose in degrees (as `tmbs
pose --degrees`; tolerance stays in rad, as --tolerance does).
certify: run Krawczyk's interval test on every pose (default True, as the command does; about
1.6 us a cold or restarted row, about 0.15 us a warm row of a 1 kHz trajectory, whose rows
share one box); False leaves out certified, unique_within and error_bound.
Returns a dict, one entry per row (scalars for a (6,) input):
  pose (N, 6) EUx, EUy, EUz [rad] (canonical: EUx, EUz in (-pi, pi], EUy in [-pi/2, pi/2]),
    X, Y, Z [in]; NaN where the row has no pose;
  iterations (int64: the updates of every solve of the row); residual (max |F_i| [in^2]);
  converged (bool: the last update and the next both below the tolerance);
  certified (bool: Krawczyk's interval test passed, and both its numbers are finite);
  unique_within [in] (no other pose has these lengths within this of the pose in X, Y, Z,
    unique_within / r_P [rad] in the angles, r_P the platform's joint radius; NaN when not
    certified): for a warm row the largest box around the pose inside the box that the test
    proved for the rows since the last cold one (about 1 to 2 in along a trajectory), for a
    cold or restarted row a box a few Newton steps wide (about 1e-10 in); not an error bound;
  error_bound [in] (the pose's error: the exact solution is within this of the returned pose
    in X, Y, Z and within error_bound / r_P [rad] in each angle, rounding included, from the
    enclosure of the solution that Krawczyk's test yields, about 1e-12 in on cold rows and
    1e-10 in on warm ones; NaN when not certified);
  start (list of "cold", "warm" or "restarted"); status (list of "ok" or why the row has no
    pose, as the command's status column).

Example: tmbs.forward(tmbs.lengths([0.349, 0, 0, 0, 0, 0]))["pose"] -> [0.349, 0, 0, 0, 0, 0]
(to 1e-12).)";

inline constexpr const char* kAssembliesDoc =
    R"(Every real assembly mode for six lengths, as `tmbs assemblies`.

lengths: (6,) or (N, 6) array of L1..L6 [in]. platform: a tmbs.Platform (default: the TMBS).
Returns, for a (6,) input, a list of dicts, one per real mode sorted by distance from the
neutral pose: mode (1..n), pose (6,) EUx, EUy, EUz [rad] (canonical angles), X, Y, Z [in],
residual (max |L_i - L| [in]), cond_S, above_base (HGT + Z > 0), certified, unique_within
[in] (no other mode within it, angles / r_max) and error_bound [in] (the mode's error at most,
angles / r_max) as `tmbs assemblies` (NaN when not certified),
nearest (the mode tmbs.forward reaches from its default initial guess), distance (the sort key,
|(X, Y, Z)| + r_P * rotation angle [in]) and status ("ok" when every homotopy path was
tracked, else the command's message). Lengths that no pose can have, or without a real mode,
give, as the command does, one entry with mode 0, a NaN pose and the message in status. For
(N, 6), a list of such lists. degrees: True for the poses' angles in degrees (as `tmbs
assemblies --degrees`). The geometry's start system (about 0.1 s) is computed once per
thread and geometry.)";

inline constexpr const char* kWrenchDoc =
    R"(Net force and torque from actuator forces (report Eq 11-15), as `tmbs wrench`.

poses: (N, 6) or (6,) [rad, in]; forces: (N, 6) or (6,) Q1..Q6 [lb] (one row for every pose,
or one row per pose). weight: subtract mass_dynamics * gravity from FZ (Eq 12). degrees: True
for the poses' angles in degrees and angular_acceleration in deg/s^2 (as --degrees).
Returns a dict: force (N, 3) FX, FY, FZ [lb] in the base frame, torque (N, 3) TX, TY, TZ
[in lb] in the platform frame, angular_acceleration (N, 3) T / I [rad/s^2], status.)";

inline constexpr const char* kRatesDoc =
    R"(Actuator rates from platform rates (report Eq 16-20), as `tmbs rates`.

poses: (N, 6) or (6,) [rad, in]; rates: (N, 6) or (6,) WX, WY, WZ [rad/s] (platform frame),
VX, VY, VZ [in/s] (base frame). degrees: True for the poses' angles in degrees and WX, WY, WZ
in deg/s (as --degrees).
Returns a dict: swivel_velocity (N, 6, 3) SV1..SV6 [in/s] (base frame), length_rate (N, 6)
LD1..LD6 [in/s], status.)";

inline constexpr const char* kJacobianDoc =
    R"(S, S^-1 and D at poses (report Eq 21-43), as `tmbs jacobian`.

pose: (6,) or (N, 6) [rad, in] (degrees: True for the angles in degrees, as --degrees; S, S^-1
and D stay per radian). platform: a tmbs.Platform (D uses its mass_dynamics, as the dynamics
and `tmbs jacobian` do; the menu's option 4 uses mass_menu).
Returns a dict: S, S_inv, D ((6, 6) or (N, 6, 6); S_inv and D NaN where S is singular),
cond_S (2-norm condition number of S), D_eigenvalues (ascending), D_mass (the mass of D
[lb s^2/in]), status.)";

inline constexpr const char* kHoldDoc =
    R"(The six forces that hold the platform at rest at a pose (Eq 12-15), as `tmbs hold`.

pose: (6,) [rad, in] (default neutral; degrees: True for its angles in degrees, as --degrees).
platform: a tmbs.Platform (mass_dynamics, gravity).
Returns a dict: Q (6,) [lb], L (6,) [in], DL (6,) = L - DNEUTRAL [in], status.)";

inline constexpr const char* kSimulateDoc =
    R"(The report's dynamics run (section 5.9), as `tmbs simulate`.

Keyword arguments as the command's options: forces (Q1..Q6 [lb], default the report's),
end_time [s] (5), interval [s] (0.05), pose (initial, [rad, in]), rates (initial WX, WY, WZ
[rad/s] platform frame, VX, VY, VZ [in/s] base frame), gyroscopic (True), integrator
("dopri5" or "rk4"), step (rk4's largest step [s], 1e-3), rtol, atol (1e-10), max_euy [deg]
(89.9), stroke ((min, max) [in] or None), d_matrix (False), platform, degrees (True: the
pose's angles, the rates' WX, WY, WZ and the returned angles and angular rates in deg, deg/s and
deg/s^2, as --degrees).
Returns a dict of arrays keyed by the CSV column names of `tmbs simulate --format csv`
(T, L1.., EUx.., ...; D_STATUS a list of strings), and status: "ok", or the message of
the stop (the reports before it are returned), with stop_time [s].)";

inline constexpr const char* kTrajectoryDoc =
    R"(Actuator lengths, rates, accelerations, forces and powers along a motion, each row
checked against the actuator limits, as `tmbs trajectory` (the inverse problem of the report's
dynamics, section 5.9).

T: (N,) sample times [s], strictly increasing (not necessarily uniform).
poses: (N, 6) EUx, EUy, EUz [rad], X, Y, Z [in] at those times.
rates: optional (N, 6) exact WX, WY, WZ [rad/s, platform frame], VX, VY, VZ [in/s, base
frame]; accelerations: optional (N, 6) exact WDX, WDY, WDZ [rad/s^2], AX, AY, AZ [in/s^2]
(the command's optional columns, as tmbs.simulate returns them). What is absent is derived from
the poses (a polynomial through 5 samples: rates O(h^4), accelerations O(h^3)).
platform: a tmbs.Platform (default: the report's TMBS); its [limits] apply under the options.
Keyword arguments as the command's options: stroke (MIN, MAX) [in], max_speed [in/s],
max_acceleration [in/s^2], force (MIN, MAX) [lb] (each also as the option's text, e.g.
"130,190"); smooth (N: a cubic fitted to the 2N+1 samples around each row, for measured,
noisy poses; 0: off); from_poses (derive the rates and accelerations even where given);
gyroscopic (False: drop w x (I w), Eq 79 instead of Eq 78); degrees (True: EUx..EUz [deg],
WX..WZ [deg/s], WDX..WDZ [deg/s^2], in and out, as --degrees).
Returns a dict of arrays keyed by the CSV column names of `tmbs trajectory --format csv`: T,
EUx..Z, L1..L6, CMD1..CMD6 = L - DNEUTRAL [in], LD1..LD6 [in/s], LDD1..LDD6 [in/s^2], Q1..Q6
[lb] (Newton-Euler, Eq 77-79, through the wrench map), P1..P6 = Q LD [in lb/s], status (a list:
"ok" within the limits given, "unchecked" when no limit was given, the limits violated, e.g.
"L6<min_length; Q2>max_force", or why the row has no forces); and summary: the dict of `tmbs
trajectory --summary` (quantity, actuator, unit, min, T_min, max, T_max, limit_min, limit_max,
violating_rows, T_first_violation, share_within (NaN where no limit was given), checked (the
limits given on the quantity, or "none"); the last row "all" is the run). ValueError with the command's message for bad options or input (a time not
increasing, a pose below the base, a non-finite number, fewer than 3 rows without the exact
columns).)";

inline constexpr const char* kWorkspaceDoc =
    R"(The motion base's data sheet at a pose, as `tmbs workspace`: the excursion of each
degree of freedom within the stroke, the speed the actuator rate limit allows (from S, report
Eq 35-38), the largest pure forces and torques within the actuator force limits (the wrench
map, Eq 11-15) and the payload; with slices=True the constant-orientation slices and the volume.

Keyword arguments as the command's options: pose (6,) EUx, EUy, EUz [rad], X, Y, Z [in]
(default neutral); stroke (MIN, MAX) actuator length [in]; max_speed largest |LD| [in/s];
force (MIN, MAX) actuator force [lb] (positive pushes: the actuator extends against the
load); slices; levels (Z1, Z2, ... heights of the X-Y slices [in], default 5 across the heave excursion); rays per slice (256);
grid nodes per side of a slice (41); cells per face of the volume's cube (32); platform (a
tmbs.Platform; its [limits] apply under the options); degrees (True: the pose's angles and the
rows EUx..EUz, min, max and speed, in deg and deg/s, as --degrees). At least one limit is
needed.
Returns a dict keyed by the CSV column names of `tmbs workspace --format csv`: dof, unit,
min, max [rad or in], min_limit, max_limit (what stops each, e.g. "L3 max_length"), speed
[rad/s or in/s], speed_unit, speed_limit, force_min, force_max [lb or in lb] (with the
platform's weight held), force_unit, force_min_limit, force_max_limit, force_min_no_weight,
force_max_no_weight (about zero force), status; one entry per degree of freedom EUx..Z, then
"payload" [lb] (in force_max; None, and a status saying why, when it is not positive) when
force limits are given. With slices=True also slices: the
columns of `tmbs workspace --slices --format csv` (plane, level [in], size, size_error,
size_unit, min_cond_S, min_cond_X, min_cond_Y, min_cond_Z [in], samples, status; the last row
is the volume [in^3]) and, per slice, boundary ((rays, 2) traced points in the plane's two
coordinates [in]), u, v (the grid's coordinates [in]) and condition ((len(v), len(u)) cond S,
NaN outside). ValueError with the command's message for bad options.)";

inline constexpr const char* kServoDoc =
    R"(The platform dynamics under six closed actuator loops (the report's comprehensive
model, section 5.10.1), or its closed-loop frequency response, as `tmbs servo`.

Keyword arguments as the command's options. Command (one of): step (DOF, AMPLITUDE): a step
at t = 0, DOF one of "EUx", "EUy", "EUz" [rad], "X", "Y", "Z" [in]; sine (DOF, AMPLITUDE,
FREQUENCY [Hz]); command: a trajectory, (T (N,) [s], poses (N, 6) [rad, in]), a dict with
T, EUx..Z (what tmbs.simulate, tmbs.trajectory and tmbs.servo return) or the path of a CSV
file (cubic interpolation); sweep: DOF, the frequency response in that dof, with from_hz
(0.5), to_hz (50), points (25, log-spaced) and amplitude [rad or in] (0.01). Step and sine
also take the option's text, "Z,1".
control: "decoupled" (D of the current pose) or "decentralized"; feedforward: "motion" or
"weight" (default motion; weight for a sweep); integral (Ki = 0.1 wn^3); frequency: loop
wn / 2 pi [Hz] (5); damping: zeta (0.7); actuator: "ideal", "lag" or "hydraulic" (needs
config, a TOML file with the [actuator] table); actuator_bandwidth: lag's corner [Hz] (20);
force: saturation (MIN, MAX) [lb]; end_time [s] (2); interval: communication interval [s]
(0.005); rtol, atol (1e-10); config: the configuration file (--config: the platform and its
[actuator] table) or platform: a tmbs.Platform, not both. degrees: True for the angles given
(step's, sine's and the sweep's amplitude in EUx..EUz, the command's poses) and returned in
deg, deg/s and deg/s^2, as --degrees.
Returns a dict of arrays keyed by the CSV column names of `tmbs servo --format csv`: those of
tmbs.simulate, CMD_L1..6 commanded lengths [in], ERR1..ERR6 length errors [in], Q1..Q6 applied
forces [lb]; status ("ok", or why the run left the model: the reports before it are
returned) and stop_time [s]. For a sweep: frequency [Hz], gain [dB], phase [deg], to_<dof>
[dB] for the other five, status (a list), bandwidth (the -3 dB frequency [Hz], refined
between the two points that bracket it to 0.2 % by more simulated frequencies; NaN when no
two points bracket it) and summary (the command's line: the bandwidth, or that it is below
the sweep, above it, or that one frequency cannot bracket it). ValueError with the command's message for bad
options.)";

}  // namespace tmbs::python
