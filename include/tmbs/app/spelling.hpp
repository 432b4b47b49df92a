#pragma once
/// \file
/// How a front end spells the settings that messages name: the command line's options
/// ("--stroke", usage "--stroke MIN,MAX") or the Python module's keyword arguments ("stroke",
/// usage "stroke=(MIN, MAX)"). The settings a front end fills carry the spelling, so that the
/// checks of tmbs::app (and through them those of sim and config) name each setting as the
/// user gave it.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace tmbs::app {

/// The settings the messages of the application layer, the simulation and the configuration
/// name.
enum class Setting {
  kStroke,
  kMaxSpeed,
  kMaxAcceleration,
  kForce,
  kPose,
  kRates,
  kForces,
  kSlices,
  kLevels,
  kRays,
  kGrid,
  kCells,
  kIntegrator,
  kMaxEuy,
  kCommand,
  kControl,
  kFeedforward,
  kActuator,
  kActuatorBandwidth,
  kPressureFeedback,     // the hydraulic spool's load-pressure feedback,
  kVelocityFeedforward,  // and its velocity feedforward
  kStep,
  kSine,
  kSweep,
  kFromHz,  // the band of a sweep or an envelope: its lowest frequency,
  kToHz,    // its highest,
  kPoints,  // and how many frequencies
  kEndTime,
  kSmooth,
  kConfig,
  kTarget,  // the motion tmbs replay reproduces
  kDegrees,
};
inline constexpr std::size_t kSettingCount = static_cast<std::size_t>(Setting::kDegrees) + 1;

/// A front end's names of the settings and the forms of their values. A small value: two
/// exist, command_line() and python(), each over a constant table.
class Spelling {
 public:
  /// One setting as a front end spells it.
  struct Word {
    std::string_view name;   // "--stroke", "stroke"
    std::string_view value;  // the form of its value: "MIN,MAX", "(MIN, MAX)"; a flag's "",
                             // "True"
    bool text = false;       // its value is a text (quoted where the syntax quotes texts)
  };

  /// The command line's: "--stroke", "--stroke MIN,MAX", "--points 2", "130,190".
  static Spelling command_line();
  /// The Python module's keyword arguments: "stroke", "stroke=(MIN, MAX)", "points=2",
  /// "(130, 190)".
  static Spelling python();

  /// The setting's name: "--max-speed", "max_speed".
  std::string_view name(Setting setting) const { return word(setting).name; }
  /// The form of its value: "V"; "MIN,MAX" or "(MIN, MAX)".
  std::string_view value(Setting setting) const { return word(setting).value; }
  /// The name with the form of its value: "--stroke MIN,MAX", "stroke=(MIN, MAX)"; a flag
  /// "--slices", "slices=True".
  std::string usage(Setting setting) const;
  /// The name with a value given: "--points 2", "points=2"; a text "--actuator hydraulic",
  /// "actuator=\"hydraulic\"".
  std::string given(Setting setting, std::string_view value) const;
  /// Two numbers' texts as a value: "130,190", "(130, 190)".
  std::string pair(std::string_view first, std::string_view second) const;

  /// How a front end joins a name and a value, and writes a pair and a text.
  struct Syntax {
    std::string_view assign;          // between name and value: " ", "="
    std::string_view pair_open;       // "", "("
    std::string_view pair_separator;  // ",", ", "
    std::string_view pair_close;      // "", ")"
    std::string_view quote;           // around a text value: "", "\""
  };

 private:
  Spelling(std::span<const Word, kSettingCount> words, const Syntax& syntax)
      : words_(words), syntax_(&syntax) {}
  const Word& word(Setting setting) const { return words_[static_cast<std::size_t>(setting)]; }

  std::span<const Word, kSettingCount> words_;
  const Syntax* syntax_;
};

}  // namespace tmbs::app
