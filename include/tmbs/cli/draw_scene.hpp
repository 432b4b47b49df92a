#pragma once
/// \file
/// The geometry of `tmbs draw`'s picture: where gnuplot's view puts the twelve joints and their
/// labels B1..B6, P1..P6 on the screen, the view that keeps them apart, and which poses can be
/// drawn at all.

#include <optional>
#include <span>
#include <string>

#include <Eigen/Core>

#include "tmbs/cli/gnuplot.hpp"
#include "tmbs/common/result.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/pose.hpp"

namespace tmbs::cli {

/// gnuplot's `set view ROT_X,ROT_Z` [deg].
struct DrawView {
  double rot_x_deg = 0.0;
  double rot_z_deg = 0.0;
};

/// The point on gnuplot's view plane (screen right, screen up) of a point of the base frame
/// [in], with `set view equal xyz`: a rotation by ROT_Z about z, then by ROT_X about the new
/// x axis (gnuplot's graph3d.c), the depth dropped.
Eigen::Vector2d project_to_view(const DrawView& view, const Eigen::Vector3d& p_B);

/// The joints B1..B6 (columns 0-5) and P1..P6 (6-11) in the base frame [in], and where their
/// labels go: out from the middle of their hexagon, in its plane, by a fifth of the distance
/// between the hexagon's two closest joints plus a twentieth of its radius.
struct JointMarks {
  Eigen::Matrix<double, 3, 12> joints_B;
  Eigen::Matrix<double, 3, 12> labels_B;
};
JointMarks joint_marks(const Geometry& geometry, const ActuatorState& state);

/// The least distance on the view plane [in] between any two of the 24 marks (joints and
/// labels), a label and its own joint excepted, relative to the base's radius.
double least_mark_separation(const JointMarks& marks, const DrawView& view);

/// The view (ROT_X in 55..70 deg, ROT_Z in 0..90 deg in steps of 2 deg: from the front right,
/// the gun's x towards the viewer's right) whose least mark separation is the largest at this
/// state: no two joints nor labels fall together.
DrawView default_view(const Geometry& geometry, const ActuatorState& state);

/// The largest distance of a platform joint from the base's origin that a picture shows, as a
/// multiple of the platform's size (the base's radius plus the neutral height).
inline constexpr double kDrawReach = 10.0;

/// Success when a pose can be drawn, else an Error saying why not (not finite; the platform at
/// or below the base plane; a joint beyond kDrawReach).
Result<void> check_drawable_pose(const Geometry& geometry, const Pose& pose,
                                 const ActuatorState& state);

/// What the picture shows beyond the poses: the terminal, the view, the extent of the axes, and
/// what the actuators' colours say (the length, or the margin to the stroke when it is known,
/// over [color_min, color_max]).
struct DrawPicture {
  PictureFormat format = PictureFormat::kPng;
  int width = 900;
  int height = 700;
  int delay = 10;  // between the frames of an animation [1/100 s]
  DrawView view;
  double half_width = 0.0;  // x and y range +/- this [in]
  double top = 0.0;         // z range [0, top] [in]
  std::optional<StrokeLimits> stroke;
  double color_min = 0.0;
  double color_max = 0.0;
};

/// What an actuator's colour shows: its length, or with a stroke its margin to the nearer end,
/// min(L - MIN, MAX - L) (negative outside) [in].
double actuator_color_value(const std::optional<StrokeLimits>& stroke, double length);

/// The gnuplot script of the picture (one frame per pose, each with its title): per frame the
/// datablocks $base and $platform (each a closed hexagon of seven points, no blank line) and
/// $actuators (six segments of two points, two blank lines between them: separate data sets,
/// which splot does not join into a mesh), the joints' labels, the platform frame's axes.
std::string draw_script(const Geometry& geometry, std::span<const Pose> poses,
                        std::span<const std::string> titles, const DrawPicture& picture);

}  // namespace tmbs::cli
