// tmbs jacobian: S, S^-1 and D at a pose (the menu's option 4), the condition number of S and
// the eigenvalues of D, over one pose or the rows of a CSV file.

#include <limits>
#include <memory>

#include <Eigen/Eigenvalues>

#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/row_engine.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"

namespace tmbs::cli {
namespace {

struct JacobianOptions {
  CommonOptions common;
  std::string pose;
};

/// The result cells of a row, in order: the pose, S, S^-1 and D row-major, cond(S), the
/// eigenvalues of D, then the optional within_stroke flag and the status.
constexpr std::size_t kPoseCell = 0;
constexpr std::size_t kMatrixCells = 36;
constexpr std::size_t kMatrixCount = 3;  // S, S^-1, D
constexpr std::size_t kFirstMatrixCell = kPoseCell + 6;
constexpr std::size_t kConditionCell = kFirstMatrixCell + kMatrixCount * kMatrixCells;
constexpr std::size_t kFirstEigenvalueCell = kConditionCell + 1;
constexpr std::size_t kMassCell = kFirstEigenvalueCell + 6;

/// The text layout of one row: the pose, the three matrices as 6x6 blocks, cond(S), the
/// eigenvalues of D and the status.
void jacobian_text_block(fmt::memory_buffer& out, const RowView& row) {
  const auto number = [&row](std::size_t k) { return std::get<double>(row.results[k]); };
  for (std::size_t p = 0; p < row.passthrough.size(); ++p) {
    fmt::format_to(std::back_inserter(out), "{} = {}  ", row.passthrough_columns[p].name,
                   std::get<std::string_view>(row.passthrough[p]));
  }
  fmt::format_to(std::back_inserter(out),
                 "EUx = {:.6f}  EUy = {:.6f}  EUz = {:.6f} [{}]  X = {:.4f}  Y = {:.4f}  "
                 "Z = {:.4f} [in]\n",
                 number(kPoseCell), number(kPoseCell + 1), number(kPoseCell + 2),
                 row.result_columns[kPoseCell].unit, number(kPoseCell + 3), number(kPoseCell + 4),
                 number(kPoseCell + 5));
  const std::string titles[kMatrixCount] = {
      "S MATRIX (Eq 35-38)", "S INVERSE MATRIX (Jacobian, Eq 39)",
      fmt::format("D MATRIX (Eq 40-43), with the platform's mass m = {} lb s^2/in "
                  "(mass_dynamics; the menu's option 4 uses mass_menu)",
                  number(kMassCell))};
  for (std::size_t m = 0; m < kMatrixCount; ++m) {
    fmt::format_to(std::back_inserter(out), "{}\n", titles[m]);
    const std::size_t first = kFirstMatrixCell + m * kMatrixCells;
    for (std::size_t i = 0; i < 6; ++i) {
      for (std::size_t j = 0; j < 6; ++j) {
        fmt::format_to(std::back_inserter(out), " {:>14.6g}", number(first + 6 * i + j));
      }
      out.push_back('\n');
    }
  }
  fmt::format_to(std::back_inserter(out),
                 "cond(S) = {:.6g}\neigenvalues of D:", number(kConditionCell));
  for (std::size_t k = 0; k < 6; ++k) {
    fmt::format_to(std::back_inserter(out), " {:.6g}", number(kFirstEigenvalueCell + k));
  }
  fmt::format_to(std::back_inserter(out), "\nstatus: {}\n\n",
                 std::get<std::string_view>(row.results.back()));
}

int run_jacobian(const CommandContext& context, const JacobianOptions& options) {
  auto pose = parse_optional_six(options.pose, "--pose");
  if (!pose) {
    return usage_error("jacobian", pose.message());
  }
  const std::array<InputGroup, 1> groups = {InputGroup{kPoseColumns, "--pose", *pose}};
  const Geometry& geometry = context.platform.geometry;
  const MassProperties& mass = context.platform.mass;
  std::vector<Column> columns = pose_columns();
  for (const std::string_view matrix : {"S", "Sinv", "D"}) {
    for (int i = 1; i <= 6; ++i) {
      for (int j = 1; j <= 6; ++j) {
        columns.push_back({fmt::format("{}{}{}", matrix, i, j), "", 4});
      }
    }
  }
  columns.push_back({"cond_S", "", 4});
  add_columns(columns, std::array<std::string_view, 6>{"DE1", "DE2", "DE3", "DE4", "DE5", "DE6"},
              "", 4);
  // D with the platform's mass (mass_dynamics, as the dynamics use it; the menu's option 4
  // uses mass_menu), named in the column D_mass.
  columns.push_back({"D_mass", "lb s^2/in", 4});
  const Result<ActuatorLimits> stroke = length_limits(context.platform.limits);
  add_stroke_column(columns, *stroke);
  return run_rows(
      "jacobian", options.common, groups, std::move(columns),
      [&geometry, &mass, &stroke](std::span<const Vector6d> in, CellCursor& cells,
                                  std::string& message) {
        const ActuatorState state = actuator_state(geometry, Pose::from_vector(in[0]));
        const RateMatrices matrices =
            rate_matrices(geometry, state, mass.inertia_P, mass.mass_dynamics);
        cells.put_vector(in[0]);
        const auto put_matrix = [&cells](const Matrix6d& matrix) {
          for (int i = 0; i < 6; ++i) {
            cells.put_vector(matrix.row(i));
          }
        };
        put_matrix(matrices.S);
        put_matrix(matrices.S_inv);
        put_matrix(matrices.D);
        const double cond_S = condition_number(matrices.S);
        cells.put(cond_S);
        if (matrices.status != Status::kOk) {
          cells.put_vector(Vector6d::Constant(std::numeric_limits<double>::quiet_NaN()));
          cells.put(mass.mass_dynamics);
          put_stroke(cells, *stroke, state.length, message);
          message =
              state.length.allFinite()
                  ? fmt::format("S is singular (condition number {:.3g}): no S^-1 or D", cond_S)
                  : std::string("the lengths are not finite numbers: no S, S^-1 or D");
          return false;
        }
        // D is symmetric positive definite where S is regular; eigenvalues ascending.
        const Eigen::SelfAdjointEigenSolver<Matrix6d> solver(matrices.D, Eigen::EigenvaluesOnly);
        cells.put_vector(solver.eigenvalues());
        cells.put(mass.mass_dynamics);
        return put_stroke(cells, *stroke, state.length, message);
      },
      jacobian_text_block);
}

constexpr const char* kJacobianExample = R"(
Example:
  tmbs jacobian --pose 0.349,0,0,0,0,0 --format json
Output: S (S11..S66, row-major), S^-1 (Sinv11..), D = S^-T diag(I, m) S^-1 (D11..),
cond_S (2-norm condition number of S), the eigenvalues DE1..DE6 of D, ascending, and
D_mass, the mass m of D: the platform's (mass_dynamics, 192 lb s^2/in by default, as the
dynamics use it; the menu's option 4 uses mass_menu, 468.75).
A row where S is singular fails (status 1): S is printed, S^-1 and D are nan.)";

}  // namespace

void add_jacobian_command(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<JacobianOptions>();
  auto* command = app.add_subcommand(
      "jacobian", "S, S^-1 and D at a pose, the condition number of S, the eigenvalues of D");
  command->add_option("-p,--pose", options->pose, "EUx,EUy,EUz [rad],X,Y,Z [in]");
  add_common_options(command, options->common, context);
  command->footer(kJacobianExample);
  command->callback([&context, options] {
    context.run = [options](const CommandContext& ctx) { return run_jacobian(ctx, *options); };
  });
}

}  // namespace tmbs::cli
