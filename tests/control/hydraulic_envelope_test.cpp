// The envelope of sinusoidal motion in one degree of freedom (`tmbs hydraulics --envelope`):
// its three regimes against their closed forms for the symmetric TMBS at neutral with the
// example hydraulics (heave: every leg moves HGT / L per inch and carries m / (6 HGT / L) per
// in/s^2), the crossovers where two limits meet, the table through the executable row by row
// against the closed forms and against `--at` at the same frequency, and the refusals.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "hydraulic_example.hpp"
#include "tmbs/app/hydraulic_envelope.hpp"
#include "tmbs/config/config.hpp"
#include "tmbs/kinematics/kinematics.hpp"

namespace tmbs::cli::testing {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const std::string kExample = std::string(TMBS_SOURCE_DIR) + "/data/hydraulic-example.toml";
constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Heave's three limits at neutral in closed form: the stroke [in], the flow's velocity
/// [in/s] and the force's acceleration [in/s^2].
struct HeaveLimits {
  double stroke_in;
  double velocity_in_per_s;
  double acceleration_in_per_s2;
};

HeaveLimits heave_closed_forms(const Platform& platform, const HydraulicParameters& h) {
  const Geometry& geometry = platform.geometry;
  // Leg 1's share of heave, HGT / L, the same for the six legs of the three-fold TMBS.
  const Eigen::Vector3d v =
      Eigen::Vector3d(0, 0, geometry.hgt) + geometry.p_PoPi_P.col(0) - geometry.p_BoBi_B.col(0);
  const double dz = v.z() / v.norm();
  const double room_in = h.total_volume_in3 / (2 * h.piston_area_in2);  // the cylinder's
  const double rated_in_per_s = h.valve_gain * std::sqrt(h.supply_pressure_psi) / h.piston_area_in2;
  const double force_lb = std::min(h.piston_area_in2 * h.supply_pressure_psi, h.force_limit_lb);
  const double m = platform.mass.mass_dynamics;
  const double hold_lb = m * platform.mass.gravity / (6 * dz);
  return {room_in / dz, rated_in_per_s / dz, (force_lb - hold_lb) * 6 * dz / m};
}

TEST(HydraulicEnvelope, HeaveAtNeutralHasItsThreeRegimesAndTheirCrossovers) {
  Platform platform = default_platform();
  platform.geometry.stroke.reset();  // the cylinder's own excursion: the closed form's
  const HydraulicParameters h = tmbs::testing::example_hydraulics();
  const HeaveLimits expected = heave_closed_forms(platform, h);
  const app::EnvelopeLaws laws = app::envelope_laws(platform, h, Pose::neutral(), 5);
  ASSERT_EQ(laws.status, Status::kOk);
  // Quotients of the same numbers in another order: 1e-12 relative.
  EXPECT_NEAR(laws.stroke_amplitude, expected.stroke_in, 1e-12 * expected.stroke_in);
  EXPECT_NEAR(laws.velocity_limit, expected.velocity_in_per_s, 1e-12 * expected.velocity_in_per_s);
  EXPECT_NEAR(laws.acceleration_limit, expected.acceleration_in_per_s2,
              1e-12 * expected.acceleration_in_per_s2);
  // The crossovers: stroke = velocity / omega and velocity / omega = acceleration / omega^2.
  const double stroke_to_flow = expected.velocity_in_per_s / expected.stroke_in / kTwoPi;
  const double flow_to_force =
      expected.acceleration_in_per_s2 / expected.velocity_in_per_s / kTwoPi;
  ASSERT_LT(stroke_to_flow, flow_to_force);  // heave's flow limits a band of its own
  EXPECT_NEAR(laws.stroke_to_flow_hz, stroke_to_flow, 1e-12 * stroke_to_flow);
  EXPECT_NEAR(laws.flow_to_force_hz, flow_to_force, 1e-12 * flow_to_force);
  // On each side of a crossover, the envelope's word is the regime's.
  const Geometry& geometry = platform.geometry;
  const MassProperties& mass = platform.mass;
  for (const auto& [f_hz, word] : {std::pair{0.9 * stroke_to_flow, SineLimit::kStroke},
                                   std::pair{1.1 * stroke_to_flow, SineLimit::kValveFlow},
                                   std::pair{0.9 * flow_to_force, SineLimit::kValveFlow},
                                   std::pair{1.1 * flow_to_force, SineLimit::kForce}}) {
    EXPECT_EQ(sine_envelope(geometry, mass, h, Pose::neutral(), f_hz).limit[5], word) << f_hz;
  }
  const std::string regimes = app::describe_regimes(laws, 5, false);
  EXPECT_EQ(regimes, fmt::format("Z: stroke below {:.4g} Hz ({:.4g} in), valve flow to {:.4g} Hz "
                                 "({:.4g} in/s), force above ({:.4g} in/s^2)",
                                 stroke_to_flow, expected.stroke_in, flow_to_force,
                                 expected.velocity_in_per_s, expected.acceleration_in_per_s2));
}

TEST(HydraulicEnvelope, WithoutABandOfItsOwnTheFlowIsSaidNotToLimit) {
  // A valve 100 times larger: the flow's velocity limit moves above what the force allows at
  // the stroke-to-force crossover, so the stroke gives way to the force directly.
  Platform platform = default_platform();
  platform.geometry.stroke.reset();
  HydraulicParameters h = tmbs::testing::example_hydraulics();
  h.valve_gain *= 100.0;
  const HeaveLimits expected = heave_closed_forms(platform, h);
  const app::EnvelopeLaws laws = app::envelope_laws(platform, h, Pose::neutral(), 5);
  const double crossover = std::sqrt(expected.acceleration_in_per_s2 / expected.stroke_in) / kTwoPi;
  EXPECT_NEAR(laws.stroke_to_flow_hz, crossover, 1e-12 * crossover);
  EXPECT_EQ(laws.flow_to_force_hz, laws.stroke_to_flow_hz);
  EXPECT_TRUE(contains(app::describe_regimes(laws, 5, false), "the valve flow")) << "";
}

TEST(HydraulicEnvelope, TheCommandsRowsAreTheClosedFormsAndTheAtRowsOfTheirFrequencies) {
  const RunResult run = run_tmbs("hydraulics --config '" + kExample +
                                 "' --envelope Z --from 0.1 --to 100 --points 13 --format csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const CsvTable table = parse_csv(run.out);
  ASSERT_EQ(table.rows.size(), 13u);
  // The file's platform is the TMBS with its stroke limits; its [actuator] table the example.
  const Result<Platform> platform = config::load_config_file(kExample);
  ASSERT_TRUE(platform) << platform.message();
  const app::EnvelopeLaws laws =
      app::envelope_laws(*platform, tmbs::testing::example_hydraulics(), Pose::neutral(), 5);
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const double f_hz = table.number(k, "frequency");
    // Log-spaced from 0.1 to 100 Hz: 10^(k / 4 - 1), to round-off.
    EXPECT_NEAR(f_hz, std::pow(10.0, double(k) / 4.0 - 1.0), 1e-12 * f_hz);
    const double omega = kTwoPi * f_hz;
    const double stroke = table.number(k, "stroke");
    const double flow = table.number(k, "flow");
    const double force = table.number(k, "force");
    // The three laws (1e-12 relative: the same quotients scaled by omega).
    EXPECT_NEAR(stroke, laws.stroke_amplitude, 1e-12 * stroke);
    EXPECT_NEAR(flow, laws.velocity_limit / omega, 1e-12 * flow);
    EXPECT_NEAR(force, laws.acceleration_limit / (omega * omega), 1e-12 * force);
    const double amplitude = table.number(k, "amplitude");
    EXPECT_EQ(amplitude, std::min({stroke, flow, force}));
    EXPECT_NEAR(table.number(k, "velocity"), amplitude * omega, 1e-15 * amplitude * omega);
    EXPECT_NEAR(table.number(k, "acceleration"), amplitude * omega * omega,
                1e-15 * amplitude * omega * omega);
    EXPECT_EQ(table.text(k, "limit"), stroke <= std::min(flow, force) ? "stroke"
                                      : flow <= force                 ? "valve flow"
                                                                      : "force");
    EXPECT_EQ(table.text(k, "status"), "ok");
  }
  // At 10 Hz (row 8, 10 to round-off: exp of a log) the row is --at 10's heave.
  const CsvTable at =
      parse_csv(run_tmbs("hydraulics --config '" + kExample + "' --at 10 --format csv").out);
  EXPECT_NEAR(table.number(8, "amplitude"), at.number(0, "AMP_Z"), 1e-12 * at.number(0, "AMP_Z"));
  EXPECT_NEAR(table.number(8, "flow"), at.number(0, "FLOW_Z"), 1e-12 * at.number(0, "FLOW_Z"));
  EXPECT_EQ(table.text(8, "limit"), at.text(0, "LIMIT_Z"));
  EXPECT_TRUE(contains(run.err, app::describe_regimes(laws, 5, false))) << run.err;
}

TEST(HydraulicEnvelope, AnEndOfStrokeGivesFailedRowsThatSayWhy) {
  // 40 in of heave: a chamber of every leg is empty (the cylinder's 30 in either way).
  const RunResult run = run_tmbs("hydraulics --config '" + kExample +
                                 "' --envelope Z --points 3 --pose 0,0,0,0,0,40 --format csv");
  EXPECT_EQ(run.status, 1) << run.err;
  const CsvTable table = parse_csv(run.out);
  ASSERT_EQ(table.rows.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(table.text(k, "status"), "end of stroke: a leg has no excursion left at the pose");
    EXPECT_EQ(table.text(k, "limit"), "-");
  }
  EXPECT_TRUE(contains(run.err, "Z: no envelope at the pose")) << run.err;
}

TEST(HydraulicEnvelope, ThePlotIsAPictureOrSaysWhyNot) {
  const std::string command = "hydraulics --config '" + kExample + "' --envelope Z --points 5";
  const std::string png = scratch_dir() + "/envelope.png";
  const RunResult drawn = run_tmbs(command + " --format csv --plot '" + png + "'");
  ASSERT_EQ(drawn.status, 0) << drawn.err;
  EXPECT_EQ(parse_csv(drawn.out).rows.size(), 5u);
  const std::string picture = read_file(png);
  ASSERT_GT(picture.size(), 1000u);
  EXPECT_EQ(picture.substr(1, 3), "PNG");
  // A folder that does not exist: the table is written, the plot's failure said, status 1.
  const RunResult lost = run_tmbs(command + " --format csv --plot /nonexistent/folder/e.png");
  EXPECT_EQ(lost.status, 1);
  EXPECT_EQ(parse_csv(lost.out).rows.size(), 5u);
  EXPECT_TRUE(contains(lost.err, "no plot written to /nonexistent/folder/e.png")) << lost.err;
  EXPECT_TRUE(contains(lost.err, "the table was written")) << lost.err;
  const RunResult text = run_tmbs(command + " --plot e.txt");
  EXPECT_EQ(text.status, 2);
  EXPECT_TRUE(contains(text.err, "--plot needs a file name ending in .png or .svg")) << text.err;
  const RunResult alone = run_tmbs("hydraulics --config '" + kExample + "' --plot e.png");
  EXPECT_EQ(alone.status, 2);
  EXPECT_TRUE(contains(alone.err, "--plot draws the envelope")) << alone.err;
}

TEST(HydraulicEnvelope, DegreesAndBadSettings) {
  const std::string command = "hydraulics --config '" + kExample + "' --envelope EUx";
  const RunResult radians = run_tmbs(command + " --points 3 --format csv");
  const RunResult degrees = run_tmbs(command + " --points 3 --format csv --degrees");
  ASSERT_EQ(degrees.status, 0) << degrees.err;
  const CsvTable in_rad = parse_csv(radians.out);
  const CsvTable in_deg = parse_csv(degrees.out);
  EXPECT_TRUE(contains(degrees.out, "amplitude [deg]")) << degrees.out;
  EXPECT_NEAR(in_deg.number(1, "amplitude"), in_rad.number(1, "amplitude") * 180 / std::numbers::pi,
              1e-12 * in_deg.number(1, "amplitude"));
  const RunResult text = run_tmbs(command + " --format text");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_TRUE(contains(text.out, "EUx: stroke below")) << text.out;
  for (const auto& [options, message] :
       {std::pair{"--envelope Q", "--envelope must name a degree of freedom"},
        std::pair{"--envelope Z --from 0", "--from must be a positive frequency"},
        std::pair{"--envelope Z --from 10 --to 5", "--to must be a frequency [Hz] at or above"},
        std::pair{"--envelope Z --points 0", "--points must be 1 to 10000"},
        std::pair{"--envelope Z --at 10", "--envelope is of one pose"}}) {
    const RunResult bad = run_tmbs("hydraulics --config '" + kExample + "' " + options);
    EXPECT_EQ(bad.status, 2) << options;
    EXPECT_TRUE(contains(bad.err, message)) << bad.err;
  }
}

}  // namespace
}  // namespace tmbs::cli::testing
