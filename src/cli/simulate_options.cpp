// tmbs simulate's options from its arguments (the command line's or the Python module's).

#include "tmbs/cli/simulate_options.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <span>

#include <fmt/format.h>

#include "tmbs/io/numbers.hpp"
#include "tmbs/io/units.hpp"

namespace tmbs::cli {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

}  // namespace

Result<void> simulation_options(const SimulateArguments& arguments, Platform& config,
                                sim::SimulationOptions& options) {
  if (!arguments.forces.empty()) {
    if (auto parsed = io::parse_values(arguments.forces, "--forces",
                                       std::span<double>(options.force_lb.data(), 6));
        !parsed) {
      return parsed.error();
    }
  }
  if (!arguments.pose.empty()) {
    Vector6d pose;
    if (auto parsed = io::parse_values(arguments.pose, "--pose", std::span<double>(pose.data(), 6));
        !parsed) {
      return parsed.error();
    }
    io::pose_option_in_tmbs_units(std::span<double, 6>(pose.data(), 6), arguments.degrees,
                                  "--pose");
    options.initial.pose = Pose::from_vector(pose);
  }
  if (!arguments.rates.empty()) {
    Vector6d rates;
    if (auto parsed =
            io::parse_values(arguments.rates, "--rates", std::span<double>(rates.data(), 6));
        !parsed) {
      return parsed.error();
    }
    constexpr std::array<std::string_view, 6> kRateNames = {"WX", "WY", "WZ", "VX", "VY", "VZ"};
    io::option_in_tmbs_units(std::span<double>(rates.data(), 6), kRateNames, arguments.degrees,
                             "--rates");
    options.initial.w_BP_P = rates.head<3>();
    options.initial.v_BPo_B = rates.tail<3>();
  }
  if (!arguments.stroke.empty()) {
    double limits[2];
    if (auto parsed = io::parse_values(arguments.stroke, "--stroke", std::span<double>(limits, 2));
        !parsed) {
      return parsed.error();
    }
    if (!(limits[0] > 0.0 && limits[0] < limits[1])) {
      return Error{
          fmt::format("--stroke MIN,MAX needs 0 < MIN < MAX (got {},{})", limits[0], limits[1])};
    }
    config.geometry.stroke = StrokeLimits{limits[0], limits[1]};
  }
  if (arguments.integrator == "dopri5") {
    options.integrator = sim::Integrator::kDormandPrince;
  } else if (arguments.integrator == "rk4") {
    options.integrator = sim::Integrator::kRungeKutta4;
  } else {
    return Error{
        fmt::format("--integrator must be dopri5 or rk4 (got \"{}\")", arguments.integrator)};
  }
  options.end_time_s = arguments.end_time_s;
  options.communication_interval_s = arguments.interval_s;
  options.relative_tolerance = arguments.rtol;
  options.absolute_tolerance = arguments.atol;
  options.rk4_max_step_s = arguments.step_s;
  if (!std::isfinite(arguments.max_euy_deg) || !(arguments.max_euy_deg > 0.0) ||
      !(arguments.max_euy_deg < 90.0)) {
    return Error{fmt::format("--max-euy must lie strictly between 0 and 90 deg (got {})",
                             arguments.max_euy_deg)};
  }
  options.limits.max_abs_euler_y_rad = arguments.max_euy_deg * kRadPerDeg;
  options.model.gyroscopic = !arguments.no_gyroscopic;
  options.with_decoupling = arguments.with_d;
  if (auto error = sim::validate(config, options); !error.empty()) {
    return Error{error};
  }
  return success();
}

}  // namespace tmbs::cli
