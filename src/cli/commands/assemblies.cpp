// tmbs assemblies: every real assembly mode (pose) for six actuator lengths, over one set of
// lengths or the rows of a CSV file, one output row per mode, each certified by Krawczyk's
// interval test and the one `tmbs pose --cold` returns marked.

#include <algorithm>
#include <array>
#include <limits>
#include <memory>

#include "tmbs/app/pose_rows.hpp"
#include "tmbs/assembly/assemblies.hpp"
#include "tmbs/certify/pose_solve.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/row_engine.hpp"

namespace tmbs::cli {
namespace {

struct AssembliesOptions {
  CommonOptions common;
  std::string lengths;
};

/// The modes of the current input row and the next one to write.
struct ModeRows {
  LengthCheck check;
  AssemblyModes modes;
  int next = 0;
};

/// The columns after the input's: the mode, its pose and what is known of it.
std::vector<Column> assemblies_columns() {
  std::vector<Column> columns;
  add_columns(columns, kLengthColumns, "in", 4);
  columns.push_back({"mode", "", 0});
  const std::vector<Column> pose = pose_columns();
  columns.insert(columns.end(), pose.begin(), pose.end());
  columns.push_back({"residual", "in", 3, true});
  columns.push_back({"cond_S", "", 2});
  columns.push_back({"above_base", "", 0});
  app::add_certificate_columns(columns);
  columns.push_back({"nearest", "", 0});
  columns.push_back({"path_failures", "", 0});
  return columns;
}

int run_assemblies(const CommandContext& context, const AssembliesOptions& options) {
  auto lengths = parse_optional_six(options.lengths, "--lengths");
  if (!lengths) {
    return usage_error("assemblies", lengths.message());
  }
  const Geometry& geometry = context.platform.geometry;
  const std::array<InputGroup, 1> groups = {InputGroup{kLengthColumns, "--lengths", *lengths}};
  const auto solver = std::make_shared<const AssemblySolver>(geometry);
  const auto setup = std::make_shared<const PoseRowSetup>(make_pose_row_setup(geometry));
  const auto state = std::make_shared<ModeRows>();
  // Lengths that no pose can have (check_lengths) are refused before any path is tracked.
  const RowCountFunction count = [solver, setup, state](std::span<const Vector6d> in) {
    state->check = check_lengths(*setup, in[0]);
    state->modes =
        state->check.problem == LengthProblem::kNone ? solver->solve(in[0]) : AssemblyModes{};
    state->next = 0;
    return static_cast<std::size_t>(std::max(state->modes.count, 1));
  };
  return run_rows(
      "assemblies", options.common, groups, assemblies_columns(),
      [state](std::span<const Vector6d> in, CellCursor& cells, std::string& message) {
        const AssemblyModes& modes = state->modes;
        cells.put_vector(in[0]);
        message = app::assemblies_failure(state->check, modes, in[0]);
        if (modes.count == 0) {
          constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
          cells.put(0LL);
          cells.put_vector(Vector6d::Constant(kNaN));
          cells.put(kNaN);
          cells.put(kNaN);
          cells.put(false);
          put_certificate(cells, app::ReportedCertificate{});
          cells.put(false);
          cells.put(static_cast<long long>(modes.path_failures));
          return false;
        }
        const AssemblyMode& mode = modes.modes[static_cast<std::size_t>(state->next++)];
        cells.put(static_cast<long long>(state->next));
        cells.put_vector(mode.pose.to_vector());
        cells.put(mode.residual);
        cells.put(mode.cond_S);
        cells.put(mode.above_base);
        put_certificate(cells, app::report_certificate(mode.certified, mode.certified_radius,
                                                       mode.error_bound));
        cells.put(mode.nearest);
        cells.put(static_cast<long long>(modes.path_failures));
        return message.empty();
      },
      nullptr, count);
}

constexpr const char* kAssembliesExample = R"(
Example (Dietmaier's platform with 40 real modes):
  tmbs assemblies --config data/dietmaier.toml --lengths 1,0.645275,1.086284,1.503439,1.281933,0.771071
  tmbs lengths --pose 0.1,0,0,0,0,10 | tmbs assemblies --input - --format json
Output: one row per real mode (the input row's columns repeated): mode 1..n sorted by the
distance from the neutral pose, |(X, Y, Z)| + r_P * rotation angle [in] (r_P the mean platform
joint radius); the pose (EUx, EUz in (-pi, pi], EUy in [-pi/2, pi/2]); residual = max |L_i - L|
[in]; cond_S; above_base (HGT + Z > 0); certified (Krawczyk's interval test passed: no other
mode lies within unique_within [in] of the pose in X, Y, Z and unique_within / r_max [rad] in
the angles, r_max the largest platform joint radius, and the exact mode is within
error_bound [in] of the printed pose, error_bound / r_max [rad] in the angles; both empty
when not certified); nearest
(the mode tmbs pose --cold returns); path_failures (homotopy path trackings that failed
and were retried, for the row's lengths). Lengths that no pose can have, or without a real mode, give one failed row, and a set
whose paths could not all be tracked says so in its status (exit status 1).)";

/// Text on a terminal without --columns: each assembly's pose, residual, side of the base and
/// status.
constexpr std::array<std::string_view, 10> kAssembliesTerminalColumns = {
    "mode", "EUx", "EUy", "EUz", "X", "Y", "Z", "residual", "above_base", "status"};

}  // namespace

void add_assemblies_command(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<AssembliesOptions>();
  auto* command =
      app.add_subcommand("assemblies", "Every real assembly mode (pose) for six actuator lengths");
  command->add_option("-l,--lengths", options->lengths, "L1,...,L6 [in]");
  options->common.terminal_columns = kAssembliesTerminalColumns;
  add_common_options(command, options->common, context);
  command->footer(kAssembliesExample);
  command->callback([&context, options] {
    context.run = [options](const CommandContext& ctx) { return run_assemblies(ctx, *options); };
  });
}

}  // namespace tmbs::cli
