// The command line's and the Python module's spellings of the settings that messages name.

#include "tmbs/app/spelling.hpp"

#include <array>

#include <fmt/format.h>

namespace tmbs::app {
namespace {

using Word = Spelling::Word;

/// In the order of Setting.
constexpr std::array<Word, kSettingCount> kCommandLineWords = {{
    {"--stroke", "MIN,MAX"},
    {"--max-speed", "V"},
    {"--max-acceleration", "A"},
    {"--force", "MIN,MAX"},
    {"--pose", "EUx,EUy,EUz,X,Y,Z"},
    {"--rates", "WX,WY,WZ,VX,VY,VZ"},
    {"--forces", "Q1,...,Q6"},
    {"--slices", ""},
    {"--levels", "Z1,Z2,..."},
    {"--rays", "N"},
    {"--grid", "N"},
    {"--cells", "N"},
    {"--integrator", "NAME", true},
    {"--max-euy", "DEG"},
    {"--command", "FILE", true},
    {"--control", "NAME", true},
    {"--feedforward", "NAME", true},
    {"--actuator", "NAME", true},
    {"--actuator-bandwidth", "HZ"},
    {"--pressure-feedback", "K"},
    {"--velocity-feedforward", "K"},
    {"--step", "DOF,AMPLITUDE"},
    {"--sine", "DOF,AMPLITUDE,FREQUENCY"},
    {"--sweep", "DOF", true},
    {"--from", "HZ"},
    {"--to", "HZ"},
    {"--points", "N"},
    {"--end-time", "S"},
    {"--smooth", "N"},
    {"--config", "FILE", true},
    {"--target", "FILE", true},
    {"--degrees", ""},
}};

/// In the order of Setting; the names of the keyword arguments (python/src, py::arg).
constexpr std::array<Word, kSettingCount> kPythonWords = {{
    {"stroke", "(MIN, MAX)"},
    {"max_speed", "V"},
    {"max_acceleration", "A"},
    {"force", "(MIN, MAX)"},
    {"pose", "(EUx, EUy, EUz, X, Y, Z)"},
    {"rates", "(WX, WY, WZ, VX, VY, VZ)"},
    {"forces", "(Q1, ..., Q6)"},
    {"slices", "True"},
    {"levels", "(Z1, Z2, ...)"},
    {"rays", "N"},
    {"grid", "N"},
    {"cells", "N"},
    {"integrator", "NAME", true},
    {"max_euy", "DEG"},
    {"command", "FILE", true},
    {"control", "NAME", true},
    {"feedforward", "NAME", true},
    {"actuator", "NAME", true},
    {"actuator_bandwidth", "HZ"},
    {"pressure_feedback", "K"},
    {"velocity_feedforward", "K"},
    {"step", "(DOF, AMPLITUDE)"},
    {"sine", "(DOF, AMPLITUDE, FREQUENCY)"},
    {"sweep", "DOF", true},
    {"from_hz", "HZ"},
    {"to_hz", "HZ"},
    {"points", "N"},
    {"end_time", "S"},
    {"smooth", "N"},
    {"config", "FILE", true},
    {"target", "(T, POSES)"},
    {"degrees", "True"},
}};

constexpr Spelling::Syntax kCommandLineSyntax = {" ", "", ",", "", ""};
constexpr Spelling::Syntax kPythonSyntax = {"=", "(", ", ", ")", "\""};

}  // namespace

Spelling Spelling::command_line() { return Spelling(kCommandLineWords, kCommandLineSyntax); }

Spelling Spelling::python() { return Spelling(kPythonWords, kPythonSyntax); }

std::string Spelling::usage(Setting setting) const {
  const Word& spelled = word(setting);
  if (spelled.value.empty()) {
    return std::string(spelled.name);
  }
  return fmt::format("{}{}{}", spelled.name, syntax_->assign, spelled.value);
}

std::string Spelling::given(Setting setting, std::string_view value) const {
  const Word& spelled = word(setting);
  const std::string_view quote = spelled.text ? syntax_->quote : std::string_view();
  return fmt::format("{}{}{}{}{}", spelled.name, syntax_->assign, quote, value, quote);
}

std::string Spelling::pair(std::string_view first, std::string_view second) const {
  return fmt::format("{}{}{}{}{}", syntax_->pair_open, first, syntax_->pair_separator, second,
                     syntax_->pair_close);
}

}  // namespace tmbs::app
