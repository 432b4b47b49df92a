// simulate in the tmbs Python module: the run of `tmbs simulate`, its reports as arrays keyed
// by the command's CSV column names.

#include <string>
#include <tuple>
#include <vector>

#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "tables.hpp"
#include "tmbs/app/dynamics_output.hpp"
#include "tmbs/app/simulate_options.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/sim/simulate.hpp"

namespace tmbs::python {

namespace {

py::dict simulate(const py::object& forces, double end_time, double interval,
                  const py::object& pose, const py::object& rates, bool gyroscopic,
                  const std::string& integrator, double step, double rtol, double atol,
                  double max_euy, const py::object& stroke, bool d_matrix,
                  const py::object& platform_object, bool degrees) {
  // The command's options, checked by the code the command checks them with.
  app::SimulateSettings arguments;
  arguments.spelling = app::Spelling::python();
  for (const auto& [value, setting, to] :
       {std::tuple{&forces, app::Setting::kForces, &arguments.forces},
        std::tuple{&pose, app::Setting::kPose, &arguments.pose},
        std::tuple{&rates, app::Setting::kRates, &arguments.rates}}) {
    if (!value->is_none()) {
      *to = six_numbers(*value, "simulate", setting);
    }
  }
  if (!stroke.is_none()) {
    arguments.stroke = number_pair(stroke, "simulate", app::Setting::kStroke);
  }
  arguments.integrator = integrator;
  arguments.end_time_s = end_time;
  arguments.interval_s = interval;
  arguments.rtol = rtol;
  arguments.atol = atol;
  arguments.step_s = step;
  arguments.max_euy_deg = max_euy;
  arguments.no_gyroscopic = !gyroscopic;
  arguments.with_d = d_matrix;
  arguments.degrees = degrees;  // pose's angles, rates' WX..WZ and the output in deg, deg/s
  Platform platform = platform_or_default(platform_object);
  sim::SimulationOptions options;
  if (auto valid = app::simulation_options(arguments, platform, options); !valid) {
    throw py::value_error("tmbs.simulate: " + valid.message());
  }

  std::vector<io::Column> columns = app::simulate_columns(options.with_decoupling);
  if (degrees) {
    io::show_in_degrees(columns);
  }
  TableCollector table(std::move(columns));
  sim::SimulationResult result;
  {
    py::gil_scoped_release release;
    std::vector<io::Cell> cells;
    result = sim::simulate(platform, options, [&](const sim::Sample& sample) {
      app::simulate_cells(sample, options.with_decoupling, cells);
      table.add(cells);
    });
  }
  py::dict out = table.to_dict();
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
             py::arg("d_matrix") = false, py::arg("platform") = py::none(),
             py::arg("degrees") = false, kSimulateDoc);
}

}  // namespace tmbs::python
