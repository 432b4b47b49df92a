// tmbs draw's picture: what gnuplot is handed (the datablocks: no mesh, the colours' values)
// and what it draws (in the SVG: six black base edges, six grey platform edges, six actuators
// joining them, twelve joints and labels apart), the view's projection against gnuplot's,
// the time on an animation's frames, and the poses refused before any file is made.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "picture_support.hpp"
#include "run_tmbs.hpp"
#include "tmbs/cli/draw_scene.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/platform.hpp"

namespace tmbs::pictures::testing {
namespace {

constexpr const char* kBlack = "rgb(  0,   0,   0)";
constexpr const char* kGrey = "rgb(128, 128, 128)";
// The platform frame's axes (gun x_P, y_P, z_P) and gnuplot's own strokes.
const std::set<std::string> kNotActuators = {kBlack,
                                             kGrey,
                                             "rgb(214,  39,  40)",
                                             "rgb( 44, 160,  44)",
                                             "rgb( 31, 119, 180)",
                                             "black",
                                             "gray",
                                             "currentColor",
                                             "none"};

/// The polylines drawn in the plot (the key's samples, at the top of the picture, left out).
std::vector<SvgPolyline> plot_polylines(const std::string& svg) {
  std::vector<SvgPolyline> lines = svg_polylines(svg);
  std::erase_if(lines, [](const SvgPolyline& line) { return line.points.front().y() < 100.0; });
  return lines;
}

std::size_t segments(const std::vector<SvgPolyline>& lines, const std::string& stroke) {
  std::size_t count = 0;
  for (const SvgPolyline& line : lines) {
    if (line.stroke == stroke) {
      count += line.points.size() - 1;
    }
  }
  return count;
}

/// The six vertices of the closed hexagon drawn in `stroke` (its polyline of seven points).
std::vector<Eigen::Vector2d> hexagon(const std::vector<SvgPolyline>& lines,
                                     const std::string& stroke) {
  for (const SvgPolyline& line : lines) {
    if (line.stroke == stroke && line.points.size() == 7) {
      return {line.points.begin(), line.points.begin() + 6};
    }
  }
  ADD_FAILURE() << "no hexagon drawn in " << stroke;
  return std::vector<Eigen::Vector2d>(6, Eigen::Vector2d::Zero());
}

struct Drawn {
  RunResult run;
  std::string script;
  std::string svg;
};

Drawn draw(const std::string& name, const std::string& options) {
  const std::string kept = scratch_dir() + "/" + name + ".gp";
  const std::string svg = scratch_dir() + "/" + name + ".svg";
  const std::string folder = stand_in_gnuplot("gnuplot-" + name, kept);
  Drawn drawn{run_with(folder, "draw " + options + " --output '" + svg + "'"), {}, {}};
  drawn.script = read_file(kept);
  drawn.svg = read_file(svg);
  return drawn;
}

TEST(DrawPicture, AtNeutralSixBlackBaseEdgesSixGreyPlatformEdgesAndSixActuatorsJoiningThem) {
  if (!have_gnuplot()) {
    GTEST_SKIP() << "gnuplot is not installed";
  }
  const Drawn drawn = draw("neutral", "");
  ASSERT_EQ(drawn.run.status, 0) << drawn.run.err;
  // Handed to gnuplot: closed hexagons of seven points, six actuators as six data sets of two
  // points (two blank lines apart), and no block that splot would read as a mesh.
  const std::vector<Datablock> blocks = datablocks(drawn.script);
  ASSERT_EQ(blocks.size(), 3u) << drawn.script;
  for (const Datablock& block : blocks) {
    EXPECT_FALSE(makes_a_mesh(block)) << block.name;
  }
  for (const Datablock& block : {blocks[0], blocks[1]}) {
    ASSERT_EQ(block.lines.size(), 7u) << block.name;
    EXPECT_EQ(block.lines.front(), block.lines.back()) << block.name;
  }
  EXPECT_EQ(blocks[2].name, "actuators");
  const auto actuators = data_sets(blocks[2]);
  ASSERT_EQ(actuators.size(), 6u);
  for (const auto& actuator : actuators) {
    EXPECT_EQ(actuator.size(), 2u);
  }
  EXPECT_EQ(count_of(drawn.script, "\n\n\n"), 5u);  // a double blank line between each pair
  // Drawn: the base in black and the platform in grey, six edges each; the actuators the only
  // other colour, six single segments, each from a base vertex to a platform vertex.
  const std::vector<SvgPolyline> lines = plot_polylines(drawn.svg);
  EXPECT_EQ(segments(lines, kBlack), 6u);
  EXPECT_EQ(segments(lines, kGrey), 6u);
  const std::vector<Eigen::Vector2d> base = hexagon(lines, kBlack);
  const std::vector<Eigen::Vector2d> platform = hexagon(lines, kGrey);
  std::vector<int> joined(6, 0);
  std::size_t coloured = 0;
  for (const SvgPolyline& line : lines) {
    if (kNotActuators.count(line.stroke) != 0) {
      continue;
    }
    ++coloured;
    ASSERT_EQ(line.points.size(), 2u) << line.stroke;
    for (int i = 0; i < 6; ++i) {
      // SVG coordinates are written to 0.01 px.
      const auto near = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        return (a - b).norm() < 0.02;
      };
      const auto k = static_cast<std::size_t>(i);
      if ((near(line.points[0], base[k]) && near(line.points[1], platform[k])) ||
          (near(line.points[1], base[k]) && near(line.points[0], platform[k]))) {
        ++joined[k];
      }
    }
  }
  EXPECT_EQ(coloured, 6u);
  EXPECT_EQ(joined, std::vector<int>(6, 1));
}

TEST(DrawPicture, DefaultViewKeepsTheTwelveJointsAndTheirLabelsApart) {
  if (!have_gnuplot()) {
    GTEST_SKIP() << "gnuplot is not installed";
  }
  for (const char* pose : {"", "--pose 0.2,0,0,0,0,10", "--pose 0,0.1,0.2,5,-8,5"}) {
    const Drawn drawn = draw("apart", pose);
    ASSERT_EQ(drawn.run.status, 0) << drawn.run.err;
    const std::vector<SvgPolyline> lines = plot_polylines(drawn.svg);
    std::vector<Eigen::Vector2d> joints = hexagon(lines, kBlack);
    for (const Eigen::Vector2d& p : hexagon(lines, kGrey)) {
      joints.push_back(p);
    }
    const auto texts = svg_texts(drawn.svg);
    std::vector<Eigen::Vector2d> labels;
    for (int k = 0; k < 12; ++k) {
      const std::string name = fmt::format("{}{}", k < 6 ? 'B' : 'P', k % 6 + 1);
      ASSERT_EQ(texts.count(name), 1u) << name;
      // The middle of a 10 px label, from its baseline.
      labels.push_back(texts.find(name)->second - Eigen::Vector2d(0.0, 3.5));
    }
    // Joint markers are 5 px across: 12 px keeps two apart; a label (about 14 x 10 px) does
    // not overlap another, and its nearest joint is its own.
    for (int a = 0; a < 12; ++a) {
      int nearest = 0;
      for (int b = 0; b < 12; ++b) {
        const auto i = static_cast<std::size_t>(a);
        const auto j = static_cast<std::size_t>(b);
        if ((labels[i] - joints[j]).norm() <
            (labels[i] - joints[static_cast<std::size_t>(nearest)]).norm()) {
          nearest = b;
        }
        if (b > a) {
          EXPECT_GE((joints[i] - joints[j]).norm(), 12.0) << pose << ": joints " << a << ", " << b;
          const Eigen::Vector2d gap = (labels[i] - labels[j]).cwiseAbs();
          EXPECT_TRUE(gap.x() >= 14.0 || gap.y() >= 10.0)
              << pose << ": labels " << a << ", " << b << " overlap";
        }
      }
      EXPECT_EQ(nearest, a) << pose << ": label " << a;
    }
  }
}

TEST(DrawPicture, TheViewsProjectionIsGnuplotsAndTheOldDefaultViewFailsTheSeparation) {
  if (!have_gnuplot()) {
    GTEST_SKIP() << "gnuplot is not installed";
  }
  const Platform platform = default_platform();
  const ActuatorState state = actuator_state(platform.geometry, Pose::neutral());
  const cli::JointMarks marks = cli::joint_marks(platform.geometry, state);
  const cli::DrawView old_view{62.0, 32.0};
  const Drawn drawn = draw("old-view", "--view 62,32");
  ASSERT_EQ(drawn.run.status, 0) << drawn.run.err;
  const std::vector<SvgPolyline> lines = plot_polylines(drawn.svg);
  std::vector<Eigen::Vector2d> screen = hexagon(lines, kBlack);
  for (const Eigen::Vector2d& p : hexagon(lines, kGrey)) {
    screen.push_back(p);
  }
  // screen = s (u, -v) + t with `set view equal xyz`: s and t by least squares over the 12
  // joints, then every joint within half a pixel of it.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(24, 3);
  Eigen::VectorXd b(24);
  for (int k = 0; k < 12; ++k) {
    const Eigen::Vector2d uv = cli::project_to_view(old_view, marks.joints_B.col(k));
    a(2 * k, 0) = uv.x();
    a(2 * k, 1) = 1.0;
    a(2 * k + 1, 0) = -uv.y();
    a(2 * k + 1, 2) = 1.0;
    b(2 * k) = screen[static_cast<std::size_t>(k)].x();
    b(2 * k + 1) = screen[static_cast<std::size_t>(k)].y();
  }
  const Eigen::Vector3d fit = a.colPivHouseholderQr().solve(b);
  EXPECT_GT(fit(0), 0.0);
  EXPECT_LT((a * fit - b).cwiseAbs().maxCoeff(), 0.5);
  // The old default view put the rear pairs on one spot (a few pixels apart in the picture);
  // the default view's least separation is the best of its search and clears 0.09 of the
  // base's radius (about 20 px at 900 x 700).
  double least_px = 1e9;
  for (std::size_t i = 0; i < 12; ++i) {
    for (std::size_t j = i + 1; j < 12; ++j) {
      least_px = std::min(least_px, (screen[i] - screen[j]).norm());
    }
  }
  EXPECT_LT(least_px, 12.0);
  const cli::DrawView view = cli::default_view(platform.geometry, state);
  EXPECT_LT(cli::least_mark_separation(marks, old_view), 0.05);
  EXPECT_GE(cli::least_mark_separation(marks, view), 0.09);
}

TEST(DrawPicture, ActuatorColoursAreTheLengthsOrTheMarginsToTheStroke) {
  Pose pose = Pose::neutral();
  pose.euler.x() = 0.2;
  pose.offset.z() = 10.0;
  const Vector6d length = actuator_lengths(default_platform().geometry, pose);
  for (const bool stroke : {false, true}) {
    const Drawn drawn =
        draw("colours", std::string("--pose 0.2,0,0,0,0,10") + (stroke ? " --stroke 130,190" : ""));
    ASSERT_EQ(drawn.run.status, 0) << drawn.run.err;
    const auto blocks = datablocks(drawn.script);
    ASSERT_EQ(blocks.size(), 3u);
    const auto actuators = data_sets(blocks[2]);
    ASSERT_EQ(actuators.size(), 6u);
    double least = 1e9;
    for (int i = 0; i < 6; ++i) {
      const double expected = stroke ? std::min(length(i) - 130.0, 190.0 - length(i)) : length(i);
      least = std::min(least, expected);
      for (const std::string& line : actuators[static_cast<std::size_t>(i)]) {
        double x = 0, y = 0, z = 0, value = 0;
        ASSERT_EQ(std::sscanf(line.c_str(), "%lf %lf %lf %lf", &x, &y, &z, &value), 4) << line;
        EXPECT_NEAR(value, expected, 5e-7) << line;  // written to 6 decimals
      }
    }
    if (stroke) {  // from the least margin (or 0) to mid-stroke, and the colour bar says so
      EXPECT_TRUE(
          contains(drawn.script, fmt::format("set cbrange [{:.4f}:30.0000]", std::min(0.0, least))))
          << drawn.script;
      EXPECT_TRUE(contains(drawn.script, "margin to the stroke 130..190 in")) << drawn.script;
    } else {
      EXPECT_TRUE(contains(drawn.script, "actuator colour: length L [in]")) << drawn.script;
    }
  }
}

TEST(DrawPicture, AnAnimationHasTheTimeOnEachFrame) {
  const std::string rows = write_file("timed.csv",
                                      "T,EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0,0\n0.25,0.1,0,0,0,0,5\n"
                                      "0.5,0.2,0,0,0,0,10\n0.75,0.1,0,0,5,0,5\n");
  const std::string kept = scratch_dir() + "/timed.gp";
  const std::string gif = scratch_dir() + "/timed.gif";
  const std::string folder = stand_in_gnuplot("gnuplot-timed", kept);
  const RunResult run =
      run_with(folder, "draw --input '" + rows + "' --animate '" + gif + "' --size 320,240");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string script = read_file(kept);
  for (const char* when :
       {"t = 0.000 s, row 1", "t = 0.250 s, row 2", "t = 0.500 s, row 3", "t = 0.750 s, row 4"}) {
    EXPECT_EQ(count_of(script, std::string("set title '") + when), 1u) << when;
  }
  EXPECT_EQ(count_of(script, "splot $base"), 4u);
  if (have_gnuplot()) {
    EXPECT_EQ(count_of(read_file(gif), std::string("\x21\xF9\x04", 3)), 4u);  // four frames
  }
}

TEST(DrawPicture, APoseThatCannotBeDrawnIsRefusedBeforeAnyFileIsMade) {
  struct Case {
    const char* pose;
    const char* why;
  };
  for (const Case& c : {Case{"0,0,0,1e100,0,0", "beyond the"}, Case{"0,0,0,0,1e5,0", "beyond the"},
                        Case{"0,0,0,0,0,-200", "base plane"}, Case{"0,0,nan,0,0,0", "--pose"}}) {
    const std::string kept = scratch_dir() + "/refused.gp";
    std::filesystem::remove(kept);
    const std::string png = scratch_dir() + "/refused.png";
    const std::string folder = stand_in_gnuplot("gnuplot-refused", kept);
    const RunResult run =
        run_with(folder, std::string("draw --pose ") + c.pose + " --output '" + png + "'");
    EXPECT_EQ(run.status, 2) << c.pose << ": " << run.err;
    EXPECT_TRUE(contains(run.err, c.why)) << c.pose << ": " << run.err;
    EXPECT_FALSE(std::filesystem::exists(png)) << c.pose;
    EXPECT_FALSE(std::filesystem::exists(kept)) << c.pose << ": gnuplot was run";
  }
}

}  // namespace
}  // namespace tmbs::pictures::testing
