// tmbs draw: a 3-D picture of the base, the platform and the six actuators at a pose, or an
// animation over the rows of a trajectory (the report's Figure 5-1 showed such a kinematic
// animation of the TMBS), drawn by gnuplot.

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/cli/gnuplot.hpp"
#include "tmbs/cli/units.hpp"
#include "tmbs/io/batch_input.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/kinematics.hpp"

namespace tmbs::cli {
namespace {

constexpr std::size_t kMaxFrames = 5000;  // an animation of more frames is refused

struct DrawOptions {
  std::string pose;
  std::string input;
  std::string output;
  std::string animate;
  std::string stroke;
  std::string size = "900,700";
  std::string view = "62,32";
  int every = 1;
  int delay = 10;
};

/// What the picture needs to know beyond the poses.
struct Scene {
  double half_width = 0.0;  // x and y range +/- this [in]
  double top = 0.0;         // z range [0, top] [in]
  double color_min = 0.0;   // colour range of the actuator lengths [in]
  double color_max = 0.0;
  bool stroke_known = false;
};

void append_point(std::string& block, const Eigen::Vector3d& point, double value = 0.0) {
  block += fmt::format("{:.6f} {:.6f} {:.6f} {:.6f}\n", point.x(), point.y(), point.z(), value);
}

/// One frame: the datablocks of the base, the platform and the actuators, the labels, the
/// platform frame's axes and the gun direction (platform x), and the splot.
std::string frame_script(const Geometry& geometry, const Pose& pose, const std::string& title) {
  const ActuatorState state = actuator_state(geometry, pose);
  std::string script;
  auto out = std::back_inserter(script);
  script += "$base << EOD\n";
  for (int i = 0; i <= kActuatorCount; ++i) {
    append_point(script, geometry.p_BoBi_B.col(i % kActuatorCount));
  }
  script += "EOD\n$platform << EOD\n";
  for (int i = 0; i <= kActuatorCount; ++i) {
    append_point(script, state.p_BoPi_B.col(i % kActuatorCount));
  }
  script += "EOD\n$actuators << EOD\n";
  for (int i = 0; i < kActuatorCount; ++i) {
    append_point(script, geometry.p_BoBi_B.col(i), state.length(i));
    append_point(script, state.p_BoPi_B.col(i), state.length(i));
    script += "\n";
  }
  script += "EOD\nunset label\nunset arrow\n";
  for (int i = 0; i < kActuatorCount; ++i) {
    const Eigen::Vector3d middle =
        0.5 * (geometry.p_BoBi_B.col(i) + state.p_BoPi_B.col(i)) + Eigen::Vector3d(0.0, 0.0, 4.0);
    fmt::format_to(out,
                   "set label {} 'ACT{} {:.1f} in' at {:.4f},{:.4f},{:.4f} font ',8' noenhanced\n",
                   i + 1, i + 1, state.length(i), middle.x(), middle.y(), middle.z());
  }
  // The platform frame's axes from its origin; x, the gun's direction, drawn longest.
  const double radius = geometry.p_PoPi_P.colwise().norm().maxCoeff();
  const std::array<double, 3> axis_length = {1.4 * radius, 0.6 * radius, 0.6 * radius};
  const std::array<const char*, 3> axis_colour = {"#d62728", "#2ca02c", "#1f77b4"};
  const std::array<const char*, 3> axis_name = {"gun x_P", "y_P", "z_P"};
  const Eigen::Vector3d& origin = state.p_BoPo_B;
  for (int k = 0; k < 3; ++k) {
    const auto index = static_cast<std::size_t>(k);
    const Eigen::Vector3d tip = origin + axis_length[index] * state.R_BP.col(k);
    fmt::format_to(out,
                   "set arrow {} from {:.4f},{:.4f},{:.4f} to {:.4f},{:.4f},{:.4f} lw {} lc rgb "
                   "'{}' front\n",
                   k + 1, origin.x(), origin.y(), origin.z(), tip.x(), tip.y(), tip.z(),
                   k == 0 ? 3 : 2, axis_colour[index]);
    fmt::format_to(out,
                   "set label {} '{}' at {:.4f},{:.4f},{:.4f} tc rgb '{}' font ',9' noenhanced\n",
                   11 + k, axis_name[index], tip.x(), tip.y(), tip.z(), axis_colour[index]);
  }
  fmt::format_to(out, "set title {} noenhanced\n", gnuplot_single_quoted(title));
  script +=
      "splot $base using 1:2:3 with lines lw 2 lc rgb 'black' title 'base', \\\n"
      "      $platform using 1:2:3 with lines lw 2 lc rgb '#555555' title 'platform', \\\n"
      "      $actuators using 1:2:3:4 with lines lw 5 lc palette title 'actuators', \\\n"
      "      $actuators using 1:2:3 with points pt 7 ps 0.8 lc rgb 'black' notitle\n";
  return script;
}

std::string pose_title(const Pose& pose) {
  return fmt::format("EUx {:.2f}  EUy {:.2f}  EUz {:.2f} deg,  X {:.2f}  Y {:.2f}  Z {:.2f} in",
                     pose.euler.x() * kDegPerRad, pose.euler.y() * kDegPerRad,
                     pose.euler.z() * kDegPerRad, pose.offset.x(), pose.offset.y(),
                     pose.offset.z());
}

std::string draw_script(const Geometry& geometry, std::span<const Pose> poses, const Scene& scene,
                        PictureFormat format, const std::string& output, int width, int height,
                        double rot_x, double rot_z, int delay,
                        std::span<const std::string> titles) {
  std::string script = gnuplot_terminal(format, width, height, delay);
  auto out = std::back_inserter(script);
  fmt::format_to(out, "set output {}\n", gnuplot_single_quoted(output));
  fmt::format_to(out,
                 "set view {},{}\nset view equal xyz\nset xyplane at 0\nset grid\n"
                 "set xrange [{:.3f}:{:.3f}]\nset yrange [{:.3f}:{:.3f}]\nset zrange [0:{:.3f}]\n",
                 rot_x, rot_z, -scene.half_width, scene.half_width, -scene.half_width,
                 scene.half_width, scene.top);
  script +=
      "set xlabel 'X [in]'\nset ylabel 'Y [in]'\nset zlabel 'Z [in]' rotate parallel\n"
      "set key top left\nset palette defined (0 '#2166ac', 0.5 '#1a9850', 1 '#d73027')\n";
  fmt::format_to(out, "set cbrange [{:.4f}:{:.4f}]\nset cblabel {}\n", scene.color_min,
                 scene.color_max,
                 gnuplot_single_quoted(scene.stroke_known ? "actuator length within the stroke [in]"
                                                          : "actuator length [in]"));
  for (std::size_t k = 0; k < poses.size(); ++k) {
    script += frame_script(geometry, poses[k], titles[k]);
  }
  script += "set output\n";
  return script;
}

Result<std::array<double, 2>> parse_pair(const std::string& text, std::string_view option) {
  std::array<double, 2> values{};
  if (auto parsed = io::parse_values(text, option, std::span<double>(values)); !parsed) {
    return parsed.error();
  }
  return values;
}

int run_draw(const CommandContext& context, const DrawOptions& options) {
  const Geometry& geometry = context.platform.geometry;
  const bool animate = !options.animate.empty();
  if (!animate && options.output.empty()) {
    return usage_error("draw", "give --output FILE.png|FILE.svg, or --animate FILE.gif");
  }
  if (animate && !options.output.empty()) {
    return usage_error("draw", "give either --output or --animate, not both");
  }
  const std::string& path = animate ? options.animate : options.output;
  const std::optional<PictureFormat> format = picture_format_of(path);
  if (animate && format != PictureFormat::kGif) {
    return usage_error("draw", fmt::format("--animate needs a .gif file (got \"{}\")", path));
  }
  if (!animate && format != PictureFormat::kPng && format != PictureFormat::kSvg) {
    return usage_error("draw",
                       fmt::format("--output needs a .png or .svg file (got \"{}\")", path));
  }
  if (!options.input.empty() && !options.pose.empty()) {
    return usage_error("draw", "give either --pose or --input, not both");
  }
  if (options.every < 1) {
    return usage_error("draw", fmt::format("--every must be 1 or more (got {})", options.every));
  }
  if (options.delay < 1 || options.delay > 1000) {
    return usage_error(
        "draw",
        fmt::format("--delay must be 1..1000 hundredths of a second (got {})", options.delay));
  }
  const auto size = parse_pair(options.size, "--size");
  if (!size) {
    return usage_error("draw", size.message());
  }
  const auto [width_value, height_value] = *size;
  if (!(width_value >= 100 && width_value <= 4000 && height_value >= 100 && height_value <= 4000) ||
      width_value != std::floor(width_value) || height_value != std::floor(height_value)) {
    return usage_error("draw", "--size must be two whole numbers of pixels in 100..4000");
  }
  const auto view = parse_pair(options.view, "--view");
  if (!view) {
    return usage_error("draw", view.message());
  }
  if (!((*view)[0] >= 0.0 && (*view)[0] <= 180.0 && (*view)[1] >= 0.0 && (*view)[1] <= 360.0)) {
    return usage_error("draw", "--view must be ROT_X in 0..180 and ROT_Z in 0..360 [deg]");
  }
  std::optional<StrokeLimits> stroke = geometry.stroke;
  if (!options.stroke.empty()) {
    const auto pair = parse_pair(options.stroke, "--stroke");
    if (!pair) {
      return usage_error("draw", pair.message());
    }
    if (!((*pair)[0] > 0.0 && (*pair)[0] < (*pair)[1])) {
      return usage_error("draw", "--stroke must be MIN,MAX with 0 < MIN < MAX [in]");
    }
    stroke = StrokeLimits{(*pair)[0], (*pair)[1]};
  }

  // The poses: one from --pose, or every --every'th row of --input.
  std::vector<Pose> poses;
  std::vector<std::string> titles;
  if (options.input.empty()) {
    Vector6d q = Vector6d::Zero();
    if (!options.pose.empty()) {
      auto parsed = io::parse_vector6(options.pose, "--pose");
      if (!parsed) {
        return usage_error("draw", parsed.message());
      }
      q = *parsed;
    }
    poses.push_back(Pose::from_vector(q));
    titles.push_back(pose_title(poses.back()));
  } else {
    const std::array<io::InputGroup, 1> groups = {
        io::InputGroup{{"EUx", "EUy", "EUz", "X", "Y", "Z"}, "--pose", std::nullopt}};
    auto input = io::BatchInput::open(options.input, groups);
    if (!input) {
      return usage_error("draw", input.message());
    }
    std::array<Vector6d, 1> values;
    long long row = 0;
    long long failed_rows = 0;
    for (;;) {
      const auto status = (*input)->next(values);
      if (status == io::BatchInput::Status::kEnd) {
        break;
      }
      if (status == io::BatchInput::Status::kError) {
        return usage_error("draw", (*input)->error());
      }
      if (status == io::BatchInput::Status::kFailedRow) {
        // A row an upstream command failed has no pose: it is not drawn, and stderr says so.
        ++failed_rows;
        continue;
      }
      if (row++ % options.every != 0) {
        continue;
      }
      if (poses.size() == kMaxFrames) {
        return usage_error("draw", fmt::format("more than {} frames: use --every to draw fewer "
                                               "rows",
                                               kMaxFrames));
      }
      poses.push_back(Pose::from_vector(values[0]));
      titles.push_back(fmt::format("row {}:  {}", row, pose_title(poses.back())));
    }
    if (failed_rows > 0) {
      tmbs::io::message("tmbs draw: {} failed {} of the input not drawn", failed_rows,
                        failed_rows == 1 ? "row" : "rows");
    }
    if (poses.empty()) {
      return usage_error("draw", fmt::format("{} has no rows to draw", options.input));
    }
    if (!animate && poses.size() > 1) {
      return usage_error("draw",
                         "--output draws one pose: give --animate FILE.gif for the rows "
                         "of --input");
    }
  }

  // The scene's extent and colour range over every frame.
  Scene scene;
  const double platform_radius = geometry.p_PoPi_P.colwise().norm().maxCoeff();
  double half_width = geometry.p_BoBi_B.colwise().norm().maxCoeff();
  double top = 0.0;
  double shortest = std::numeric_limits<double>::infinity();
  double longest = -shortest;
  for (const Pose& pose : poses) {
    const ActuatorState state = actuator_state(geometry, pose);
    if (!state.length.allFinite() || !(geometry.hgt + pose.offset.z() > 0.0)) {
      return usage_error("draw", fmt::format("the pose {} puts the platform at or below the "
                                             "base plane or is not finite",
                                             pose_title(pose)));
    }
    half_width = std::max(half_width, state.p_BoPo_B.head<2>().norm() + 1.4 * platform_radius);
    top = std::max(top, state.p_BoPo_B.z() + 1.4 * platform_radius);
    shortest = std::min(shortest, state.length.minCoeff());
    longest = std::max(longest, state.length.maxCoeff());
  }
  scene.half_width = 1.1 * half_width;
  scene.top = top;
  if (stroke) {
    scene.color_min = stroke->min_length;
    scene.color_max = stroke->max_length;
    scene.stroke_known = true;
  } else {
    scene.color_min = shortest - 1.0;
    scene.color_max = longest + 1.0;
  }
  const std::string script =
      draw_script(geometry, poses, scene, *format, path, static_cast<int>(width_value),
                  static_cast<int>(height_value), (*view)[0], (*view)[1], options.delay, titles);
  if (auto drawn = run_gnuplot(script, path); !drawn) {
    tmbs::io::message("tmbs draw: {}", drawn.message());
    return kExitSomeRowsFailed;
  }
  return kExitOk;
}

constexpr const char* kDrawExample = R"(
Examples:
  tmbs draw --pose 0.2,0,0,0,0,10 --output tmbs.png
  tmbs draw --input trajectory.csv --animate tmbs.gif --every 5
The base (black), the platform (grey), the six actuators coloured by their length (within the
stroke when it is known: blue shortest, red longest), the platform frame's axes and the gun
direction x_P. Needs gnuplot (Debian package gnuplot-nox). Exit status 0; 1 when gnuplot fails;
2 for a usage or input error.)";

}  // namespace

void add_draw_command(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<DrawOptions>();
  auto* command = app.add_subcommand(
      "draw", "A 3-D picture of the platform at a pose, or an animation of a trajectory");
  command->add_option("-p,--pose", options->pose, "EUx,EUy,EUz [rad],X,Y,Z [in] (default neutral)");
  command->add_option("-i,--input", options->input,
                      "A CSV file of poses (columns EUx..Z; - for standard input)");
  command->add_option("-o,--output", options->output, "The picture, FILE.png or FILE.svg");
  command->add_option("--animate", options->animate, "An animation of --input's rows, FILE.gif");
  command->add_option("--every", options->every, "Draw every Nth row of --input (default 1)");
  command->add_option("--delay", options->delay,
                      "Between frames of the animation [1/100 s] (default 10)");
  command->add_option("--stroke", options->stroke,
                      "MIN,MAX actuator lengths [in] for the colours (default the "
                      "configuration's)");
  command->add_option("--size", options->size, "W,H in pixels (default 900,700)");
  command->add_option("--view", options->view,
                      "ROT_X,ROT_Z of gnuplot's view [deg] (default 62,32)");
  add_config_option(command, context);
  command->footer(kDrawExample);
  command->callback([&context, options] {
    context.run = [options](const CommandContext& ctx) { return run_draw(ctx, *options); };
  });
}

}  // namespace tmbs::cli
