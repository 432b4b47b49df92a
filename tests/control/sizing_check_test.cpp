// The simulated check of a hydraulic sizing (sim::check_sizing, `tmbs hydraulics --size`): the
// dead volume's closed form, and the sized cylinders of 1 in of heave at 10 Hz simulated under
// tmbs servo's default loop: the amplitude, the peak load pressure and the peak valve flow
// measured again here from the run's states (a DFT over whole cycles, the relief's clamp and
// the signed square-root law written out), against the check's numbers and its verdict; the
// plain force loop (no velocity feedforward) does not reach it, and the check says so; the
// command prints the same numbers and exits 0 only when confirmed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "cli_support.hpp"
#include "hydraulic_example.hpp"
#include "tmbs/app/hydraulic_sizing_answer.hpp"
#include "tmbs/config/config.hpp"
#include "tmbs/control/hydraulic_sizing.hpp"
#include "tmbs/sim/servo.hpp"
#include "tmbs/sim/sizing_check.hpp"

namespace tmbs::cli::testing {
namespace {

const std::string kExample = std::string(TMBS_SOURCE_DIR) + "/data/hydraulic-example.toml";

TEST(SizingCheck, TheDeadVolumeAsksForMoreAreaInProportion) {
  // Z 1 in at 10 Hz is set by the oil columns: with Vt = 2 A s (1 + r) each leg's stiffness is
  // beta A / (s (1 + r)) times a factor of the piston's place, so the area for the same lowest
  // mode grows as 1 + r.
  const Platform platform = default_platform();
  const HydraulicParameters given = tmbs::testing::example_hydraulics(true);
  const HydraulicSizing bare = size_hydraulics(platform.geometry, platform.mass, given,
                                               Pose::neutral(), 5, 1.0, 10.0, 3.0, 0.0);
  const HydraulicSizing with_dead =
      size_hydraulics(platform.geometry, platform.mass, given, Pose::neutral(), 5, 1.0, 10.0, 3.0,
                      kDefaultDeadVolumeRatio);
  ASSERT_EQ(bare.status, Status::kOk);
  ASSERT_EQ(with_dead.status, Status::kOk);
  ASSERT_EQ(with_dead.area_bound, AreaBound::kOilColumn);
  EXPECT_NEAR(with_dead.hydraulic.piston_area_in2 / bare.hydraulic.piston_area_in2,
              1.0 + kDefaultDeadVolumeRatio, 1e-9);
  EXPECT_EQ(bare.dead_volume_in3, 0.0);
  const double swept = 2.0 * with_dead.hydraulic.piston_area_in2 * with_dead.leg_stroke_in;
  EXPECT_NEAR(with_dead.dead_volume_in3, kDefaultDeadVolumeRatio * swept, 1e-9 * swept);
  EXPECT_NEAR(with_dead.lowest_mode_hz, 30.0, 1e-9);
  EXPECT_NEAR(bare.lowest_mode_hz, 30.0, 1e-9);
}

/// What the test measures of a run: the dof's amplitude by a DFT over whole cycles, the peak
/// |PL| and the peak |Q|.
struct Measured {
  double amplitude = 0.0;
  double peak_pressure_psi = 0.0;
  double peak_flow_in3_s = 0.0;
  bool ok = false;
};

Measured measure(const Platform& platform, const HydraulicParameters& h, int dof, double a,
                 double f_hz, double settle_s) {
  sim::ServoOptions options;
  options.servo.actuator = ActuatorType::kHydraulic;
  options.servo.hydraulic = h;
  options.command.kind = sim::ServoCommand::Kind::kSine;
  options.command.dof = dof;
  options.command.amplitude = a;
  options.command.frequency_hz = f_hz;
  const double period = 1.0 / f_hz;
  options.communication_interval_s = period / 64;
  options.end_time_s = settle_s + 4 * period;
  options.full_report = false;
  const double relief = h.relief_pressure_psi.value_or(h.supply_pressure_psi);
  Measured m;
  std::complex<double> sum = 0.0;
  int used = 0;
  const sim::SimulationResult run =
      sim::run_servo(platform, options, [&](const sim::ServoSample& s) {
        for (int i = 0; i < 6; ++i) {
          const double pl = std::clamp(s.x(kServoActuatorOffset + i), -relief, relief);
          const double x = s.x(kServoSpoolOffset + i);
          const double drop = h.supply_pressure_psi - (x > 0 ? pl : (x < 0 ? -pl : 0.0));
          const double q = h.valve_gain * x * std::sqrt(std::abs(drop)) * (drop < 0 ? -1 : 1);
          m.peak_pressure_psi = std::max(m.peak_pressure_psi, std::abs(pl));
          m.peak_flow_in3_s = std::max(m.peak_flow_in3_s, std::abs(q));
        }
        // Four whole cycles from the settling time (a report at k T / 64 to round-off).
        if (s.time_s > settle_s - 0.25 * options.communication_interval_s && used < 4 * 64) {
          sum += s.state.pose.to_vector()(dof) *
                 std::exp(std::complex<double>(0.0, -2 * std::numbers::pi * f_hz * s.time_s));
          ++used;
        }
      });
  m.ok = run.status == Status::kOk && used == 4 * 64;
  m.amplitude = 2.0 * std::abs(sum) / used;
  return m;
}

TEST(SizingCheck, TheSizedHeaveAt10HzIsSimulatedAndConfirmed) {
  const Result<Platform> platform = config::load_config_file(kExample);
  ASSERT_TRUE(platform) << platform.message();
  const HydraulicParameters given = tmbs::testing::example_hydraulics(true);
  const app::SizingAnswer answer =
      app::size_and_check(*platform, given, Pose::neutral(), {5, 1.0, 10.0, 3.0, 0.2});
  ASSERT_EQ(answer.sizing.status, Status::kOk);
  ASSERT_TRUE(answer.check);
  const sim::SizingCheck& check = *answer.check;
  ASSERT_EQ(check.status, Status::kOk) << check.error;
  EXPECT_EQ(check.velocity_feedforward, 1.0);  // the example gives none: fed forward in full
  const HydraulicParameters checked = app::sizing_check_actuator(answer.sizing.hydraulic);
  const Measured m = measure(*platform, checked, 5, 1.0, 10.0, check.settle_time_s);
  ASSERT_TRUE(m.ok);
  // The DFT over whole cycles is the least-squares fit of a sin + b cos + c (the three are
  // orthogonal over them): the same amplitude to round-off.
  EXPECT_NEAR(check.amplitude, m.amplitude, 1e-9);
  EXPECT_EQ(check.peak_pressure_psi, m.peak_pressure_psi);
  EXPECT_EQ(check.peak_flow_in3_s, m.peak_flow_in3_s);
  // 0.970 in of 1 in: within the 5 % asked; 156 psi against the sized 236 psi; 6.0e4 in^3/s
  // against 9.58e4 rated.
  std::printf("amplitude %.6f in, peak PL %.2f of %.2f psi, peak Q %.1f of %.1f in^3/s\n",
              m.amplitude, m.peak_pressure_psi, check.relief_pressure_psi, m.peak_flow_in3_s,
              check.rated_flow_in3_s);
  EXPECT_NEAR(m.amplitude, 0.9698, 5e-4);
  EXPECT_LT(m.peak_pressure_psi, answer.sizing.hydraulic.supply_pressure_psi);
  EXPECT_LT(m.peak_flow_in3_s, answer.sizing.hydraulic.valve_gain *
                                   std::sqrt(answer.sizing.hydraulic.supply_pressure_psi));
  EXPECT_TRUE(check.reaches && check.within_pressure && check.within_flow);
  EXPECT_TRUE(answer.confirmed());
  EXPECT_EQ(app::sizing_status(answer), "ok");

  // The plain force loop: each leg a damper, the platform lags and falls short (0.87 in).
  HydraulicParameters plain = answer.sizing.hydraulic;
  plain.velocity_feedforward = 0.0;
  const sim::SizingCheck damped =
      sim::check_sizing(*platform, app::sizing_check_loop(), plain, 5, 1.0, 10.0);
  ASSERT_EQ(damped.status, Status::kOk);
  const Measured md = measure(*platform, plain, 5, 1.0, 10.0, damped.settle_time_s);
  EXPECT_NEAR(damped.amplitude, md.amplitude, 1e-9);
  EXPECT_LT(md.amplitude, 0.95);
  EXPECT_FALSE(damped.reaches);
  EXPECT_FALSE(damped.confirmed());
}

TEST(SizingCheck, TheCommandPrintsTheCheckAndIsOkOnlyWhenConfirmed) {
  const RunResult run =
      run_tmbs("hydraulics --config '" + kExample + "' --size Z,1,10 --format csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const CsvTable table = parse_csv(run.out);
  ASSERT_EQ(table.rows.size(), 1u);
  const Result<Platform> platform = config::load_config_file(kExample);
  ASSERT_TRUE(platform) << platform.message();
  const app::SizingAnswer answer =
      app::size_and_check(*platform, tmbs::testing::example_hydraulics(true), Pose::neutral(),
                          {5, 1.0, 10.0, 3.0, 0.2});
  ASSERT_TRUE(answer.check);
  // CSV: shortest round-trip numbers, the same doubles.
  EXPECT_EQ(table.number(0, "sim_amplitude"), answer.check->amplitude);
  EXPECT_EQ(table.number(0, "sim_peak_pressure"), answer.check->peak_pressure_psi);
  EXPECT_EQ(table.number(0, "sim_peak_flow"), answer.check->peak_flow_in3_s);
  EXPECT_EQ(table.text(0, "sim_check"), "confirmed");
  EXPECT_EQ(table.text(0, "status"), "ok");
  EXPECT_NE(run.err.find("0.9698 in of 1 in (97.0 %"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("the sizing is confirmed"), std::string::npos) << run.err;

  // The plain force loop of a file that feeds no velocity forward is not what the check runs;
  // one that feeds a little forward is: its heave falls short (0.88 in), the row says so, exit
  // status 1.
  const std::string weak =
      write_file("weak.toml", read_file(kExample) + "velocity_feedforward = 0.1\n");
  const RunResult short_run =
      run_tmbs("hydraulics --config '" + weak + "' --size Z,1,10 --format csv");
  EXPECT_EQ(short_run.status, 1) << short_run.err;
  const CsvTable short_table = parse_csv(short_run.out);
  ASSERT_EQ(short_table.rows.size(), 1u);
  EXPECT_EQ(short_table.text(0, "sim_check"), "not confirmed");
  EXPECT_EQ(short_table.text(0, "status"), "not confirmed by the simulation: the amplitude");
  EXPECT_NE(short_run.err.find("the sizing is NOT confirmed (the amplitude not met)"),
            std::string::npos)
      << short_run.err;

  // Away from neutral there is no check: sized, not confirmed, exit status 1.
  const RunResult away = run_tmbs("hydraulics --config '" + kExample +
                                  "' --size Z,1,10 --pose 0,0,0,0,0,1 --format csv");
  EXPECT_EQ(away.status, 1);
  const CsvTable away_table = parse_csv(away.out);
  ASSERT_EQ(away_table.rows.size(), 1u);
  EXPECT_EQ(away_table.text(0, "sim_check"), "-");
  EXPECT_EQ(away_table.text(0, "status"),
            "sized, not simulated: the check runs the sine from rest at neutral");
  const RunResult bad =
      run_tmbs("hydraulics --config '" + kExample + "' --size Z,1,10 --dead-volume -1");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--dead-volume must be a number >= 0"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace tmbs::cli::testing
