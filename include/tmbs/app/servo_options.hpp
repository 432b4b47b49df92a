#pragma once
// tmbs servo's options as given (by the command line, or by the Python module's keyword
// arguments), their translation into the simulation's options, and the columns and cells of
// its tables (src/app/servo_options.cpp; the command, src/app/servo_command.cpp).

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tmbs/app/given.hpp"
#include "tmbs/app/spelling.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs::app {

/// A degree of freedom and its numbers, as `--step Z,0.5` and `step=("Z", 0.5)` give them.
struct DofValues {
  std::string dof;             // EUx, EUy, EUz, X, Y or Z
  std::vector<double> values;  // the amplitude [rad or in; deg with degrees], then the
                               // frequency [Hz] of a sine
};

/// The options of `tmbs servo` as given, before validation: numbers and the names of choices.
struct ServoSettings {
  Given<DofValues> step;     // DOF, AMPLITUDE
  Given<DofValues> sine;     // DOF, AMPLITUDE, FREQUENCY
  std::string command_file;  // the trajectory as a CSV file ("-": standard input)
  Given<DofValues> sweep;    // DOF only
  std::string control = "decoupled";
  std::string feedforward;  // empty: motion, or weight with a sweep
  std::string actuator = "ideal";
  Given<std::array<double, 2>> force;  // MIN, MAX [lb]
  double frequency_hz = 5.0;
  double damping = 0.7;
  double actuator_bandwidth_hz = 20.0;
  // The hydraulic spool's load-pressure feedback [1/psi] and velocity feedforward; none: the
  // [actuator] table's (HydraulicParameters::pressure_feedback_per_psi, velocity_feedforward).
  std::optional<double> pressure_feedback;
  std::optional<double> velocity_feedforward;
  double end_time_s = 2.0;
  double interval_s = 0.005;
  double rtol = 1e-10;
  double atol = 1e-10;
  double from_hz = 0.5;
  double to_hz = 50.0;
  int points = 25;
  double amplitude = 0.01;
  bool integral = false;
  bool degrees = false;  // angles (step, sine, amplitude, the command file) in degrees
  /// The trajectory as samples (T and the poses) instead of a command file (the Python module).
  std::optional<sim::ServoCommand> command_samples;
  Spelling spelling = Spelling::command_line();  // how the messages name the settings
};

/// The index of degree of freedom `name` (0..5 for EUx..Z), or what is wrong; `option` names
/// the setting in the message, as the front end spells it (Spelling::name).
Result<int> dof_index(std::string_view name, std::string_view option);

/// The index of `given.dof` with exactly `count` numbers, each one the command line reads
/// (app::check_option_numbers), or what is wrong.
Result<int> dof_values(const DofValues& given, std::string_view option, std::size_t count);

/// The text "DOF,NUMBER[,NUMBER]" of `option` (--step Z,0.5; step="Z,0.5" in Python) with `count`
/// numbers (0: the dof alone), or what is wrong with it. The dof's name is checked first; a text
/// without numbers leaves them to dof_values to ask for.
Result<DofValues> read_dof_values(const std::string& text, std::string_view option,
                                  std::size_t count);

// The command of a run (src/app/servo_command.cpp).

/// For an amplitude in degree of freedom `dof` (0..2 the angles): pi/180 with `degrees`.
double angle_input_scale(bool degrees, int dof);

/// The samples of a CSV file of T and the six pose columns (as --command reads them: names in
/// any case, the header's units converted, "-" standard input) into `samples`, or what is
/// wrong; the messages name the file as `spelling` spells `setting`.
Result<void> read_pose_file(const std::string& path, bool degrees, const Spelling& spelling,
                            Setting setting, sim::ServoCommand& samples);

/// The command of `settings` (a step, a sine, a command file or its samples) into `command`,
/// or what is wrong with it.
Result<void> servo_command(const ServoSettings& settings, sim::ServoCommand& command);

// The options of a run and of a sweep (src/app/servo_options.cpp).

/// The options of a run, or what is wrong with them; `config_path` is the file of the
/// [actuator] table of a hydraulic actuator (empty: the embedded defaults).
Result<void> servo_options(const Platform& platform, const std::string& config_path,
                           const ServoSettings& settings, sim::ServoOptions& options);

/// The closed loop of `settings` alone, without a command (the control law, the feedforward,
/// the gains, the actuator model and its force bounds) into `parameters`, or what is wrong.
Result<void> loop_parameters(const Platform& platform, const std::string& config_path,
                             const ServoSettings& settings, ServoParameters& parameters);

/// The loop whose frequency response is measured, as a sweep measures it: loop_parameters with
/// the weight fed forward unless the settings name a feedforward.
Result<ServoParameters> measured_loop(const Platform& platform, const std::string& config_path,
                                      const ServoSettings& settings);

/// The sweep of `settings.sweep`, from_hz, to_hz, points and amplitude, or what is wrong.
Result<sim::SweepOptions> sweep_options(const ServoSettings& settings);

/// The columns of a run: those of simulate, CMD_L1..6, ERR1..6 and Q1..6.
std::vector<io::Column> servo_columns();

/// Fills `cells` with one report of a run.
void servo_cells(const sim::ServoSample& sample, std::vector<io::Cell>& cells);

/// The columns of a sweep in `dof`: frequency, gain, phase, to_<dof> of the other five, status.
std::vector<io::Column> sweep_columns(int dof);

/// Fills `cells` with one frequency of a sweep in `dof`.
void sweep_cells(const sim::SweepPoint& point, int dof, std::vector<io::Cell>& cells);

/// Where the bandwidth is: "-3 dB bandwidth 5.05 Hz (refined between ...)", below the sweep,
/// above it, too few points to bracket it (the settings to change named as `spelling` does),
/// or none for a failed point.
std::string describe_bandwidth(const sim::SweepResult& result, const sim::SweepOptions& sweep,
                               const Spelling& spelling);

}  // namespace tmbs::app
