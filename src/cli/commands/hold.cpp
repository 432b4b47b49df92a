// tmbs hold: the six actuator forces that hold the platform at rest at a pose against its
// weight (Eq 12-15 solved for Q).

#include <array>
#include <cstdio>
#include <cstring>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "tmbs/app/dynamics_output.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/output.hpp"
#include "tmbs/io/table_writer.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/motion/dynamics.hpp"

namespace tmbs::cli {
namespace {

struct HoldArguments {
  std::string pose;
  std::string format = "auto";
  std::string columns;
  bool degrees = false;
};

/// Text on a terminal without --columns: the forces and the lengths.
constexpr std::array<std::string_view, 12> kHoldTerminalColumns = {
    "Q1", "Q2", "Q3", "Q4", "Q5", "Q6", "L1", "L2", "L3", "L4", "L5", "L6"};

int run_hold(const CommandContext& context, const HoldArguments& arguments) {
  const Result<io::OutputFormat> format = choose_format(arguments.format);
  if (!format) {
    return usage_error("hold", format.message());
  }
  std::vector<io::Column> columns = app::hold_columns();
  if (arguments.degrees) {
    io::show_in_degrees(columns);
  }
  Result<std::vector<std::size_t>> shown =
      choose_columns("hold", arguments.columns, columns, *format, kHoldTerminalColumns);
  if (!shown) {
    return usage_error("hold", shown.message());
  }
  Vector6d pose_vector = Vector6d::Zero();
  if (!arguments.pose.empty()) {
    if (auto parsed =
            io::parse_values(arguments.pose, "--pose", std::span<double>(pose_vector.data(), 6));
        !parsed) {
      return usage_error("hold", parsed.message());
    }
    io::pose_option_in_tmbs_units(std::span<double, 6>(pose_vector.data(), 6), arguments.degrees,
                                  "--pose");
  }
  const Platform& config = context.platform;
  const Pose pose = Pose::from_vector(pose_vector);
  if (config.geometry.hgt + pose.offset.z() <= 0.0) {
    // A pose like any other that has no answer (as lengths marks it): a failed result.
    tmbs::io::message(
        "tmbs hold: the pose puts the platform origin at or below the base plane (HGT + Z = {} "
        "in): no forces hold it there",
        config.geometry.hgt + pose.offset.z());
    return kExitSomeRowsFailed;
  }
  const HoldForces hold = hold_forces(config.geometry, config.mass, pose);
  if (hold.status != Status::kOk) {
    tmbs::io::message(
        "tmbs hold: the actuators cannot hold the platform at this pose: {} (the "
        "wrench matrix W of Eq 12-15 has reciprocal condition {:.3g})",
        describe(hold.status), hold.reciprocal_condition);
    return kExitSomeRowsFailed;
  }
  io::TableWriter writer(stdout, *format, columns, std::move(*shown));
  writer.write_row(app::hold_cells(hold));
  writer.finish();
  if (writer.failed()) {
    return usage_error(
        "hold", fmt::format("cannot write the output: {}", std::strerror(writer.error_number())));
  }
  if (auto written = io::finish_output(stdout); !written) {
    return usage_error("hold", written.message());
  }
  return kExitOk;
}

}  // namespace

void add_hold_command(CLI::App& app, CommandContext& context) {
  auto hold_arguments = std::make_shared<HoldArguments>();
  auto* hold = app.add_subcommand(
      "hold",
      "The six actuator forces that hold the platform at rest at a pose against its weight "
      "(Eq 12-15 solved for Q), with the pose's actuator lengths");
  hold->footer(
      "Columns: Q1..Q6 [lb], L1..L6 [in], DL1..DL6 = L - DNEUTRAL [in]. Exit status 0, 1 when "
      "the wrench matrix is singular at the pose or the pose is below the base, 2 for a usage "
      "error or an output that cannot be written.\n\nExample:\n  tmbs hold --pose "
      "0,0,0,0,0,10 --format csv");
  hold->add_option("-p,--pose", hold_arguments->pose,
                   "Pose EUx,EUy,EUz [rad],X,Y,Z [in] (default neutral)");
  add_degrees_option(hold, hold_arguments->degrees);
  add_format_option(hold, hold_arguments->format);
  add_columns_option(hold, hold_arguments->columns);
  add_config_option(hold, context);
  hold->callback([&context, hold_arguments] {
    context.run = [hold_arguments](const CommandContext& ctx) {
      return run_hold(ctx, *hold_arguments);
    };
  });
}

}  // namespace tmbs::cli
