#pragma once
// tmbs servo's command line: the texts of its options as given, read into the application's
// settings (tmbs/app/servo_options.hpp) (src/cli/servo_arguments.cpp).

#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "tmbs/app/servo_options.hpp"

namespace tmbs::cli {

/// The options of `tmbs servo` as parsed by CLI11, before validation.
struct ServoArguments {
  app::ServoSettings settings;  // the numbers, the flags and the names of choices
  std::string step;             // --step DOF,AMPLITUDE
  std::string sine;             // --sine DOF,AMPLITUDE,FREQUENCY
  std::string sweep;            // --sweep DOF
  std::string force;            // --force MIN,MAX
  std::string format = "auto";
  std::string columns;  // --columns (choose_columns)
  std::string plot;
  bool large_output = false;  // --large-output: write a table estimated over kMaxTableBytes
};

/// The closed loop's options, as tmbs servo takes them, onto `command`: --control,
/// --feedforward (described by `feedforward_help`: what its default is there), --integral,
/// --frequency, --damping, --actuator and --actuator-bandwidth, read into `settings`; the
/// options added.
std::vector<CLI::Option*> add_loop_options(CLI::App* command, app::ServoSettings& settings,
                                           std::string_view feedforward_help);

/// The settings of `arguments` with the texts read (what cannot be read kept for the checks to
/// report in their order).
app::ServoSettings servo_settings(const ServoArguments& arguments);

}  // namespace tmbs::cli
