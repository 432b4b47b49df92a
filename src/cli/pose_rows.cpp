// The rows of `tmbs pose` and tmbs.forward: the core's row policy, the certificate and the
// message of a row without a pose.

#include "tmbs/cli/pose_rows.hpp"

#include <cmath>

#include <fmt/format.h>

#include "tmbs/cli/row_engine.hpp"

namespace tmbs::cli {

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

PoseRowAnswer PoseRowSolver::solve(const Vector6d& length) {
  const Vector6d cold_start = initial_w_ ? *initial_w_ : original_initial_guess(length);
  PoseRowAnswer answer;
  answer.row = solve_pose_row(geometry_, setup_, length, cold_start,
                              warm_ && previous_w_ ? &*previous_w_ : nullptr, options_, solver_);
  if (answer.row.solved) {
    if (certify_ && answer.row.start == SolveStart::kWarm) {
      // A warm row, proven continuous with the last: the certificate shared along the run.
      answer.certificate = shared_.certify(length, answer.row.result.w);
    } else if (certify_) {
      // A cold or restarted row: its own certificate, and the run's box is dropped.
      shared_.clear();
      answer.certificate = certify_solution(geometry_, length, answer.row.result.w);
    }
    previous_w_ = answer.row.result.w;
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

void put_certificate(CellCursor& cells, const ReportedCertificate& certificate) {
  cells.put(certificate.certified);
  if (certificate.certified) {
    cells.put(certificate.unique_within);
    cells.put(certificate.error_bound);
  } else {
    cells.put(io::kNoValue);
    cells.put(io::kNoValue);
  }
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

}  // namespace tmbs::cli
