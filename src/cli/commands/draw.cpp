// tmbs draw: a 3-D picture of the base, the platform and the six actuators at a pose, or an
// animation over the rows of a trajectory (the report's Figure 5-1 showed such a kinematic
// animation of the TMBS), drawn by gnuplot.

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tmbs/app/units.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/cli/draw_scene.hpp"
#include "tmbs/cli/gnuplot.hpp"
#include "tmbs/io/batch_input.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/io/numbers.hpp"
#include "tmbs/io/units.hpp"
#include "tmbs/kinematics/kinematics.hpp"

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
  std::string view;  // default: default_view at the neutral pose
  int every = 1;
  int delay = 10;
  bool degrees = false;
};

/// A coordinate of a title: two decimals, or four digits and an exponent beyond a million.
std::string title_number(double value) {
  return std::abs(value) < 1e6 ? fmt::format("{:.2f}", value) : fmt::format("{:.4g}", value);
}

std::string pose_title(const Pose& pose) {
  return fmt::format("EUx {}  EUy {}  EUz {} deg,  X {}  Y {}  Z {} in",
                     title_number(pose.euler.x() * app::kDegPerRad),
                     title_number(pose.euler.y() * app::kDegPerRad),
                     title_number(pose.euler.z() * app::kDegPerRad), title_number(pose.offset.x()),
                     title_number(pose.offset.y()), title_number(pose.offset.z()));
}

/// The frames to draw and their titles: the pose of --pose (neutral without it), or every
/// --every'th row of --input (a row an upstream command failed is not drawn, and stderr says
/// so); what is wrong with them.
Result<void> read_frames(const DrawOptions& options, bool animate, std::vector<Pose>& poses,
                         std::vector<std::string>& titles) {
  if (options.input.empty()) {
    Vector6d q = Vector6d::Zero();
    if (!options.pose.empty()) {
      auto parsed = io::parse_vector6(options.pose, "--pose");
      if (!parsed) {
        return parsed.error();
      }
      q = *parsed;
      io::pose_option_in_tmbs_units(std::span<double, 6>(q.data(), 6), options.degrees, "--pose");
    }
    poses.push_back(Pose::from_vector(q));
    titles.push_back(pose_title(poses.back()));
    return success();
  }
  const std::array<io::InputGroup, 1> groups = {
      io::InputGroup{{"EUx", "EUy", "EUz", "X", "Y", "Z"}, "--pose", std::nullopt}};
  auto input = io::BatchInput::open(options.input, groups, options.degrees);
  if (!input) {
    return input.error();
  }
  // A T column (a trajectory's time) puts the time on each frame.
  std::optional<std::size_t> time_column;
  for (std::size_t k = 0; k < (*input)->passthrough_titles().size(); ++k) {
    const std::string& name = (*input)->passthrough_titles()[k];
    if (name == "T" || name == "t" || name.starts_with("T [")) {
      time_column = k;
    }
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
      return Error{(*input)->error()};
    }
    if (status == io::BatchInput::Status::kFailedRow) {
      ++failed_rows;
      continue;
    }
    if (row++ % options.every != 0) {
      continue;
    }
    if (poses.size() == kMaxFrames) {
      return Error{fmt::format("more than {} frames: use --every to draw fewer rows", kMaxFrames)};
    }
    poses.push_back(Pose::from_vector(values[0]));
    std::string when = fmt::format("row {}", row);
    if (time_column) {
      const std::string_view field = (*input)->passthrough()[*time_column];
      double t = 0.0;
      if (io::parse_number(field, t) == io::NumberParse::kOk) {
        when = fmt::format("t = {:.3f} s, row {}", t, row);
      }
    }
    titles.push_back(fmt::format("{}:  {}", when, pose_title(poses.back())));
  }
  if (failed_rows > 0) {
    tmbs::io::message("tmbs draw: {} failed {} of the input not drawn", failed_rows,
                      failed_rows == 1 ? "row" : "rows");
  }
  if (poses.empty()) {
    return Error{fmt::format("{} has no rows to draw", options.input)};
  }
  if (!animate && poses.size() > 1) {
    return Error{"--output draws one pose: give --animate FILE.gif for the rows of --input"};
  }
  return success();
}

/// The scene of the frames: its half width and top over every frame and the colour range of
/// the actuators (their margin to `stroke`, else their lengths); a pose that cannot be drawn
/// is refused.
Result<DrawPicture> frame_scene(const Geometry& geometry, const std::vector<Pose>& poses,
                                const std::vector<std::string>& titles,
                                const std::optional<StrokeLimits>& stroke) {
  DrawPicture picture;
  const double platform_radius = geometry.p_PoPi_P.colwise().norm().maxCoeff();
  double half_width = geometry.p_BoBi_B.colwise().norm().maxCoeff();
  double top = 0.0;
  double least = std::numeric_limits<double>::infinity();
  double most = -least;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const ActuatorState state = actuator_state(geometry, poses[k]);
    if (const Result<void> drawable = check_drawable_pose(geometry, poses[k], state); !drawable) {
      return Error{fmt::format("cannot draw {}: the pose {}", titles[k], drawable.message())};
    }
    half_width = std::max(half_width, state.p_BoPo_B.head<2>().norm() + 1.4 * platform_radius);
    top = std::max(top, state.p_BoPo_B.z() + 1.4 * platform_radius);
    for (int i = 0; i < kActuatorCount; ++i) {
      const double value = actuator_color_value(stroke, state.length(i));
      least = std::min(least, value);
      most = std::max(most, value);
    }
  }
  picture.half_width = 1.1 * half_width;
  picture.top = top;
  picture.stroke = stroke;
  if (stroke) {  // from the least margin (0 or below) to the middle of the stroke
    picture.color_min = std::min(0.0, least);
    picture.color_max = 0.5 * (stroke->max_length - stroke->min_length);
  } else {  // the lengths, widened by an inch: a pose with six equal lengths has a range
    picture.color_min = least - 1.0;
    picture.color_max = most + 1.0;
  }
  return picture;
}

/// --size WIDTH,HEIGHT: two whole numbers of pixels in 100..4000.
Result<std::array<double, 2>> picture_size(const std::string& text) {
  const auto size = io::parse_pair(text, "--size");
  if (!size) {
    return size.error();
  }
  const auto [width_value, height_value] = *size;
  if (!(width_value >= 100 && width_value <= 4000 && height_value >= 100 && height_value <= 4000) ||
      width_value != std::floor(width_value) || height_value != std::floor(height_value)) {
    return Error{"--size must be two whole numbers of pixels in 100..4000"};
  }
  return *size;
}

/// --view ROT_X,ROT_Z [deg], when given.
Result<std::optional<DrawView>> view_option(const std::string& text) {
  std::optional<DrawView> view;
  if (!text.empty()) {
    const auto pair = io::parse_pair(text, "--view");
    if (!pair) {
      return pair.error();
    }
    if (!((*pair)[0] >= 0.0 && (*pair)[0] <= 180.0 && (*pair)[1] >= 0.0 && (*pair)[1] <= 360.0)) {
      return Error{"--view must be ROT_X in 0..180 and ROT_Z in 0..360 [deg]"};
    }
    view = DrawView{(*pair)[0], (*pair)[1]};
  }
  return view;
}

/// --stroke MIN,MAX [in] when given, else the configuration's stroke.
Result<std::optional<StrokeLimits>> stroke_option(const std::string& text,
                                                  const std::optional<StrokeLimits>& configured) {
  std::optional<StrokeLimits> stroke = configured;
  if (!text.empty()) {
    const auto pair = io::parse_pair(text, "--stroke");
    if (!pair) {
      return pair.error();
    }
    if (!((*pair)[0] > 0.0 && (*pair)[0] < (*pair)[1])) {
      return Error{"--stroke must be MIN,MAX with 0 < MIN < MAX [in]"};
    }
    stroke = StrokeLimits{(*pair)[0], (*pair)[1]};
  }
  return stroke;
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
  const Result<std::array<double, 2>> size = picture_size(options.size);
  if (!size) {
    return usage_error("draw", size.message());
  }
  const auto [width_value, height_value] = *size;
  const Result<std::optional<DrawView>> view = view_option(options.view);
  if (!view) {
    return usage_error("draw", view.message());
  }
  const Result<std::optional<StrokeLimits>> stroke = stroke_option(options.stroke, geometry.stroke);
  if (!stroke) {
    return usage_error("draw", stroke.message());
  }

  // The poses: one from --pose, or every --every'th row of --input.
  std::vector<Pose> poses;
  std::vector<std::string> titles;
  if (auto read = read_frames(options, animate, poses, titles); !read) {
    return usage_error("draw", read.message());
  }
  // The scene's extent and colour range over every frame; a pose that cannot be drawn is
  // refused before any file is made.
  Result<DrawPicture> scene = frame_scene(geometry, poses, titles, *stroke);
  if (!scene) {
    return usage_error("draw", scene.message());
  }
  DrawPicture& picture = *scene;
  picture.format = *format;
  picture.width = static_cast<int>(width_value);
  picture.height = static_cast<int>(height_value);
  picture.delay = options.delay;
  picture.view = *view ? **view : default_view(geometry, actuator_state(geometry, Pose::neutral()));
  const std::string script = draw_script(geometry, poses, titles, picture);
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
The base (black), the platform (grey), the joints B1..B6 and P1..P6, the six actuators coloured
by their length (blue shortest, red longest), or by their margin to the stroke when it is known
(red at an end, green mid-stroke), the platform frame's axes and the gun direction x_P. The
default view keeps every joint and label apart at the neutral pose. A T column of --input puts the time on each
frame. Needs gnuplot (Debian package gnuplot-nox). Exit status 0; 1 when gnuplot fails;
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
  add_degrees_option(command, options->degrees);
  command->add_option("--every", options->every, "Draw every Nth row of --input (default 1)");
  command->add_option("--delay", options->delay,
                      "Between frames of the animation [1/100 s] (default 10)");
  command->add_option("--stroke", options->stroke,
                      "MIN,MAX actuator lengths [in] for the colours (default the "
                      "configuration's)");
  command->add_option("--size", options->size, "W,H in pixels (default 900,700)");
  command->add_option(
      "--view", options->view,
      "ROT_X,ROT_Z of gnuplot's view [deg] (default: the view that keeps the joints apart)");
  add_config_option(command, context);
  command->footer(kDrawExample);
  command->callback([&context, options] {
    context.run = [options](const CommandContext& ctx) { return run_draw(ctx, *options); };
  });
}

}  // namespace tmbs::cli
