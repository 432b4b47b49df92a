#pragma once
/// \file
/// The ported TMBS_KINEMATICS menu.

#include <iosfwd>

#include "config/config.hpp"

namespace tmbs::menu {

/// How the menu runs.
struct MenuOptions {
  config::Config config;     // the platform
  bool pauses = true;        // "HIT RETURN TO CONTINUE" pauses (false: --no-pause)
  bool interactive = false;  // input is a terminal: bad answers are asked again
};

/// Runs the menu on the given streams; returns the process exit status (0, or 2 for bad or
/// truncated input from a pipe).
int run_menu(std::istream& in, std::ostream& out, std::ostream& err, const MenuOptions& options);

}  // namespace tmbs::menu
