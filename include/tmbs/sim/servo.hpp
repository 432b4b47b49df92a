#pragma once
/// \file
/// The platform under closed-loop actuator control (tmbs servo): the core's closed-loop vector
/// field (tmbs/control/servo.hpp) integrated with Dormand-Prince 5(4) and dense output, reported at
/// the communication instants, stopped where the motion leaves the model (as simulate), and
/// the closed-loop frequency response by simulation of small sines.

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tmbs/common/result.hpp"
#include "tmbs/control/servo.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/motion/dynamics.hpp"
#include "tmbs/sim/simulate.hpp"

namespace tmbs::sim {

/// The degrees of freedom in pose order: EUx, EUy, EUz [rad], X, Y, Z [in].
inline constexpr std::array<const char*, 6> kDofNames = {"EUx", "EUy", "EUz", "X", "Y", "Z"};

/// The index 0..5 of a degree of freedom's name (EUx ... Z), or -1.
int dof_index(const std::string& name);

/// What the loops are asked to follow.
struct ServoCommand {
  enum class Kind { kHold, kStep, kSine, kTrajectory };
  Kind kind = Kind::kHold;
  int dof = 5;                 // kStep, kSine: 0..5 (EUx ... Z)
  double amplitude = 0.0;      // [rad or in]
  double frequency_hz = 0;     // kSine [Hz]
  std::vector<double> time_s;  // kTrajectory: strictly increasing instants [s]
  std::vector<Vector6d> pose;  // kTrajectory: the pose at each instant
};

/// The commanded motion at an instant: a step from neutral at t = 0, A sin(2 pi f t), or the
/// trajectory by cubic Hermite interpolation (Catmull-Rom slopes; held before and after).
CommandedMotion commanded_motion(const ServoCommand& command, double t);

/// The names of the settings a run's messages mention, as the front end spells them
/// (app::servo_options fills them from its app::Spelling: "--end-time", "end_time").
struct ServoSettingNames {
  std::string_view end_time;
  std::string_view actuator_bandwidth;
};

/// A closed-loop run.
struct ServoOptions {
  ServoParameters servo;
  ServoCommand command;
  double end_time_s = 2.0;
  double communication_interval_s = 0.005;
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-10;
  ValidityLimits limits;
  long long max_steps = 50'000'000;
  bool full_report = true;  // compute the DynamicsReport of every sample
  ServoSettingNames names;  // for the messages
  /// Called after every integration step with the time reached and the steps taken; a false
  /// return stops the run (SimulationResult::cancelled), as simulate's.
  std::function<bool(double t_s, long long step_count)> progress;
};

/// Success if the run is well defined, else an Error naming what is wrong (its
/// options, the commanded poses it visits, servo_start_error).
Result<void> validate_servo(const Platform& config, const ServoOptions& options);

/// The largest |pole| of the loop linearised at neutral [1/s] (NaN without a linearisation).
double fastest_servo_rate(const Platform& config, const ServoParameters& parameters);

/// The loop of `parameters` linearised at the neutral pose (linearize_servo), or nothing when
/// its controller or its linearisation fails there.
std::optional<ServoLinearization> linearize_servo_at_neutral(const Platform& config,
                                                             const ServoParameters& parameters);

/// Success if the run can start, else why not: a hold force at neutral outside the
/// force limits (the force setting, the hydraulic force limit, supply_pressure x piston_area), or
/// more integration steps than the cap, at least end time x fastest_servo_rate / 3.3 (the explicit
/// integrator's stability limit).
Result<void> servo_start_error(const Platform& config, const ServoOptions& options);

/// One report of a closed-loop run.
struct ServoSample {
  double time_s;
  PlatformState state;
  DynamicsReport report;  // with the applied forces (only with full_report)
  LengthCommand command;  // L_cmd, L'_cmd, Q_ff
  ServoEvaluation loop;   // L, e, Q_cmd, Q
  ServoVector x;          // the whole closed-loop state
};

using ServoObserver = std::function<void(const ServoSample&)>;

/// Integrates the closed loop from its equilibrium at neutral over [0, end time], calling
/// `observer` at each communication instant; the stop rules of simulate apply.
SimulationResult run_servo(const Platform& config, const ServoOptions& options,
                           const ServoObserver& observer);

/// The response reported for a degree of freedom that moves by round-off only (below 1e-12
/// of the amplitude) [dB].
inline constexpr double kResponseFloorDb = -240.0;

/// One frequency of a sweep.
struct SweepPoint {
  double frequency_hz = 0.0;
  double gain_db = 0.0;                 // the swept degree of freedom, 20 log10 |H|
  double phase_deg = 0.0;               // arg H, unwrapped along the sweep
  std::array<double, 6> response_db{};  // |response of each dof| / amplitude [dB]
  Status status = Status::kOk;
};

/// The names of the settings a sweep's messages mention, as the front end spells them
/// (app::sweep_options fills them from its app::Spelling: "--from", "from_hz").
struct SweepSettingNames {
  std::string_view from;
  std::string_view to;
  std::string_view points;
};

/// A frequency sweep.
struct SweepOptions {
  int dof = 5;
  double from_hz = 0.1;
  double to_hz = 20.0;
  int points = 20;
  double amplitude = 0.01;  // [rad or in]
  int fit_cycles = 4;       // whole cycles fitted after settling
  int samples_per_cycle = 64;
  SweepSettingNames names;  // for the messages
};

/// Where a sweep found the -3 dB bandwidth (the first frequency where the gain falls below
/// -3 dB).
enum class BandwidthPlace {
  kNone,          ///< a point failed: nothing is claimed
  kTooFewPoints,  ///< one frequency (one point, or from = to) brackets nothing
  kBelowRange,    ///< below -3 dB already at the first frequency
  kAboveRange,    ///< at or above -3 dB at every frequency
  kBetween,       ///< between two points, refined there
};

/// The result of a sweep: the points and the -3 dB bandwidth.
struct SweepResult {
  std::vector<SweepPoint> points;
  BandwidthPlace place = BandwidthPlace::kNone;
  // kBetween: the first -3 dB crossing, refined between the two points that bracket it by
  // more simulated frequencies (regula falsi in log f) to a bracket [bracket_lo_hz,
  // bracket_hi_hz] within 0.2 %; NaN otherwise.
  double bandwidth_hz = 0.0;
  double bracket_lo_hz = 0.0;
  double bracket_hi_hz = 0.0;
  int refinements = 0;         // the frequencies simulated to refine it (not in points)
  double settle_time_s = 0.0;  // the transient time skipped at every frequency [s]
  Status status = Status::kOk;
  std::string error;  // kInvalidArgument: why there is no sweep (sweep_error)
};

/// Success if the sweep is well defined, else what is wrong.
Result<void> validate_sweep(const SweepOptions& sweep);

/// The closed-loop frequency response in one dof: at each log-spaced frequency a sine of the
/// given amplitude from the equilibrium, the transient skipped (9.2 / the slowest decay rate of
/// the linearised loop: e^-9.2 = 1e-4), then gain and phase fitted over whole cycles; then
/// where the -3 dB bandwidth is (BandwidthPlace), refined where two points bracket it.
SweepResult sweep(const Platform& config, const ServoOptions& base, const SweepOptions& sweep);

/// Success if `sweep` can run on `config` from `base`, else what is wrong: its options
/// (validate_sweep), a closed loop that is not stable at neutral (nothing settles), or more
/// reports over all its points than one run may make (kMaxReports: a point's reports grow
/// with its frequency times the settling time).
Result<void> sweep_error(const Platform& config, const ServoOptions& base,
                         const SweepOptions& sweep);

}  // namespace tmbs::sim
