// simulate in the tmbs Python module: the run of `tmbs simulate`, its reports as arrays keyed
// by the command's CSV column names.

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "tmbs/cli/dynamics_output.hpp"
#include "tmbs/sim/simulate.hpp"

namespace tmbs::python {

namespace {

Vector6d six_or(const py::object& object, const char* argument, const Vector6d& fallback) {
  if (object.is_none()) {
    return fallback;
  }
  const Rows6 rows(object, "simulate", argument);
  if (!rows.single()) {
    throw py::value_error(fmt::format("tmbs.simulate: {} must have shape (6,)", argument));
  }
  return rows.row(0);
}

py::dict simulate(const py::object& forces, double end_time, double interval,
                  const py::object& pose, const py::object& rates, bool gyroscopic,
                  const std::string& integrator, double step, double rtol, double atol,
                  double max_euy, const py::object& stroke, bool d_matrix,
                  const py::object& platform_object) {
  Platform platform = platform_or_default(platform_object);
  sim::SimulationOptions options;
  options.force_lb = six_or(forces, "forces", options.force_lb);
  options.initial.pose = Pose::from_vector(six_or(pose, "pose", options.initial.pose.to_vector()));
  Vector6d initial_rates;
  initial_rates << options.initial.w_BP_P, options.initial.v_BPo_B;
  initial_rates = six_or(rates, "rates", initial_rates);
  options.initial.w_BP_P = initial_rates.head<3>();
  options.initial.v_BPo_B = initial_rates.tail<3>();
  if (!stroke.is_none()) {
    const auto limits = stroke.cast<std::pair<double, double>>();
    if (!(limits.first > 0.0 && limits.first < limits.second)) {
      throw py::value_error(
          fmt::format("tmbs.simulate: stroke (MIN, MAX) needs 0 < MIN < MAX "
                      "(got {},{})",
                      limits.first, limits.second));
    }
    platform.geometry.stroke = StrokeLimits{limits.first, limits.second};
  }
  if (integrator == "dopri5") {
    options.integrator = sim::Integrator::kDormandPrince;
  } else if (integrator == "rk4") {
    options.integrator = sim::Integrator::kRungeKutta4;
  } else {
    throw py::value_error(
        fmt::format("tmbs.simulate: integrator must be dopri5 or rk4 (got \"{}\")", integrator));
  }
  options.end_time_s = end_time;
  options.communication_interval_s = interval;
  options.relative_tolerance = rtol;
  options.absolute_tolerance = atol;
  options.rk4_max_step_s = step;
  if (!std::isfinite(max_euy) || !(max_euy > 0.0) || !(max_euy < 90.0)) {
    throw py::value_error(fmt::format(
        "tmbs.simulate: max_euy must lie strictly between 0 and 90 deg (got {})", max_euy));
  }
  options.limits.max_abs_euler_y_rad = max_euy * std::numbers::pi / 180.0;
  options.model.gyroscopic = gyroscopic;
  options.with_decoupling = d_matrix;
  if (const std::string error = sim::validate(platform, options); !error.empty()) {
    throw py::value_error("tmbs.simulate: " + error);
  }

  const std::vector<io::Column> columns = cli::simulate_columns(options.with_decoupling);
  std::vector<std::vector<double>> numbers(columns.size());
  std::vector<std::vector<std::string>> texts(columns.size());
  std::vector<io::Cell> cells;
  sim::SimulationResult result;
  {
    py::gil_scoped_release release;
    result = sim::simulate(platform, options, [&](const sim::Sample& sample) {
      cli::simulate_cells(sample, options.with_decoupling, cells);
      for (std::size_t k = 0; k < columns.size() && k < cells.size(); ++k) {
        if (const auto* number = std::get_if<double>(&cells[k])) {
          numbers[k].push_back(*number);
        } else if (const auto* text = std::get_if<std::string_view>(&cells[k])) {
          texts[k].emplace_back(*text);
        } else if (const auto* integer = std::get_if<long long>(&cells[k])) {
          numbers[k].push_back(static_cast<double>(*integer));
        } else {
          numbers[k].push_back(std::get<bool>(cells[k]) ? 1.0 : 0.0);
        }
      }
    });
  }
  py::dict out;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (!texts[k].empty()) {
      out[py::str(columns[k].name)] = py::cast(texts[k]);
    } else {
      py::array_t<double> array(static_cast<py::ssize_t>(numbers[k].size()));
      std::copy(numbers[k].begin(), numbers[k].end(), array.mutable_data());
      out[py::str(columns[k].name)] = array;
    }
  }
  out["status"] =
      result.status == Status::kOk ? std::string("ok") : sim::describe_stop(result, options);
  out["stop_time"] = result.stop_time_s;
  return out;
}

}  // namespace

void bind_dynamics(py::module_& module) {
  module.def("simulate", &simulate, py::kw_only(), py::arg("forces") = py::none(),
             py::arg("end_time") = 5.0, py::arg("interval") = 0.05, py::arg("pose") = py::none(),
             py::arg("rates") = py::none(), py::arg("gyroscopic") = true,
             py::arg("integrator") = "dopri5", py::arg("step") = 1e-3, py::arg("rtol") = 1e-10,
             py::arg("atol") = 1e-10, py::arg("max_euy") = 89.9, py::arg("stroke") = py::none(),
             py::arg("d_matrix") = false, py::arg("platform") = py::none(), kSimulateDoc);
}

}  // namespace tmbs::python
