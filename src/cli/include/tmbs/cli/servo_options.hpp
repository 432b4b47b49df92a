#pragma once
// tmbs servo's arguments as given (on the command line, or by the Python module's keyword
// arguments), their translation into the simulation's options, and the columns and cells of
// its tables (src/cli/servo_options.cpp).

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tmbs/cli/command_support.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs::cli {

/// The options of `tmbs servo` as parsed, before validation.
struct ServoArguments {
  std::string step;
  std::string sine;
  std::string command_file;
  std::string sweep;
  std::string control = "decoupled";
  std::string feedforward;
  std::string actuator = "ideal";
  std::string force;
  std::string format = "auto";
  std::string columns;  // --columns (choose_columns)
  std::string plot;
  double frequency_hz = 5.0;
  double damping = 0.7;
  double actuator_bandwidth_hz = 20.0;
  double end_time_s = 2.0;
  double interval_s = 0.005;
  double rtol = 1e-10;
  double atol = 1e-10;
  double from_hz = 0.5;
  double to_hz = 50.0;
  int points = 25;
  double amplitude = 0.01;
  bool integral = false;
  bool large_output = false;  // --large-output: write a table estimated over kMaxTableBytes
  bool degrees = false;       // --degrees: angles (options, --command, output) in degrees
  /// The trajectory as samples (T and the poses) instead of --command FILE (the Python module).
  std::optional<sim::ServoCommand> command_samples;
};

/// "DOF,NUMBER[,NUMBER]": the dof's index and the numbers, or what is wrong.
Result<int> parse_dof_values(const std::string& text, const char* option, std::span<double> values);

/// The options of a run from the arguments, or what is wrong with them.
Result<void> servo_options(const CommandContext& context, const ServoArguments& arguments,
                           sim::ServoOptions& options);

/// The sweep of --sweep DOF, --from, --to, --points and --amplitude, or what is wrong.
Result<sim::SweepOptions> sweep_options(const ServoArguments& arguments);

/// The columns of a run: those of simulate, CMD_L1..6, ERR1..6 and Q1..6.
std::vector<io::Column> servo_columns();

/// Fills `cells` with one report of a run.
void servo_cells(const sim::ServoSample& sample, std::vector<io::Cell>& cells);

/// The columns of a sweep in `dof`: frequency, gain, phase, to_<dof> of the other five, status.
std::vector<io::Column> sweep_columns(int dof);

/// Fills `cells` with one frequency of a sweep in `dof`.
void sweep_cells(const sim::SweepPoint& point, int dof, std::vector<io::Cell>& cells);

/// Where the bandwidth is: "-3 dB bandwidth 5.05 Hz (refined between ...)", below the sweep,
/// above it, too few points to bracket it, or none for a failed point.
std::string describe_bandwidth(const sim::SweepResult& result, const sim::SweepOptions& sweep);

}  // namespace tmbs::cli
