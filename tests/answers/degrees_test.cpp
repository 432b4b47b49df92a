// Angles in degrees and the units of a CSV header: every command that reads or writes angles
// gives, with --degrees (options and columns without a unit) or with `[deg]` headers, the
// numbers it gives in radians, to 1e-12, and writes its angular columns in [deg], [deg/s],
// [deg/s^2]; every motion-reading command converts T [ms], X [mm], ... and refuses a unit it
// does not know, naming the column and the unit; an angle beyond 2 pi in radians is computed
// and noted on stderr once.

// GCC 12 warns falsely (-Wrestrict) in std::string's operator+ of a literal and a temporary
// when it inlines it here; the warning is off for this file (before <string> is included).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "answers_support.hpp"

namespace tmbs::cli::testing {
namespace {

constexpr std::uint64_t kSeed = 20260102;

/// "a,b,c,d,e,f" of a pose with its angles divided by `angle_unit`.
std::string pose_text(const std::array<double, 6>& pose, double angle_unit) {
  std::string text;
  for (std::size_t k = 0; k < 6; ++k) {
    text += (k == 0 ? "" : ",") + shortest(k < 3 ? pose[k] / angle_unit : pose[k]);
  }
  return text;
}

constexpr double kRadPerDeg = 1.0 / kDegPerRad;

/// A command with its pose option, in radians and in degrees, gives the same table.
void expect_degrees_agree(const std::string& command, const std::string& radians_option,
                          const std::string& degrees_option) {
  const RunResult radians = run_tmbs(command + " -f csv " + radians_option);
  const RunResult degrees = run_tmbs(command + " -f csv --degrees " + degrees_option);
  ASSERT_EQ(radians.status, degrees.status) << command << ": " << radians.err << degrees.err;
  expect_same_table(parse_csv(radians.out), parse_csv(degrees.out), command + " " + degrees_option);
}

TEST(Degrees, EveryPoseOptionReadsDegreesAndTheOutputIsInDegrees) {
  for (const auto& pose : generated_poses(3, kSeed)) {
    const std::string rad = "--pose " + pose_text(pose, 1.0);
    const std::string deg = "--pose " + pose_text(pose, kRadPerDeg);
    expect_degrees_agree("lengths", rad, deg);
    expect_degrees_agree("jacobian", rad, deg);
    expect_degrees_agree("hold", rad, deg);
    expect_degrees_agree("wrench --forces 1000,2000,3000,-1000,500,100", rad, deg);
    // Angular rates: WX..WZ in deg/s with --degrees.
    expect_degrees_agree("rates", rad + " --rates 0.1,-0.2,0.05,1,2,3",
                         deg + " --rates " + shortest(0.1 * kDegPerRad) + "," +
                             shortest(-0.2 * kDegPerRad) + "," + shortest(0.05 * kDegPerRad) +
                             ",1,2,3");
    expect_degrees_agree("simulate --end-time 0.1 --interval 0.05", rad, deg);
  }
  // The headers say degrees.
  const RunResult lengths = run_tmbs("lengths -f csv --degrees --pose 20,0,0,0,0,0");
  const CsvTable table = parse_csv(lengths.out);
  EXPECT_EQ(table.titles.at(0), "EUx [deg]");
  EXPECT_EQ(table.number(0, "EUx"), 20.0);
  const RunResult simulate =
      run_tmbs("simulate -f csv --degrees --end-time 0.05 --interval 0.05 --columns WX,WDX");
  EXPECT_EQ(parse_csv(simulate.out).titles,
            (std::vector<std::string>{"WX [deg/s]", "WDX [deg/s^2]"}));
  // The servo's amplitudes and its output.
  expect_degrees_agree("servo --end-time 0.02 --interval 0.01", "--step EUx,0.01",
                       "--step EUx," + shortest(0.01 * kDegPerRad));
  expect_degrees_agree("servo --end-time 0.02 --interval 0.01", "--sine EUy,0.01,2",
                       "--sine EUy," + shortest(0.01 * kDegPerRad) + ",2");
}

TEST(Degrees, CsvColumnsInDegreesByTheHeaderOrByTheOptionAgreeWithRadians) {
  const auto poses = generated_poses(8, kSeed + 1);
  const std::string radians = poses_csv(poses);
  const std::string header_degrees =
      poses_csv(poses, "EUx [deg],EUy [deg],EUz [deg],X,Y,Z", kRadPerDeg);
  const std::string plain_degrees = poses_csv(poses, "EUx,EUy,EUz,X,Y,Z", kRadPerDeg);
  for (const std::string command : {"lengths", "jacobian", "wrench --forces 1,2,3,4,5,6"}) {
    const RunResult base = run_tmbs(command + " -f csv -i -", radians);
    ASSERT_EQ(base.status, 0) << command << base.err;
    // [deg] in the header: converted; the output stays in radians without --degrees.
    const RunResult by_header = run_tmbs(command + " -f csv -i -", header_degrees);
    ASSERT_EQ(by_header.status, 0) << command << by_header.err;
    const CsvTable header_table = parse_csv(by_header.out);
    EXPECT_EQ(header_table.titles.at(0), "EUx [rad]");
    expect_same_table(parse_csv(base.out), header_table, command + " [deg] header");
    // --degrees: unit-less columns are degrees, and so is the output.
    const RunResult by_option = run_tmbs(command + " -f csv --degrees -i -", plain_degrees);
    ASSERT_EQ(by_option.status, 0) << command << by_option.err;
    expect_same_table(parse_csv(base.out), parse_csv(by_option.out), command + " --degrees");
  }
  // `pose` writes the poses of lengths in degrees: the same as radians.
  const RunResult lengths = run_tmbs("lengths -f csv -i - --columns L1,L2,L3,L4,L5,L6", radians);
  const RunResult in_radians = run_tmbs("pose -f csv -i -", lengths.out);
  const RunResult in_degrees = run_tmbs("pose -f csv --degrees -i -", lengths.out);
  ASSERT_EQ(in_radians.status, 0) << in_radians.err;
  expect_same_table(parse_csv(in_radians.out), parse_csv(in_degrees.out), "pose --degrees");
  const RunResult assemblies = run_tmbs("assemblies -f csv --degrees --lengths " + [&] {
    const CsvTable t = parse_csv(lengths.out);
    return fmt::format("{},{},{},{},{},{}", t.text(0, "L1"), t.text(0, "L2"), t.text(0, "L3"),
                       t.text(0, "L4"), t.text(0, "L5"), t.text(0, "L6"));
  }());
  const CsvTable modes = parse_csv(assemblies.out);
  EXPECT_EQ(modes.titles.at(modes.column("EUx")), "EUx [deg]") << assemblies.err;
}

TEST(HeaderUnits, EveryMotionReadingCommandConvertsTheUnitsItKnows) {
  const Motion motion = generated_motion(12, kSeed + 2);
  const std::string base = motion_csv(motion);
  // T in ms, the angles in deg, X in mm, Y in cm, Z in m: the same motion.
  const std::string converted = motion_csv(
      motion, {"T [ms]", "EUx [deg]", "EUy [deg]", "EUz [rad]", "X [mm]", "Y [cm]", "Z [m]"},
      {1e-3, kRadPerDeg, kRadPerDeg, 1.0, 1.0 / 25.4, 1.0 / 2.54, 1.0 / 0.0254});
  for (const std::string command :
       {"trajectory -f csv -i", "servo -f csv --end-time 0.1 --interval 0.05 --command"}) {
    const RunResult expected = run_tmbs(command + " " + write_file("units_base.csv", base));
    ASSERT_EQ(expected.status, 0) << command << expected.err;
    const RunResult actual = run_tmbs(command + " " + write_file("units_converted.csv", converted));
    ASSERT_EQ(actual.status, 0) << command << actual.err;
    const CsvTable table = parse_csv(actual.out);
    // Written back in tmbs's units, never the input's.
    EXPECT_EQ(table.titles.at(0), "T [s]");
    // servo integrates adaptively (rtol = atol = 1e-10 a step): inputs one ulp apart may take
    // other steps, so its rows agree to the integrator's tolerance over the run (the
    // accelerations and forces, derivatives of the state through the loop's gains, to about
    // 3e-8 relative here), not to 1e-12; a unit taken wrongly is off by 25.4 or 57.3 times.
    const bool integrated = command.rfind("servo", 0) == 0;
    expect_same_table(parse_csv(expected.out), table, command + " units", integrated ? 1e-6 : 1e-12,
                      integrated ? 1e-4 : 1e-12);
  }
  // The poses' commands read the same units.
  std::vector<std::array<double, 6>> poses = motion.pose;
  std::string millimetres = "EUx [deg],EUy,EUz,X [mm],Y [ft],Z [in]\n";
  for (const auto& pose : poses) {
    millimetres += fmt::format("{},{},{},{},{},{}\n", shortest(pose[0] * kDegPerRad),
                               shortest(pose[1]), shortest(pose[2]), shortest(pose[3] * 25.4),
                               shortest(pose[4] / 12.0), shortest(pose[5]));
  }
  const RunResult lengths = run_tmbs("lengths -f csv -i -", poses_csv(poses));
  const RunResult lengths_units = run_tmbs("lengths -f csv -i -", millimetres);
  ASSERT_EQ(lengths_units.status, 0) << lengths_units.err;
  expect_same_table(parse_csv(lengths.out), parse_csv(lengths_units.out), "lengths units");
  // Rates in deg/s, forces in N.
  const RunResult rates =
      run_tmbs("rates -f csv --pose 0,0,0,0,0,0 -i -", "WX,WY,WZ,VX,VY,VZ\n0.1,0.2,-0.1,1,2,3\n");
  const RunResult rates_units = run_tmbs(
      "rates -f csv --pose 0,0,0,0,0,0 -i -",
      "WX [deg/s],WY [deg/s],WZ [deg/s],VX [mm/s],VY,VZ\n" + shortest(0.1 * kDegPerRad) + "," +
          shortest(0.2 * kDegPerRad) + "," + shortest(-0.1 * kDegPerRad) + ",25.4,2,3\n");
  expect_same_table(parse_csv(rates.out), parse_csv(rates_units.out), "rates units");
  const RunResult wrench = run_tmbs("wrench -f csv --pose 0,0,0,0,0,0 -i -",
                                    "Q1,Q2,Q3,Q4,Q5,Q6\n4.4482216152605,0,0,0,0,0\n");
  const RunResult wrench_units =
      run_tmbs("wrench -f csv --pose 0,0,0,0,0,0 -i -",
               "Q1 [lb],Q2,Q3,Q4,Q5,Q6 [N]\n4.4482216152605,0,0,0,0,0\n");
  EXPECT_EQ(parse_csv(wrench.out).number(0, "FZ"), parse_csv(wrench_units.out).number(0, "FZ"));
}

TEST(HeaderUnits, AUnitTmbsDoesNotKnowIsRefusedNamingTheColumnAndTheUnit) {
  const Motion motion = generated_motion(6, kSeed + 3);
  const struct {
    std::array<std::string, 7> header;
    const char* named;
  } cases[] = {
      {{"T [h]", "EUx", "EUy", "EUz", "X", "Y", "Z"}, "column \"T [h]\": the unit [h]"},
      {{"T", "EUx [grad]", "EUy", "EUz", "X", "Y", "Z"}, "column \"EUx [grad]\": the unit [grad]"},
      {{"T", "EUx", "EUy", "EUz", "X [s]", "Y", "Z"}, "column \"X [s]\": the unit [s]"},
      {{"T", "EUx", "EUy", "EUz", "X", "Y", "Z [furlong]"}, "the unit [furlong]"},
  };
  for (const auto& test : cases) {
    const std::string path = write_file("bad_unit.csv", motion_csv(motion, test.header));
    for (const std::string command : {"trajectory -i", "servo --end-time 0.1 --command"}) {
      const RunResult result = run_tmbs(command + " " + path);
      EXPECT_EQ(result.status, 2) << command << " " << test.named;
      EXPECT_NE(result.err.find(test.named), std::string::npos) << command << ": " << result.err;
      EXPECT_TRUE(result.out.empty()) << command;
    }
  }
  const RunResult lengths = run_tmbs("lengths -i -", "EUx [rev],EUy,EUz,X,Y,Z\n0,0,0,0,0,0\n");
  EXPECT_EQ(lengths.status, 2);
  EXPECT_NE(lengths.err.find("column \"EUx [rev]\": the unit [rev] is not one tmbs reads for EUx "
                             "(it reads [rad], [deg])"),
            std::string::npos)
      << lengths.err;
}

TEST(Degrees, TrajectoryReadsAndWritesDegreesAndExactRatesInDegreesPerSecond) {
  const Motion motion = generated_motion(15, kSeed + 4);
  const RunResult radians =
      run_tmbs("trajectory -f csv -i " + write_file("d_rad.csv", motion_csv(motion)));
  const RunResult degrees = run_tmbs(
      "trajectory -f csv --degrees -i " +
      write_file("d_deg.csv", motion_csv(motion, {"T", "EUx", "EUy", "EUz", "X", "Y", "Z"},
                                         {1, kRadPerDeg, kRadPerDeg, kRadPerDeg, 1, 1, 1})));
  ASSERT_EQ(degrees.status, 0) << degrees.err;
  const CsvTable table = parse_csv(degrees.out);
  EXPECT_EQ(table.titles.at(1), "EUx [deg]");
  expect_same_table(parse_csv(radians.out), table, "trajectory --degrees");
  // Exact rates WX [deg/s], VZ [mm/s] and accelerations WDX [deg/s^2], AZ [m/s^2].
  const RunResult exact = run_tmbs("trajectory -f csv -i -",
                                   "T,EUx,EUy,EUz,X,Y,Z,WX,WY,WZ,VX,VY,VZ,WDX,WDY,WDZ,AX,AY,AZ\n"
                                   "0,0.1,0,0,0,0,0,0.2,0,0,0,0,1,0.3,0,0,0,0,2\n");
  const RunResult exact_units = run_tmbs(
      "trajectory -f csv -i -",
      "T,EUx [deg],EUy,EUz,X,Y,Z,WX [deg/s],WY,WZ,VX,VY,VZ [mm/s],WDX [deg/s^2],WDY,WDZ,AX,AY,"
      "AZ [m/s^2]\n0," +
          shortest(0.1 * kDegPerRad) + ",0,0,0,0,0," + shortest(0.2 * kDegPerRad) +
          ",0,0,0,0,25.4," + shortest(0.3 * kDegPerRad) + ",0,0,0,0,0.0508\n");
  ASSERT_EQ(exact.status, 0) << exact.err;
  ASSERT_EQ(exact_units.status, 0) << exact_units.err;
  expect_same_table(parse_csv(exact.out), parse_csv(exact_units.out), "trajectory exact rates");
}

TEST(Degrees, AnAngleBeyondTwoPiInRadiansIsComputedAndNotedOnce) {
  const RunResult option = run_tmbs("lengths -f csv --pose 20,0,0,0,0,0");
  EXPECT_EQ(option.status, 0) << option.err;
  EXPECT_NE(option.err.find("angles are in radians; use --degrees"), std::string::npos)
      << option.err;
  // Computed as given: the lengths of 20 rad, which are those of 20 - 6 pi rad.
  const RunResult wrapped =
      run_tmbs("lengths -f csv --pose " + shortest(20.0 - 6.0 * std::numbers::pi) + ",0,0,0,0,0");
  EXPECT_TRUE(
      close(parse_csv(option.out).number(0, "L1"), parse_csv(wrapped.out).number(0, "L1"), 1e-12));
  EXPECT_EQ(wrapped.err, "");
  // Once per run, however many rows; none with --degrees or a [rad] header.
  const std::string csv = "EUx,EUy,EUz,X,Y,Z\n20,0,0,0,0,0\n0,-30,0,0,0,0\n0,0,7,0,0,0\n";
  const RunResult rows = run_tmbs("lengths -f csv -i -", csv);
  std::size_t count = 0;
  for (std::size_t at = rows.err.find("use --degrees"); at != std::string::npos;
       at = rows.err.find("use --degrees", at + 1)) {
    ++count;
  }
  EXPECT_EQ(count, 1u) << rows.err;
  EXPECT_EQ(run_tmbs("lengths -f csv --degrees -i -", csv).err, "");
  const RunResult trajectory = run_tmbs("trajectory -f csv -i -",
                                        "T,EUx,EUy,EUz,X,Y,Z\n0,7,0,0,0,0,0\n0.1,7,0,0,0,0,0\n"
                                        "0.2,7,0,0,0,0,0\n");
  EXPECT_NE(trajectory.err.find("angles are in radians; use --degrees"), std::string::npos)
      << trajectory.err;
}

}  // namespace
}  // namespace tmbs::cli::testing
