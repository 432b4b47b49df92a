// tmbs hydraulics through the executable: the printed oil stiffness, frequencies and shares
// against closed forms at neutral (the symmetric TMBS's heave and yaw are modes of their own),
// against the core's modes at a generated pose, the end of stroke as a failed row, and the
// refusals of a configuration without an [actuator] table or with a bad key.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "random_poses.hpp"
#include "text_scan.hpp"
#include "tmbs/config/actuator.hpp"
#include "tmbs/control/hydraulics.hpp"

namespace tmbs::cli::testing {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const std::string kExample = std::string(TMBS_SOURCE_DIR) + "/data/hydraulic-example.toml";

/// The example file with one more line in its [actuator] table (the table is the file's last).
std::string example_with(const std::string& name, const std::string& line) {
  return write_file(name, read_file(kExample) + line + "\n");
}

/// The example's beta, A and Vt [psi, in^2, in^3].
constexpr double kBeta = 100000.0;
constexpr double kArea = 50.0;
constexpr double kVolume = 3000.0;

TEST(HydraulicsCommand, TheNeutralModesAreTheClosedFormsOfHeaveAndYaw) {
  const RunResult run = run_tmbs("hydraulics --config '" + kExample + "' --format csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const CsvTable table = parse_csv(run.out);
  ASSERT_EQ(table.rows.size(), 1u);
  EXPECT_EQ(table.text(0, "status"), "ok");
  // At mid-stroke each leg is 4 beta A^2 / Vt (to round-off of the volumes, 1e-12).
  const double k_mid = 4.0 * kBeta * kArea * kArea / kVolume;
  for (int i = 1; i <= 6; ++i) {
    EXPECT_NEAR(table.number(0, fmt::format("KOIL{}", i)), k_mid, 1e-12 * k_mid);
    EXPECT_NEAR(table.number(0, fmt::format("V1_{}", i)), kVolume / 2, 1e-9);
  }
  // The TMBS's joints lie in two planes HGT apart: heave moves each leg by HGT / L per inch,
  // yaw by (Pp_i x (Po + Pp_i - Bb_i))_z / L per radian, and both are modes of their own.
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  double heave = 0.0;
  double yaw = 0.0;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d p = geometry.p_PoPi_P.col(i);
    const Eigen::Vector3d v = Eigen::Vector3d(0, 0, geometry.hgt) + p - geometry.p_BoBi_B.col(i);
    heave += k_mid * std::pow(v.z() / v.norm(), 2);
    yaw += k_mid * std::pow(p.cross(v).z() / v.norm(), 2);
  }
  const double f_heave = std::sqrt(heave / mass.mass_dynamics) / (2 * std::numbers::pi);
  const double f_yaw = std::sqrt(yaw / mass.inertia_P.z()) / (2 * std::numbers::pi);
  // The eigensolver's round-off on a 6x6 (1e-13 relative), with a margin.
  EXPECT_NEAR(table.number(0, "f3"), f_heave, 1e-10 * f_heave);
  EXPECT_NEAR(table.number(0, "f4"), f_yaw, 1e-10 * f_yaw);
  EXPECT_NEAR(table.number(0, "M3_Z"), 1.0, 1e-12);
  EXPECT_NEAR(table.number(0, "M4_EUz"), 1.0, 1e-12);
  // The pairs: surge and sway at 6.94 Hz, roll and pitch at 51.5 Hz, repeated to round-off.
  EXPECT_NEAR(table.number(0, "f1"), table.number(0, "f2"), 1e-9);
  EXPECT_NEAR(table.number(0, "f5"), table.number(0, "f6"), 1e-9);
  EXPECT_NEAR(table.number(0, "f1"), 6.94, 0.005);  // within half the last quoted digit
  EXPECT_NEAR(table.number(0, "f5"), 51.5, 0.05);
  EXPECT_GT(table.number(0, "M1_X"), 0.99);
  EXPECT_GT(table.number(0, "M2_Y"), 0.99);

  // Text: the same numbers in a line per mode, with four decimals.
  const RunResult text = run_tmbs("hydraulics --config '" + kExample + "' --format text");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_TRUE(contains(text.out, fmt::format("   3  {:>14.4f}", f_heave))) << text.out;
  EXPECT_TRUE(contains(text.out, fmt::format("   4  {:>14.4f}", f_yaw))) << text.out;
  EXPECT_TRUE(contains(text.out, fmt::format("{:>21.1f}", k_mid))) << text.out;
  EXPECT_TRUE(contains(text.out, "status: ok")) << text.out;
}

TEST(HydraulicsCommand, APistonAwayFromMidStrokeIsTheSeriesPairOfItsChambers) {
  const std::string config = example_with("mid150.toml", "mid_stroke_length = 150.0");
  const RunResult run = run_tmbs("hydraulics --config '" + config + "' --format csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const CsvTable table = parse_csv(run.out);
  const Vector6d length = actuator_state(tmbs_geometry(), Pose::neutral()).length;
  for (int i = 0; i < 6; ++i) {
    const double d = length(i) - 150.0;
    const double k =
        kBeta * kArea * kArea * (1.0 / (kVolume / 2 + kArea * d) + 1.0 / (kVolume / 2 - kArea * d));
    // Round-off of the volumes (1e-13 of 3000 in^3) and the quotients: 1e-12 relative.
    EXPECT_NEAR(table.number(0, fmt::format("KOIL{}", i + 1)), k, 1e-12 * k);
    EXPECT_NEAR(table.number(0, fmt::format("XP{}", i + 1)), d, 1e-12);
  }
}

TEST(HydraulicsCommand, GeneratedPosesPrintTheCoresModesToTheLastDigit) {
  const Result<HydraulicParameters> h =
      config::load_actuator_table(kExample, "the test", "--config FILE");
  ASSERT_TRUE(h) << h.message();
  for (const Pose& pose : random_poses(4, test_seed(), 0.2, 10.0)) {
    const Vector6d q = pose.to_vector();
    const RunResult run =
        run_tmbs(fmt::format("hydraulics --config '{}' --format json --pose "
                             "{},{},{},{},{},{}",
                             kExample, q(0), q(1), q(2), q(3), q(4), q(5)));
    ASSERT_EQ(run.status, 0) << run.err;
    const nlohmann::json json = nlohmann::json::parse(run.out);
    ASSERT_EQ(json.size(), 1u);
    // The option's text is the shortest round trip of q ({} of fmt): the same pose.
    const OilColumnModes modes =
        oil_column_modes(tmbs_geometry(), tmbs_mass_properties(), *h, pose);
    ASSERT_EQ(modes.status, Status::kOk);
    for (int j = 0; j < 6; ++j) {
      EXPECT_EQ(json[0][fmt::format("f{}", j + 1)].get<double>(), modes.frequency_hz(j));
      EXPECT_EQ(json[0][fmt::format("KOIL{}", j + 1)].get<double>(), modes.legs.k_leg_lb_per_in(j));
      EXPECT_EQ(json[0][fmt::format("M{}_Z", j + 1)].get<double>(), modes.energy_share(5, j));
    }
    EXPECT_EQ(json[0]["status"], "ok");
  }
}

TEST(HydraulicsCommand, AnEndOfStrokeIsAFailedRowWithoutModes) {
  const RunResult run =
      run_tmbs("hydraulics --config '" + kExample + "' --pose 0,0,0,0,0,40 --format csv");
  EXPECT_EQ(run.status, 1);
  const CsvTable table = parse_csv(run.out);
  ASSERT_EQ(table.rows.size(), 1u);
  EXPECT_TRUE(contains(table.text(0, "status"), "end of stroke")) << table.text(0, "status");
  EXPECT_TRUE(std::isnan(table.number(0, "f1")) || table.text(0, "f1").empty());
  // Z = 40 in lengthens each leg by 33.02 in: V2 = 1500 - 50 x 33.02 < 0.
  EXPECT_LT(table.number(0, "V2_1"), 0.0);
}

TEST(HydraulicsCommand, AConfigurationWithoutAnActuatorTableIsRefused) {
  const std::string plain = std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml";
  for (const std::string& config : {std::string(), " --config '" + plain + "'"}) {
    const RunResult run = run_tmbs("hydraulics" + config);
    EXPECT_EQ(run.status, 2);
    EXPECT_TRUE(contains(run.err, "tmbs hydraulics: ")) << run.err;
    EXPECT_TRUE(contains(run.err, "[actuator] table")) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
  }
}

TEST(HydraulicsCommand, EveryCommandChecksTheMidStrokeKey) {
  const std::string text = example_with("mid_text.toml", "mid_stroke_length = \"long\"");
  for (const char* command : {"lengths --pose 0,0,0,0,0,0", "hydraulics", "hold"}) {
    const RunResult run = run_tmbs(std::string(command) + " --config '" + text + "'");
    EXPECT_EQ(run.status, 2) << command;
    EXPECT_TRUE(contains(run.err, "actuator.mid_stroke_length")) << command << ": " << run.err;
  }
  const std::string negative = example_with("mid_negative.toml", "mid_stroke_length = -5.0");
  const RunResult run = run_tmbs("hydraulics --config '" + negative + "'");
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(contains(run.err, "actuator.mid_stroke_length: expected a positive length"))
      << run.err;
  const std::string good = example_with("mid_good.toml", "mid_stroke_length = 160.0");
  EXPECT_EQ(run_tmbs("lengths --pose 0,0,0,0,0,0 --config '" + good + "'").status, 0);
}

TEST(HydraulicsCommand, AtAFrequencyEachDegreeOfFreedomHasItsLargestSineAndItsLimit) {
  const RunResult run = run_tmbs("hydraulics --config '" + kExample + "' --at 10 --format csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const CsvTable table = parse_csv(run.out);
  ASSERT_EQ(table.rows.size(), 1u);
  // Heave at 10 Hz: the valve's rated flow Kv sqrt(Ps) over A (HGT / L) 2 pi 10, the same for
  // the six legs of the three-fold TMBS (round-off: 1e-12 relative).
  const Geometry geometry = tmbs_geometry();
  const Eigen::Vector3d v =
      Eigen::Vector3d(0, 0, geometry.hgt) + geometry.p_PoPi_P.col(0) - geometry.p_BoBi_B.col(0);
  const double flow =
      25.0 * std::sqrt(3000.0) / kArea / (2 * std::numbers::pi * 10.0 * v.z() / v.norm());
  EXPECT_NEAR(table.number(0, "FLOW_Z"), flow, 1e-12 * flow);
  EXPECT_NEAR(table.number(0, "AMP_Z"), flow, 1e-12 * flow);
  EXPECT_EQ(table.text(0, "LIMIT_Z"), "valve flow");
  EXPECT_EQ(table.text(0, "status"), "ok");
  // Each amplitude the smallest of its three limits, in a word.
  for (const char* dof : {"EUx", "EUy", "EUz", "X", "Y", "Z"}) {
    const std::string d(dof);
    const double stroke = table.number(0, "STROKE_" + d);
    const double valve = table.number(0, "FLOW_" + d);
    const double force = table.number(0, "FORCE_" + d);
    EXPECT_EQ(table.number(0, "AMP_" + d), std::min({stroke, valve, force})) << d;
    const std::string word = table.text(0, "LIMIT_" + d);
    EXPECT_EQ(word, stroke <= std::min(valve, force) ? "stroke"
                    : valve <= force                 ? "valve flow"
                                                     : "force")
        << d;
  }
  const RunResult text =
      run_tmbs("hydraulics --config '" + kExample + "' --at 10 --format text --degrees");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_TRUE(contains(text.out, fmt::format("Z    in    {:>10.4g}", flow))) << text.out;
  EXPECT_TRUE(contains(text.out, "EUx  deg")) << text.out;
  const RunResult bad = run_tmbs("hydraulics --config '" + kExample + "' --at 0");
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(contains(bad.err, "--at must be a positive frequency")) << bad.err;
}

}  // namespace
}  // namespace tmbs::cli::testing
