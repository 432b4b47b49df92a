// tmbs lengths: pose to actuator lengths and leg commands (the menu's option 1), over one pose
// or the rows of a CSV file.

#include <array>
#include <memory>

#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/row_engine.hpp"
#include "tmbs/fast/batch.hpp"

namespace tmbs::cli {
namespace {

struct LengthsOptions {
  CommonOptions common;
  std::string pose;
  std::string stroke;  // --stroke MIN,MAX
};

int run_lengths(const CommandContext& context, const LengthsOptions& options) {
  auto pose = parse_optional_six(options.pose, "--pose");
  if (!pose) {
    return usage_error("lengths", pose.message());
  }
  const std::array<InputGroup, 1> groups = {InputGroup{kPoseColumns, "--pose", *pose}};
  const Geometry& geometry = context.platform.geometry;
  std::vector<Column> columns = pose_columns();
  add_columns(columns, kLengthColumns, "in", 4);
  add_columns(columns,
              std::array<std::string_view, 6>{"CMD1", "CMD2", "CMD3", "CMD4", "CMD5", "CMD6"}, "in",
              4);
  const auto given = parse_stroke_option(options.stroke);
  if (!given) {
    return usage_error("lengths", given.message());
  }
  const Result<ActuatorLimits> stroke =
      length_limits(context.platform.limits, *given, app::Spelling::command_line());
  if (!stroke) {
    return usage_error("lengths", stroke.message());
  }
  add_stroke_column(columns, *stroke);
  return run_rows(
      "lengths", options.common, groups, std::move(columns),
      [&geometry, &stroke](std::span<const Vector6d> in, CellCursor& cells, std::string& message) {
        // Eq 6-9 by the batched core, the numbers of tmbs.lengths to the bit (a pose's lengths
        // do not depend on its place in a batch: the lanes are independent and the core is
        // built without contraction); the leg commands as ACTUATOR computes them.
        const Pose row_pose = Pose::from_vector(in[0]);
        Vector6d length;
        (void)actuator_lengths_batch(geometry, std::span<const Pose>(&row_pose, 1),
                                     std::span<Vector6d>(&length, 1));
        cells.put_vector(in[0]);
        cells.put_vector(length);
        cells.put_vector((length.array() - geometry.dneutral).matrix());
        const bool within = put_stroke(cells, *stroke, length, message);
        if (!length.allFinite()) {
          message = kLengthsNotFinite;
          return false;
        }
        return within;
      });
}

constexpr const char* kLengthsExample = R"(
Example (report Table 5-2, EUx = 0.349 rad):
  tmbs lengths --pose 0.349,0,0,0,0,0
  tmbs lengths --input poses.csv --format json
  tmbs lengths --input poses.csv --columns L1,L2,L3,L4,L5,L6,status
where poses.csv has a header row EUx,EUy,EUz,X,Y,Z; other columns are passed through.
Output: the pose, lengths L1..L6 and leg commands CMD1..CMD6 = L - DNEUTRAL [in]; text on a
terminal shows the pose, L1..L6 and status (--columns all: every column). Where length
limits are given (--stroke, or min_length/max_length in the configuration's [limits] or
[geometry.stroke]), within_stroke says whether every length is within them, and a row
outside fails (its status names the lengths; exit status 1).)";

/// Text on a terminal without --columns: the pose, its lengths, the stroke flag and the status.
constexpr std::array<std::string_view, 14> kLengthsTerminalColumns = {
    "EUx", "EUy", "EUz",           "X",     "Y", "Z", "L1", "L2", "L3", "L4",
    "L5",  "L6",  "within_stroke", "status"};

}  // namespace

void add_lengths_command(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<LengthsOptions>();
  auto* command = app.add_subcommand("lengths", "Pose to actuator lengths and leg commands");
  command->add_option("-p,--pose", options->pose, "EUx,EUy,EUz [rad],X,Y,Z [in]");
  command->add_option("--stroke", options->stroke,
                      "Length limits MIN,MAX [in] (over the configuration's [limits] or "
                      "[geometry.stroke]): a row with a length outside fails, exit status 1");
  options->common.terminal_columns = kLengthsTerminalColumns;
  add_common_options(command, options->common, context);
  command->footer(kLengthsExample);
  command->callback([&context, options] {
    context.run = [options](const CommandContext& ctx) { return run_lengths(ctx, *options); };
  });
}

}  // namespace tmbs::cli
