// The kinematics of the tmbs Python module: lengths, forward kinematics, assemblies, wrench,
// rates, jacobian and hold, each the computation of the tmbs command of the same name.

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/stl.h>
#include <Eigen/Eigenvalues>

#include "arrays.hpp"
#include "bindings.hpp"
#include "tables.hpp"
#include "tmbs/app/length_limits.hpp"
#include "tmbs/app/pose_rows.hpp"
#include "tmbs/assembly/assemblies.hpp"
#include "tmbs/certify/pose_solve.hpp"
#include "tmbs/fast/batch.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/kinematics/statics.hpp"
#include "tmbs/motion/dynamics.hpp"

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

/// A row's entry of a result: the array for (N, 6) input, its one element for (6,).
template <typename T>
py::object entry(bool single, const py::array_t<T>& array) {
  return single ? py::cast(array.at(0)) : py::object(array);
}

/// Poses to lengths through the batched core, read in place and written into the result (no
/// copy, no allocation but the result's); where a length limit applies (stroke, or the
/// platform's), each row checked against it as `tmbs lengths` checks it.
py::object lengths(const py::object& poses_given, const py::object& platform_object, bool degrees,
                   const py::object& stroke) {
  const py::object poses_object =
      angles_from_degrees(poses_given, degrees, kPoseColumns, "lengths", "poses");
  const Rows6 poses(poses_object, "lengths", "poses");
  const Platform& platform = platform_or_default(platform_object);
  std::optional<app::GivenPair> given;
  if (!stroke.is_none()) {
    given = given_pair(stroke, "lengths", app::Setting::kStroke);
  }
  const Result<ActuatorLimits> limits =
      app::length_limits(platform.limits, given, app::Spelling::python());
  if (!limits) {
    throw py::value_error("tmbs.lengths: " + limits.message());
  }
  py::array_t<double> out = new_rows(poses.rows(), 6, poses.single());
  const std::span<double> lengths_out(out.mutable_data(), static_cast<std::size_t>(out.size()));
  Status status = Status::kOk;
  {
    py::gil_scoped_release release;
    status = actuator_lengths_batch(platform.geometry, poses.view(), lengths_out);
  }
  if (status != Status::kOk) {  // the sizes agree by construction
    throw std::logic_error("tmbs.lengths: the result does not match the poses");
  }
  if (!app::has_length_limit(*limits)) {
    return out;
  }
  const py::ssize_t n = poses.rows();
  py::array_t<bool> within(std::vector<py::ssize_t>{n});
  py::list status_list(n);
  for (py::ssize_t k = 0; k < n; ++k) {
    const Vector6d length = Eigen::Map<const Vector6d>(out.data() + k * 6);
    const std::string problem = app::stroke_problem(*limits, length);
    within.mutable_data()[k] = problem.empty();
    // As the command's status: non-finite lengths first, then the stroke.
    status_list[static_cast<std::size_t>(k)] = !length.allFinite()
                                                   ? py::str(std::string(app::kLengthsNotFinite))
                                               : problem.empty() ? py::str("ok")
                                                                 : py::str(problem);
  }
  py::dict result;
  result["lengths"] = out;
  result["within_stroke"] = entry(poses.single(), within);
  result["status"] = poses.single() ? py::object(status_list[0]) : py::object(status_list);
  return result;
}

/// One number or six: the tolerance of every unknown, or of each (EUx, EUy, EUz, X, Y, VERT)
/// (app::forward_solve checks the numbers).
Vector6d tolerance_of(const py::object& tolerance) {
  const auto values = py::array_t<double, py::array::forcecast>::ensure(tolerance);
  if (!values) {
    PyErr_Clear();
    throw py::type_error("tmbs.forward: tolerance must be a number or six numbers");
  }
  Vector6d epsilon;
  if (values.ndim() == 0) {
    epsilon.setConstant(*values.data());
  } else if (values.ndim() == 1 && values.shape(0) == 6) {
    for (int j = 0; j < 6; ++j) {
      epsilon(j) = values.at(j);
    }
  } else {
    throw py::value_error(fmt::format(
        "tmbs.forward: tolerance must be one number or six (EUx, EUy, EUz, X, Y, VERT), got {} "
        "numbers",
        values.size()));
  }
  return epsilon;
}

/// The options and the solver of forward's arguments, checked as the command checks them
/// (app::forward_solve).
app::ForwardSolve forward_solve_of(const py::object& tolerance, int max_iterations,
                                   const py::object& iterations_object,
                                   const std::string& solver_name) {
  app::ForwardSettings settings;
  settings.tolerance = tolerance_of(tolerance);
  settings.tolerance_given = py::str(tolerance);
  settings.max_iterations = max_iterations;
  settings.solver = solver_name;
  if (!iterations_object.is_none()) {
    settings.iterations = iterations_object.cast<int>();
  }
  const Result<app::ForwardSolve> solve = app::forward_solve(settings);
  if (!solve) {
    throw py::value_error("tmbs.forward: " + solve.message());
  }
  return *solve;
}

/// The unknowns of forward's initial_guess (one finite pose), or none when it is None.
std::optional<Vector6d> initial_unknowns(const Geometry& geometry, const py::object& initial_guess,
                                         bool degrees) {
  std::optional<Vector6d> initial_w;
  if (!initial_guess.is_none()) {
    const Rows6 guess(
        angles_from_degrees(initial_guess, degrees, kPoseColumns, "forward", "initial_guess"),
        "forward", "initial_guess");
    if (!guess.single()) {
      throw py::value_error("tmbs.forward: initial_guess must be one pose, shape (6,)");
    }
    if (!guess.row(0).allFinite()) {
      throw py::value_error("tmbs.forward: initial_guess must be finite");
    }
    initial_w = unknowns_from_pose(geometry, Pose::from_vector(guess.row(0)));
  }
  return initial_w;
}

/// The columns of forward's result, an entry a row; the certificate's only when asked for (no
/// memory to fault in otherwise).
struct ForwardColumns {
  ForwardColumns(py::ssize_t n, bool single, bool certify)
      : pose(new_rows(n, 6, single)),
        iterations(std::vector<py::ssize_t>{n}),
        converged(std::vector<py::ssize_t>{n}),
        residual(std::vector<py::ssize_t>{n}),
        certified(std::vector<py::ssize_t>{certify ? n : 0}),
        unique_within(std::vector<py::ssize_t>{certify ? n : 0}),
        error_bound(std::vector<py::ssize_t>{certify ? n : 0}),
        start(static_cast<std::size_t>(n)),
        branch(static_cast<std::size_t>(n)) {}

  py::array_t<double> pose;
  py::array_t<long long> iterations;
  py::array_t<bool> converged;
  py::array_t<double> residual;
  py::array_t<bool> certified;
  py::array_t<double> unique_within;
  py::array_t<double> error_bound;
  std::vector<std::uint8_t> start;                            // SolveStart
  std::vector<std::uint8_t> branch;                           // Branch
  std::vector<std::pair<py::ssize_t, std::string>> failures;  // the failed rows and why
};

/// Every row of lengths_in solved into `c` (app::PoseRowSolver), without the GIL: a block of
/// rows at a time through solve_rows on `threads` threads (the same answers, bit for bit, as
/// row by row).
void solve_forward_rows(const Rows6& lengths_in, const Geometry& geometry,
                        const app::ForwardSolve& solve, bool warm,
                        const std::optional<Vector6d>& initial_w, bool certify, int threads,
                        ForwardColumns& c) {
  const py::ssize_t n = lengths_in.rows();
  py::gil_scoped_release release;
  double* pose_data = c.pose.mutable_data();
  long long* iteration_data = c.iterations.mutable_data();
  bool* converged_data = c.converged.mutable_data();
  double* residual_data = c.residual.mutable_data();
  bool* certified_data = c.certified.mutable_data();
  double* unique_data = c.unique_within.mutable_data();
  double* error_data = c.error_bound.mutable_data();
  app::PoseRowSolver rows(geometry, solve.options, solve.solver, warm, initial_w, certify);
  constexpr py::ssize_t kBlock = 1024;
  std::vector<Vector6d> block_lengths;
  std::vector<app::PoseRowAnswer> answers;
  for (py::ssize_t first = 0; first < n; first += kBlock) {
    const py::ssize_t count = std::min(kBlock, n - first);
    block_lengths.resize(static_cast<std::size_t>(count));
    answers.resize(static_cast<std::size_t>(count));
    for (py::ssize_t r = 0; r < count; ++r) {
      block_lengths[static_cast<std::size_t>(r)] = lengths_in.row(first + r);
    }
    rows.solve_rows(block_lengths, answers, threads);
    for (py::ssize_t r = 0; r < count; ++r) {
      const py::ssize_t k = first + r;
      const Vector6d& length = block_lengths[static_cast<std::size_t>(r)];
      const app::PoseRowAnswer& answer = answers[static_cast<std::size_t>(r)];
      const PoseRow& row = answer.row;
      // No pose for a failed row: its last iterate is not a solution.
      const Vector6d pose_vector =
          row.solved ? row.result.pose.to_vector() : Vector6d::Constant(kNaN);
      for (int j = 0; j < 6; ++j) {
        pose_data[k * 6 + j] = pose_vector(j);
      }
      iteration_data[k] = row.iterations;
      residual_data[k] = row.result.residual.cwiseAbs().maxCoeff();
      converged_data[k] = row.converged;
      if (certify) {
        // As `tmbs pose` reports it; NaN where the CSV cell is empty.
        const app::ReportedCertificate reported = app::report_certificate(answer.certificate);
        certified_data[k] = reported.certified;
        unique_data[k] = reported.certified ? reported.unique_within : kNaN;
        error_data[k] = reported.certified ? reported.error_bound : kNaN;
      }
      c.start[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(row.start);
      c.branch[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(row.branch);
      if (!row.solved) {
        c.failures.emplace_back(k, app::pose_row_failure(row, length));
      }
    }
  }
}

/// forward's result of the n solved rows in `c`: the arrays, and the start, branch and status
/// of each row as strings.
py::dict forward_result(ForwardColumns& c, py::ssize_t n, bool single, bool certify, bool degrees) {
  // The strings: one Python object for "ok" and for each start (in SolveStart's order), shared
  // by the rows.
  const py::str ok("ok");
  const std::array<py::str, 3> start_names = {py::str(describe(SolveStart::kCold)),
                                              py::str(describe(SolveStart::kWarm)),
                                              py::str(describe(SolveStart::kRestarted))};
  // Each Branch in its order; "" where `tmbs pose` leaves the cell empty (Branch::kNone).
  const std::array<py::str, 4> branch_names = {
      py::str(describe(Branch::kNone)), py::str(describe(Branch::kKept)),
      py::str(describe(Branch::kUnproven)), py::str(describe(Branch::kChanged))};
  py::list status_list(n);
  py::list start_list(n);
  py::list branch_list(n);
  // Filled in place (the lists are new, their items empty): one new reference a row each.
  for (py::ssize_t k = 0; k < n; ++k) {
    const py::str& start_name = start_names[c.start[static_cast<std::size_t>(k)]];
    PyList_SET_ITEM(status_list.ptr(), k, ok.inc_ref().ptr());
    PyList_SET_ITEM(start_list.ptr(), k, start_name.inc_ref().ptr());
    const py::str& branch_name = branch_names[c.branch[static_cast<std::size_t>(k)]];
    PyList_SET_ITEM(branch_list.ptr(), k, branch_name.inc_ref().ptr());
  }
  for (const auto& [k, message] : c.failures) {
    status_list[static_cast<std::size_t>(k)] = py::str(message);
  }
  angles_to_degrees(c.pose, degrees, kPoseColumns);
  py::dict out;
  out["pose"] = c.pose;
  out["iterations"] = entry(single, c.iterations);
  out["converged"] = entry(single, c.converged);
  out["residual"] = entry(single, c.residual);
  if (certify) {
    out["certified"] = entry(single, c.certified);
    out["unique_within"] = entry(single, c.unique_within);
    out["error_bound"] = entry(single, c.error_bound);
  }
  out["start"] = single ? py::object(start_list[0]) : py::object(start_list);
  out["branch"] = single ? py::object(branch_list[0]) : py::object(branch_list);
  out["status"] = single ? py::object(status_list[0]) : py::object(status_list);
  return out;
}

/// Lengths to poses by Newton-Raphson, as `tmbs pose` solves them: the same row policy
/// (app::PoseRowSolver over the core's solve_pose_row), certificate and messages, the options
/// checked as the command checks them (app::forward_solve).
py::dict forward(const py::object& lengths_object, const py::object& platform_object, bool warm,
                 const py::object& tolerance, int max_iterations,
                 const py::object& iterations_object, const std::string& solver_name,
                 const py::object& initial_guess, bool certify, bool degrees, int threads) {
  const Rows6 lengths_in(lengths_object, "forward", "lengths");
  if (threads < 0 || threads > app::PoseRowSolver::kMaxRowThreads) {
    throw py::value_error(fmt::format("tmbs.forward: threads must lie in 0..{}, got {}",
                                      app::PoseRowSolver::kMaxRowThreads, threads));
  }
  threads = app::row_threads(threads);
  const Geometry& geometry = platform_or_default(platform_object).geometry;
  const app::ForwardSolve solve =
      forward_solve_of(tolerance, max_iterations, iterations_object, solver_name);
  const std::optional<Vector6d> initial_w = initial_unknowns(geometry, initial_guess, degrees);
  const py::ssize_t n = lengths_in.rows();
  const bool single = lengths_in.single();
  ForwardColumns columns(n, single, certify);
  solve_forward_rows(lengths_in, geometry, solve, warm, initial_w, certify, threads, columns);
  return forward_result(columns, n, single, certify, degrees);
}

/// A mode as a dict, with the status of its row as `tmbs assemblies` writes it.
py::dict mode_dict(int number, const AssemblyMode& mode, long long path_failures,
                   const std::string& status, bool degrees) {
  py::dict out;
  out["mode"] = number;
  py::array_t<double> pose(6);
  put_row(pose, 0, mode.pose.to_vector());
  angles_to_degrees(pose, degrees, kPoseColumns);
  out["pose"] = pose;
  out["residual"] = mode.residual;
  out["cond_S"] = mode.cond_S;
  out["above_base"] = mode.above_base;
  const app::ReportedCertificate reported =
      app::report_certificate(mode.certified, mode.certified_radius, mode.error_bound);
  out["certified"] = reported.certified;
  out["unique_within"] = reported.certified ? reported.unique_within : kNaN;
  out["error_bound"] = reported.certified ? reported.error_bound : kNaN;
  out["nearest"] = mode.nearest;
  out["distance"] = mode.distance;
  out["path_failures"] = path_failures;  // of the length set's homotopy paths
  out["status"] = status;
  return out;
}

/// Every real assembly mode, as `tmbs assemblies` lists them: one dict per mode; lengths
/// without a real mode give the command's failed row (mode 0, NaN pose, the message).
py::object assemblies(const py::object& lengths_object, const py::object& platform_object,
                      bool degrees) {
  const Rows6 lengths_in(lengths_object, "assemblies", "lengths");
  const Geometry& geometry = platform_or_default(platform_object).geometry;
  const auto count = static_cast<std::size_t>(lengths_in.rows());
  std::vector<AssemblyModes> solved(count);
  std::vector<LengthCheck> checks(count);
  {
    py::gil_scoped_release release;
    // Lengths that no pose can have are refused before any path is tracked, as the command
    // does. The geometry's start system is computed once per thread and geometry (~0.1 s).
    const PoseRowSetup setup = make_pose_row_setup(geometry);
    for (std::size_t row = 0; row < count; ++row) {
      const Vector6d length = lengths_in.row(static_cast<py::ssize_t>(row));
      checks[row] = check_lengths(setup, length);
      if (checks[row].problem == LengthProblem::kNone) {
        solved[row] = solve_assemblies(geometry, length);
      }
    }
  }
  py::list rows;
  for (std::size_t row = 0; row < count; ++row) {
    const AssemblyModes& modes = solved[row];
    const std::string failure =
        app::assemblies_failure(checks[row], modes, lengths_in.row(static_cast<py::ssize_t>(row)));
    py::list list;
    if (modes.count == 0) {
      AssemblyMode none;
      none.pose = Pose::from_vector(Vector6d::Constant(kNaN));
      none.residual = kNaN;
      none.cond_S = kNaN;
      none.distance = kNaN;
      list.append(mode_dict(0, none, modes.path_failures, failure, degrees));
    }
    const std::string status = failure.empty() ? std::string("ok") : failure;
    for (int k = 0; k < modes.count; ++k) {
      list.append(mode_dict(k + 1, modes.modes[static_cast<std::size_t>(k)], modes.path_failures,
                            status, degrees));
    }
    rows.append(list);
  }
  return lengths_in.single() ? py::object(rows[0]) : py::object(rows);
}

}  // namespace

void bind_kinematics(py::module_& module) {
  module.def("lengths", &lengths, py::arg("poses"), py::arg("platform") = py::none(), py::kw_only(),
             py::arg("degrees") = false, py::arg("stroke") = py::none(), kLengthsDoc);
  module.def("forward", &forward, py::arg("lengths"), py::arg("platform") = py::none(),
             py::arg("warm") = true, py::arg("tolerance") = 1e-12, py::arg("max_iterations") = 100,
             py::arg("iterations") = py::none(), py::arg("solver") = "fast",
             py::arg("initial_guess") = py::none(), py::arg("certify") = true, py::kw_only(),
             py::arg("degrees") = false, py::arg("threads") = 1, kForwardDoc);
  module.def("assemblies", &assemblies, py::arg("lengths"), py::arg("platform") = py::none(),
             py::kw_only(), py::arg("degrees") = false, kAssembliesDoc);
}

}  // namespace tmbs::python
