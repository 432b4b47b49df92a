#include "tmbs/config/config.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "tmbs/config/actuator.hpp"
#include "tmbs/config/toml_depth.hpp"
#include "tmbs/model/validity.hpp"
#include "tree_reader.hpp"

namespace tmbs::config {
namespace {

using detail::ReadError;
using detail::TreeReader;

/// Which keys described the joints, for the messages of validate_platform.
struct JointKeys {
  std::string base;
  std::string platform;
};

/// The [limits] table: each limit optional; min_length and max_length here or in
/// [geometry.stroke], not both, and together they are the stroke the other commands use.
void read_limits(const toml::table& table, const TreeReader& reader, Platform& config) {
  const std::string path = "limits";
  reader.check_keys(
      table, path,
      {"min_length", "max_length", "max_speed", "max_acceleration", "min_force", "max_force"});
  const auto optional = [&](std::string_view key) -> std::optional<double> {
    if (table.get(key) == nullptr) {
      return std::nullopt;
    }
    return reader.number(table, path, key);
  };
  ActuatorLimits limits;
  limits.min_length = optional("min_length");
  limits.max_length = optional("max_length");
  limits.max_speed = optional("max_speed");
  limits.max_acceleration = optional("max_acceleration");
  limits.min_force = optional("min_force");
  limits.max_force = optional("max_force");
  if (config.geometry.stroke && (limits.min_length || limits.max_length)) {
    reader.fail(&table, path,
                "give the length limits in [limits] or in [geometry.stroke], not both");
  }
  if (const LimitsError error = validate_limits(limits); error != LimitsError::kNone) {
    reader.fail(&table, path, std::string(describe(error)));
  }
  if (limits.min_length && limits.max_length) {
    config.geometry.stroke = StrokeLimits{*limits.min_length, *limits.max_length};
  }
  config.limits = merge_limits(config.limits, limits);
}

/// CONFIG's parameters from [geometry.circles]: the two radii, the start angles and each pair's
/// half spacing [in] or half angle [deg] (not both).
ConfigParameters read_circles(const toml::table& circles_table, const TreeReader& reader,
                              double hgt, double dneutral) {
  const toml::table* circles = &circles_table;
  const std::string path = "geometry.circles";
  reader.check_keys(*circles, path,
                    {"base_radius", "platform_radius", "base_half_spacing", "platform_half_spacing",
                     "base_half_angle_deg", "platform_half_angle_deg", "base_start_angle_deg",
                     "platform_start_angle_deg"});
  ConfigParameters parameters{};
  parameters.base_radius = reader.number(*circles, path, "base_radius");
  parameters.platform_radius = reader.number(*circles, path, "platform_radius");
  parameters.base_start_angle_deg = reader.number(*circles, path, "base_start_angle_deg");
  parameters.platform_start_angle_deg = reader.number(*circles, path, "platform_start_angle_deg");
  parameters.hgt = hgt;
  parameters.dneutral = dneutral;
  // A pair by its half spacing [in] or its half angle [deg] (CONFIG's DELB, DELP), not both.
  const auto read_pair = [&](const std::string& which, double radius, double& half_spacing,
                             std::optional<double>& half_angle_deg) {
    const std::string spacing_key = which + "_half_spacing";
    const std::string angle_key = which + "_half_angle_deg";
    const toml::node* spacing = circles->get(spacing_key);
    const toml::node* angle = circles->get(angle_key);
    if ((spacing == nullptr) == (angle == nullptr)) {
      reader.fail(spacing != nullptr ? spacing : circles, path + "." + spacing_key,
                  spacing == nullptr ? "missing (or give " + angle_key + ")"
                                     : "give " + spacing_key + " or " + angle_key + ", not both");
    }
    if (spacing != nullptr) {
      half_spacing = reader.number(*circles, path, spacing_key);
      if (!(half_spacing >= 0.0 && half_spacing < radius)) {
        reader.fail(spacing, path + "." + spacing_key,
                    "must be at least 0 and less than " + which + "_radius");
      }
      return;
    }
    half_angle_deg = reader.number(*circles, path, angle_key);
    if (!(*half_angle_deg >= 0.0 && *half_angle_deg < 60.0)) {
      reader.fail(angle, path + "." + angle_key,
                  "must be at least 0 and less than 60 (the pairs are 120 deg apart)");
    }
    half_spacing = radius * sin_degrees(*half_angle_deg);  // for reference only
  };
  for (const char* which : {"base", "platform"}) {
    const std::string key = std::string(which) + "_radius";
    if (!(reader.number(*circles, path, key) > 0.0)) {
      reader.fail(circles->get(key), path + "." + key, "must be positive");
    }
  }
  read_pair("base", parameters.base_radius, parameters.base_half_spacing,
            parameters.base_half_angle_deg);
  read_pair("platform", parameters.platform_radius, parameters.platform_half_spacing,
            parameters.platform_half_angle_deg);
  return parameters;
}

/// The [mass] table: inertia [in lb s^2], mass_menu and mass_dynamics [lb s^2/in], gravity
/// [in/s^2].
MassProperties read_mass(const toml::table& root, const TreeReader& reader) {
  MassProperties properties{};  // every field is read below
  const toml::table& mass = reader.table(root, "", "mass", nullptr);
  reader.check_keys(mass, "mass", {"inertia", "mass_menu", "mass_dynamics", "gravity"});
  const toml::node* inertia = mass.get("inertia");
  if (inertia == nullptr) {
    reader.fail(&mass, "mass.inertia", "missing");
  }
  properties.inertia_P = reader.vector3(*inertia, "mass.inertia");
  properties.mass_menu = reader.number(mass, "mass", "mass_menu");
  properties.mass_dynamics = reader.number(mass, "mass", "mass_dynamics");
  properties.gravity = reader.number(mass, "mass", "gravity");
  return properties;
}

/// The limits the [actuator] table sets on a leg's flow and load pressure (valve_flow,
/// supply_pressure), where it gives the piston area, the supply pressure and the valve gain.
std::optional<HydraulicLimits> hydraulic_limits(const toml::table& root, const TreeReader& reader) {
  const toml::table* actuator = reader.optional_table(root, "", "actuator");
  if (actuator == nullptr) {
    return std::nullopt;
  }
  const toml::node* area = actuator->get("piston_area");
  const toml::node* supply = actuator->get("supply_pressure");
  const toml::node* gain = actuator->get("valve_gain");
  if (area == nullptr || supply == nullptr || gain == nullptr) {
    return std::nullopt;
  }
  return HydraulicLimits{reader.number_of(*area, "actuator.piston_area"),
                         reader.number_of(*supply, "actuator.supply_pressure"),
                         reader.number_of(*gain, "actuator.valve_gain")};
}

Platform read_config(const toml::table& root, const TreeReader& reader, JointKeys& keys) {
  reader.check_keys(root, "", {"geometry", "mass", "limits", "actuator"});
  // [actuator] serves servo --actuator hydraulic only, but every command checks the file whole.
  if (const toml::table* actuator = reader.optional_table(root, "", "actuator")) {
    reader.check_keys(*actuator, "actuator", kActuatorKeys);
    for (const auto& [key, node] : *actuator) {
      reader.number_of(node, "actuator." + std::string(key.str()));
    }
  }
  Platform config{Geometry{}, MassProperties{}, ActuatorLimits{}};  // every field is read below
  const toml::table& geometry = reader.table(root, "", "geometry", nullptr);
  reader.check_keys(geometry, "geometry", {"hgt", "dneutral", "circles", "joints", "stroke"});
  const double hgt = reader.number(geometry, "geometry", "hgt");
  const double dneutral = reader.number(geometry, "geometry", "dneutral");
  const toml::table* circles = reader.optional_table(geometry, "geometry", "circles");
  const toml::table* joints = reader.optional_table(geometry, "geometry", "joints");
  if ((circles == nullptr) == (joints == nullptr)) {
    reader.fail(&geometry, "geometry",
                circles == nullptr
                    ? "give the joints: a table [geometry.circles] (CONFIG's parameters) or "
                      "[geometry.joints] (coordinates)"
                    : "give either [geometry.circles] or [geometry.joints], not both");
  }
  if (circles != nullptr) {
    const std::string path = "geometry.circles";
    config.geometry = make_geometry(read_circles(*circles, reader, hgt, dneutral));
    keys = {path + " (base joints)", path + " (platform joints)"};
  } else {
    const std::string path = "geometry.joints";
    reader.check_keys(*joints, path, {"base", "platform"});
    config.geometry.p_BoBi_B = reader.joints(*joints, path, "base");
    config.geometry.p_PoPi_P = reader.joints(*joints, path, "platform");
    config.geometry.hgt = hgt;
    config.geometry.dneutral = dneutral;
    keys = {path + ".base", path + ".platform"};
  }
  if (const toml::table* stroke = reader.optional_table(geometry, "geometry", "stroke")) {
    const std::string path = "geometry.stroke";
    reader.check_keys(*stroke, path, {"min_length", "max_length"});
    config.geometry.stroke = StrokeLimits{reader.number(*stroke, path, "min_length"),
                                          reader.number(*stroke, path, "max_length")};
  }
  config.limits = limits_from_stroke(config.geometry.stroke);
  if (const toml::table* limits = reader.optional_table(root, "", "limits")) {
    read_limits(*limits, reader, config);
  }
  config.limits.hydraulic = hydraulic_limits(root, reader);

  config.mass = read_mass(root, reader);
  return config;
}

/// The configuration key of a field of the platform.
std::string key_of(PlatformField field, const JointKeys& keys) {
  switch (field) {
    case PlatformField::kBaseJoints:
      return keys.base;
    case PlatformField::kPlatformJoints:
      return keys.platform;
    case PlatformField::kHgt:
      return "geometry.hgt";
    case PlatformField::kDneutral:
      return "geometry.dneutral";
    case PlatformField::kInertiaX:
      return "mass.inertia[0]";
    case PlatformField::kInertiaY:
      return "mass.inertia[1]";
    case PlatformField::kInertiaZ:
      return "mass.inertia[2]";
    case PlatformField::kMassMenu:
      return "mass.mass_menu";
    case PlatformField::kMassDynamics:
      return "mass.mass_dynamics";
    case PlatformField::kGravity:
      return "mass.gravity";
    case PlatformField::kStrokeMin:
      return "geometry.stroke.min_length";
    case PlatformField::kStrokeMax:
      return "geometry.stroke.max_length";
    case PlatformField::kStroke:
      return "geometry.stroke";
    case PlatformField::kGeometry:
    case PlatformField::kNone:
      break;
  }
  return "geometry";
}

/// The core's check of the platform, in words naming the key.
Result<void> validate(const Platform& platform, const JointKeys& keys) {
  const PlatformCheck check = check_platform(platform);
  const bool joints =
      check.field == PlatformField::kBaseJoints || check.field == PlatformField::kPlatformJoints;
  const std::string key = "key '" + key_of(check.field, keys) + "': ";
  switch (check.fault) {
    case PlatformFault::kNone:
      return success();
    case PlatformFault::kNonFinite:
      return Error{key + (joints ? "the coordinates must be finite" : "the number must be finite")};
    case PlatformFault::kNotPositive:
      return Error{key + "must be positive"};
    case PlatformFault::kJointsCoincide:
      return Error{key + "joints " + std::to_string(check.joint_a) + " and " +
                   std::to_string(check.joint_b) + " coincide"};
    case PlatformFault::kJointsCollinear:
      return Error{key + "the six joints are collinear"};
    case PlatformFault::kStrokeOrder:
      return Error{key + "min_length must be less than max_length"};
    case PlatformFault::kZeroLengthAtNeutral:
      return Error{key + "an actuator has zero length at the neutral pose"};
    case PlatformFault::kNotNormal:
      return Error{key + "must be a normal double (at least 2.2e-308)"};
    case PlatformFault::kMassRatio:  // m r^2: the platform's size is as much the cause
      return Error{fmt::format(
          "keys 'mass.inertia', 'mass.mass_menu', 'mass.mass_dynamics' with '{}' (r = {:.6g} "
          "in): {}",
          keys.platform, std::sqrt(platform.geometry.p_PoPi_P.colwise().squaredNorm().mean()),
          describe(PlatformFault::kMassRatio))};
    case PlatformFault::kGravityRange:
      return Error{key + fmt::format("must lie between {} and {:g} in/s^2 (got {:g}; the TMBS's "
                                     "is 32.2 * 12 = 386.4)",
                                     kMinGravity, kMaxGravity, platform.mass.gravity)};
    case PlatformFault::kIllConditionedAtNeutral:
      return Error{key + std::string(describe(PlatformFault::kIllConditionedAtNeutral))};
    case PlatformFault::kSingularAtNeutral:
      return Error{key +
                   "the rate matrix S is singular at the neutral pose (no six actuators can hold "
                   "the platform there)"};
  }
  return Error{key + "invalid"};
}

}  // namespace

Result<void> validate_platform(const Platform& platform) {
  return validate(platform, JointKeys{"geometry (base joints)", "geometry (platform joints)"});
}

Result<Platform> parse_config(std::string_view toml_text, std::string_view source_name) {
  const TreeReader reader(source_name);
  // toml++ recurses once per part of a dotted key: refuse a deep one before parsing.
  if (const auto line = find_too_deep_key(toml_text)) {
    return Error{std::string(source_name) + ":" + std::to_string(*line) +
                 ": a key or table header is too deep (more than " + std::to_string(kMaxKeyParts) +
                 " dotted parts)"};
  }
  try {
    const toml::table root = toml::parse(toml_text, source_name);
    JointKeys keys;
    Platform config = read_config(root, reader, keys);
    if (auto valid = validate(config, keys); !valid) {
      return Error{std::string(source_name) + ": " + valid.message()};
    }
    return config;
  } catch (const toml::parse_error& error) {
    return Error{std::string(source_name) + ":" + std::to_string(error.source().begin.line) +
                 ": not valid TOML: " + std::string(error.description())};
  } catch (const ReadError& error) {
    return Error{error.message};
  } catch (const std::exception& error) {
    return Error{std::string(source_name) + ": " + error.what()};
  }
}

Result<Platform> load_config_file(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                       &std::fclose);
  if (!file) {
    return Error{"cannot read configuration file \"" + path + "\": " + std::strerror(errno)};
  }
  std::string text;
  char chunk[4096];
  std::size_t count = 0;
  while ((count = std::fread(chunk, 1, sizeof chunk, file.get())) > 0) {
    text.append(chunk, count);
    if (text.size() > kMaxConfigFileBytes) {
      return Error{"configuration file \"" + path + "\" is larger than " +
                   std::to_string(kMaxConfigFileBytes) + " bytes"};
    }
  }
  if (std::ferror(file.get()) != 0) {
    return Error{"cannot read configuration file \"" + path + "\": read error"};
  }
  return parse_config(text, path);
}

}  // namespace tmbs::config
