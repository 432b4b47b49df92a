// tmbs servo's option texts read into the application's settings.

#include "tmbs/cli/servo_arguments.hpp"

#include <cstddef>
#include <tuple>

#include "tmbs/io/numbers.hpp"

namespace tmbs::cli {

std::vector<CLI::Option*> add_loop_options(CLI::App* command, app::ServoSettings& settings,
                                           std::string_view feedforward_help) {
  return {
      command
          ->add_option("--control", settings.control,
                       "decoupled (D of the current pose) or decentralized")
          ->capture_default_str(),
      command->add_option("--feedforward", settings.feedforward, std::string(feedforward_help)),
      command->add_flag("--integral", settings.integral, "Add an integral term Ki = 0.1 wn^3"),
      command->add_option("--frequency", settings.frequency_hz, "Loop frequency wn / 2 pi [Hz]")
          ->capture_default_str(),
      command->add_option("--damping", settings.damping, "Damping ratio zeta")
          ->capture_default_str(),
      command
          ->add_option("--actuator", settings.actuator,
                       "ideal, lag or hydraulic (needs the [actuator] table of --config)")
          ->capture_default_str(),
      command
          ->add_option("--actuator-bandwidth", settings.actuator_bandwidth_hz,
                       "lag: corner frequency [Hz]")
          ->capture_default_str(),
      command->add_option("--pressure-feedback", settings.pressure_feedback,
                          "hydraulic: the spool's load-pressure feedback [1/psi] (default the "
                          "[actuator] table's pressure_feedback, else 0)"),
      command->add_option("--velocity-feedforward", settings.velocity_feedforward,
                          "hydraulic: the share of the piston's flow fed forward to the spool "
                          "(default the [actuator] table's velocity_feedforward, else 0; 1: the "
                          "leg is no longer a damper)"),
  };
}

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
