// The rows of `tmbs pose` and tmbs.forward: the core's row policy, the certificate and the
// message of a row without a pose.

#include "tmbs/app/pose_rows.hpp"

#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "tmbs/fast/fast_forward_kinematics.hpp"

namespace tmbs::app {

Result<ForwardSolve> forward_solve(const ForwardSettings& settings) {
  ForwardSolve solve;
  ForwardKinematicsOptions& options = solve.options;
  if (!(settings.tolerance.array() > 0.0).all() || !settings.tolerance.allFinite()) {
    return Error{fmt::format("tolerance must be positive and finite, got {}",
                             settings.tolerance_given.empty()
                                 ? fmt::format("{}", fmt::join(settings.tolerance, ", "))
                                 : settings.tolerance_given)};
  }
  options.epsilon = settings.tolerance;
  if (settings.max_iterations < 1 || settings.max_iterations > 1000000) {
    return Error{
        fmt::format("max_iterations must lie in 1..1000000, got {}", settings.max_iterations)};
  }
  options.max_iterations = settings.max_iterations;
  // Both solvers give the same pose to 1e-12
  // (tests/forward_kinematics/batch_forward_kinematics_test.cpp); the faithful one is the menu's,
  // update for update.
  if (settings.solver == "fast") {
    solve.solver = &solve_forward_kinematics_fast;
  } else if (settings.solver == "faithful") {
    solve.solver = &solve_forward_kinematics;
  } else {
    return Error{
        fmt::format("solver must be \"fast\" or \"faithful\", got \"{}\"", settings.solver)};
  }
  if (settings.iterations) {
    if (*settings.iterations < 0 || *settings.iterations > 1000000) {
      return Error{fmt::format("iterations must lie in 0..1000000, got {}", *settings.iterations)};
    }
    options.mode = IterationMode::kFixedCount;
    options.iteration_count = *settings.iterations;
  }
  return solve;
}

PoseRowSolver::PoseRowSolver(const Geometry& geometry, const ForwardKinematicsOptions& options,
                             LengthsSolver solver, bool warm,
                             const std::optional<Vector6d>& initial_w, bool certify)
    : geometry_(geometry),
      setup_(make_pose_row_setup(geometry)),
      options_(options),
      solver_(solver),
      warm_(warm),
      certify_(certify),
      initial_w_(initial_w),
      shared_(geometry) {}

PoseRowAnswer PoseRowSolver::solve_row(const Vector6d& length, const Vector6d* length_before) {
  const Vector6d cold_start = initial_w_ ? *initial_w_ : original_initial_guess(length);
  PoseRowAnswer answer;
  const bool after = warm_ && previous_w_;
  if (warm_ && !after && length_before != nullptr) {
    // A chain's first row: solved as a row too far from a previous one (cold; its sign of
    // det S kept for the branch), the cold start standing in for the previous unknowns, which
    // only a row that is not solved cold would use (join_chain solves such a row again).
    answer.row = solve_pose_row(geometry_, setup_, length, cold_start, &cold_start, options_,
                                solver_, length_before, &reuse_);
  } else {
    answer.row =
        solve_pose_row(geometry_, setup_, length, cold_start, after ? &*previous_w_ : nullptr,
                       options_, solver_, after ? &previous_length_ : nullptr, &reuse_);
  }
  if (answer.row.solved) {
    if (certify_ && answer.row.start == SolveStart::kWarm) {
      // A warm row, proven continuous with the last: the certificate shared along the run.
      answer.certificate = shared_.certify(length, answer.row.result.w);
    } else if (certify_) {
      // A cold or restarted row (also one too far from the last for a warm start): its own
      // certificate, and the run's box is dropped.
      shared_.clear();
      answer.certificate = certify_solution(geometry_, length, answer.row.result.w, &reuse_.here);
    }
    previous_w_ = answer.row.result.w;
    previous_length_ = length;
    // det S's sign at these unknowns where the branch test factored T at them (not where the
    // canonical angles differ from the solved ones: the sign at the printed unknowns is then
    // computed when the next row needs it).
    reuse_.previous_sign = reuse_.here.at(*previous_w_)
                               ? std::optional<int>(determinant_sign(reuse_.here))
                               : std::nullopt;
  }
  return answer;
}

ReportedCertificate report_certificate(bool certified, double radius, double error_bound) {
  if (!certified || !std::isfinite(radius) || !std::isfinite(error_bound)) {
    return {};
  }
  return {true, radius, error_bound};
}

void add_certificate_columns(std::vector<io::Column>& columns) {
  columns.push_back({"certified", "", 0});
  columns.push_back({"unique_within", "in", 3, true});
  columns.push_back({"error_bound", "in", 3, true});
}

std::string length_problem_message(const LengthCheck& check, const Vector6d& length) {
  const auto name = [](int i) { return fmt::format("L{}", i + 1); };
  switch (check.problem) {
    case LengthProblem::kNone:
      return {};
    case LengthProblem::kNonFinite:
      return fmt::format("no pose: {} is not a finite number", name(check.actuator));
    case LengthProblem::kNotPositive:
      return fmt::format("no pose: {} = {} is not positive", name(check.actuator),
                         length(check.actuator));
    case LengthProblem::kUnreachable:
      return fmt::format(
          "no pose: {} - {} = {:.6g} in exceeds {:.6g} in, the distance its joints allow",
          name(check.actuator), name(check.other), length(check.actuator) - length(check.other),
          check.limit);
  }
  return "no pose: the lengths were refused";
}

std::string pose_row_failure(const PoseRow& row, const Vector6d& length) {
  if (row.check.problem != LengthProblem::kNone) {
    return length_problem_message(row.check, length);
  }
  const ForwardKinematicsResult& result = row.result;
  if (row.converged && result.status == Status::kBelowBase) {
    return "no pose: the solution has the platform at or below the base plane";
  }
  if (!row.solved) {
    const bool broke =
        result.status == Status::kSingularMatrix || result.status == Status::kNonFinite;
    return fmt::format("no pose: {} after {} iterations",
                       broke ? describe(result.status) : "did not converge", row.iterations);
  }
  return {};
}

std::string assemblies_failure(const LengthCheck& check, const AssemblyModes& modes,
                               const Vector6d& length) {
  if (check.problem != LengthProblem::kNone) {
    return length_problem_message(check, length);
  }
  switch (modes.status) {
    case AssemblyStatus::kComplete:
      return modes.count == 0 ? "no real assembly mode has these lengths" : std::string();
    case AssemblyStatus::kIncomplete:
      if (modes.paths_lost == 0) {
        return "the pose solver's solution is a mode that no homotopy path reached: modes may "
               "be missing";
      }
      return fmt::format(
          "{} of {} homotopy paths could not be tracked, even when retried{}: modes may be "
          "missing",
          modes.paths_lost, modes.paths,
          modes.modes_missed > 0 ? ", and the pose solver's solution is a mode none reached" : "");
    case AssemblyStatus::kInvalidLengths:
    case AssemblyStatus::kNoStartSystem:
      break;
  }
  return std::string(describe(modes.status));
}

}  // namespace tmbs::app
