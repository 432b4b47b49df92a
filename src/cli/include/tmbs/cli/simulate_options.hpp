#pragma once
/// \file
/// `tmbs simulate`'s arguments as given (on the command line, or by the Python module's
/// keyword arguments) and their translation into the simulation's options, with the command's
/// messages for what is wrong (src/cli/simulate_options.cpp).

#include <string>

#include "tmbs/common/result.hpp"
#include "tmbs/platform.hpp"
#include "tmbs/sim/simulate.hpp"

namespace tmbs::cli {

/// The options of `tmbs simulate` as parsed, before validation.
struct SimulateArguments {
  std::string forces;
  std::string pose;
  std::string rates;
  std::string stroke;
  std::string integrator = "dopri5";
  std::string format = "auto";
  std::string columns;  // --columns (choose_columns)
  std::string plot;
  double end_time_s = 5.0;
  double interval_s = 0.05;
  double rtol = 1e-10;
  double atol = 1e-10;
  double step_s = 1e-3;
  double max_euy_deg = 89.9;
  bool no_gyroscopic = false;
  bool with_d = false;
  bool force = false;
  bool degrees = false;  // --degrees: --pose's angles and --rates' WX..WZ, and the output
};

/// The forces, initial state, integrator ... of the arguments, or what is wrong with them;
/// --stroke replaces `config`'s stroke.
Result<void> simulation_options(const SimulateArguments& arguments, Platform& config,
                                sim::SimulationOptions& options);

}  // namespace tmbs::cli
