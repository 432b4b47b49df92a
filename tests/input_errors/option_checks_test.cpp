// The application layer's checks of the options, in the words both front ends show: each
// message here is the one `tmbs <command>` prints after its name and the Python module raises
// after "tmbs.<function>: ".

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tmbs/app/length_limits.hpp"
#include "tmbs/app/option_numbers.hpp"
#include "tmbs/app/pose_rows.hpp"
#include "tmbs/app/servo_options.hpp"
#include "tmbs/app/workspace.hpp"
#include "tmbs/model/platform.hpp"

namespace tmbs::app {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const Spelling kCommandLine = Spelling::command_line();

// Breaks when a refused stroke loses what was given: the front end's text, else its numbers.
TEST(OptionChecks, AStrokeNeedsZeroBelowMinBelowMax) {
  const ActuatorLimits none;
  const Result<ActuatorLimits> numbers =
      length_limits(none, GivenPair{{190.0, 130.0}, ""}, kCommandLine);
  ASSERT_FALSE(numbers);
  EXPECT_EQ(numbers.message(), "--stroke must be MIN,MAX with 0 < MIN < MAX [in] (got 190,130)");
  const Result<ActuatorLimits> text =
      length_limits(none, GivenPair{{190.0, 130.0}, "190.0, 130"}, kCommandLine);
  ASSERT_FALSE(text);
  EXPECT_EQ(text.message(), "--stroke must be MIN,MAX with 0 < MIN < MAX [in] (got 190.0, 130)");
  const Result<ActuatorLimits> kept =
      length_limits(none, GivenPair{{130.0, 190.0}, ""}, kCommandLine);
  ASSERT_TRUE(kept);
  EXPECT_EQ(kept->min_length, 130.0);
  EXPECT_EQ(kept->max_length, 190.0);
}

// Breaks when numbers given as numbers pass where the command line refuses their text.
TEST(OptionChecks, NumbersAreHeldToTheCommandLinesRule) {
  const std::array<double, 6> pose = {0.0, 0.0, 0.0, 0.0, kNaN, 0.0};
  EXPECT_EQ(check_option_numbers(pose, "--pose").message(),
            "--pose: value 5 \"nan\" is not a finite number");
  const std::array<double, 2> force = {-kInf, 1.0};
  EXPECT_EQ(check_option_numbers(force, "--force").message(),
            "--force: value 1 \"-inf\" is not a finite number");
  const std::array<double, 2> fine = {-1e308, 5e-300};
  EXPECT_TRUE(check_option_numbers(fine, "--force"));
}

// Breaks when a step, a sine or a sweep is read with the wrong degree of freedom or count.
TEST(OptionChecks, ADegreeOfFreedomComesFirstWithItsNumbers) {
  EXPECT_EQ(dof_values(DofValues{"Q", {1.0}}, "--step", 1).message(),
            "--step needs a degree of freedom EUx, EUy, EUz, X, Y or Z first (got \"Q\")");
  EXPECT_EQ(dof_values(DofValues{"Z", {}}, "--step", 1).message(),
            "--step needs 1 number(s) after the degree of freedom");
  EXPECT_EQ(dof_values(DofValues{"Y", {1.0}}, "--sine", 2).message(),
            "--sine: expected 2 numbers, found 1");
  EXPECT_EQ(dof_values(DofValues{"X", {kInf}}, "--step", 1).message(),
            "--step: value 1 \"inf\" is not a finite number");
  const Result<int> z = dof_values(DofValues{"Z", {0.5}}, "--step", 1);
  ASSERT_TRUE(z);
  EXPECT_EQ(*z, 5);
  EXPECT_EQ(read_dof_values("Z,1", "--sweep", 0).message(),
            "--sweep takes only a degree of freedom (got \"Z,1\")");
  const Result<DofValues> sine = read_dof_values("EUy,0.01,2", "--sine", 2);
  ASSERT_TRUE(sine);
  EXPECT_EQ(sine->dof, "EUy");
  EXPECT_EQ(sine->values, (std::vector<double>{0.01, 2.0}));
}

// Breaks when servo's choices or its force limits are checked otherwise than the command says.
TEST(OptionChecks, ServoNamesItsChoicesAndTheForceOrder) {
  const Platform platform;
  sim::ServoOptions options;
  ServoSettings control;
  control.control = "ideal";
  EXPECT_EQ(servo_options(platform, "", control, options).message(),
            "--control must be decoupled or decentralized (got \"ideal\")");
  ServoSettings force;
  force.force = std::array<double, 2>{5.0, 1.0};
  EXPECT_EQ(servo_options(platform, "", force, options).message(),
            "--force MIN,MAX needs MIN < MAX (got 5,1)");
  ServoSettings two;
  two.step = DofValues{"Z", {1.0}};
  two.sine = DofValues{"Z", {1.0, 1.0}};
  EXPECT_EQ(servo_options(platform, "", two, options).message(),
            "give one of --step, --sine, --command and --sweep");
}

// Breaks when a text that could not be read is reported before a problem the checks meet
// first, or a problem after it before it.
TEST(OptionChecks, AnUnreadOptionIsReportedInItsTurn) {
  const Platform platform;
  sim::ServoOptions options;
  ServoSettings settings;
  settings.control = "bad";
  settings.step = Error{"--step: value 1 \"x\" is not a number"};
  EXPECT_EQ(servo_options(platform, "", settings, options).message(),
            "--control must be decoupled or decentralized (got \"bad\")");
  settings.control = "decoupled";
  EXPECT_EQ(servo_options(platform, "", settings, options).message(),
            "--step: value 1 \"x\" is not a number");
  WorkspaceSettings workspace;
  workspace.pose = Error{"--pose: expected 6 numbers, found 2"};
  EXPECT_EQ(workspace_sheet(platform, workspace).message().substr(0, 16), "no limits given:");
}

// Breaks when tmbs.forward and `tmbs pose` stop sharing the solver's checks.
TEST(OptionChecks, ForwardSettingsNameTheSetting) {
  ForwardSettings tolerance;
  tolerance.tolerance.setZero();
  tolerance.tolerance_given = "0.0";
  EXPECT_EQ(forward_solve(tolerance).message(), "tolerance must be positive and finite, got 0.0");
  ForwardSettings cap;
  cap.max_iterations = 0;
  EXPECT_EQ(forward_solve(cap).message(), "max_iterations must lie in 1..1000000, got 0");
  ForwardSettings solver;
  solver.solver = "quick";
  EXPECT_EQ(forward_solve(solver).message(),
            "solver must be \"fast\" or \"faithful\", got \"quick\"");
  ForwardSettings count;
  count.iterations = -1;
  EXPECT_EQ(forward_solve(count).message(), "iterations must lie in 0..1000000, got -1");
  ForwardSettings fixed;
  fixed.iterations = 3;
  const Result<ForwardSolve> solve = forward_solve(fixed);
  ASSERT_TRUE(solve);
  EXPECT_EQ(solve->options.mode, IterationMode::kFixedCount);
  EXPECT_EQ(solve->options.iteration_count, 3);
}

// Breaks when the workspace runs without any limit, or takes a force that cannot hold.
TEST(OptionChecks, TheWorkspaceNeedsALimit) {
  const Platform platform;
  EXPECT_EQ(workspace_sheet(platform, WorkspaceSettings{}).message(),
            "no limits given: use --stroke MIN,MAX [in], --max-speed V [in/s] or --force MIN,MAX "
            "[lb], or give them in the configuration's [limits] (or the stroke in "
            "[geometry.stroke])");
  WorkspaceSettings force;
  force.force = GivenPair{{1.0, 2.0}, ""};
  EXPECT_EQ(workspace_sheet(platform, force).message(),
            "--force must be MIN,MAX with MIN <= 0 < MAX [lb] (a positive force pushes: the "
            "actuator extends against the load; got 1,2)");
}

}  // namespace
}  // namespace tmbs::app
