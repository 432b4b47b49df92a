// tmbs hold: the six actuator forces that hold the platform at rest at a pose against its
// weight (Eq 12-15 solved for Q).

#include <cstdio>
#include <memory>
#include <span>
#include <string>

#include <fmt/format.h>

#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/cli/dynamics_output.hpp"
#include "tmbs/dynamics.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/table_writer.hpp"

namespace tmbs::cli {
namespace {

struct HoldArguments {
  std::string pose;
  std::string format = "auto";
};

int run_hold(const CommandContext& context, const HoldArguments& arguments) {
  const Result<io::OutputFormat> format = choose_format(arguments.format);
  if (!format) {
    return usage_error("hold", format.message());
  }
  Vector6d pose_vector = Vector6d::Zero();
  if (!arguments.pose.empty()) {
    if (auto parsed =
            io::parse_values(arguments.pose, "--pose", std::span<double>(pose_vector.data(), 6));
        !parsed) {
      return usage_error("hold", parsed.message());
    }
  }
  const Platform& config = context.platform;
  const Pose pose = Pose::from_vector(pose_vector);
  if (config.geometry.hgt + pose.offset.z() <= 0.0) {
    return usage_error(
        "hold",
        fmt::format(
            "the pose puts the platform origin at or below the base plane (HGT + Z = {} in)",
            config.geometry.hgt + pose.offset.z()));
  }
  const HoldForces hold = hold_forces(config.geometry, config.mass, pose);
  if (hold.status != Status::kOk) {
    fmt::print(stderr,
               "tmbs hold: the actuators cannot hold the platform at this pose: {} (the "
               "wrench matrix W of Eq 12-15 has reciprocal condition {:.3g})\n",
               describe(hold.status), hold.reciprocal_condition);
    return kExitSomeRowsFailed;
  }
  io::TableWriter writer(stdout, *format, hold_columns());
  writer.write_row(hold_cells(hold));
  writer.finish();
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
      "the wrench matrix is singular at the pose, 2 for a usage error.");
  hold->add_option("--pose", hold_arguments->pose,
                   "Pose EUx,EUy,EUz [rad],X,Y,Z [in] (default neutral)");
  add_format_option(hold, hold_arguments->format);
  add_config_option(hold, context);
  hold->callback([&context, hold_arguments] {
    context.run = [hold_arguments](const CommandContext& ctx) {
      return run_hold(ctx, *hold_arguments);
    };
  });
}

}  // namespace tmbs::cli
