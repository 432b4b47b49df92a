// The closed loop's commands (commanded_motion): the commanded rate and acceleration of a
// step, a sine and a file trajectory are the time derivatives of the commanded position,
// checked against central differences of the position (and of the rate), and a trajectory
// linear in time is reproduced with its constant rate and zero acceleration.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "tmbs/control/servo.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs::sim {
namespace {

Vector6d position(const CommandedMotion& m) { return m.pose.to_vector(); }

Vector6d rate(const CommandedMotion& m) {
  Vector6d r;
  r << m.euler_rate, m.offset_rate;
  return r;
}

Vector6d acceleration(const CommandedMotion& m) {
  Vector6d a;
  a << m.euler_accel, m.offset_accel;
  return a;
}

/// Central differences with step h: error h^2/6 |x'''| for the rate, h^2/12 |x''''| for the
/// acceleration (x smooth around t); `scale` bounds those derivatives' orders of magnitude.
void expect_derivatives_match_differences(const ServoCommand& command, double t, double h,
                                          double tolerance) {
  const CommandedMotion here = commanded_motion(command, t);
  const CommandedMotion before = commanded_motion(command, t - h);
  const CommandedMotion after = commanded_motion(command, t + h);
  const Vector6d rate_fd = (position(after) - position(before)) / (2.0 * h);
  const Vector6d accel_fd = (rate(after) - rate(before)) / (2.0 * h);
  const Vector6d accel_fd2 = (position(after) - 2.0 * position(here) + position(before)) / (h * h);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(rate(here)(i), rate_fd(i), tolerance) << "rate " << i << " at t = " << t;
    EXPECT_NEAR(acceleration(here)(i), accel_fd(i), tolerance)
        << "acceleration " << i << " at t = " << t;
    EXPECT_NEAR(acceleration(here)(i), accel_fd2(i), 100.0 * tolerance)
        << "second difference " << i << " at t = " << t;
  }
}

TEST(ServoCommand, ASinesRateAndAccelerationAreTheDerivativesOfItsPosition) {
  for (int dof : {0, 2, 3, 5}) {
    ServoCommand command;
    command.kind = ServoCommand::Kind::kSine;
    command.dof = dof;
    command.amplitude = dof < 3 ? 0.05 : 0.5;
    command.frequency_hz = 2.0;
    // x''' ~ A w^3 = 0.5 (4 pi)^3 ~ 1e3: h = 1e-5 s gives a rate error ~2e-8 and a
    // difference round-off ~1e-16 / 1e-5; 1e-5 of the acceleration A w^2 ~ 79 is far above.
    for (double t : {0.013, 0.1, 0.37, 0.9}) {
      expect_derivatives_match_differences(command, t, 1e-5, 1e-5);
    }
    // The position itself: A sin(2 pi f t) on its degree of freedom alone.
    const double t = 0.37;
    const Vector6d x = position(commanded_motion(command, t));
    for (int i = 0; i < 6; ++i) {
      const double expected =
          i == dof ? command.amplitude * std::sin(2.0 * std::numbers::pi * 2.0 * t) : 0.0;
      EXPECT_NEAR(x(i), expected, 1e-15) << "dof " << dof << ", component " << i;
    }
    // At a quarter period the rate is zero and the acceleration is -A w^2 (it pulls back).
    const CommandedMotion peak = commanded_motion(command, 0.125);
    const double w = 2.0 * std::numbers::pi * 2.0;
    EXPECT_NEAR(acceleration(peak)(dof), -command.amplitude * w * w, 1e-12 * w * w);
    EXPECT_NEAR(rate(peak)(dof), 0.0, 1e-12 * w);
  }
}

TEST(ServoCommand, AStepIsHeldAtItsAmplitudeAtRest) {
  ServoCommand command;
  command.kind = ServoCommand::Kind::kStep;
  command.dof = 4;
  command.amplitude = -2.5;
  for (double t : {0.0, 0.3, 5.0}) {
    const CommandedMotion m = commanded_motion(command, t);
    Vector6d expected = Vector6d::Zero();
    expected(4) = -2.5;
    EXPECT_EQ(position(m), expected) << "t = " << t;
    EXPECT_EQ(rate(m), Vector6d::Zero());
    EXPECT_EQ(acceleration(m), Vector6d::Zero());
  }
}

ServoCommand trajectory(const std::vector<double>& times, const std::vector<Vector6d>& poses) {
  ServoCommand command;
  command.kind = ServoCommand::Kind::kTrajectory;
  command.time_s = times;
  command.pose = poses;
  return command;
}

TEST(ServoCommand, AFileTrajectorysRateAndAccelerationAreTheDerivativesOfItsPosition) {
  Vector6d a;
  a << 0.0, 0.01, -0.02, 1.0, 0.0, 0.5;
  Vector6d b;
  b << 0.02, 0.0, 0.01, -1.0, 2.0, 0.0;
  const ServoCommand command = trajectory(
      {0.0, 0.4, 1.0, 1.3, 2.0}, {Vector6d::Zero(), a, b, 0.5 * (a + b), Vector6d::Zero()});
  // Inside each interval the position is a cubic: central differences of it are exact to
  // h^2/6 |x'''| (|x'''| ~ 6 |p| / h_k^3 ~ 200 in/s^3, h = 1e-5 s: 3e-9) and of its rate to
  // h^2/12 |x''''| = 0; round-off ~1e-16 / 1e-5 s.
  for (double t : {0.1, 0.35, 0.5, 0.77, 1.05, 1.29, 1.6, 1.95}) {
    expect_derivatives_match_differences(command, t, 1e-5, 1e-6);
  }
  // The knots are passed through, and before the first and after the last the pose is held.
  EXPECT_LE((position(commanded_motion(command, 0.4)) - a).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LE((position(commanded_motion(command, 1.0)) - b).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(position(commanded_motion(command, 3.0)), Vector6d::Zero());
}

TEST(ServoCommand, ATrajectoryLinearInTimeKeepsItsConstantRate) {
  // Catmull-Rom slopes (one-sided at the ends) of samples of p(t) = p0 + v t are v
  // everywhere: the interpolant is p(t) itself, with rate v and no acceleration.
  Vector6d p0;
  p0 << 0.01, -0.02, 0.03, 1.0, -2.0, 3.0;
  Vector6d v;
  v << 0.1, 0.05, -0.2, 4.0, 1.0, -3.0;
  const std::vector<double> times = {0.0, 0.3, 0.5, 1.2};
  std::vector<Vector6d> poses;
  for (double t : times) {
    poses.push_back(p0 + v * t);
  }
  const ServoCommand command = trajectory(times, poses);
  // Round-off of cubics in s of terms ~|p| ~ 7: a few 1e-15, divided by h >= 0.2 s for the
  // rate and h^2 for the acceleration.
  for (double t : {0.05, 0.29, 0.31, 0.6, 1.19}) {
    const CommandedMotion m = commanded_motion(command, t);
    EXPECT_LE((position(m) - (p0 + v * t)).cwiseAbs().maxCoeff(), 1e-13) << "t = " << t;
    EXPECT_LE((rate(m) - v).cwiseAbs().maxCoeff(), 1e-12) << "t = " << t;
    EXPECT_LE(acceleration(m).cwiseAbs().maxCoeff(), 1e-10) << "t = " << t;
  }
}

}  // namespace
}  // namespace tmbs::sim
