// tmbs lengths, wrench, rates, jacobian, pose: each task of the menu over one value or over the
// rows of a CSV file, written as text, CSV or JSON.

#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "cli/batch_input.hpp"
#include "cli/commands.hpp"
#include "cli/table_writer.hpp"
#include "tmbs/fast_forward_kinematics.hpp"
#include "tmbs/forward_kinematics.hpp"
#include "tmbs/jacobian.hpp"
#include "tmbs/kinematics.hpp"
#include "tmbs/statics.hpp"

namespace tmbs::cli {
namespace {

constexpr std::array<std::string_view, 6> kPoseColumns = {"EUx", "EUy", "EUz", "X", "Y", "Z"};
constexpr std::array<std::string_view, 6> kLengthColumns = {"L1", "L2", "L3", "L4", "L5", "L6"};
constexpr std::array<std::string_view, 6> kForceColumns = {"Q1", "Q2", "Q3", "Q4", "Q5", "Q6"};
constexpr std::array<std::string_view, 6> kRateColumns = {"WX", "WY", "WZ", "VX", "VY", "VZ"};

/// Options every batch command has.
struct CommonOptions {
  std::string input;            // --input FILE or -
  std::string format = "auto";  // --format
};

/// Where a command writes the cells of a row: bounded, so that a command writing more or fewer
/// cells than it has columns is caught, not written past the row.
class CellCursor {
 public:
  CellCursor(Cell* begin, Cell* end) : next_(begin), end_(end) {}
  void put(Cell cell) {
    if (next_ == end_) {
      overflow_ = true;
      return;
    }
    *next_++ = cell;
  }
  bool complete() const { return next_ == end_ && !overflow_; }

 private:
  Cell* next_;
  Cell* end_;
  bool overflow_ = false;
};

/// A command's work on one row: fills the result cells (all but the status) from the input
/// groups; returns false, with `message` set, when the row failed.
using RowFunction =
    std::function<bool(std::span<const Vector6d> inputs, CellCursor& cells, std::string& message)>;

/// A command's own text layout of one row (all columns, passed-through ones first), for
/// results that read better as blocks than as one wide line.
using TextBlockFunction = std::function<void(fmt::memory_buffer& out,
                                             std::span<const Column> columns, const Cell* cells)>;

void add_common_options(CLI::App* command, CommonOptions& options, CommandContext& context) {
  command->add_option("-i,--input", options.input,
                      "CSV file of input rows (a header row names the columns), - for standard "
                      "input");
  command
      ->add_option("-f,--format", options.format,
                   "Output format: text, csv or json (default: text on a terminal, csv "
                   "otherwise)")
      ->check(CLI::IsMember({"auto", "text", "csv", "json"}));
  command->add_option("--config", context.config_path,
                      "TOML file with the platform's geometry and mass properties (default: the "
                      "report's TMBS)");
}

void add_six(std::vector<Column>& columns, std::span<const std::string_view> names,
             std::string_view unit, int decimals) {
  for (const std::string_view name : names) {
    columns.push_back({std::string(name), std::string(unit), decimals});
  }
}

std::vector<Column> pose_columns() {
  std::vector<Column> columns;
  add_six(columns, std::span(kPoseColumns).first(3), "rad", 6);
  add_six(columns, std::span(kPoseColumns).last(3), "in", 4);
  return columns;
}

void put_vector(CellCursor& cells, const auto& vector) {
  for (Eigen::Index k = 0; k < vector.size(); ++k) {
    cells.put(vector(k));
  }
}

/// Where the stroke limits are, the per-row flag.
void add_stroke_column(std::vector<Column>& columns, const Geometry& geometry) {
  if (geometry.stroke) {
    columns.push_back({"in_stroke", "", 0});
  }
}
void put_stroke(CellCursor& cells, const Geometry& geometry, const Vector6d& length) {
  if (geometry.stroke) {
    cells.put(within_stroke(geometry, length));
  }
}

/// Reads the rows, runs `row` on each and writes the table. Returns the exit status.
int run_rows(std::string_view command, const CommonOptions& options,
             std::span<const InputGroup> groups, std::vector<Column> result_columns,
             const RowFunction& row, const TextBlockFunction& text_block = nullptr) {
  OutputFormat format = OutputFormat::kCsv;
  if (options.format == "auto") {
    format = ::isatty(STDOUT_FILENO) == 1 ? OutputFormat::kText : OutputFormat::kCsv;
  } else if (!parse_output_format(options.format, format)) {
    fmt::print(stderr, "tmbs {}: unknown format \"{}\" (text, csv or json)\n", command,
               options.format);
    return kExitUsage;
  }
  std::string error;
  const std::unique_ptr<BatchInput> input = BatchInput::open(options.input, groups, error);
  if (!input) {
    fmt::print(stderr, "tmbs {}: {}\n", command, error);
    return kExitUsage;
  }

  result_columns.push_back({"status", "", 0});
  std::vector<Column> columns;
  for (const std::string& title : input->passthrough_titles()) {
    std::string name(column_name(title));
    for (const Column& result : result_columns) {
      if (result.name == name) {
        name = "in_" + name;  // keep both: the input's column and the result's
        break;
      }
    }
    columns.push_back({name, std::string(column_unit(title)), 0});
  }
  const std::size_t passthrough_count = columns.size();
  columns.insert(columns.end(), result_columns.begin(), result_columns.end());

  std::vector<Cell> cells(columns.size());
  std::vector<Vector6d> values(groups.size());
  std::string message;
  std::size_t rows = 0;
  std::size_t failed_rows = 0;
  std::size_t first_failed_line = 0;
  const bool blocks = format == OutputFormat::kText && text_block;
  const std::vector<Column> block_columns = blocks ? columns : std::vector<Column>();
  fmt::memory_buffer block;
  TableWriter writer(stdout, blocks ? OutputFormat::kCsv : format,
                     blocks ? std::vector<Column>() : std::move(columns));
  for (;;) {
    const BatchInput::Status status = input->next(values);
    if (status == BatchInput::Status::kEnd) {
      break;
    }
    if (status == BatchInput::Status::kError) {
      if (!blocks) {
        writer.finish();
      }
      std::fflush(stdout);
      fmt::print(stderr, "tmbs {}: input {}: {} ({} rows written before it)\n", command,
                 options.input == "-" ? std::string("standard input") : options.input,
                 input->error(), rows);
      return kExitUsage;
    }
    ++rows;
    const auto passthrough = input->passthrough();
    for (std::size_t p = 0; p < passthrough_count; ++p) {
      cells[p] = passthrough[p];
    }
    message.clear();
    CellCursor cursor(cells.data() + passthrough_count, cells.data() + cells.size() - 1);
    const bool ok = row(values, cursor, message);
    if (!cursor.complete()) {
      fmt::print(stderr, "tmbs {}: internal error: a row does not match the columns\n", command);
      return kExitUsage;
    }
    cells.back() = ok ? std::string_view("ok") : std::string_view(message);
    if (!ok) {
      if (failed_rows == 0) {
        first_failed_line = input->line();
      }
      ++failed_rows;
    }
    if (blocks) {
      block.clear();
      text_block(block, block_columns, cells.data());
      std::fwrite(block.data(), 1, block.size(), stdout);
    } else {
      writer.write_row(cells.data());
    }
  }
  if (!blocks) {
    writer.finish();
  }
  if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0) {
    fmt::print(stderr, "tmbs {}: cannot write the output: {}\n", command, std::strerror(errno));
    return kExitUsage;
  }
  if (failed_rows > 0) {
    if (input->line() == 0) {
      fmt::print(stderr, "tmbs {}: {}\n", command, message);
    } else {
      fmt::print(stderr,
                 "tmbs {}: {} of {} rows failed (the first on line {}); see the status "
                 "column\n",
                 command, failed_rows, rows, first_failed_line);
    }
    return kExitSomeRowsFailed;
  }
  return kExitOk;
}

/// Parses an option holding six numbers, if it was given.
bool parse_optional_six(const std::string& text, std::string_view option,
                        std::optional<Vector6d>& value, std::string& error) {
  if (text.empty()) {
    return true;
  }
  Vector6d parsed;
  if (!parse_vector6(text, option, parsed, error)) {
    return false;
  }
  value = parsed;
  return true;
}

/// The options of a command that reads a pose and perhaps a second group.
struct PoseOptions {
  CommonOptions common;
  std::string pose;
  std::string second;  // --forces or --rates
  bool weight = false;
};

int usage_error(std::string_view command, const std::string& error) {
  fmt::print(stderr, "tmbs {}: {}\n", command, error);
  return kExitUsage;
}

// ---------------------------------------------------------------------------------------------
// tmbs lengths

int run_lengths(const CommandContext& context, const PoseOptions& options) {
  std::string error;
  std::array<InputGroup, 1> groups = {InputGroup{kPoseColumns, "--pose", std::nullopt}};
  if (!parse_optional_six(options.pose, "--pose", groups[0].value, error)) {
    return usage_error("lengths", error);
  }
  const Geometry& geometry = context.config.geometry;
  std::vector<Column> columns = pose_columns();
  add_six(columns, kLengthColumns, "in", 4);
  add_six(columns, std::array<std::string_view, 6>{"CMD1", "CMD2", "CMD3", "CMD4", "CMD5", "CMD6"},
          "in", 4);
  add_stroke_column(columns, geometry);
  return run_rows(
      "lengths", options.common, groups, std::move(columns),
      [&geometry](std::span<const Vector6d> in, CellCursor& cells, std::string& message) {
        // The fast path of Eq 6-9; the leg commands as ACTUATOR computes them.
        const Vector6d length = actuator_lengths(geometry, Pose::from_vector(in[0]));
        put_vector(cells, in[0]);
        put_vector(cells, length);
        put_vector(cells, (length.array() - geometry.dneutral).matrix());
        put_stroke(cells, geometry, length);
        if (!length.allFinite()) {
          message = "the lengths are not finite numbers";
          return false;
        }
        return true;
      });
}

// ---------------------------------------------------------------------------------------------
// tmbs wrench

int run_wrench(const CommandContext& context, const PoseOptions& options) {
  std::string error;
  std::array<InputGroup, 2> groups = {InputGroup{kPoseColumns, "--pose", std::nullopt},
                                      InputGroup{kForceColumns, "--forces", std::nullopt}};
  if (!parse_optional_six(options.pose, "--pose", groups[0].value, error) ||
      !parse_optional_six(options.second, "--forces", groups[1].value, error)) {
    return usage_error("wrench", error);
  }
  const Geometry& geometry = context.config.geometry;
  const MassProperties& mass = context.config.mass;
  std::vector<Column> columns = pose_columns();
  add_six(columns, kForceColumns, "lb", 4);
  add_six(columns, std::array<std::string_view, 3>{"FX", "FY", "FZ"}, "lb", 6);
  add_six(columns, std::array<std::string_view, 3>{"TX", "TY", "TZ"}, "in lb", 6);
  add_six(columns, std::array<std::string_view, 3>{"ANGACX", "ANGACY", "ANGACZ"}, "rad/s^2", 8);
  add_stroke_column(columns, geometry);
  const bool weight = options.weight;
  return run_rows("wrench", options.common, groups, std::move(columns),
                  [&geometry, &mass, weight](std::span<const Vector6d> in, CellCursor& cells,
                                             std::string& message) {
                    const ActuatorState state = actuator_state(geometry, Pose::from_vector(in[0]));
                    const PlatformWrench wrench = platform_wrench(geometry, state, in[1]);
                    const Eigen::Vector3d force_B =
                        weight ? net_force_with_weight_B(wrench, mass.mass_dynamics, mass.gravity)
                               : wrench.net_force_B;
                    const Eigen::Vector3d angular_acceleration_P =
                        tmbs::angular_acceleration_P(wrench, mass);
                    put_vector(cells, in[0]);
                    put_vector(cells, in[1]);
                    put_vector(cells, force_B);
                    put_vector(cells, wrench.net_torque_P);
                    put_vector(cells, angular_acceleration_P);
                    put_stroke(cells, geometry, state.length);
                    if (!force_B.allFinite() || !wrench.net_torque_P.allFinite()) {
                      message = "the force or torque is not a finite number";
                      return false;
                    }
                    return true;
                  });
}

// ---------------------------------------------------------------------------------------------
// tmbs rates

int run_rates(const CommandContext& context, const PoseOptions& options) {
  std::string error;
  std::array<InputGroup, 2> groups = {InputGroup{kPoseColumns, "--pose", std::nullopt},
                                      InputGroup{kRateColumns, "--rates", std::nullopt}};
  if (!parse_optional_six(options.pose, "--pose", groups[0].value, error) ||
      !parse_optional_six(options.second, "--rates", groups[1].value, error)) {
    return usage_error("rates", error);
  }
  const Geometry& geometry = context.config.geometry;
  std::vector<Column> columns = pose_columns();
  add_six(columns, std::span(kRateColumns).first(3), "rad/s", 6);
  add_six(columns, std::span(kRateColumns).last(3), "in/s", 4);
  for (int i = 1; i <= kActuatorCount; ++i) {
    for (const char axis : {'X', 'Y', 'Z'}) {
      columns.push_back({fmt::format("SV{}{}", i, axis), "in/s", 4});
    }
  }
  add_six(columns, std::array<std::string_view, 6>{"LD1", "LD2", "LD3", "LD4", "LD5", "LD6"},
          "in/s", 4);
  add_stroke_column(columns, geometry);
  return run_rows(
      "rates", options.common, groups, std::move(columns),
      [&geometry](std::span<const Vector6d> in, CellCursor& cells, std::string& message) {
        const ActuatorState state = actuator_state(geometry, Pose::from_vector(in[0]));
        const ActuatorRates rates =
            actuator_rates(geometry, state, in[1].head<3>(), in[1].tail<3>());
        put_vector(cells, in[0]);
        put_vector(cells, in[1]);
        for (int i = 0; i < kActuatorCount; ++i) {
          put_vector(cells, rates.v_BPi_B.col(i));
        }
        put_vector(cells, rates.length_rate);
        put_stroke(cells, geometry, state.length);
        if (!rates.length_rate.allFinite()) {
          message = "the actuator rates are not finite numbers";
          return false;
        }
        return true;
      });
}

// ---------------------------------------------------------------------------------------------
// tmbs jacobian

int run_jacobian(const CommandContext& context, const PoseOptions& options) {
  std::string error;
  std::array<InputGroup, 1> groups = {InputGroup{kPoseColumns, "--pose", std::nullopt}};
  if (!parse_optional_six(options.pose, "--pose", groups[0].value, error)) {
    return usage_error("jacobian", error);
  }
  const Geometry& geometry = context.config.geometry;
  const MassProperties& mass = context.config.mass;
  std::vector<Column> columns = pose_columns();
  for (const std::string_view matrix : {"S", "Sinv", "D"}) {
    for (int i = 1; i <= 6; ++i) {
      for (int j = 1; j <= 6; ++j) {
        columns.push_back({fmt::format("{}{}{}", matrix, i, j), "", 4});
      }
    }
  }
  columns.push_back({"cond_S", "", 4});
  add_six(columns, std::array<std::string_view, 6>{"DE1", "DE2", "DE3", "DE4", "DE5", "DE6"}, "",
          4);
  add_stroke_column(columns, geometry);
  const std::size_t result_count = columns.size() + 1;  // and the status
  const TextBlockFunction text_block =
      [result_count](fmt::memory_buffer& out, std::span<const Column> all, const Cell* cells) {
        const std::size_t first = all.size() - result_count;  // after the passed-through columns
        const auto number = [&](std::size_t k) { return std::get<double>(cells[first + k]); };
        for (std::size_t p = 0; p < first; ++p) {
          fmt::format_to(std::back_inserter(out), "{} = {}  ", all[p].name,
                         std::get<std::string_view>(cells[p]));
        }
        fmt::format_to(std::back_inserter(out),
                       "EUx = {:.6f}  EUy = {:.6f}  EUz = {:.6f} [rad]  X = {:.4f}  Y = {:.4f}  "
                       "Z = {:.4f} [in]\n",
                       number(0), number(1), number(2), number(3), number(4), number(5));
        const char* titles[] = {"S MATRIX (Eq 35-38)", "S INVERSE MATRIX (Jacobian, Eq 39)",
                                "D MATRIX (Eq 40-43)"};
        for (std::size_t m = 0; m < 3; ++m) {
          fmt::format_to(std::back_inserter(out), "{}\n", titles[m]);
          for (std::size_t i = 0; i < 6; ++i) {
            for (std::size_t j = 0; j < 6; ++j) {
              fmt::format_to(std::back_inserter(out), " {:>14.6g}", number(6 + 36 * m + 6 * i + j));
            }
            out.push_back('\n');
          }
        }
        fmt::format_to(std::back_inserter(out), "cond(S) = {:.6g}\neigenvalues of D:", number(114));
        for (std::size_t k = 0; k < 6; ++k) {
          fmt::format_to(std::back_inserter(out), " {:.6g}", number(115 + k));
        }
        fmt::format_to(std::back_inserter(out), "\nstatus: {}\n\n",
                       std::get<std::string_view>(cells[all.size() - 1]));
      };
  return run_rows(
      "jacobian", options.common, groups, std::move(columns),
      [&geometry, &mass](std::span<const Vector6d> in, CellCursor& cells, std::string& message) {
        const ActuatorState state = actuator_state(geometry, Pose::from_vector(in[0]));
        const RateMatrices matrices =
            rate_matrices(geometry, state, mass.inertia_P, mass.mass_menu);
        put_vector(cells, in[0]);
        const auto put_matrix = [&cells](const Matrix6d& matrix) {
          for (int i = 0; i < 6; ++i) {
            put_vector(cells, matrix.row(i));
          }
        };
        put_matrix(matrices.S);
        put_matrix(matrices.S_inv);
        put_matrix(matrices.D);
        const double cond_S = condition_number(matrices.S);
        cells.put(cond_S);
        if (matrices.status != Status::kOk) {
          put_vector(cells, Vector6d::Constant(std::numeric_limits<double>::quiet_NaN()));
          put_stroke(cells, geometry, state.length);
          message =
              state.length.allFinite()
                  ? fmt::format("S is singular (condition number {:.3g}): no S^-1 or D", cond_S)
                  : std::string("the lengths are not finite numbers: no S, S^-1 or D");
          return false;
        }
        // D is symmetric positive definite where S is regular; eigenvalues ascending.
        const Eigen::SelfAdjointEigenSolver<Matrix6d> solver(matrices.D, Eigen::EigenvaluesOnly);
        put_vector(cells, solver.eigenvalues());
        put_stroke(cells, geometry, state.length);
        return true;
      },
      text_block);
}

// ---------------------------------------------------------------------------------------------
// tmbs pose

struct PoseFromLengthsOptions {
  CommonOptions common;
  std::string lengths;
  std::string tolerance;
  int max_iterations = 100;
  int iterations = -1;  // fixed-count mode when >= 0
  std::string initial_guess;
  bool cold = false;
  std::string solver = "fast";  // "fast" or "faithful"
};

int run_pose(const CommandContext& context, const PoseFromLengthsOptions& options) {
  std::string error;
  std::array<InputGroup, 1> groups = {InputGroup{kLengthColumns, "--lengths", std::nullopt}};
  if (!parse_optional_six(options.lengths, "--lengths", groups[0].value, error)) {
    return usage_error("pose", error);
  }
  ForwardKinematicsOptions solve;
  solve.max_iterations = options.max_iterations;
  if (options.iterations >= 0) {
    solve.mode = IterationMode::kFixedCount;
    solve.iteration_count = options.iterations;
  }
  if (!options.tolerance.empty()) {
    const bool six = options.tolerance.find(',') != std::string::npos;
    if (six ? !parse_vector6(options.tolerance, "--tolerance", solve.epsilon, error)
            : !parse_values(options.tolerance, "--tolerance",
                            std::span<double>(solve.epsilon.data(), 1), error)) {
      return usage_error("pose", error);
    }
    if (!six) {
      solve.epsilon.setConstant(solve.epsilon(0));
    }
    if (!(solve.epsilon.array() > 0.0).all()) {
      return usage_error("pose", "--tolerance: every value must be positive");
    }
  }
  // Both solvers give the same pose to 1e-12 (tests/unit/batch_forward_kinematics_test.cpp);
  // the faithful one is the menu's, update for update.
  using Solver = ForwardKinematicsResult (*)(const Geometry&, const Vector6d&, const Vector6d&,
                                             const ForwardKinematicsOptions&);
  const Solver solve_lengths = options.solver == "faithful"
                                   ? Solver{&solve_forward_kinematics}
                                   : Solver{&solve_forward_kinematics_fast};
  const Geometry& geometry = context.config.geometry;
  std::optional<Vector6d> initial_w;
  if (!options.initial_guess.empty()) {
    Vector6d guess;
    if (!parse_vector6(options.initial_guess, "--initial-guess", guess, error)) {
      return usage_error("pose", error);
    }
    initial_w = unknowns_from_pose(geometry, Pose::from_vector(guess));
  }

  std::vector<Column> columns;
  add_six(columns, kLengthColumns, "in", 4);
  std::vector<Column> pose = pose_columns();
  columns.insert(columns.end(), pose.begin(), pose.end());
  columns.push_back({"iterations", "", 0});
  columns.push_back({"residual", "in^2", 3, true});
  columns.push_back({"converged", "", 0});
  add_stroke_column(columns, geometry);

  // A trajectory: each solve starts from the previous row's pose (the report's plan for its
  // simulation), unless --cold or the previous row failed.
  std::optional<Vector6d> previous_w;
  const bool warm = !options.cold;
  return run_rows(
      "pose", options.common, groups, std::move(columns),
      [&](std::span<const Vector6d> in, CellCursor& cells, std::string& message) {
        const Vector6d& length = in[0];
        const Vector6d cold_start = initial_w ? *initial_w : original_initial_guess(length);
        const auto usable = [](const ForwardKinematicsResult& r) {
          return r.status == Status::kOk && r.w(5) > 0.0;
        };
        ForwardKinematicsResult result =
            solve_lengths(geometry, length, warm && previous_w ? *previous_w : cold_start, solve);
        if (warm && previous_w && !usable(result)) {
          // A jump in the trajectory: solve again from the initial guess, and count
          // the updates of both solves.
          const int warm_iterations = result.iterations;
          result = solve_lengths(geometry, length, cold_start, solve);
          result.iterations += warm_iterations;
        }
        const bool converged = result.status == Status::kOk &&
                               (result.last_step.array().abs() < solve.epsilon.array()).all();
        put_vector(cells, length);
        // No pose for a failed row (nan in CSV, null in JSON): its last iterate is not a
        // solution and must not be read as one.
        put_vector(cells, usable(result)
                              ? result.pose.to_vector()
                              : Vector6d::Constant(std::numeric_limits<double>::quiet_NaN()));
        cells.put(static_cast<long long>(result.iterations));
        cells.put(result.residual.cwiseAbs().maxCoeff());
        cells.put(converged);
        put_stroke(cells, geometry, length);
        if (result.status != Status::kOk && result.status != Status::kBelowBase) {
          message = fmt::format("no pose: {} after {} iterations", describe(result.status),
                                result.iterations);
          return false;
        }
        if (result.status == Status::kBelowBase || !(result.w(5) > 0.0)) {
          message = "no pose: the solution has the platform at or below the base plane";
          return false;
        }
        previous_w = result.w;
        return true;
      });
}

constexpr const char* kLengthsExample = R"(
Example (report Table 5-2, EUx = 0.349 rad):
  tmbs lengths --pose 0.349,0,0,0,0,0
  tmbs lengths --input poses.csv --format json
where poses.csv has a header row EUx,EUy,EUz,X,Y,Z; other columns are passed through.
Output: the pose, lengths L1..L6 and leg commands CMD1..CMD6 = L - DNEUTRAL [in].)";

constexpr const char* kWrenchExample = R"(
Example (equal forces at the neutral pose: no torque):
  tmbs wrench --pose 0,0,0,0,0,0 --forces 1000,1000,1000,1000,1000,1000
  tmbs wrench --input rows.csv --weight      (columns EUx..Z and Q1..Q6)
Output: FX, FY, FZ [lb] in the base frame, TX, TY, TZ [in lb] in the platform frame,
ANGACX..Z = T / I [rad/s^2]. --weight subtracts mass_dynamics * gravity from FZ (Eq 12).)";

constexpr const char* kRatesExample = R"(
Example:
  tmbs rates --pose 0,0,0,0,0,0 --rates 0.1,0,0,0,0,2
  tmbs rates --input rows.csv                (columns EUx..Z and WX,WY,WZ,VX,VY,VZ)
Rates: WX, WY, WZ [rad/s] in the platform frame, VX, VY, VZ [in/s] in the base frame.
Output: swivel point velocities SV1X..SV6Z and actuator rates LD1..LD6 [in/s].)";

constexpr const char* kJacobianExample = R"(
Example:
  tmbs jacobian --pose 0.349,0,0,0,0,0 --format json
Output: S (S11..S66, row-major), S^-1 (Sinv11..), D = S^-T diag(I, m) S^-1 (D11..),
cond_S (2-norm condition number of S) and the eigenvalues DE1..DE6 of D, ascending.
A row where S is singular fails (status 1): S is printed, S^-1 and D are nan.)";

constexpr const char* kPoseExample = R"(
Example (report Table 5-2):
  tmbs pose --lengths 136.6,137.9,157.9,162.7,186.1,180.9
  tmbs lengths --input poses.csv | tmbs pose --input -
Over rows (a trajectory) each solve starts from the previous row's pose, unless --cold.
Output: the pose, the iterations, the residual max |F_i| [in^2] and whether it converged;
a row without a pose is marked in the status column and the exit status is 1.)";

}  // namespace

void add_batch_commands(CLI::App& app, CommandContext& context) {
  {
    auto options = std::make_shared<PoseOptions>();
    auto* command = app.add_subcommand("lengths", "Pose to actuator lengths and leg commands");
    command->add_option("-p,--pose", options->pose, "EUx,EUy,EUz [rad],X,Y,Z [in]");
    add_common_options(command, options->common, context);
    command->footer(kLengthsExample);
    command->callback([&context, options] {
      context.run = [options](const CommandContext& ctx) { return run_lengths(ctx, *options); };
    });
  }
  {
    auto options = std::make_shared<PoseOptions>();
    auto* command =
        app.add_subcommand("wrench", "Pose and actuator forces to net force and torque");
    command->add_option("-p,--pose", options->pose, "EUx,EUy,EUz [rad],X,Y,Z [in]");
    command->add_option("-q,--forces", options->second, "Q1..Q6, actuator forces [lb]");
    command->add_flag("--weight", options->weight,
                      "Subtract the weight mass_dynamics * gravity from FZ (Eq 12)");
    add_common_options(command, options->common, context);
    command->footer(kWrenchExample);
    command->callback([&context, options] {
      context.run = [options](const CommandContext& ctx) { return run_wrench(ctx, *options); };
    });
  }
  {
    auto options = std::make_shared<PoseOptions>();
    auto* command = app.add_subcommand(
        "rates", "Pose and platform rates to swivel point velocities and actuator rates");
    command->add_option("-p,--pose", options->pose, "EUx,EUy,EUz [rad],X,Y,Z [in]");
    command->add_option("-r,--rates", options->second,
                        "WX,WY,WZ [rad/s, platform frame],VX,VY,VZ [in/s, base frame]");
    add_common_options(command, options->common, context);
    command->footer(kRatesExample);
    command->callback([&context, options] {
      context.run = [options](const CommandContext& ctx) { return run_rates(ctx, *options); };
    });
  }
  {
    auto options = std::make_shared<PoseOptions>();
    auto* command = app.add_subcommand(
        "jacobian", "S, S^-1 and D at a pose, the condition number of S, the eigenvalues of D");
    command->add_option("-p,--pose", options->pose, "EUx,EUy,EUz [rad],X,Y,Z [in]");
    add_common_options(command, options->common, context);
    command->footer(kJacobianExample);
    command->callback([&context, options] {
      context.run = [options](const CommandContext& ctx) { return run_jacobian(ctx, *options); };
    });
  }
  {
    auto options = std::make_shared<PoseFromLengthsOptions>();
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
    add_common_options(command, options->common, context);
    command->footer(kPoseExample);
    command->callback([&context, options] {
      context.run = [options](const CommandContext& ctx) { return run_pose(ctx, *options); };
    });
  }
}

}  // namespace tmbs::cli
