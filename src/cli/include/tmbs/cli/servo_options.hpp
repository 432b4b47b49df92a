#pragma once
// tmbs servo's arguments as given on the command line, and their translation into the
// simulation's options (src/cli/servo_options.cpp).

#include <span>
#include <string>

#include "tmbs/cli/command_support.hpp"
#include "tmbs/common/result.hpp"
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
};

/// "DOF,NUMBER[,NUMBER]": the dof's index and the numbers, or what is wrong.
Result<int> parse_dof_values(const std::string& text, const char* option, std::span<double> values);

/// The options of a run from the arguments, or what is wrong with them.
Result<void> servo_options(const CommandContext& context, const ServoArguments& arguments,
                           sim::ServoOptions& options);

}  // namespace tmbs::cli
