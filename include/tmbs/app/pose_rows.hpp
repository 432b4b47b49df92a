#pragma once
/// \file
/// The rows of `tmbs pose` and `tmbs assemblies`, shared with the Python module (tmbs.forward,
/// tmbs.assemblies): lengths to poses by the core's row policy (solve_pose_row: a warm start
/// from the previous row's pose only where the Kantorovich test proves it continuous with it),
/// each solved pose certified by Krawczyk's interval test, and the messages of failed rows.

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include <vector>

#include "tmbs/assembly/assemblies.hpp"
#include "tmbs/certify/certification.hpp"
#include "tmbs/certify/pose_solve.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"

namespace tmbs::app {

/// How `tmbs pose` and tmbs.forward solve their rows, as given.
struct ForwardSettings {
  Vector6d tolerance = Vector6d::Constant(1e-12);  // of each unknown (EUx, EUy, EUz, X, Y, VERT)
  std::string tolerance_given;    // the tolerance as the front end was given it, for the message
  int max_iterations = 100;       // the cap in tolerance mode
  std::string solver = "fast";    // fast: the vectorised Newton-Raphson; faithful: the menu's,
                                  // update for update (the same pose to 1e-12)
  std::optional<int> iterations;  // exactly this many updates
};

/// The core's options and solver of the rows.
struct ForwardSolve {
  ForwardKinematicsOptions options;
  LengthsSolver solver;
};

/// The options and the solver of `settings`, or what is wrong with them: the tolerance not
/// positive and finite, max_iterations outside 1..1000000, the solver not fast or faithful,
/// iterations outside 0..1000000 (in that order).
Result<ForwardSolve> forward_solve(const ForwardSettings& settings);

/// One row's answer: the core's row and, for a solved row, its certificate.
struct PoseRowAnswer {
  PoseRow row;
  Certificate certificate;  // not certified (radius 0) for a row without a pose or not tested
};

class RowWorkers;

/// Rows of lengths to poses, in order. Keeps the geometry's row setup and the unknowns of the
/// last solved row, the warm start of the next row (the first row is solved cold; a failed row
/// leaves them, as a row that failed upstream, which `tmbs pose` never sees, must); a row whose
/// lengths are too far from that row's for a warm start to be proven is solved cold without
/// trying one (solve_pose_row's previous_length); allocates nothing per row.
class PoseRowSolver {
 public:
  /// `warm`: start from the previous solved row's pose where proven (else always cold);
  /// `initial_w`: the cold start of every row (default: original_initial_guess of the row);
  /// `certify`: run Krawczyk's test on each solved row (`tmbs pose` always does): a cold or
  /// restarted row by certify_solution (about 0.8 us with the factors of T its branch test
  /// made, 1.1 us without), a warm row by the SharedCertificate of the rows since the last
  /// cold one (about 0.3 us along a 1 kHz trajectory), whose radius is that of the largest box
  /// around the row's pose inside the shared box.
  PoseRowSolver(const Geometry& geometry, const ForwardKinematicsOptions& options,
                LengthsSolver solver, bool warm, const std::optional<Vector6d>& initial_w,
                bool certify);

  /// The next row (report Eq 45-76).
  PoseRowAnswer solve(const Vector6d& length) { return solve_row(length, nullptr); }

  /// The next rows, `lengths` in order, into `answers` (as many): bit for bit what solve()
  /// gives row by row, the state carried on in the same way. With `threads` > 1 (at most
  /// kMaxRowThreads) the rows are cut into chains at rows whose lengths are too far from the
  /// row before's for a warm start (starts_cold_after: solved cold whatever came before), the
  /// chains solved at once, one thread each, each from no previous row, and joined in order: a
  /// chain's first row takes its branch from the real row before it, and a chain whose first
  /// row would not have been solved cold after the rows before it (the row before it had no
  /// pose and an earlier one is near, or the cold solve found none and the warm one would be
  /// tried) is solved again after them, on this thread. With --cold every row is a cut. A
  /// trajectory has no cuts and is solved on this thread. `alongside` (when given) runs on
  /// another thread meanwhile (after the second chain, on the thread that solved it, or on a
  /// thread of its own where there is one chain; with one thread, after the rows), and
  /// `either` once, after the chain of the thread the balance gives it: `tmbs pose` writes the
  /// block before with the one and reads the next with the other. Where `either` runs is
  /// chosen by the times of the last call's rows, `alongside` and `either`: only the time the
  /// rows take depends on it, never an answer. No more than `threads` threads run at once.
  void solve_rows(std::span<const Vector6d> lengths, std::span<PoseRowAnswer> answers, int threads,
                  const std::function<void()>& alongside = {},
                  const std::function<void()>& either = {});

  static constexpr int kMaxRowThreads = 64;

 private:
  /// A row; with `length_before` (a chain's first row, after rows solved elsewhere), solved as
  /// a row too far from a previous one whose pose is not known here (its branch is set when
  /// the chain is joined).
  PoseRowAnswer solve_row(const Vector6d& length, const Vector6d* length_before);
  /// Rows begin to end of `lengths` into `answers`; with `after_rows_elsewhere`, the first as a
  /// chain's first row (solve_row's length_before: the row before it).
  void solve_range(std::span<const Vector6d> lengths, std::span<PoseRowAnswer> answers,
                   std::size_t begin, std::size_t end, bool after_rows_elsewhere);
  /// Takes on the state of `chain`, which solved answers[begin..] from no previous row, where
  /// its first row is what this solver would have made of it; false (nothing changed) where
  /// not.
  bool join_chain(const PoseRowSolver& chain, std::span<const Vector6d> lengths,
                  std::span<PoseRowAnswer> answers, std::size_t begin);

  const Geometry& geometry_;
  PoseRowSetup setup_;
  ForwardKinematicsOptions options_;
  LengthsSolver solver_;
  bool warm_;
  bool certify_;
  std::optional<Vector6d> initial_w_;
  std::optional<Vector6d> previous_w_;
  Vector6d previous_length_ = Vector6d::Zero();  // the lengths previous_w_ solved [in]
  SharedCertificate shared_;  // the box shared by the warm rows since the last cold one
  // T's factors at the last row's unknowns (for its certificate) and det S's sign at
  // previous_w_ where known (for the next row's branch).
  RowFactors reuse_;
  std::shared_ptr<RowWorkers> workers_;  // the threads of solve_rows, kept from call to call
  // The times of solve_rows's last calls [s], for where `either` runs: a row's solve on this
  // thread (0 before any), `alongside` and `either`, each half the last call's and half the
  // one's before.
  double row_seconds_ = 0.0;
  double alongside_seconds_ = 0.0;
  double either_seconds_ = 0.0;
};

/// The threads solve_rows is given for a requested count (`tmbs pose --threads`,
/// tmbs.forward's threads): 0 for one per core (one where the machine does not say), at most
/// PoseRowSolver::kMaxRowThreads.
int row_threads(int requested);

/// A certificate as it is reported: certified only when Krawczyk's test passed and both its
/// numbers are finite (a certificate whose radius or error bound cannot be computed proves
/// nothing); otherwise not certified, with no numbers. One rule for `tmbs pose`, `tmbs
/// assemblies` and the Python module.
struct ReportedCertificate {
  bool certified = false;
  double unique_within = 0.0;  // [in] the radius of the box with one solution (radius)
  double error_bound = 0.0;    // [in] the pose's distance from that solution at most
};
ReportedCertificate report_certificate(bool certified, double radius, double error_bound);
inline ReportedCertificate report_certificate(const Certificate& certificate) {
  return report_certificate(certificate.certified, certificate.radius, certificate.error_bound);
}

/// The certificate's columns of `tmbs pose` and `tmbs assemblies`: certified, unique_within
/// [in], error_bound [in].
void add_certificate_columns(std::vector<io::Column>& columns);

/// The message of a row whose lengths check_lengths refused ("no pose: L3 = -160 is not
/// positive", naming the length or the pair of legs); empty when the check found no problem.
std::string length_problem_message(const LengthCheck& check, const Vector6d& length);

/// Empty for a solved row; otherwise why it has no pose ("no pose: L2 = -1 is not positive",
/// "no pose: did not converge after 100 iterations", ...).
std::string pose_row_failure(const PoseRow& row, const Vector6d& length);

/// Empty when `modes` are all the real modes of `length` and there is one at least; otherwise
/// the message of the rows of `tmbs assemblies`: the lengths refused by `check` (as `tmbs pose`
/// refuses them), "no real assembly mode has these lengths", "3 of 40 homotopy paths could not
/// be tracked, even when retried: modes may be missing", ...
std::string assemblies_failure(const LengthCheck& check, const AssemblyModes& modes,
                               const Vector6d& length);

}  // namespace tmbs::app
