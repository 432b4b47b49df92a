// tmbs pose: actuator lengths to the pose by Newton-Raphson (the menu's option 5), over one set
// of lengths or the rows of a CSV file, by the core's row policy (solve_pose_row: a warm start
// only where it is proven continuous with the previous row's pose), each pose certified by
// Krawczyk's interval test.

#include <algorithm>
#include <array>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "tmbs/app/pose_rows.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/row_engine.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"

namespace tmbs::cli {
namespace {

struct PoseOptions {
  CommonOptions common;
  std::string lengths;
  std::string tolerance;
  int max_iterations = 100;
  int iterations = -1;  // fixed-count mode when >= 0
  std::string initial_guess;
  bool cold = false;
  std::string solver = "fast";  // "fast" or "faithful"
  int threads = 0;              // 0: one per core; 1: every row on the main thread
};

/// --tolerance: one value for every unknown, or six.
Result<Vector6d> parse_tolerance(const std::string& text) {
  Vector6d epsilon;
  const Result<std::size_t> count =
      io::parse_number_list(text, "--tolerance", std::span<double>(epsilon.data(), 6));
  if (!count) {
    return count.error();
  }
  if (*count == 1) {
    epsilon.setConstant(epsilon(0));
  } else if (*count != 6) {
    return Error{fmt::format("--tolerance: expected 1 or 6 numbers, found {}", *count)};
  }
  if (!(epsilon.array() > 0.0).all()) {
    return Error{"--tolerance: every value must be positive"};
  }
  return epsilon;
}

/// The solver's settings of the options: the iteration counts, --tolerance and --solver.
Result<app::ForwardSettings> forward_settings(const PoseOptions& options) {
  app::ForwardSettings settings;
  settings.max_iterations = options.max_iterations;
  if (options.iterations >= 0) {
    settings.iterations = options.iterations;
  }
  if (!options.tolerance.empty()) {
    auto epsilon = parse_tolerance(options.tolerance);
    if (!epsilon) {
      return epsilon.error();
    }
    settings.tolerance = *epsilon;
  }
  settings.solver = options.solver;
  return settings;
}

/// The columns of a row: the lengths, the pose, the solve (iterations, residual, converged,
/// the certificate, start and branch) and, with a stroke, whether the lengths are within it.
std::vector<Column> pose_row_columns(const ActuatorLimits& stroke) {
  std::vector<Column> columns;
  add_columns(columns, kLengthColumns, "in", 4);
  std::vector<Column> pose = pose_columns();
  columns.insert(columns.end(), pose.begin(), pose.end());
  columns.push_back({"iterations", "", 0});
  columns.push_back({"residual", "in^2", 3, true});
  columns.push_back({"converged", "", 0});
  app::add_certificate_columns(columns);
  columns.push_back({"start", "", 0});
  columns.push_back({"branch", "", 0});
  add_stroke_column(columns, stroke);
  return columns;
}

int run_pose(const CommandContext& context, const PoseOptions& options) {
  auto lengths = parse_optional_six(options.lengths, "--lengths");
  if (!lengths) {
    return usage_error("pose", lengths.message());
  }
  const std::array<InputGroup, 1> groups = {InputGroup{kLengthColumns, "--lengths", *lengths}};
  const Result<app::ForwardSettings> settings = forward_settings(options);
  if (!settings) {
    return usage_error("pose", settings.message());
  }
  const Result<app::ForwardSolve> solve = app::forward_solve(*settings);
  if (!solve) {
    return usage_error("pose", solve.message());
  }
  const Geometry& geometry = context.platform.geometry;
  std::optional<Vector6d> initial_w;
  if (!options.initial_guess.empty()) {
    auto guess = io::parse_vector6(options.initial_guess, "--initial-guess");
    if (!guess) {
      return usage_error("pose", guess.message());
    }
    io::pose_option_in_tmbs_units(std::span<double, 6>(guess->data(), 6), options.common.degrees,
                                  "--initial-guess");
    initial_w = unknowns_from_pose(geometry, Pose::from_vector(*guess));
  }

  const Result<ActuatorLimits> stroke = length_limits(context.platform.limits);
  std::vector<Column> columns = pose_row_columns(*stroke);

  // Rows: a warm start from the previous row's pose where the core proves the result the root
  // nearest it (a trajectory), otherwise the cold start; --cold: always the cold start.
  app::PoseRowSolver rows(geometry, solve->options, solve->solver, !options.cold, initial_w,
                          /*certify=*/true);
  const int threads = app::row_threads(options.threads);
  // With threads, the rows are solved a block ahead (PoseRowSolver::solve_rows, in chains)
  // and the cells filled from the block's answers, in order; with one, row by row.
  std::array<std::vector<app::PoseRowAnswer>, kRowsAheadSlots> solved;
  std::span<const app::PoseRowAnswer> filling;
  const RowsAhead ahead{
      [&](int slot, std::span<const Vector6d> block_lengths, const std::function<void()>& alongside,
          const std::function<void()>& either) {
        std::vector<app::PoseRowAnswer>& answers = solved[static_cast<std::size_t>(slot)];
        answers.resize(block_lengths.size());
        rows.solve_rows(block_lengths, answers, threads, alongside, either);
      },
      [&](int slot) { filling = solved[static_cast<std::size_t>(slot)]; }};
  // A row's cells from its answer.
  const auto put_answer = [&](const Vector6d& length, const app::PoseRowAnswer& answer,
                              CellCursor& cells, std::string& message) {
    const PoseRow& row = answer.row;
    const ForwardKinematicsResult& result = row.result;
    cells.put_vector(length);
    // No pose for a failed row (nan in CSV, null in JSON): its last iterate is not a
    // solution and must not be read as one.
    cells.put_vector(row.solved ? result.pose.to_vector()
                                : Vector6d::Constant(std::numeric_limits<double>::quiet_NaN()));
    cells.put(static_cast<long long>(row.iterations));
    cells.put(result.residual.cwiseAbs().maxCoeff());
    cells.put(row.converged);
    put_certificate(cells, app::report_certificate(answer.certificate));
    cells.put(std::string_view(describe(row.start)));
    if (row.branch == Branch::kNone) {
      cells.put(io::kNoValue);
    } else {
      cells.put(std::string_view(describe(row.branch)));
    }
    const bool within = put_stroke(cells, *stroke, length, message);
    if (!row.solved) {
      message = app::pose_row_failure(row, length);
      return false;
    }
    return within;
  };
  if (threads == 1) {
    return run_rows("pose", options.common, groups, std::move(columns),
                    [&](std::span<const Vector6d> in, CellCursor& cells, std::string& message) {
                      return put_answer(in[0], rows.solve(in[0]), cells, message);
                    });
  }
  return run_rows_ahead(
      "pose", options.common, groups, std::move(columns), ahead,
      [&](std::span<const Vector6d> in, CellCursor& cells, std::string& message) {
        if (filling.empty()) {
          return false;  // no answer for the row: the engine's internal error (no cells)
        }
        const app::PoseRowAnswer& answer = filling.front();
        filling = filling.subspan(1);
        return put_answer(in[0], answer, cells, message);
      });
}

constexpr const char* kPoseExample = R"(
Example (report Table 5-2):
  tmbs pose --lengths 136.6,137.9,157.9,162.7,186.1,180.9
  tmbs lengths --input poses.csv | tmbs pose --input -
Over rows, a solve from the previous row's pose is kept only where the Kantorovich test
proves it the solution nearest that pose (a trajectory); otherwise the row is solved from
the initial guess (restarted), without trying the warm start (cold) where the lengths are
too far from the previous row's for the test to pass (21 to 24 in for the TMBS). Output: the pose (canonical angles), the iterations, the residual
max |F_i| [in^2], converged (the lengths reproduced to 1e-12 L^2 and the last step and
the next both below the tolerance, or the residual at its round-off floor), certified
(Krawczyk's interval test passed), its two numbers, start (cold, warm, restarted), branch
and status; a row without a pose is marked in the status column, exit status 1.
branch: how the pose stands to the previous row's assembly mode: kept (warm, proven
continuous), changed (det S of the other sign: another mode, or a singular pose crossed),
unproven (not proven either way), empty for the first row and with --cold.
The certificate's numbers say different things (r_P: the platform's joint radius):
  unique_within [in]  no other pose has these lengths within this of the pose (in X, Y, Z;
                      unique_within / r_P [rad] in the angles). For a warm row the largest
                      box around the pose inside a box proven for the rows since the last
                      cold one (about 1 in); for a cold or restarted row a box a few Newton
                      steps wide (about 1e-10 in). It is not the pose's error.
  error_bound [in]    the pose's error: the exact solution is within this of the printed
                      pose (CSV, JSON) in X, Y, Z and within error_bound / r_P [rad] in each
                      angle, rounding included (from the enclosure of the solution that
                      Krawczyk's test yields; about 1e-12 in cold, 1e-10 in warm).
A certificate that cannot be computed leaves both empty with certified no; the row keeps
its pose.)";

/// Text on a terminal without --columns: the pose, how it was found, its branch and the status.
constexpr std::array<std::string_view, 10> kPoseTerminalColumns = {
    "EUx", "EUy", "EUz", "X", "Y", "Z", "iterations", "residual", "branch", "status"};

}  // namespace

void add_pose_command(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<PoseOptions>();
  auto* command = app.add_subcommand("pose", "Actuator lengths to the pose by Newton-Raphson");
  command->add_option("-l,--lengths", options->lengths, "L1..L6 [in]");
  command->add_option("--tolerance", options->tolerance,
                      "Stop when every update is below this: one value or six "
                      "(EUx,EUy,EUz,X,Y,Z) (default 1e-12)");
  auto* max_iterations = command
                             ->add_option("--max-iterations", options->max_iterations,
                                          "Iteration cap in tolerance mode (default 100)")
                             ->check(CLI::Range(1, 1000000));
  command
      ->add_option("--iterations", options->iterations,
                   "Perform exactly this many updates (the menu's mode 1)")
      ->check(CLI::Range(0, 1000000))
      ->excludes(max_iterations);
  command->add_option("--initial-guess", options->initial_guess,
                      "EUx,EUy,EUz,X,Y,Z of the first solve (default: zero angles and offsets "
                      "with VERT the mean length)");
  command->add_flag("--cold", options->cold,
                    "Start every row from the initial guess, not from the previous row's pose");
  command
      ->add_option("--solver", options->solver,
                   "fast (default): the vectorised Newton-Raphson; faithful: the menu's, "
                   "update for update (the same pose to 1e-12)")
      ->check(CLI::IsMember({"fast", "faithful"}));
  command
      ->add_option("--threads", options->threads,
                   "Threads for the rows (default 0: one per core; 1: row after row, on one "
                   "thread); the output is the same for any number")
      ->check(CLI::Range(0, app::PoseRowSolver::kMaxRowThreads));
  options->common.terminal_columns = kPoseTerminalColumns;
  add_common_options(command, options->common, context);
  command->footer(kPoseExample);
  command->callback([&context, options] {
    context.run = [options](const CommandContext& ctx) { return run_pose(ctx, *options); };
  });
}

}  // namespace tmbs::cli
