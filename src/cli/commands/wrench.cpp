// tmbs wrench: pose and actuator forces to the net force and torque on the platform (the
// menu's option 2), over one value or the rows of a CSV file.

#include <array>
#include <memory>

#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/row_engine.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/kinematics/statics.hpp"
#include "tmbs/model/validity.hpp"

namespace tmbs::cli {
namespace {

constexpr std::array<std::string_view, 6> kForceColumns = {"Q1", "Q2", "Q3", "Q4", "Q5", "Q6"};

struct WrenchOptions {
  CommonOptions common;
  std::string pose;
  std::string forces;
  bool weight = false;
};

int run_wrench(const CommandContext& context, const WrenchOptions& options) {
  auto pose = parse_optional_six(options.pose, "--pose");
  if (!pose) {
    return usage_error("wrench", pose.message());
  }
  auto forces = parse_optional_six(options.forces, "--forces");
  if (!forces) {
    return usage_error("wrench", forces.message());
  }
  const std::array<InputGroup, 2> groups = {InputGroup{kPoseColumns, "--pose", *pose},
                                            InputGroup{kForceColumns, "--forces", *forces}};
  const Geometry& geometry = context.platform.geometry;
  const MassProperties& mass = context.platform.mass;
  std::vector<Column> columns = pose_columns();
  add_columns(columns, kForceColumns, "lb", 4);
  add_columns(columns, std::array<std::string_view, 3>{"FX", "FY", "FZ"}, "lb", 6);
  add_columns(columns, std::array<std::string_view, 3>{"TX", "TY", "TZ"}, "in lb", 6);
  add_columns(columns, std::array<std::string_view, 3>{"ANGACX", "ANGACY", "ANGACZ"}, "rad/s^2", 8);
  const Result<ActuatorLimits> stroke = length_limits(context.platform.limits);
  add_stroke_column(columns, *stroke);
  const bool weight = options.weight;
  return run_rows("wrench", options.common, groups, std::move(columns),
                  [&geometry, &mass, weight, &stroke](std::span<const Vector6d> in,
                                                      CellCursor& cells, std::string& message) {
                    const ActuatorState state = actuator_state(geometry, Pose::from_vector(in[0]));
                    const PlatformWrench wrench = platform_wrench(geometry, state, in[1]);
                    const Eigen::Vector3d force_B =
                        weight ? net_force_with_weight_B(wrench, mass.mass_dynamics, mass.gravity)
                               : wrench.net_force_B;
                    const Eigen::Vector3d angular_acceleration_P =
                        tmbs::angular_acceleration_P(wrench, mass);
                    cells.put_vector(in[0]);
                    cells.put_vector(in[1]);
                    cells.put_vector(force_B);
                    cells.put_vector(wrench.net_torque_P);
                    cells.put_vector(angular_acceleration_P);
                    const bool within = put_stroke(cells, *stroke, state.length, message);
                    if (actuator_state_status(state) != Status::kOk) {
                      message = kLengthsNotFinite;
                      return false;
                    }
                    if (!force_B.allFinite() || !wrench.net_torque_P.allFinite()) {
                      message = "the force or torque is not a finite number";
                      return false;
                    }
                    return within;
                  });
}

constexpr const char* kWrenchExample = R"(
Example (equal forces at the neutral pose: no torque):
  tmbs wrench --pose 0,0,0,0,0,0 --forces 1000,1000,1000,1000,1000,1000
  tmbs wrench --input rows.csv --weight      (columns EUx..Z and Q1..Q6)
Output: FX, FY, FZ [lb] in the base frame, TX, TY, TZ [in lb] in the platform frame,
ANGACX..Z = T / I [rad/s^2]. --weight subtracts mass_dynamics * gravity from FZ (Eq 12).)";

/// Text on a terminal without --columns: the wrench, the angular acceleration and the status.
constexpr std::array<std::string_view, 10> kWrenchTerminalColumns = {
    "FX", "FY", "FZ", "TX", "TY", "TZ", "ANGACX", "ANGACY", "ANGACZ", "status"};

}  // namespace

void add_wrench_command(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<WrenchOptions>();
  auto* command = app.add_subcommand("wrench", "Pose and actuator forces to net force and torque");
  command->add_option("-p,--pose", options->pose, "EUx,EUy,EUz [rad],X,Y,Z [in]");
  command->add_option("-q,--forces", options->forces, "Q1..Q6, actuator forces [lb]");
  command->add_flag("--weight", options->weight,
                    "Subtract the weight mass_dynamics * gravity from FZ (Eq 12)");
  options->common.terminal_columns = kWrenchTerminalColumns;
  add_common_options(command, options->common, context);
  command->footer(kWrenchExample);
  command->callback([&context, options] {
    context.run = [options](const CommandContext& ctx) { return run_wrench(ctx, *options); };
  });
}

}  // namespace tmbs::cli
