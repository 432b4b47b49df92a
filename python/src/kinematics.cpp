// The kinematics of the tmbs Python module: lengths, forward kinematics, assemblies, wrench,
// rates, jacobian and hold, each the computation of the tmbs command of the same name.

#include <array>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/stl.h>
#include <Eigen/Eigenvalues>

#include "arrays.hpp"
#include "bindings.hpp"
#include "tmbs/assemblies.hpp"
#include "tmbs/batch.hpp"
#include "tmbs/dynamics.hpp"
#include "tmbs/fast_forward_kinematics.hpp"
#include "tmbs/forward_kinematics.hpp"
#include "tmbs/jacobian.hpp"
#include "tmbs/kinematics.hpp"
#include "tmbs/statics.hpp"
#include "tmbs/warm_start.hpp"

namespace tmbs::python {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void put_row(py::array_t<double>& array, py::ssize_t row,
             const Eigen::Ref<const Eigen::VectorXd>& v, py::ssize_t first_column = 0) {
  double* data = array.mutable_data();
  const py::ssize_t columns = array.ndim() == 1 ? array.shape(0) : array.shape(1);
  for (Eigen::Index j = 0; j < v.size(); ++j) {
    data[row * columns + first_column + j] = v(j);
  }
}

/// Poses to lengths through the batched core, a block at a time (no allocation per pose).
py::array_t<double> lengths(const py::object& poses_object, const py::object& platform_object) {
  const Rows6 poses(poses_object, "lengths", "poses");
  const Geometry& geometry = platform_or_default(platform_object).geometry;
  py::array_t<double> out = new_rows(poses.rows(), 6, poses.single());
  double* data = out.mutable_data();
  {
    py::gil_scoped_release release;
    constexpr py::ssize_t kChunk = 512;
    std::array<Pose, kChunk> pose_block;
    std::array<Vector6d, kChunk> length_block;
    for (py::ssize_t start = 0; start < poses.rows(); start += kChunk) {
      const py::ssize_t count = std::min(kChunk, poses.rows() - start);
      for (py::ssize_t k = 0; k < count; ++k) {
        pose_block[static_cast<std::size_t>(k)] = Pose::from_vector(poses.row(start + k));
      }
      const auto n = static_cast<std::size_t>(count);
      (void)actuator_lengths_batch(geometry, std::span<const Pose>(pose_block.data(), n),
                                   std::span<Vector6d>(length_block.data(), n));
      for (py::ssize_t k = 0; k < count; ++k) {
        const Vector6d& length = length_block[static_cast<std::size_t>(k)];
        for (int j = 0; j < 6; ++j) {
          data[(start + k) * 6 + j] = length(j);
        }
      }
    }
  }
  return out;
}

/// Lengths to poses by Newton-Raphson, as `tmbs pose` solves them.
py::dict forward(const py::object& lengths_object, const py::object& platform_object, bool warm,
                 double tolerance, int max_iterations, const py::object& iterations_object,
                 const std::string& solver_name) {
  const Rows6 lengths_in(lengths_object, "forward", "lengths");
  const Geometry& geometry = platform_or_default(platform_object).geometry;
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) {
    throw py::value_error(
        fmt::format("tmbs.forward: tolerance must be a positive number, got {}", tolerance));
  }
  if (max_iterations < 1 || max_iterations > 1000000) {
    throw py::value_error(
        fmt::format("tmbs.forward: max_iterations must lie in 1..1000000, got {}", max_iterations));
  }
  if (solver_name != "fast" && solver_name != "faithful") {
    throw py::value_error(fmt::format(
        "tmbs.forward: solver must be \"fast\" or \"faithful\", got \"{}\"", solver_name));
  }
  ForwardKinematicsOptions options;
  options.epsilon.setConstant(tolerance);
  options.max_iterations = max_iterations;
  if (!iterations_object.is_none()) {
    const int count = iterations_object.cast<int>();
    if (count < 0 || count > 1000000) {
      throw py::value_error(
          fmt::format("tmbs.forward: iterations must lie in 0..1000000, got {}", count));
    }
    options.mode = IterationMode::kFixedCount;
    options.iteration_count = count;
  }
  const LengthsSolver solver = solver_name == "faithful"
                                   ? LengthsSolver{&solve_forward_kinematics}
                                   : LengthsSolver{&solve_forward_kinematics_fast};
  const py::ssize_t n = lengths_in.rows();
  py::array_t<double> pose = new_rows(n, 6, lengths_in.single());
  py::array_t<long long> iterations(std::vector<py::ssize_t>{n});
  py::array_t<bool> converged(std::vector<py::ssize_t>{n});
  py::array_t<double> residual(std::vector<py::ssize_t>{n});
  std::vector<std::string> status(static_cast<std::size_t>(n));
  {
    py::gil_scoped_release release;
    double* pose_data = pose.mutable_data();
    long long* iteration_data = iterations.mutable_data();
    bool* converged_data = converged.mutable_data();
    double* residual_data = residual.mutable_data();
    std::optional<Vector6d> previous_w;
    for (py::ssize_t row = 0; row < n; ++row) {
      const Vector6d length = lengths_in.row(row);
      const ForwardKinematicsResult result =
          solve_pose_warm_start(solver, geometry, length, warm ? previous_w : std::nullopt,
                                original_initial_guess(length), options);
      const Vector6d pose_vector =
          result.status == Status::kOk ? result.pose.to_vector() : Vector6d::Constant(kNaN);
      for (int j = 0; j < 6; ++j) {
        pose_data[row * 6 + j] = pose_vector(j);
      }
      iteration_data[row] = result.iterations;
      residual_data[row] = result.residual.cwiseAbs().maxCoeff();
      converged_data[row] = result.status == Status::kOk &&
                            (result.last_step.array().abs() < options.epsilon.array()).all();
      std::string& row_status = status[static_cast<std::size_t>(row)];
      if (result.status == Status::kOk) {
        row_status = "ok";
        previous_w = result.w;
      } else if (result.status == Status::kBelowBase) {
        row_status = "no pose: the solution has the platform at or below the base plane";
        previous_w.reset();
      } else {
        row_status = fmt::format("no pose: {} after {} iterations", describe(result.status),
                                 result.iterations);
        previous_w.reset();
      }
    }
  }
  py::dict out;
  out["pose"] = pose;
  out["iterations"] = lengths_in.single() ? py::object(py::int_(iterations.at(0))) : iterations;
  out["converged"] = lengths_in.single() ? py::object(py::bool_(converged.at(0))) : converged;
  out["residual"] = lengths_in.single() ? py::object(py::float_(residual.at(0))) : residual;
  out["status"] = lengths_in.single() ? py::object(py::str(status[0])) : py::cast(status);
  return out;
}

py::dict mode_dict(const AssemblyMode& mode) {
  py::dict out;
  py::array_t<double> pose(6);
  put_row(pose, 0, mode.pose.to_vector());
  out["pose"] = pose;
  out["residual"] = mode.residual;
  out["cond_S"] = mode.cond_S;
  out["above_base"] = mode.above_base;
  out["certified"] = mode.certified;
  out["certified_radius"] = mode.certified_radius;
  out["nearest"] = mode.nearest;
  out["distance"] = mode.distance;
  return out;
}

/// Every real assembly mode, as `tmbs assemblies` lists them.
py::object assemblies(const py::object& lengths_object, const py::object& platform_object) {
  const Rows6 lengths_in(lengths_object, "assemblies", "lengths");
  const Geometry& geometry = platform_or_default(platform_object).geometry;
  std::vector<AssemblyModes> solved(static_cast<std::size_t>(lengths_in.rows()));
  {
    py::gil_scoped_release release;
    const AssemblySolver solver(geometry);
    for (py::ssize_t row = 0; row < lengths_in.rows(); ++row) {
      solved[static_cast<std::size_t>(row)] = solver.solve(lengths_in.row(row));
    }
  }
  py::list rows;
  for (const AssemblyModes& modes : solved) {
    py::list list;
    for (int k = 0; k < modes.count; ++k) {
      py::dict mode = mode_dict(modes.modes[static_cast<std::size_t>(k)]);
      mode["mode"] = k + 1;
      mode["status"] = std::string(describe(modes.status));
      list.append(mode);
    }
    rows.append(list);
  }
  return lengths_in.single() ? py::object(rows[0]) : py::object(rows);
}

}  // namespace

void bind_kinematics(py::module_& module) {
  module.def("lengths", &lengths, py::arg("poses"), py::arg("platform") = py::none(), kLengthsDoc);
  module.def("forward", &forward, py::arg("lengths"), py::arg("platform") = py::none(),
             py::arg("warm") = true, py::arg("tolerance") = 1e-12, py::arg("max_iterations") = 100,
             py::arg("iterations") = py::none(), py::arg("solver") = "fast", kForwardDoc);
  module.def("assemblies", &assemblies, py::arg("lengths"), py::arg("platform") = py::none(),
             kAssembliesDoc);
}

}  // namespace tmbs::python
