// Wrench, rates, jacobian and hold in the tmbs Python module, as the commands of those names
// compute them.

#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/stl.h>
#include <Eigen/Eigenvalues>

#include "arrays.hpp"
#include "bindings.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/kinematics/statics.hpp"
#include "tmbs/motion/dynamics.hpp"

namespace tmbs::python {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The rows of a call on poses and a second argument: one row of the second for every pose,
/// or one row per pose (none when there are no poses, never a row read past the arrays).
py::ssize_t paired_rows(const Rows6& first, const Rows6& second, const char* function,
                        const char* argument) {
  if (second.rows() != 1 && second.rows() != first.rows()) {
    throw py::value_error(
        fmt::format("tmbs.{}: {} has {} rows for {} poses (give one row, or "
                    "one per pose)",
                    function, argument, second.rows(), first.rows()));
  }
  return first.rows() == 0 ? 0 : std::max(first.rows(), second.rows());
}

py::object status_object(const std::vector<std::string>& status, bool single) {
  return single ? py::object(py::str(status[0])) : py::cast(status);
}

py::dict wrench(const py::object& poses_object, const py::object& forces_object,
                const py::object& platform_object, bool weight, bool degrees) {
  const Rows6 poses(angles_from_degrees(poses_object, degrees, kPoseColumns, "wrench", "poses"),
                    "wrench", "poses");
  const Rows6 forces(forces_object, "wrench", "forces");
  const py::ssize_t n = paired_rows(poses, forces, "wrench", "forces");
  const Platform& platform = platform_or_default(platform_object);
  const bool single = poses.single() && forces.single();
  py::array_t<double> force = new_rows(n, 3, single);
  py::array_t<double> torque = new_rows(n, 3, single);
  py::array_t<double> acceleration = new_rows(n, 3, single);
  std::vector<std::string> status(static_cast<std::size_t>(n));
  {
    py::gil_scoped_release release;
    for (py::ssize_t row = 0; row < n; ++row) {
      const Vector6d pose = poses.row(poses.rows() == 1 ? 0 : row);
      const Vector6d q = forces.row(forces.rows() == 1 ? 0 : row);
      const ActuatorState state = actuator_state(platform.geometry, Pose::from_vector(pose));
      const PlatformWrench w = platform_wrench(platform.geometry, state, q);
      const Eigen::Vector3d force_B =
          weight ? net_force_with_weight_B(w, platform.mass.mass_dynamics, platform.mass.gravity)
                 : w.net_force_B;
      const Eigen::Vector3d angular_P = angular_acceleration_P(w, platform.mass);
      for (int j = 0; j < 3; ++j) {
        force.mutable_data()[row * 3 + j] = force_B(j);
        torque.mutable_data()[row * 3 + j] = w.net_torque_P(j);
        acceleration.mutable_data()[row * 3 + j] = angular_P(j);
      }
      status[static_cast<std::size_t>(row)] =
          force_B.allFinite() && w.net_torque_P.allFinite() && state.length.allFinite()
              ? "ok"
              : "the force or torque is not a finite number";
    }
  }
  angles_to_degrees(acceleration, degrees, {});  // [deg/s^2]
  py::dict out;
  out["force"] = force;
  out["torque"] = torque;
  out["angular_acceleration"] = acceleration;
  out["status"] = status_object(status, single);
  return out;
}

py::dict rates(const py::object& poses_object, const py::object& rates_object,
               const py::object& platform_object, bool degrees) {
  const Rows6 poses(angles_from_degrees(poses_object, degrees, kPoseColumns, "rates", "poses"),
                    "rates", "poses");
  const Rows6 rates_in(angles_from_degrees(rates_object, degrees, kRateColumns, "rates", "rates"),
                       "rates", "rates");
  const py::ssize_t n = paired_rows(poses, rates_in, "rates", "rates");
  const Geometry& geometry = platform_or_default(platform_object).geometry;
  const bool single = poses.single() && rates_in.single();
  py::array_t<double> swivel = single ? py::array_t<double>({py::ssize_t{6}, py::ssize_t{3}})
                                      : py::array_t<double>({n, py::ssize_t{6}, py::ssize_t{3}});
  py::array_t<double> length_rate = new_rows(n, 6, single);
  std::vector<std::string> status(static_cast<std::size_t>(n));
  {
    py::gil_scoped_release release;
    for (py::ssize_t row = 0; row < n; ++row) {
      const Vector6d pose = poses.row(poses.rows() == 1 ? 0 : row);
      const Vector6d rate = rates_in.row(rates_in.rows() == 1 ? 0 : row);
      const ActuatorState state = actuator_state(geometry, Pose::from_vector(pose));
      const ActuatorRates r = actuator_rates(geometry, state, rate.head<3>(), rate.tail<3>());
      for (int i = 0; i < 6; ++i) {
        for (int axis = 0; axis < 3; ++axis) {
          swivel.mutable_data()[row * 18 + i * 3 + axis] = r.v_BPi_B(axis, i);
        }
        length_rate.mutable_data()[row * 6 + i] = r.length_rate(i);
      }
      status[static_cast<std::size_t>(row)] = r.length_rate.allFinite() && state.length.allFinite()
                                                  ? "ok"
                                                  : "the actuator rates are not finite numbers";
    }
  }
  py::dict out;
  out["swivel_velocity"] = swivel;
  out["length_rate"] = length_rate;
  out["status"] = status_object(status, single);
  return out;
}

py::dict jacobian(const py::object& poses_object, const py::object& platform_object, bool degrees) {
  const Rows6 poses(angles_from_degrees(poses_object, degrees, kPoseColumns, "jacobian", "pose"),
                    "jacobian", "pose");
  const Platform& platform = platform_or_default(platform_object);
  const py::ssize_t n = poses.rows();
  const auto matrices_array = [&] {
    return poses.single() ? py::array_t<double>({py::ssize_t{6}, py::ssize_t{6}})
                          : py::array_t<double>({n, py::ssize_t{6}, py::ssize_t{6}});
  };
  py::array_t<double> S = matrices_array();
  py::array_t<double> S_inv = matrices_array();
  py::array_t<double> D = matrices_array();
  py::array_t<double> eigenvalues = new_rows(n, 6, poses.single());
  py::array_t<double> cond(std::vector<py::ssize_t>{n});
  std::vector<std::string> status(static_cast<std::size_t>(n));
  {
    py::gil_scoped_release release;
    for (py::ssize_t row = 0; row < n; ++row) {
      const ActuatorState state =
          actuator_state(platform.geometry, Pose::from_vector(poses.row(row)));
      const RateMatrices m = rate_matrices(platform.geometry, state, platform.mass.inertia_P,
                                           platform.mass.mass_dynamics);
      const double cond_S = condition_number(m.S);
      const bool regular = m.status == Status::kOk;
      Vector6d values = Vector6d::Constant(kNaN);
      if (regular) {
        const Eigen::SelfAdjointEigenSolver<Matrix6d> solver(m.D, Eigen::EigenvaluesOnly);
        values = solver.eigenvalues();
      }
      for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j) {
          const py::ssize_t k = row * 36 + i * 6 + j;
          S.mutable_data()[k] = m.S(i, j);
          S_inv.mutable_data()[k] = regular ? m.S_inv(i, j) : kNaN;
          D.mutable_data()[k] = regular ? m.D(i, j) : kNaN;
        }
        eigenvalues.mutable_data()[row * 6 + i] = values(i);
      }
      cond.mutable_data()[row] = cond_S;
      std::string& row_status = status[static_cast<std::size_t>(row)];
      if (regular) {
        row_status = "ok";
      } else if (state.length.allFinite()) {
        row_status = fmt::format("S is singular (condition number {:.3g}): no S^-1 or D", cond_S);
      } else {
        row_status = "the lengths are not finite numbers: no S, S^-1 or D";
      }
    }
  }
  py::dict out;
  out["S"] = S;
  out["S_inv"] = S_inv;
  out["D"] = D;
  out["cond_S"] = poses.single() ? py::object(py::float_(cond.at(0))) : py::object(cond);
  out["D_eigenvalues"] = eigenvalues;
  out["D_mass"] = platform.mass.mass_dynamics;  // the mass of D [lb s^2/in]
  out["status"] = status_object(status, poses.single());
  return out;
}

py::dict hold(const py::object& pose_object, const py::object& platform_object, bool degrees) {
  Vector6d pose_vector = Vector6d::Zero();
  if (!pose_object.is_none()) {
    const Rows6 pose(angles_from_degrees(pose_object, degrees, kPoseColumns, "hold", "pose"),
                     "hold", "pose");
    if (!pose.single()) {
      throw py::value_error("tmbs.hold: pose must have shape (6,)");
    }
    pose_vector = pose.row(0);
  }
  const Platform& platform = platform_or_default(platform_object);
  HoldForces held;
  {
    py::gil_scoped_release release;
    held = hold_forces(platform.geometry, platform.mass, Pose::from_vector(pose_vector));
  }
  py::array_t<double> q(6);
  py::array_t<double> length(6);
  py::array_t<double> dl(6);
  for (py::ssize_t i = 0; i < 6; ++i) {
    q.mutable_data()[i] = held.force_lb(i);
    length.mutable_data()[i] = held.actuators.length(i);
    dl.mutable_data()[i] = held.actuators.length(i) - platform.geometry.dneutral;
  }
  py::dict out;
  out["Q"] = q;
  out["L"] = length;
  out["DL"] = dl;
  const double height_in = platform.geometry.hgt + pose_vector(5);
  out["status"] =
      !(height_in > 0.0)
          ? fmt::format(
                "the pose puts the platform origin at or below the base plane (HGT + Z = {} in)",
                height_in)
      : held.status == Status::kOk
          ? std::string("ok")
          : fmt::format("the actuators cannot hold the platform at this pose: {}",
                        describe(held.status));
  return out;
}

}  // namespace

void bind_statics(py::module_& module) {
  module.def("wrench", &wrench, py::arg("poses"), py::arg("forces"),
             py::arg("platform") = py::none(), py::arg("weight") = false, py::kw_only(),
             py::arg("degrees") = false, kWrenchDoc);
  module.def("rates", &rates, py::arg("poses"), py::arg("rates"), py::arg("platform") = py::none(),
             py::kw_only(), py::arg("degrees") = false, kRatesDoc);
  module.def("jacobian", &jacobian, py::arg("pose"), py::arg("platform") = py::none(),
             py::kw_only(), py::arg("degrees") = false, kJacobianDoc);
  module.def("hold", &hold, py::arg("pose") = py::none(), py::arg("platform") = py::none(),
             py::kw_only(), py::arg("degrees") = false, kHoldDoc);
}

}  // namespace tmbs::python
