#pragma once
// tmbs servo's command line: the texts of its options as given, read into the application's
// settings (tmbs/app/servo_options.hpp) (src/cli/servo_arguments.cpp).

#include <string>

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

/// The settings of `arguments` with the texts read (what cannot be read kept for the checks to
/// report in their order).
app::ServoSettings servo_settings(const ServoArguments& arguments);

}  // namespace tmbs::cli
