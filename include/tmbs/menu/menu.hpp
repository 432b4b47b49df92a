#pragma once
/// \file
/// The ported TMBS_KINEMATICS menu (report Appendix B; README "The menu").

#include <iosfwd>
#include <memory>

#include "tmbs/assembly/assemblies.hpp"
#include "tmbs/model/platform.hpp"

namespace tmbs::menu {

/// Most Newton-Raphson iterations option 5 performs in tolerance mode ("2) An Epsilon cost
/// error limit"); the original looped forever when the limit was never met.
inline constexpr int kToleranceIterationCap = 100;
/// Largest iteration limit option 5 accepts in count mode ("1) Number of Iterations"); every
/// iterate is printed, so this bounds the transcript.
inline constexpr int kMaxIterationLimit = 1000;

/// Most bad answers in a row the menu takes at a terminal before it gives up (status 2), so
/// that no endless stream of bad bytes keeps it asking forever.
inline constexpr int kMaxBadAnswersInARow = 100;

/// How the menu runs.
struct MenuOptions {
  Platform config;           // the platform
  bool pauses = true;        // "HIT RETURN TO CONTINUE" pauses (false: --no-pause)
  bool interactive = false;  // input is a terminal: bad answers are asked again
  bool compact = false;      // --compact: each run of blank lines is shown as one
  int tolerance_iteration_cap = kToleranceIterationCap;  // option 5, tolerance mode (>= 1)
  /// The assembly solver of config.geometry for option 5's last line (the other real modes).
  /// Empty: built at the first option 5 (its start system takes about 0.1 s); a caller that
  /// runs many menus on one geometry builds it once and passes it to each.
  std::shared_ptr<const AssemblySolver> assembly_solver = nullptr;
};

/// Runs the menu on the given streams; returns the process exit status (0, or 2 for bad or
/// truncated input from a pipe). Never throws; whatever the input bytes, it ends.
int run_menu(std::istream& in, std::ostream& out, std::ostream& err, const MenuOptions& options);

}  // namespace tmbs::menu
