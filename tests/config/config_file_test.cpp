#include <fmt/format.h>
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <variant>

#include "eigen_testing.hpp"
#include "tmbs/config/config.hpp"
#include "tmbs/kinematics/kinematics.hpp"

namespace tmbs::config {
namespace {

const std::string kTmbsFile = std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml";

Platform load_or_fail(const std::string& path) {
  auto loaded = load_config_file(path);
  if (!loaded.ok()) {
    const Error* error = &loaded.error();
    ADD_FAILURE() << error->message;
    return default_platform();
  }
  return loaded.value();
}

/// The message of a configuration that must be refused ("" if it was accepted).
std::string error_of(const std::string& text) {
  auto parsed = parse_config(text, "test.toml");
  if (!parsed.ok()) {
    const Error* error = &parsed.error();
    return error->message;
  }
  return "";
}

void expect_same(const Platform& a, const Platform& b) {
  // Bit for bit: the file holds the shortest round-trip decimals of the embedded values.
  EXPECT_EQ(a.geometry.p_BoBi_B, b.geometry.p_BoBi_B);
  EXPECT_EQ(a.geometry.p_PoPi_P, b.geometry.p_PoPi_P);
  EXPECT_EQ(a.geometry.hgt, b.geometry.hgt);
  EXPECT_EQ(a.geometry.dneutral, b.geometry.dneutral);
  EXPECT_EQ(a.geometry.stroke.has_value(), b.geometry.stroke.has_value());
  EXPECT_EQ(a.mass.inertia_P, b.mass.inertia_P);
  EXPECT_EQ(a.mass.mass_menu, b.mass.mass_menu);
  EXPECT_EQ(a.mass.mass_dynamics, b.mass.mass_dynamics);
  EXPECT_EQ(a.mass.gravity, b.mass.gravity);
}

/// The geometry and mass tables of data/tmbs.toml with `geometry_tables` in place of
/// [geometry.circles].
std::string with_geometry(const std::string& geometry_tables, const std::string& extra = "") {
  return "[geometry]\nhgt = 125.73\ndneutral = 160.0033\n" + extra + geometry_tables +
         "\n[mass]\ninertia = [59000.0, 59000.0, 118000.0]\nmass_menu = 468.75\n"
         "mass_dynamics = 192.0\ngravity = 386.4\n";
}

/// CONFIG's parameters with 9 in half spacings: the exact asin(9 / R) half angles.
const std::string kCircles =
    "[geometry.circles]\nbase_radius = 125.0\nplatform_radius = 100.0\n"
    "base_half_spacing = 9.0\nplatform_half_spacing = 9.0\nbase_start_angle_deg = 0.0\n"
    "platform_start_angle_deg = -60.0\n";

/// CONFIG's parameters as the listing gives them: the literal half angles DELB and DELP.
const std::string kListingCircles =
    "[geometry.circles]\nbase_radius = 125.0\nplatform_radius = 100.0\n"
    "base_half_angle_deg = 4.1288687\nplatform_half_angle_deg = 5.1636072\n"
    "base_start_angle_deg = 0.0\nplatform_start_angle_deg = -60.0\n";

std::string joints_table(const Matrix36d& base, const Matrix36d& platform) {
  const auto rows = [](const Matrix36d& joints) {
    std::string text = "[";
    for (int i = 0; i < kActuatorCount; ++i) {
      text += fmt::format("{}[{}, {}, {}]", i == 0 ? "" : ", ", joints(0, i), joints(1, i),
                          joints(2, i));
    }
    return text + "]";
  };
  return "[geometry.joints]\nbase = " + rows(base) + "\nplatform = " + rows(platform) + "\n";
}

TEST(ConfigFile, DataTmbsTomlIsTheEmbeddedDefault) {
  expect_same(load_or_fail(kTmbsFile), default_platform());
}

TEST(ConfigFile, TheEmbeddedDefaultIsValid) {
  const auto valid = validate_platform(default_platform());
  EXPECT_TRUE(valid.ok()) << valid.message();
}

TEST(ConfigFile, JointCoordinatesGivenDirectlyAreReadExactly) {
  const Geometry tmbs = tmbs_geometry();
  // fmt "{}" writes each coordinate in shortest round-trip form, so it reads back exactly.
  auto parsed = parse_config(with_geometry(joints_table(tmbs.p_BoBi_B, tmbs.p_PoPi_P)), "j");
  ASSERT_TRUE(parsed.ok()) << parsed.message();
  const Platform& config = parsed.value();
  EXPECT_EQ(config.geometry.p_BoBi_B, tmbs.p_BoBi_B);
  EXPECT_EQ(config.geometry.p_PoPi_P, tmbs.p_PoPi_P);
  EXPECT_EQ(config.geometry.hgt, 125.73);
}

TEST(ConfigFile, HalfAnglesAreTheDefaultAndHalfSpacingsTheExactAsin) {
  auto listing = parse_config(with_geometry(kListingCircles), "angles");
  ASSERT_TRUE(listing.ok()) << listing.message();
  EXPECT_EQ(listing.value().geometry.p_BoBi_B, tmbs_geometry().p_BoBi_B);
  EXPECT_EQ(listing.value().geometry.p_PoPi_P, tmbs_geometry().p_PoPi_P);
  auto spacing = parse_config(with_geometry(kCircles), "spacing");
  ASSERT_TRUE(spacing.ok()) << spacing.message();
  ConfigParameters parameters = tmbs_config_parameters();
  parameters.base_half_angle_deg.reset();
  parameters.platform_half_angle_deg.reset();
  const Geometry exact = make_geometry(parameters);
  EXPECT_EQ(spacing.value().geometry.p_BoBi_B, exact.p_BoBi_B);
  EXPECT_EQ(spacing.value().geometry.p_PoPi_P, exact.p_PoPi_P);
  // The literals put the joints 4.6e-8 in (base) and 1.9e-7 in (platform) from the exact
  // 9 in spacing (docs/geometry.md): 125 in * 2.1e-8 deg and 100 in * 1.09e-7 deg in radians.
  const double base_moved = (exact.p_BoBi_B - tmbs_geometry().p_BoBi_B).colwise().norm().maxCoeff();
  const double platform_moved =
      (exact.p_PoPi_P - tmbs_geometry().p_PoPi_P).colwise().norm().maxCoeff();
  EXPECT_NEAR(base_moved, 4.63e-8, 0.01e-8);
  EXPECT_NEAR(platform_moved, 1.905e-7, 0.001e-7);
}

TEST(ConfigFile, IntegersAreAcceptedAsNumbers) {
  std::string text = with_geometry(kListingCircles);
  text.replace(text.find("125.0"), 5, "125");
  auto parsed = parse_config(text, "i");
  ASSERT_TRUE(parsed.ok()) << parsed.message();
  EXPECT_EQ(parsed.value().geometry.p_BoBi_B, tmbs_geometry().p_BoBi_B);
}

TEST(ConfigFile, ATmbsScaledByTwoHasExactlyTwiceTheLengths) {
  const std::string text =
      "[geometry]\nhgt = 251.45999999999998\ndneutral = 320.0066\n"
      "[geometry.circles]\nbase_radius = 250.0\nplatform_radius = 200.0\n"
      "base_half_angle_deg = 4.1288687\nplatform_half_angle_deg = 5.1636072\n"
      "base_start_angle_deg = 0.0\nplatform_start_angle_deg = -60.0\n"
      "[mass]\ninertia = [59000.0, 59000.0, 118000.0]\nmass_menu = 468.75\n"
      "mass_dynamics = 192.0\ngravity = 386.4\n";
  auto parsed = parse_config(text, "scaled");
  ASSERT_TRUE(parsed.ok()) << parsed.message();
  const Geometry& scaled = parsed.value().geometry;
  const Geometry tmbs = tmbs_geometry();
  ASSERT_EQ(scaled.hgt, 2.0 * tmbs.hgt);
  // Scaling by a power of two is exact in binary floating point: every product, sum and
  // square root of the length computation scales exactly, so the lengths are exactly twice.
  Pose pose{Eigen::Vector3d(0.1, -0.05, 0.2), Eigen::Vector3d(3.0, -4.0, 5.0)};
  const Vector6d tmbs_length = actuator_lengths(tmbs, pose);
  pose.offset *= 2.0;
  EXPECT_EQ(actuator_lengths(scaled, pose), 2.0 * tmbs_length);
}

TEST(ConfigFile, StrokeLimitsAreRead) {
  auto parsed = parse_config(
      with_geometry(kCircles, "[geometry.stroke]\nmin_length = 130\nmax_length = 190.5\n"), "s");
  ASSERT_TRUE(parsed.ok()) << parsed.message();
  const auto& stroke = parsed.value().geometry.stroke;
  ASSERT_TRUE(stroke.has_value());
  EXPECT_EQ(stroke->min_length, 130.0);
  EXPECT_EQ(stroke->max_length, 190.5);
}

TEST(ConfigFile, AMissingFileIsNamed) {
  auto loaded = load_config_file("/nonexistent/tmbs.toml");
  ASSERT_TRUE(!loaded.ok());
  EXPECT_NE(loaded.message().find("/nonexistent/tmbs.toml"), std::string::npos);
}

struct InvalidCase {
  const char* what;
  std::string text;
  const char* message;  // a part of the expected message
};

TEST(ConfigFile, InvalidFilesAreRefusedWithTheKeyAndTheProblem) {
  std::string unknown = with_geometry(kCircles);
  unknown.insert(unknown.find("mass_menu"), "masss = 1\n");
  std::string string_value = with_geometry(kCircles);
  string_value.replace(string_value.find("125.73"), 6, "\"tall\"");
  std::string infinite = with_geometry(kCircles);
  infinite.replace(infinite.find("160.0033"), 8, "inf");
  std::string nan_value = with_geometry(kCircles);
  nan_value.replace(nan_value.find("192.0"), 5, "nan");
  std::string missing = with_geometry(kCircles);
  missing.erase(missing.find("dneutral = 160.0033\n"), 20);
  std::string zero_mass = with_geometry(kCircles);
  zero_mass.replace(zero_mass.find("468.75"), 6, "0.0");
  std::string negative_inertia = with_geometry(kCircles);
  negative_inertia.replace(negative_inertia.find("118000.0"), 8, "-1.0");
  std::string short_inertia = with_geometry(kCircles);
  short_inertia.replace(short_inertia.find("[59000.0, 59000.0, 118000.0]"), 28, "[1.0, 2.0]");
  std::string wide_spacing = with_geometry(kCircles);
  wide_spacing.replace(wide_spacing.find("base_half_spacing = 9.0"), 23,
                       "base_half_spacing = 130.0");
  std::string radius_spacing = with_geometry(kCircles);  // a pair's joints meet at the far side
  radius_spacing.replace(radius_spacing.find("base_half_spacing = 9.0"), 23,
                         "base_half_spacing = 125.0");
  std::string zero_spacing = with_geometry(kCircles);
  zero_spacing.replace(zero_spacing.find("platform_half_spacing = 9.0"), 27,
                       "platform_half_spacing = 0.0");
  std::string both_forms = with_geometry(kCircles);
  both_forms.insert(both_forms.find("base_start_angle_deg"), "base_half_angle_deg = 4.0\n");
  std::string neither_form = with_geometry(kCircles);
  neither_form.erase(neither_form.find("platform_half_spacing = 9.0\n"), 28);
  std::string wide_angle = with_geometry(kListingCircles);
  wide_angle.replace(wide_angle.find("5.1636072"), 9, "60.0");

  const Geometry tmbs = tmbs_geometry();
  Matrix36d coincident = tmbs.p_BoBi_B;
  coincident.col(4) = coincident.col(1);
  Matrix36d collinear;
  collinear << -50, -30, -10, 10, 30, 50, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0;
  Matrix36d radial = tmbs.p_PoPi_P;  // platform joints above their base joints: legs vertical
  radial.topRows<2>() = tmbs.p_BoBi_B.topRows<2>();

  const InvalidCase cases[] = {
      {"not TOML", "[geometry\nhgt = 1", "not valid TOML"},
      {"unknown key", unknown, "key 'mass.masss': unknown key"},
      {"unknown table", with_geometry(kCircles) + "[extra]\n", "key 'extra': unknown key"},
      {"wrong type", string_value, "key 'geometry.hgt': expected a number, found a string"},
      {"infinite", infinite, "key 'geometry.dneutral': the number must be finite"},
      {"NaN", nan_value, "key 'mass.mass_dynamics': the number must be finite"},
      {"missing key", missing, "key 'geometry.dneutral': missing"},
      {"missing table", "[mass]\nmass_menu = 1.0\n", "key 'geometry': missing table"},
      {"no joints", with_geometry(""), "give the joints"},
      {"both joint tables", with_geometry(kCircles + joints_table(tmbs.p_BoBi_B, tmbs.p_PoPi_P)),
       "not both"},
      {"zero mass", zero_mass, "key 'mass.mass_menu': must be positive"},
      {"negative inertia", negative_inertia, "key 'mass.inertia[2]': must be positive"},
      {"short inertia", short_inertia, "key 'mass.inertia': expected an array of 3 elements"},
      {"spacing beyond radius", wide_spacing,
       "key 'geometry.circles.base_half_spacing': must be at least 0 and less than base_radius"},
      {"spacing equal to the radius", radius_spacing,
       "key 'geometry.circles.base_half_spacing': must be at least 0 and less than base_radius"},
      {"zero spacing", zero_spacing,
       "geometry.circles (platform joints)': joints 1 and 2 coincide"},
      {"half spacing and half angle", both_forms,
       "key 'geometry.circles.base_half_spacing': give base_half_spacing or "
       "base_half_angle_deg, not both"},
      {"neither", neither_form,
       "key 'geometry.circles.platform_half_spacing': missing (or give "
       "platform_half_angle_deg)"},
      {"half angle of 60 deg", wide_angle,
       "key 'geometry.circles.platform_half_angle_deg': must be at least 0 and less than 60"},
      {"coincident joints", with_geometry(joints_table(coincident, tmbs.p_PoPi_P)),
       "key 'geometry.joints.base': joints 2 and 5 coincide"},
      {"collinear joints", with_geometry(joints_table(tmbs.p_BoBi_B, collinear)),
       "key 'geometry.joints.platform': the six joints are collinear"},
      {"five joints", with_geometry("[geometry.joints]\nbase = [[1,0,0]]\nplatform = []\n"),
       "key 'geometry.joints.base': expected an array of 6 elements, found 1"},
      {"singular S", with_geometry(joints_table(tmbs.p_BoBi_B, radial)),
       "rate matrix S is singular at the neutral pose"},
      {"stroke reversed",
       with_geometry(kCircles, "[geometry.stroke]\nmin_length = 190\nmax_length = 130\n"),
       "min_length must be less than max_length"},
  };
  for (const InvalidCase& test : cases) {
    const std::string message = error_of(test.text);
    EXPECT_NE(message.find(test.message), std::string::npos)
        << test.what << ": expected \"" << test.message << "\" in \"" << message << "\"";
    EXPECT_EQ(message.rfind("test.toml", 0), 0u) << test.what << ": " << message;
  }
}

}  // namespace
}  // namespace tmbs::config

namespace tmbs::config {
namespace {

TEST(ConfigFile, AnyBytesGiveAConfigOrAMessage) {
  // Random mutations of a valid file (fixed seed): never a throw or a crash, and a message
  // that starts with the source name whenever the text is refused.
  std::mt19937 random(11);
  const std::string valid = with_geometry(kCircles);
  std::uniform_int_distribution<std::size_t> position(0, valid.size() - 1);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int trial = 0; trial < 500; ++trial) {
    std::string text = valid;
    for (int k = 0; k < 3; ++k) {
      text[position(random)] = static_cast<char>(byte(random));
    }
    auto parsed = parse_config(text, "fuzz.toml");
    if (!parsed.ok()) {
      const Error* error = &parsed.error();
      EXPECT_EQ(error->message.rfind("fuzz.toml", 0), 0u) << error->message;
    }
  }
}

}  // namespace
}  // namespace tmbs::config
