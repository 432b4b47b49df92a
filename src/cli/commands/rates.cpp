// tmbs rates: pose and platform rates to swivel point velocities and actuator rates (the
// menu's option 3), over one value or the rows of a CSV file.

#include <array>
#include <memory>

#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/row_engine.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/validity.hpp"

namespace tmbs::cli {
namespace {

constexpr std::array<std::string_view, 6> kRateColumns = {"WX", "WY", "WZ", "VX", "VY", "VZ"};

struct RatesOptions {
  CommonOptions common;
  std::string pose;
  std::string rates;
};

int run_rates(const CommandContext& context, const RatesOptions& options) {
  auto pose = parse_optional_six(options.pose, "--pose");
  if (!pose) {
    return usage_error("rates", pose.message());
  }
  auto rates_given = parse_optional_six(options.rates, "--rates");
  if (!rates_given) {
    return usage_error("rates", rates_given.message());
  }
  const std::array<InputGroup, 2> groups = {InputGroup{kPoseColumns, "--pose", *pose},
                                            InputGroup{kRateColumns, "--rates", *rates_given}};
  const Geometry& geometry = context.platform.geometry;
  std::vector<Column> columns = pose_columns();
  add_columns(columns, std::span(kRateColumns).first(3), "rad/s", 6);
  add_columns(columns, std::span(kRateColumns).last(3), "in/s", 4);
  for (int i = 1; i <= kActuatorCount; ++i) {
    for (const char axis : {'X', 'Y', 'Z'}) {
      columns.push_back({fmt::format("SV{}{}", i, axis), "in/s", 4});
    }
  }
  add_columns(columns, std::array<std::string_view, 6>{"LD1", "LD2", "LD3", "LD4", "LD5", "LD6"},
              "in/s", 4);
  const Result<ActuatorLimits> stroke = length_limits(context.platform.limits);
  add_stroke_column(columns, *stroke);
  return run_rows(
      "rates", options.common, groups, std::move(columns),
      [&geometry, &stroke](std::span<const Vector6d> in, CellCursor& cells, std::string& message) {
        const ActuatorState state = actuator_state(geometry, Pose::from_vector(in[0]));
        const ActuatorRates rates =
            actuator_rates(geometry, state, in[1].head<3>(), in[1].tail<3>());
        cells.put_vector(in[0]);
        cells.put_vector(in[1]);
        for (int i = 0; i < kActuatorCount; ++i) {
          cells.put_vector(rates.v_BPi_B.col(i));
        }
        cells.put_vector(rates.length_rate);
        const bool within = put_stroke(cells, *stroke, state.length, message);
        if (actuator_state_status(state) != Status::kOk) {
          message = kLengthsNotFinite;
          return false;
        }
        if (!rates.length_rate.allFinite()) {
          message = "the actuator rates are not finite numbers";
          return false;
        }
        return within;
      });
}

constexpr const char* kRatesExample = R"(
Example:
  tmbs rates --pose 0,0,0,0,0,0 --rates 0.1,0,0,0,0,2
  tmbs rates --input rows.csv                (columns EUx..Z and WX,WY,WZ,VX,VY,VZ)
Rates: WX, WY, WZ [rad/s] in the platform frame, VX, VY, VZ [in/s] in the base frame.
Output: swivel point velocities SV1X..SV6Z and actuator rates LD1..LD6 [in/s].)";

/// Text on a terminal without --columns: the rates given, the actuator rates and the status.
constexpr std::array<std::string_view, 13> kRatesTerminalColumns = {
    "WX", "WY", "WZ", "VX", "VY", "VZ", "LD1", "LD2", "LD3", "LD4", "LD5", "LD6", "status"};

}  // namespace

void add_rates_command(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<RatesOptions>();
  auto* command = app.add_subcommand(
      "rates", "Pose and platform rates to swivel point velocities and actuator rates");
  command->add_option("-p,--pose", options->pose, "EUx,EUy,EUz [rad],X,Y,Z [in]");
  command->add_option("-r,--rates", options->rates,
                      "WX,WY,WZ [rad/s, platform frame],VX,VY,VZ [in/s, base frame]");
  options->common.terminal_columns = kRatesTerminalColumns;
  add_common_options(command, options->common, context);
  command->footer(kRatesExample);
  command->callback([&context, options] {
    context.run = [options](const CommandContext& ctx) { return run_rates(ctx, *options); };
  });
}

}  // namespace tmbs::cli
