// What `tmbs servo` prints for its commands, checked against the command itself: after the
// loop's transient (its error decays as e^(-22 t) for the default 5 Hz, zeta 0.7 design) the
// commanded lengths CMD_L1..6 are the lengths of the commanded pose, recomputed here, and the
// length errors ERR1..6 are at the level of the integrator's tolerance, for a step, a sine
// and a file trajectory.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include "cli_support.hpp"
#include "tmbs/io/csv_reader.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"

namespace tmbs::cli::testing {
namespace {

/// The largest |ERR_i| over the rows from t_from on, and the largest difference of CMD_L_i
/// from the lengths of `pose_at(t)`.
struct Tracking {
  double max_error_in = 0.0;
  double max_command_difference_in = 0.0;
  std::size_t rows = 0;
};

template <typename PoseAt>
Tracking tracking_after(const CsvTable& table, double t_from, PoseAt pose_at) {
  const Geometry geometry = tmbs_geometry();
  Tracking tracking;
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    const double t = table.number(row, "T");
    if (t < t_from) {
      continue;
    }
    ++tracking.rows;
    const Vector6d length = actuator_lengths(geometry, pose_at(t));
    for (int i = 0; i < kActuatorCount; ++i) {
      const std::string n = std::to_string(i + 1);
      tracking.max_error_in =
          std::max(tracking.max_error_in, std::abs(table.number(row, "ERR" + n)));
      tracking.max_command_difference_in = std::max(
          tracking.max_command_difference_in, std::abs(table.number(row, "CMD_L" + n) - length(i)));
    }
  }
  return tracking;
}

CsvTable run_servo(const std::string& arguments) {
  const RunResult run = run_tmbs("servo " + arguments + " --format csv");
  EXPECT_EQ(run.status, 0) << run.err;
  return parse_csv(run.out);
}

TEST(ServoTracking, AHeaveSineIsTrackedToTheIntegratorsTolerance) {
  const CsvTable table = run_servo("--sine Z,0.5,2 --end-time 2 --interval 0.01");
  ASSERT_EQ(table.rows.size(), 201U);
  const Tracking tracking = tracking_after(table, 1.0, [](double t) {
    Pose pose = Pose::neutral();
    pose.offset.z() = 0.5 * std::sin(2.0 * std::numbers::pi * 2.0 * t);
    return pose;
  });
  EXPECT_EQ(tracking.rows, 101U);
  // The commanded lengths are printed to shortest round-trip digits: to round-off of ~160 in.
  EXPECT_LE(tracking.max_command_difference_in, 1e-12);
  // The rate and acceleration feedforward leave the loop only the integrator's error, ~3e-7
  // in (the feedforward of a wrong acceleration would leave ~0.1 in); 1e-5 in is 30 times it.
  EXPECT_LE(tracking.max_error_in, 1e-5);
}

TEST(ServoTracking, ARollSineIsTrackedToTheIntegratorsTolerance) {
  const CsvTable table = run_servo("--sine EUx,0.02,1.5 --end-time 2 --interval 0.02");
  const Tracking tracking = tracking_after(table, 1.0, [](double t) {
    Pose pose = Pose::neutral();
    pose.euler.x() = 0.02 * std::sin(2.0 * std::numbers::pi * 1.5 * t);
    return pose;
  });
  EXPECT_EQ(tracking.rows, 51U);
  EXPECT_LE(tracking.max_command_difference_in, 1e-12);
  EXPECT_LE(tracking.max_error_in, 1e-5);
}

TEST(ServoTracking, AStepSettlesOnItsCommandedLengths) {
  const CsvTable table = run_servo("--step Y,2 --end-time 1.5 --interval 0.05");
  // From 1 s the transient is below e^-22 ~ 3e-10 of the 2 in step.
  const Tracking tracking = tracking_after(table, 1.0, [](double) {
    Pose pose = Pose::neutral();
    pose.offset.y() = 2.0;
    return pose;
  });
  EXPECT_EQ(tracking.rows, 11U);
  EXPECT_LE(tracking.max_command_difference_in, 1e-12);
  EXPECT_LE(tracking.max_error_in, 1e-6);
  const std::size_t last = table.rows.size() - 1;
  EXPECT_NEAR(table.number(last, "Y"), 2.0, 1e-6);
  EXPECT_NEAR(table.number(last, "X"), 0.0, 1e-6);
}

TEST(ServoTracking, AFileTrajectoryIsTrackedWhileItMovesAndAfter) {
  // A smooth heave and yaw: samples of 0.5 (1 - cos pi t) in and 0.05 sin(pi t / 2) rad
  // every 0.1 s up to 2 s. Between samples the command is their cubic Hermite interpolant.
  std::string text = "T,EUx,EUy,EUz,X,Y,Z\n";
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.1 * k;
    text += std::to_string(t) + ",0,0," +
            std::to_string(0.05 * std::sin(0.5 * std::numbers::pi * t)) + ",0,0," +
            std::to_string(0.5 * (1.0 - std::cos(std::numbers::pi * t))) + "\n";
  }
  const std::string path = write_file("tracked_trajectory.csv", text);
  const CsvTable table = run_servo("--command '" + path + "' --end-time 3 --interval 0.05");
  // After 2 s the last sample (EUz = 0, Z = 0) is held.
  const Tracking held = tracking_after(table, 2.95, [](double) { return Pose::neutral(); });
  EXPECT_EQ(held.rows, 2U);
  EXPECT_LE(held.max_command_difference_in, 1e-9);
  EXPECT_LE(held.max_error_in, 1e-6);
  // While it moves, the errors stay at the integrator's level too once the start's transient
  // (from the one-sided slope at t = 0) has decayed: the feedforward of the interpolant's
  // rate and acceleration is exact between samples.
  double moving_error = 0.0;
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    const double t = table.number(row, "T");
    if (t >= 1.0 && t <= 2.0) {
      for (int i = 1; i <= 6; ++i) {
        moving_error =
            std::max(moving_error, std::abs(table.number(row, "ERR" + std::to_string(i))));
      }
    }
  }
  EXPECT_LE(moving_error, 1e-5);
}

}  // namespace
}  // namespace tmbs::cli::testing
