// tmbs servo's option texts read into the application's settings.

#include "tmbs/cli/servo_arguments.hpp"

#include <cstddef>
#include <tuple>

#include "tmbs/io/numbers.hpp"

namespace tmbs::cli {

app::ServoSettings servo_settings(const ServoArguments& arguments) {
  app::ServoSettings settings = arguments.settings;
  if (!arguments.force.empty()) {
    settings.force = io::parse_pair(arguments.force, "--force");
  }
  for (const auto& [text, setting, count, to] :
       {std::tuple{&arguments.step, app::Setting::kStep, std::size_t{1}, &settings.step},
        std::tuple{&arguments.sine, app::Setting::kSine, std::size_t{2}, &settings.sine},
        std::tuple{&arguments.sweep, app::Setting::kSweep, std::size_t{0}, &settings.sweep}}) {
    if (!text->empty()) {
      *to = app::read_dof_values(*text, settings.spelling.name(setting), count);
    }
  }
  return settings;
}

}  // namespace tmbs::cli
