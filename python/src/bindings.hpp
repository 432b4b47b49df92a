// The parts of tmbs._core, the compiled core of the tmbs package, and their docstrings: each
// function points to the package's, which checks the arguments, documents them and shapes the
// result (python/tmbs).
#pragma once

#include <stdexcept>

#include <pybind11/pybind11.h>

namespace tmbs::python {

namespace py = pybind11;

/// A configuration file that could not be read (raised to Python as tmbs.ConfigError).
class ConfigFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void bind_platform(py::module_& module);
void bind_kinematics(py::module_& module);
void bind_statics(py::module_& module);
void bind_dynamics(py::module_& module);
void bind_motion(py::module_& module);
void bind_servo(py::module_& module);
void bind_hydraulics(py::module_& module);

inline constexpr const char* kLengthsDoc =
    "The core of tmbs.lengths (python/tmbs), the numbers of `tmbs lengths` keyed by its CSV "
    "columns. Call tmbs.lengths: it checks the arguments and documents them.";

inline constexpr const char* kForwardDoc =
    "The core of tmbs.forward (python/tmbs), the numbers of `tmbs pose` keyed by its CSV "
    "columns. Call tmbs.forward: it checks the arguments and documents them.";

inline constexpr const char* kAssembliesDoc =
    "The core of tmbs.assemblies (python/tmbs), the numbers of `tmbs assemblies` keyed by its CSV "
    "columns. Call tmbs.assemblies: it checks the arguments and documents them.";

inline constexpr const char* kWrenchDoc =
    "The core of tmbs.wrench (python/tmbs), the numbers of `tmbs wrench` keyed by its CSV "
    "columns. Call tmbs.wrench: it checks the arguments and documents them.";

inline constexpr const char* kRatesDoc =
    "The core of tmbs.rates (python/tmbs), the numbers of `tmbs rates` keyed by its CSV "
    "columns. Call tmbs.rates: it checks the arguments and documents them.";

inline constexpr const char* kJacobianDoc =
    "The core of tmbs.jacobian (python/tmbs), the numbers of `tmbs jacobian` keyed by its CSV "
    "columns. Call tmbs.jacobian: it checks the arguments and documents them.";

inline constexpr const char* kHoldDoc =
    "The core of tmbs.hold (python/tmbs), the numbers of `tmbs hold` keyed by its CSV "
    "columns. Call tmbs.hold: it checks the arguments and documents them.";

inline constexpr const char* kSimulateDoc =
    "The core of tmbs.simulate (python/tmbs), the numbers of `tmbs simulate` keyed by its CSV "
    "columns. Call tmbs.simulate: it checks the arguments and documents them.";

inline constexpr const char* kTrajectoryDoc =
    "The core of tmbs.trajectory (python/tmbs), the numbers of `tmbs trajectory` keyed by its CSV "
    "columns. Call tmbs.trajectory: it checks the arguments and documents them.";

inline constexpr const char* kWorkspaceDoc =
    "The core of tmbs.workspace (python/tmbs), the numbers of `tmbs workspace` keyed by its CSV "
    "columns. Call tmbs.workspace: it checks the arguments and documents them.";

inline constexpr const char* kServoDoc =
    "The core of tmbs.servo (python/tmbs), the numbers of `tmbs servo` keyed by its CSV "
    "columns. Call tmbs.servo: it checks the arguments and documents them.";

inline constexpr const char* kReplayDoc =
    "The core of tmbs.replay (python/tmbs), the iterations of `tmbs replay` keyed by its CSV "
    "columns, the drive and the response. Call tmbs.replay: it checks the arguments and "
    "documents them.";

inline constexpr const char* kHydraulicsDoc =
    "The core of tmbs.hydraulics (python/tmbs), the numbers of `tmbs hydraulics` keyed by its "
    "CSV columns. Call tmbs.hydraulics: it checks the arguments and documents them.";

inline constexpr const char* kSineLimitsDoc =
    "The core of tmbs.sine_limits (python/tmbs), the numbers of `tmbs hydraulics --at` keyed by "
    "its CSV columns. Call tmbs.sine_limits: it checks the arguments and documents them.";

inline constexpr const char* kEnvelopeDoc =
    "The core of tmbs.envelope (python/tmbs), the numbers of `tmbs hydraulics --envelope` keyed "
    "by its CSV columns. Call tmbs.envelope: it checks the arguments and documents them.";

inline constexpr const char* kWorkspaceModesDoc =
    "The core of tmbs.hydraulics(workspace=True) (python/tmbs), the numbers of `tmbs hydraulics "
    "--workspace` keyed by its CSV columns. Call tmbs.hydraulics: it checks the arguments and "
    "documents them.";

inline constexpr const char* kSizeDoc =
    "The core of tmbs.size (python/tmbs), the numbers of `tmbs hydraulics --size` keyed by its "
    "CSV columns. Call tmbs.size: it checks the arguments and documents them.";

}  // namespace tmbs::python
