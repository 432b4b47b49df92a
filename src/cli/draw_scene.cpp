#include "tmbs/cli/draw_scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace tmbs::cli {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

/// The six joints of a hexagon (columns of a 3x12 matrix from `first`) and where their labels
/// go: out from the middle, and away from the closest other joint of the hexagon, so that the
/// labels of a close pair part.
void place_labels(JointMarks& marks, int first) {
  const auto joints = marks.joints_B.middleCols<6>(first);
  const Eigen::Vector3d middle = joints.rowwise().mean();
  double radius = 0.0;
  double closest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 6; ++i) {
    radius = std::max(radius, (joints.col(i) - middle).norm());
    for (int j = i + 1; j < 6; ++j) {
      closest = std::min(closest, (joints.col(i) - joints.col(j)).norm());
    }
  }
  for (int i = 0; i < 6; ++i) {
    int partner = i == 0 ? 1 : 0;
    for (int j = 0; j < 6; ++j) {
      if (j != i &&
          (joints.col(i) - joints.col(j)).norm() < (joints.col(i) - joints.col(partner)).norm()) {
        partner = j;
      }
    }
    const Eigen::Vector3d outward = (joints.col(i) - middle).normalized();
    const Eigen::Vector3d apart = (joints.col(i) - joints.col(partner)).normalized();
    const Eigen::Vector3d direction = (outward + apart).normalized();
    marks.labels_B.col(first + i) = joints.col(i) + (0.2 * closest + 0.12 * radius) * direction;
  }
}

void append_point(std::string& block, const Eigen::Vector3d& point, double value = 0.0) {
  fmt::format_to(std::back_inserter(block), "{:.6f} {:.6f} {:.6f} {:.6f}\n", point.x(), point.y(),
                 point.z(), value);
}

/// One frame: the datablocks, the labels, the platform frame's axes and the splot.
std::string frame_script(const Geometry& geometry, const Pose& pose, const std::string& title,
                         const DrawPicture& picture) {
  const ActuatorState state = actuator_state(geometry, pose);
  const JointMarks marks = joint_marks(geometry, state);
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
    const double value = actuator_color_value(picture.stroke, state.length(i));
    if (i > 0) {
      script += "\n\n";  // a new data set: not a mesh line to the next segment
    }
    append_point(script, geometry.p_BoBi_B.col(i), value);
    append_point(script, state.p_BoPi_B.col(i), value);
  }
  script += "EOD\nunset label\nunset arrow\n";
  for (int k = 0; k < 12; ++k) {
    const Eigen::Vector3d& at = marks.labels_B.col(k);
    fmt::format_to(out, "set label {} '{}{}' at {:.4f},{:.4f},{:.4f} center tc rgb '{}' front\n",
                   k + 1, k < 6 ? 'B' : 'P', k % 6 + 1, at.x(), at.y(), at.z(),
                   k < 6 ? "black" : "#555555");
  }
  // The lengths (and margins) as a list in the corner.
  std::string lengths;
  for (int i = 0; i < kActuatorCount; ++i) {
    lengths += fmt::format("{}L{} {:.2f} in", i == 0 ? "" : "\\n", i + 1, state.length(i));
    if (picture.stroke) {
      lengths +=
          fmt::format(", margin {:.2f}", actuator_color_value(picture.stroke, state.length(i)));
    }
  }
  if (picture.stroke) {  // what the margin is
    lengths += fmt::format("\\nmargin = min(L - {:g}, {:g} - L) [in]", picture.stroke->min_length,
                           picture.stroke->max_length);
  }
  fmt::format_to(out, "set label 20 \"{}\" at screen 0.02,0.80 left font ',9' noenhanced\n",
                 lengths);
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
                   31 + k, axis_name[index], tip.x(), tip.y(), tip.z(), axis_colour[index]);
  }
  fmt::format_to(out, "set title {} noenhanced\n", gnuplot_single_quoted(title));
  script +=
      "splot $base using 1:2:3 with lines lw 2 lc rgb 'black' title 'base', \\\n"
      "      $platform using 1:2:3 with lines lw 2 lc rgb '#808080' title 'platform', \\\n"
      "      $actuators using 1:2:3:4 with lines lw 5 lc palette title 'actuators', \\\n"
      "      $actuators using 1:2:3 with points pt 7 ps 0.8 lc rgb 'black' notitle\n";
  return script;
}

}  // namespace

double actuator_color_value(const std::optional<StrokeLimits>& stroke, double length) {
  return stroke ? std::min(length - stroke->min_length, stroke->max_length - length) : length;
}

std::string draw_script(const Geometry& geometry, std::span<const Pose> poses,
                        std::span<const std::string> titles, const DrawPicture& picture) {
  std::string script =
      gnuplot_terminal(picture.format, picture.width, picture.height, picture.delay);
  auto out = std::back_inserter(script);
  script += "set output tmbs_output\n";
  fmt::format_to(out,
                 "set view {},{}\nset view equal xyz\nset xyplane at 0\nset grid\n"
                 "set xrange [{:.3f}:{:.3f}]\nset yrange [{:.3f}:{:.3f}]\nset zrange [0:{:.3f}]\n",
                 picture.view.rot_x_deg, picture.view.rot_z_deg, -picture.half_width,
                 picture.half_width, -picture.half_width, picture.half_width, picture.top);
  script +=
      "set xlabel 'X [in]'\nset ylabel 'Y [in]'\nset zlabel 'Z [in]' rotate parallel\n"
      "set key at screen 0.02,0.97 left top Left reverse\n";
  if (picture.stroke) {
    script += "set palette defined (0 '#d73027', 0.35 '#fee08b', 1 '#1a9850')\n";
  } else {
    script += "set palette defined (0 '#2166ac', 0.5 '#1a9850', 1 '#d73027')\n";
  }
  fmt::format_to(
      out, "set cbrange [{:.4f}:{:.4f}]\nset cblabel {}\n", picture.color_min, picture.color_max,
      gnuplot_single_quoted(
          picture.stroke ? fmt::format("actuator colour: margin to the stroke {:g}..{:g} in",
                                       picture.stroke->min_length, picture.stroke->max_length)
                         : std::string("actuator colour: length L [in]")));
  for (std::size_t k = 0; k < poses.size(); ++k) {
    script += frame_script(geometry, poses[k], titles[k], picture);
  }
  script += "set output\n";
  return script;
}

Eigen::Vector2d project_to_view(const DrawView& view, const Eigen::Vector3d& p_B) {
  const double cz = std::cos(view.rot_z_deg * kRadPerDeg);
  const double sz = std::sin(view.rot_z_deg * kRadPerDeg);
  const double cx = std::cos(view.rot_x_deg * kRadPerDeg);
  const double sx = std::sin(view.rot_x_deg * kRadPerDeg);
  const double x1 = p_B.x() * cz + p_B.y() * sz;   // about z (row vector times gnuplot's matrix)
  const double y1 = -p_B.x() * sz + p_B.y() * cz;  // depth before the tilt
  return {x1, y1 * cx + p_B.z() * sx};             // about x: up the screen
}

JointMarks joint_marks(const Geometry& geometry, const ActuatorState& state) {
  JointMarks marks;
  marks.joints_B.leftCols<6>() = geometry.p_BoBi_B;
  marks.joints_B.rightCols<6>() = state.p_BoPi_B;
  place_labels(marks, 0);
  place_labels(marks, 6);
  return marks;
}

double least_mark_separation(const JointMarks& marks, const DrawView& view) {
  Eigen::Matrix<double, 2, 24> screen;
  for (int k = 0; k < 12; ++k) {
    screen.col(k) = project_to_view(view, marks.joints_B.col(k));
    screen.col(12 + k) = project_to_view(view, marks.labels_B.col(k));
  }
  double least = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 24; ++a) {
    for (int b = a + 1; b < 24; ++b) {
      if (b == a + 12) {
        continue;  // a label and its own joint
      }
      least = std::min(least, (screen.col(a) - screen.col(b)).norm());
    }
  }
  const double base_radius = marks.joints_B.leftCols<6>().colwise().norm().maxCoeff();
  return least / base_radius;
}

DrawView default_view(const Geometry& geometry, const ActuatorState& state) {
  const JointMarks marks = joint_marks(geometry, state);
  DrawView best{62.0, 32.0};
  double best_separation = -1.0;
  for (double rot_x = 55.0; rot_x <= 70.0; rot_x += 5.0) {
    for (double rot_z = 0.0; rot_z < 90.0; rot_z += 2.0) {  // x_P towards the viewer's right
      const DrawView view{rot_x, rot_z};
      const double separation = least_mark_separation(marks, view);
      if (separation > best_separation) {
        best_separation = separation;
        best = view;
      }
    }
  }
  return best;
}

Result<void> check_drawable_pose(const Geometry& geometry, const Pose& pose,
                                 const ActuatorState& state) {
  if (!pose.euler.allFinite() || !pose.offset.allFinite() || !state.p_BoPi_B.allFinite() ||
      !state.length.allFinite()) {
    return Error{"is not finite"};
  }
  const double size = geometry.p_BoBi_B.colwise().norm().maxCoeff() + geometry.hgt;
  const double farthest = state.p_BoPi_B.colwise().norm().maxCoeff();
  if (!(farthest <= kDrawReach * size)) {
    return Error{fmt::format(
        "puts a platform joint {:.4g} in from the base's origin, beyond the {:g} in ({:g} times "
        "the base's radius plus the neutral height) that a picture shows",
        farthest, kDrawReach * size, kDrawReach)};
  }
  if (!(geometry.hgt + pose.offset.z() > 0.0)) {
    return Error{"puts the platform at or below the base plane"};
  }
  return success();
}

}  // namespace tmbs::cli
