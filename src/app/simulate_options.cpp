// tmbs simulate's options from its arguments (the command line's or the Python module's).

#include "tmbs/app/simulate_options.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <span>

#include <fmt/format.h>

#include "tmbs/io/units.hpp"

namespace tmbs::app {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

}  // namespace

Result<void> simulation_options(const SimulateSettings& arguments, Platform& config,
                                sim::SimulationOptions& options) {
  const Spelling& spelling = arguments.spelling;
  if (arguments.forces) {
    if (!*arguments.forces) {
      return arguments.forces->error();
    }
    options.force_lb = **arguments.forces;
  }
  if (arguments.pose) {
    if (!*arguments.pose) {
      return arguments.pose->error();
    }
    Vector6d pose = **arguments.pose;
    io::pose_option_in_tmbs_units(std::span<double, 6>(pose.data(), 6), arguments.degrees,
                                  spelling.name(Setting::kPose), spelling.usage(Setting::kDegrees));
    options.initial.pose = Pose::from_vector(pose);
  }
  if (arguments.rates) {
    if (!*arguments.rates) {
      return arguments.rates->error();
    }
    Vector6d rates = **arguments.rates;
    constexpr std::array<std::string_view, 6> kRateNames = {"WX", "WY", "WZ", "VX", "VY", "VZ"};
    io::option_in_tmbs_units(std::span<double>(rates.data(), 6), kRateNames, arguments.degrees,
                             spelling.name(Setting::kRates), spelling.usage(Setting::kDegrees));
    options.initial.w_BP_P = rates.head<3>();
    options.initial.v_BPo_B = rates.tail<3>();
  }
  if (arguments.stroke) {
    if (!*arguments.stroke) {
      return arguments.stroke->error();
    }
    const std::array<double, 2>& limits = **arguments.stroke;
    if (!(limits[0] > 0.0 && limits[0] < limits[1])) {
      return Error{
          fmt::format("{} needs 0 < MIN < MAX (got {})", spelling.usage(Setting::kStroke),
                      spelling.pair(fmt::format("{}", limits[0]), fmt::format("{}", limits[1])))};
    }
    config.geometry.stroke = StrokeLimits{limits[0], limits[1]};
  }
  if (arguments.integrator == "dopri5") {
    options.integrator = sim::Integrator::kDormandPrince;
  } else if (arguments.integrator == "rk4") {
    options.integrator = sim::Integrator::kRungeKutta4;
  } else {
    return Error{fmt::format("{} must be dopri5 or rk4 (got \"{}\")",
                             spelling.name(Setting::kIntegrator), arguments.integrator)};
  }
  options.end_time_s = arguments.end_time_s;
  options.communication_interval_s = arguments.interval_s;
  options.relative_tolerance = arguments.rtol;
  options.absolute_tolerance = arguments.atol;
  options.rk4_max_step_s = arguments.step_s;
  if (!std::isfinite(arguments.max_euy_deg) || !(arguments.max_euy_deg > 0.0) ||
      !(arguments.max_euy_deg < 90.0)) {
    return Error{fmt::format("{} must lie strictly between 0 and 90 deg (got {})",
                             spelling.name(Setting::kMaxEuy), arguments.max_euy_deg)};
  }
  options.limits.max_abs_euler_y_rad = arguments.max_euy_deg * kRadPerDeg;
  options.model.gyroscopic = !arguments.no_gyroscopic;
  options.with_decoupling = arguments.with_d;
  return sim::validate(config, options);
}

}  // namespace tmbs::app
