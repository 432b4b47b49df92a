// tmbs workspace and tmbs draw run as a user runs them: the data sheet's numbers against the
// core, the limits' messages, and the pictures gnuplot draws (their size and elements).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/workspace/workspace.hpp"

namespace tmbs::cli::testing {
namespace {

std::string read_all(const std::string& path) {
  std::string text;
  if (std::FILE* file = std::fopen(path.c_str(), "rb")) {
    char buffer[65536];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;) {
      text.append(buffer, n);
    }
    std::fclose(file);
  }
  return text;
}

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t count = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + needle.size())) {
    ++count;
  }
  return count;
}

/// Width and height of a PNG from its IHDR chunk (big-endian, bytes 16..23).
std::pair<std::uint32_t, std::uint32_t> png_size(const std::string& png) {
  const auto byte = [&png](std::size_t k) { return static_cast<std::uint8_t>(png.at(k)); };
  const auto word = [&byte](std::size_t k) {
    return (std::uint32_t{byte(k)} << 24) | (std::uint32_t{byte(k + 1)} << 16) |
           (std::uint32_t{byte(k + 2)} << 8) | std::uint32_t{byte(k + 3)};
  };
  return {word(16), word(20)};
}

const std::array<std::string, 6> kDofNames = {"EUx", "EUy", "EUz", "X", "Y", "Z"};

TEST(Workspace, CsvRowsAreTheCoreExcursionsSpeedsAndForcesBitForBit) {
  const RunResult result =
      run_tmbs("workspace --stroke 130,190 --max-speed 10 --force -50000,50000 --format csv");
  ASSERT_EQ(result.status, 0) << result.err;
  const CsvTable table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), 7u);
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const Excursions e = excursions(geometry, {130.0, 190.0}, Pose::neutral());
  const Speeds s = speeds(geometry, Pose::neutral(), 10.0);
  const PureWrenches w = pure_wrenches(geometry, Pose::neutral(), {-50000.0, 50000.0},
                                       mass.mass_dynamics, mass.gravity);
  for (std::size_t k = 0; k < 6; ++k) {
    const int dof = static_cast<int>(k);
    EXPECT_EQ(table.text(k, "dof"), kDofNames[k]);
    EXPECT_EQ(table.number(k, "min"), e.dof[k].min);
    EXPECT_EQ(table.number(k, "max"), e.dof[k].max);
    EXPECT_EQ(table.text(k, "max_limit"), fmt::format("L{} {}", e.dof[k].max_limit.actuator + 1,
                                                      bound_name(e.dof[k].max_limit.bound)));
    EXPECT_EQ(table.number(k, "speed"), s.speed(dof));
    // With the platform's weight held, and about zero force without it.
    EXPECT_EQ(table.number(k, "force_min"), w.held_min(dof));
    EXPECT_EQ(table.number(k, "force_max"), w.held_max(dof));
    EXPECT_EQ(table.number(k, "force_min_no_weight"), w.min(dof));
    EXPECT_EQ(table.number(k, "force_max_no_weight"), w.max(dof));
    EXPECT_EQ(table.text(k, "status"), "ok");
  }
  EXPECT_EQ(table.text(6, "dof"), "payload");
  EXPECT_EQ(table.number(6, "force_max"), w.payload_lb);
}

TEST(Workspace, JsonAtAPoseAndTextAsADataSheet) {
  const RunResult json_run =
      run_tmbs("workspace --stroke 130,190 --pose 0,0,0,0,0,10 --format json");
  ASSERT_EQ(json_run.status, 0) << json_run.err;
  const nlohmann::json json = nlohmann::json::parse(json_run.out);
  ASSERT_EQ(json.size(), 6u);  // no force limits: no payload row
  Pose pose = Pose::neutral();
  pose.offset.z() = 10.0;
  const Excursions e = excursions(tmbs_geometry(), {130.0, 190.0}, pose);
  EXPECT_EQ(json[5].at("max").get<double>(), e.dof[5].max);
  EXPECT_TRUE(json[5].at("speed").is_null());  // no speed limit: null
  const RunResult text =
      run_tmbs("workspace --stroke 130,190 --max-speed 10 --force -50000,50000 --format text");
  ASSERT_EQ(text.status, 0) << text.err;
  for (const char* expected :
       {"roll EUx", "heave Z", " deg ", " rad ", " in ", " m ", " deg/s ", " rad/s ", " in/s ",
        " m/s ", " lb ", " kN ", " in lb ", " kN m", "Payload held at rest"}) {
    EXPECT_NE(text.out.find(expected), std::string::npos) << expected << "\n" << text.out;
  }
}

TEST(Workspace, SaysClearlyWhenNoLimitIsGivenOrTheyAreBad) {
  const RunResult none = run_tmbs("workspace --format csv");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("no limits given"), std::string::npos) << none.err;
  const RunResult reversed = run_tmbs("workspace --stroke 190,130");
  EXPECT_EQ(reversed.status, 2);
  EXPECT_NE(reversed.err.find("--stroke"), std::string::npos) << reversed.err;
  const RunResult outside = run_tmbs("workspace --stroke 170,190");
  EXPECT_EQ(outside.status, 2);
  EXPECT_NE(outside.err.find("outside the stroke"), std::string::npos) << outside.err;
  const RunResult plot_alone = run_tmbs("workspace --plot x.png");
  EXPECT_EQ(plot_alone.status, 2);  // no limits: nothing to draw
}

/// The report's TMBS (data/tmbs.toml) with a [limits] table appended.
std::string tmbs_with_limits(const std::string& name, const std::string& limits_table) {
  return write_file(name, read_all(std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml") +
                              "\n[limits]\n" + limits_table);
}

TEST(Workspace, ReadsTheConfigurationsLimitsAndOptionsWinOverThem) {
  const std::string config = tmbs_with_limits(
      "limits.toml",
      "min_length = 130.0\nmax_length = 190.0\nmax_speed = 10.0\nmin_force = -50000.0\n"
      "max_force = 50000.0\n");
  const RunResult from_options =
      run_tmbs("workspace --stroke 130,190 --max-speed 10 --force -50000,50000 --format csv");
  const RunResult from_config = run_tmbs("--config " + config + " workspace --format csv");
  ASSERT_EQ(from_config.status, 0) << from_config.err;
  // The same limits give the same data sheet, bit for bit (the same computation).
  EXPECT_EQ(from_config.out, from_options.out);
  // An option replaces its limit only: the speeds change, the stroke and forces stay.
  const RunResult faster =
      run_tmbs("--config " + config + " workspace --max-speed 20 --format csv");
  const RunResult faster_options =
      run_tmbs("workspace --stroke 130,190 --max-speed 20 --force -50000,50000 --format csv");
  ASSERT_EQ(faster.status, 0) << faster.err;
  EXPECT_EQ(faster.out, faster_options.out);
  EXPECT_NE(faster.out, from_options.out);

  const std::string one_sided = tmbs_with_limits("one-sided.toml", "max_force = 50000.0\n");
  const RunResult refused = run_tmbs("--config " + one_sided + " workspace --format csv");
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("min_force"), std::string::npos) << refused.err;
}

TEST(Workspace, SlicesAndVolumeInCsvAndTheirContourPlotAsSvg) {
  const std::string svg = (scratch_dir() + "/workspace.svg");
  const RunResult result = run_tmbs(
      "workspace --stroke 130,190 --slices --levels -10,10 "
      "--rays 64 --grid 15 --cells 8 --format csv --plot " +
      svg);
  ASSERT_EQ(result.status, 0) << result.err;
  const CsvTable table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), 5u);  // XY at -10 and 10, XZ, YZ, volume
  EXPECT_EQ(table.text(0, "plane"), "XY");
  EXPECT_EQ(table.number(1, "level"), 10.0);
  EXPECT_EQ(table.text(4, "plane"), "volume");
  const Slice slice = trace_slice(tmbs_geometry(), {130.0, 190.0}, Eigen::Vector3d::Zero(),
                                  Eigen::Vector3d(0.0, 0.0, 10.0), SlicePlane::kXY, 64);
  EXPECT_EQ(table.number(1, "size"), slice.area);
  EXPECT_GT(table.number(4, "size"), 0.0);
  EXPECT_GE(table.number(0, "min_cond_S"), 1.0);
  const std::string picture = read_all(svg);
  ASSERT_FALSE(picture.empty());
  EXPECT_NE(picture.find("<svg"), std::string::npos);
  for (const char* text : {"XY slice, Z = -10.00 in", "XY slice, Z = 10.00 in", "XZ slice",
                           "YZ slice", "boundary", "cond S contours"}) {
    EXPECT_NE(picture.find(text), std::string::npos) << text;
  }
  // A boundary and contour lines in each of the four panels, plus axes and tics.
  EXPECT_GE(count_of(picture, "<path"), 4u * 2u);
}

TEST(Draw, SvgHasTheBaseThePlatformTheSixActuatorsAndTheGun) {
  const std::string svg = (scratch_dir() + "/draw.svg");
  const RunResult result = run_tmbs("draw --pose 0.2,0,0,0,0,10 --stroke 130,190 --output " + svg);
  ASSERT_EQ(result.status, 0) << result.err;
  const std::string picture = read_all(svg);
  EXPECT_NE(picture.find("width=\"900\""), std::string::npos);
  EXPECT_NE(picture.find("height=\"700\""), std::string::npos);
  Pose pose = Pose::neutral();
  pose.euler.x() = 0.2;
  pose.offset.z() = 10.0;
  const Vector6d length = actuator_lengths(tmbs_geometry(), pose);
  for (int i = 0; i < kActuatorCount; ++i) {
    // Each actuator's length to 0.01 in is listed, with its margin to the stroke.
    const std::string label = fmt::format("L{} {:.2f} in, margin {:.2f}", i + 1, length(i),
                                          std::min(length(i) - 130.0, 190.0 - length(i)));
    EXPECT_NE(picture.find(label), std::string::npos) << label;
  }
  for (const char* text : {"gun x_P", "y_P", "z_P", "base", "platform", "actuators", "EUx 11.46",
                           "margin to the stroke 130..190 in"}) {
    EXPECT_NE(picture.find(text), std::string::npos) << text;
  }
  // The base and platform outlines, six actuators and the axes are drawn as paths.
  EXPECT_GE(count_of(picture, "<path"), 6u + 2u);
}

TEST(Draw, PngHasTheRequestedSizeAndAGifAnimatesEveryRow) {
  const std::string png = (scratch_dir() + "/draw.png");
  const RunResult drawn = run_tmbs("draw --size 640,480 --output " + png);
  ASSERT_EQ(drawn.status, 0) << drawn.err;
  const std::string picture = read_all(png);
  ASSERT_GT(picture.size(), 24u);
  EXPECT_EQ(picture.substr(1, 3), "PNG");
  EXPECT_EQ(png_size(picture), std::make_pair(640u, 480u));

  const std::string rows = write_file("motion.csv",
                                      "t,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n0.1,0.1,0,0,0,0,5\n"
                                      "0.2,0.2,0,0,0,0,10\n0.3,0.1,0,0,5,0,5\n");
  const std::string gif = (scratch_dir() + "/motion.gif");
  const RunResult animated =
      run_tmbs("draw --input " + rows + " --animate " + gif + " --size 320,240");
  ASSERT_EQ(animated.status, 0) << animated.err;
  const std::string animation = read_all(gif);
  ASSERT_GT(animation.size(), 10u);
  EXPECT_EQ(animation.substr(0, 6), "GIF89a");
  EXPECT_EQ(
      static_cast<unsigned char>(animation[6]) | (static_cast<unsigned char>(animation[7]) << 8),
      320);
  // One graphic control extension (0x21 0xF9 0x04) per frame: four rows, four frames.
  EXPECT_EQ(count_of(animation, std::string("\x21\xF9\x04", 3)), 4u);
}

TEST(WorkspaceCommand, ASingularWrenchMapHasNoForceNumbersAndTheSameSheetEachRun) {
  // 1e200 in away the wrench map is singular: the sheet's force cells have no value (not the
  // numbers a refused computation never wrote), the units stay, and two runs agree.
  const std::string command = "workspace --force -1e308,1e308 --pose 0,0,0,1e200,0,0 --format csv";
  const RunResult first = run_tmbs(command);
  const RunResult second = run_tmbs(command);
  EXPECT_EQ(first.out, second.out);
  const CsvTable table = parse_csv(first.out);
  ASSERT_EQ(table.rows.size(), 7u);
  for (std::size_t k = 0; k < 6; ++k) {
    for (const char* column :
         {"force_min", "force_max", "force_min_no_weight", "force_max_no_weight"}) {
      EXPECT_EQ(table.text(k, column), "") << k << " " << column;
    }
    EXPECT_EQ(table.text(k, "force_unit"), k < 3 ? "in lb" : "lb");
    EXPECT_EQ(table.text(k, "status"), "singular wrench map");
  }
  EXPECT_EQ(table.text(6, "dof"), "payload");
  EXPECT_EQ(table.text(6, "status"), "singular wrench map");
}

TEST(Draw, RefusesWhatItCannotDraw) {
  EXPECT_EQ(run_tmbs("draw").status, 2);
  EXPECT_EQ(run_tmbs("draw --output x.txt").status, 2);
  EXPECT_EQ(run_tmbs("draw --animate x.png").status, 2);
  const RunResult below =
      run_tmbs("draw --pose 0,0,0,0,0,-200 --output " + (scratch_dir() + "/below.png"));
  EXPECT_EQ(below.status, 2);
  EXPECT_NE(below.err.find("base plane"), std::string::npos) << below.err;
}

}  // namespace
}  // namespace tmbs::cli::testing
