#pragma once
/// \file
/// `tmbs simulate`'s options as given (by the command line, or by the Python module's keyword
/// arguments) and their translation into the simulation's options, with the command's
/// messages for what is wrong (src/app/simulate_options.cpp).

#include <array>
#include <string>

#include "tmbs/app/given.hpp"
#include "tmbs/app/spelling.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/sim/simulate.hpp"

namespace tmbs::app {

/// The options of `tmbs simulate` as given, before validation: numbers and the names of choices.
struct SimulateSettings {
  Given<Vector6d> forces;               // Q1..Q6 [lb]
  Given<Vector6d> pose;                 // EUx, EUy, EUz [rad; deg with degrees], X, Y, Z [in]
  Given<Vector6d> rates;                // WX, WY, WZ [rad/s; deg/s with degrees], VX, VY, VZ [in/s]
  Given<std::array<double, 2>> stroke;  // MIN, MAX [in]
  std::string integrator = "dopri5";
  double end_time_s = 5.0;
  double interval_s = 0.05;
  double rtol = 1e-10;
  double atol = 1e-10;
  double step_s = 1e-3;
  double max_euy_deg = 89.9;
  bool no_gyroscopic = false;
  bool with_d = false;
  bool degrees = false;  // the pose's angles and the rates' WX..WZ (and the output) in degrees
  Spelling spelling = Spelling::command_line();  // how the messages name the settings
};

/// The forces, initial state, integrator ... of the settings, or what is wrong with them; the
/// stroke replaces `config`'s stroke.
Result<void> simulation_options(const SimulateSettings& arguments, Platform& config,
                                sim::SimulationOptions& options);

}  // namespace tmbs::app
