// The checks of the application layer (and of sim and config under it) name each setting as
// the front end that filled the settings spells it: the command line's options, the Python
// module's keyword arguments.

#include <gtest/gtest.h>

#include <array>
#include <string>

#include "tmbs/app/hydraulic_envelope.hpp"
#include "tmbs/app/length_limits.hpp"
#include "tmbs/app/servo_options.hpp"
#include "tmbs/app/simulate_options.hpp"
#include "tmbs/app/spelling.hpp"
#include "tmbs/app/trajectory_engine.hpp"
#include "tmbs/app/workspace.hpp"
#include "tmbs/model/platform.hpp"

namespace tmbs::app {
namespace {

const Spelling kCommandLine = Spelling::command_line();
const Spelling kPython = Spelling::python();

// Breaks when a spelling loses a name, a value's form or the way it joins them.
TEST(SettingSpelling, EachFrontEndJoinsNameAndValueItsWay) {
  EXPECT_EQ(kCommandLine.name(Setting::kMaxSpeed), "--max-speed");
  EXPECT_EQ(kPython.name(Setting::kMaxSpeed), "max_speed");
  EXPECT_EQ(kCommandLine.usage(Setting::kStroke), "--stroke MIN,MAX");
  EXPECT_EQ(kPython.usage(Setting::kStroke), "stroke=(MIN, MAX)");
  EXPECT_EQ(kCommandLine.usage(Setting::kSlices), "--slices");
  EXPECT_EQ(kPython.usage(Setting::kSlices), "slices=True");
  EXPECT_EQ(kCommandLine.given(Setting::kPoints, "2"), "--points 2");
  EXPECT_EQ(kPython.given(Setting::kPoints, "2"), "points=2");
  EXPECT_EQ(kCommandLine.given(Setting::kActuator, "hydraulic"), "--actuator hydraulic");
  EXPECT_EQ(kPython.given(Setting::kActuator, "hydraulic"), "actuator=\"hydraulic\"");
  EXPECT_EQ(kCommandLine.pair("130", "190"), "130,190");
  EXPECT_EQ(kPython.pair("130", "190"), "(130, 190)");
  EXPECT_EQ(kPython.name(Setting::kFromHz), "from_hz");
  EXPECT_EQ(kPython.name(Setting::kEndTime), "end_time");
}

// Breaks when a refused stroke is named otherwise than its front end spells it.
TEST(SettingSpelling, ARefusedStrokeIsNamedByItsFrontEnd) {
  const GivenPair reversed{{190.0, 130.0}, ""};
  EXPECT_EQ(length_limits(ActuatorLimits{}, reversed, kCommandLine).message(),
            "--stroke must be MIN,MAX with 0 < MIN < MAX [in] (got 190,130)");
  EXPECT_EQ(length_limits(ActuatorLimits{}, reversed, kPython).message(),
            "stroke must be (MIN, MAX) with 0 < MIN < MAX [in] (got (190, 130))");
  Platform platform = default_platform();
  sim::SimulationOptions options;
  SimulateSettings simulate;
  // As a front end gives it: the pair read (emplaced, the way the option readers fill it).
  simulate.stroke.emplace(std::array<double, 2>{190.0, 130.0});
  EXPECT_EQ(simulation_options(simulate, platform, options).message(),
            "--stroke MIN,MAX needs 0 < MIN < MAX (got 190,130)");
  simulate.spelling = kPython;
  EXPECT_EQ(simulation_options(simulate, platform, options).message(),
            "stroke=(MIN, MAX) needs 0 < MIN < MAX (got (190, 130))");
}

// Breaks when the workspace tells a user how to give a limit in the other front end's form.
TEST(SettingSpelling, TheWorkspaceSaysHowToGiveALimit) {
  const Platform platform;  // no limits
  WorkspaceSettings settings;
  EXPECT_EQ(workspace_sheet(platform, settings).message(),
            "no limits given: use --stroke MIN,MAX [in], --max-speed V [in/s] or --force MIN,MAX "
            "[lb], or give them in the configuration's [limits] (or the stroke in "
            "[geometry.stroke])");
  settings.spelling = kPython;
  EXPECT_EQ(workspace_sheet(platform, settings).message(),
            "no limits given: use stroke=(MIN, MAX) [in], max_speed=V [in/s] or force=(MIN, MAX) "
            "[lb], or give them in the configuration's [limits] (or the stroke in "
            "[geometry.stroke])");
  WorkspaceSettings slices;
  slices.max_speed = 5.0;
  slices.slices = true;
  EXPECT_EQ(workspace_sheet(platform, slices).message(),
            "--slices needs stroke limits (--stroke MIN,MAX)");
  slices.spelling = kPython;
  EXPECT_EQ(workspace_sheet(platform, slices).message(),
            "slices=True needs stroke limits (stroke=(MIN, MAX))");
  WorkspaceSettings rays;
  rays.stroke = GivenPair{{130.0, 190.0}, ""};
  rays.slice_settings_given = {Setting::kRays, Setting::kCells};
  EXPECT_EQ(workspace_sheet(platform, rays).message(),
            "--rays, --cells shapes the slices and the volume: give --slices too");
  rays.spelling = kPython;
  EXPECT_EQ(workspace_sheet(platform, rays).message(),
            "rays, cells shapes the slices and the volume: give slices=True too");
}

// Breaks when servo's checks, or those of the configuration and the sweep under them, name a
// setting in the other front end's words.
TEST(SettingSpelling, ServoAndTheChecksUnderItNameTheSettings) {
  const Platform platform = default_platform();
  sim::ServoOptions options;
  ServoSettings hydraulic;
  hydraulic.actuator = "hydraulic";
  EXPECT_EQ(servo_options(platform, "", hydraulic, options).message(),
            "--actuator hydraulic needs a configuration file with an [actuator] table (--config "
            "FILE; data/hydraulic-example.toml has textbook values)");
  hydraulic.spelling = kPython;
  EXPECT_EQ(servo_options(platform, "", hydraulic, options).message(),
            "actuator=\"hydraulic\" needs a configuration file with an [actuator] table "
            "(config=FILE; data/hydraulic-example.toml has textbook values)");
  ServoSettings sweep;
  sweep.sweep = DofValues{"Z", {}};
  sweep.from_hz = 10.0;
  sweep.to_hz = 1.0;
  EXPECT_EQ(sweep_options(sweep).message(),
            "the sweep needs 0 < --from <= --to, finite [Hz] (got 10 and 1)");
  sweep.spelling = kPython;
  EXPECT_EQ(sweep_options(sweep).message(),
            "the sweep needs 0 < from_hz <= to_hz, finite [Hz] (got 10 and 1)");
}

// Breaks when the band of an envelope is named otherwise than its front end spells it.
TEST(SettingSpelling, TheEnvelopeNamesItsBand) {
  EnvelopeSettings band;
  band.from_hz = 10.0;
  band.to_hz = 5.0;
  EXPECT_EQ(check_envelope(band).message(),
            "--to must be a frequency [Hz] at or above --from 10 (got 5)");
  band.spelling = kPython;
  EXPECT_EQ(check_envelope(band).message(),
            "to_hz must be a frequency [Hz] at or above from_hz=10 (got 5)");
  EnvelopeSettings one;
  one.points = 1;
  EXPECT_EQ(check_envelope(one).message(), "--points 1 needs --to equal to --from: one frequency");
  one.spelling = kPython;
  EXPECT_EQ(check_envelope(one).message(), "points=1 needs to_hz equal to from_hz: one frequency");
}

// Breaks when a trajectory's smoothing or its note on the limits names the command line's
// options for Python.
TEST(SettingSpelling, TheTrajectoryNamesSmoothAndTheLimits) {
  const Platform platform = default_platform();
  TrajectorySettings settings;
  settings.smooth = 1;
  const TrajectoryEngine command_line(platform, ActuatorLimits{}, settings, {});
  EXPECT_EQ(command_line.check().message(), "--smooth 1: the half window must be 2 to 50 samples");
  settings.spelling = kPython;
  const TrajectoryEngine python(platform, ActuatorLimits{}, settings, {});
  EXPECT_EQ(python.check().message(), "smooth=1: the half window must be 2 to 50 samples");
  EXPECT_EQ(limits_note(ActuatorLimits{}, kPython),
            "no limits were given, so no row was checked (status unchecked): give stroke=(MIN, "
            "MAX) [in], max_speed=V [in/s], max_acceleration=A [in/s^2], force=(MIN, MAX) [lb] "
            "or a [limits] table in the configuration (config=FILE)");
}

}  // namespace
}  // namespace tmbs::app
