// tmbs._core, the compiled core of the tmbs Python package: the core's kinematics and dynamics
// on NumPy arrays, each function the computation of the tmbs command of the same name. The
// package (python/tmbs) checks the arguments, documents them and shapes the results.

#include <string>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "tmbs/app/length_limits.hpp"
#include "tmbs/app/pose_rows.hpp"
#include "tmbs/config/config.hpp"

namespace tmbs::python {

void bind_platform(py::module_& module) {
  static py::exception<std::runtime_error> config_error(module, "ConfigError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) {
        std::rethrow_exception(error);
      }
    } catch (const ConfigFileError& e) {
      config_error(e.what());
    }
  });
  py::class_<Platform>(module, "Platform",
                       "A six-actuator platform: joint geometry (CONFIG) and mass properties "
                       "(PARAMETERS). Inches, seconds, pounds force.")
      .def_static("default", &default_platform, "The report's TMBS (the embedded default).")
      .def_static(
          "from_toml",
          [](const std::string& path) {
            Result<Platform> loaded = config::load_config_file(path);
            if (!loaded) {
              throw ConfigFileError(loaded.message());
            }
            return std::move(loaded).value();
          },
          py::arg("path"),
          "A platform from a TOML configuration file (README \"Configuration file\"); "
          "tmbs.ConfigError names the file, line and key of what is wrong.")
      .def_property_readonly(
          "base_joints",
          [](const Platform& p) {
            return Eigen::Matrix<double, 6, 3>(p.geometry.p_BoBi_B.transpose());
          },
          "(6, 3) base joints Bb_i in the base frame [in] (BASBAS)")
      .def_property_readonly(
          "platform_joints",
          [](const Platform& p) {
            return Eigen::Matrix<double, 6, 3>(p.geometry.p_PoPi_P.transpose());
          },
          "(6, 3) platform joints Pp_i in the platform frame [in] (PLAPLA)")
      .def_property_readonly(
          "hgt", [](const Platform& p) { return p.geometry.hgt; },
          "neutral base-to-platform origin distance [in]")
      .def_property_readonly(
          "dneutral", [](const Platform& p) { return p.geometry.dneutral; },
          "actuator length at neutral, for the leg commands [in]")
      .def_property_readonly(
          "stroke",
          [](const Platform& p) -> py::object {
            if (!p.geometry.stroke) {
              return py::none();
            }
            return py::make_tuple(p.geometry.stroke->min_length, p.geometry.stroke->max_length);
          },
          "(min_length, max_length) [in], or None")
      .def_property_readonly(
          "inertia", [](const Platform& p) { return Eigen::Vector3d(p.mass.inertia_P); },
          "Ix, Iy, Iz about the cg [in lb s^2]")
      .def_property_readonly(
          "mass_menu", [](const Platform& p) { return p.mass.mass_menu; },
          "RMASS of the menu program (D matrix) [lb s^2/in]")
      .def_property_readonly(
          "mass_dynamics", [](const Platform& p) { return p.mass.mass_dynamics; },
          "RMASS of the dynamics [lb s^2/in]")
      .def_property_readonly(
          "gravity", [](const Platform& p) { return p.mass.gravity; },
          "gravitational acceleration [in/s^2]")
      .def("__repr__", [](const Platform& p) {
        return "<tmbs.Platform hgt=" + std::to_string(p.geometry.hgt) +
               " in, mass_dynamics=" + std::to_string(p.mass.mass_dynamics) + " lb s^2/in>";
      });
}

}  // namespace tmbs::python

PYBIND11_MODULE(_core, module) {
  module.doc() =
      "The compiled core of the tmbs package: the functions of the tmbs commands on NumPy "
      "arrays, their results as dicts keyed by the commands' CSV columns. Use the package "
      "(import tmbs): it checks the arguments and gives the results as typed objects.";
  module.attr("__version__") = TMBS_VERSION;
  module.attr("LENGTHS_NOT_FINITE") = std::string(tmbs::app::kLengthsNotFinite);
  module.attr("MAX_ROW_THREADS") = tmbs::app::PoseRowSolver::kMaxRowThreads;
  tmbs::python::bind_platform(module);
  tmbs::python::bind_kinematics(module);
  tmbs::python::bind_statics(module);
  tmbs::python::bind_dynamics(module);
  tmbs::python::bind_motion(module);
  tmbs::python::bind_servo(module);
  tmbs::python::bind_hydraulics(module);
}
