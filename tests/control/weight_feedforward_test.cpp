// The decoupled law's weight fed forward at the ACTUAL pose: S_act^T Q_w = [0; m g e_z]
// whatever the pose error. Fed forward at the commanded pose (as it was), S_act^T S_cmd^-T
// [0; m g e_z] differs from the weight by the pose error times the weight's geometric
// stiffness, which pushes the platform across the other degrees of freedom: a roll error into
// sway. Measured with the previous law (the same loop linearised at neutral, the 5 Hz design
// with ideal actuators and the weight fed forward), the sway per unit of commanded roll was
// 4.5e-4, 4.6e-3 and 1.3e-2 in/rad at 0.1, 1 and 3 Hz; now it is round-off. With the example
// hydraulics the coupling is the force loop's (each leg a damper of ~1800 lb s/in: its S^T S
// couples roll and sway), which the weight's pose does not lower: 0.176 and 0.436 in/rad at 0.1
// and 1 Hz before, 0.182 and 0.454 after (the weight's share had partly cancelled the
// damper's); 0.0099 and 0.096 before, 0.0107 and 0.104 after with velocity_feedforward = 1
// (what remains is the flow the valve's sqrt(Ps - PL) falls short of the feedforward's
// sqrt(Ps), left to the force error). The test checks the ideal loop, whose coupling was the
// weight's alone.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include <Eigen/Dense>

#include "tmbs/control/servo.hpp"
#include "tmbs/control/servo_response.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// The linearised response of every degree of freedom to a small sine commanded in `dof`
/// alone: (i w I - A)^-1 (B_q + i w B_v - w^2 B_a) e_dof, written out here (the header's
/// servo_frequency_response gives the diagonal only).
Eigen::Matrix<std::complex<double>, 6, 1> responses(const ServoCommandLinearization& lin, int dof,
                                                    double frequency_hz) {
  const int n = lin.loop.size;
  const double w = 2.0 * kPi * frequency_hz;
  const std::complex<double> iw(0.0, w);
  const Eigen::MatrixXcd M = iw * Eigen::MatrixXcd::Identity(n, n) -
                             lin.loop.A.topLeftCorner(n, n).cast<std::complex<double>>();
  const Eigen::VectorXcd b = lin.B_pose.col(dof).head(n).cast<std::complex<double>>() +
                             iw * lin.B_rate.col(dof).head(n).cast<std::complex<double>>() -
                             w * w * lin.B_accel.col(dof).head(n).cast<std::complex<double>>();
  const Eigen::VectorXcd x = M.partialPivLu().solve(b);
  return x.head(6);  // the pose's six states come first
}

TEST(WeightFeedforward, TheDecoupledLoopNoLongerTurnsRollIntoSway) {
  const Platform platform = default_platform();
  for (const Feedforward feedforward : {Feedforward::kWeight, Feedforward::kMotion}) {
    ServoParameters p;
    p.feedforward = feedforward;
    const ServoController controller = make_servo_controller(platform.geometry, platform.mass, p);
    const ServoCommandLinearization lin =
        linearize_servo_command(platform.geometry, platform.mass, controller, Pose::neutral());
    ASSERT_TRUE(lin.stable);
    for (const double f : {0.1, 1.0, 3.0}) {
      for (int dof = 0; dof < 6; ++dof) {
        const auto h = responses(lin, dof, f);
        for (int other = 0; other < 6; ++other) {
          if (other == dof) {
            continue;
          }
          // Central differences of step 1e-6 in fields whose entries are ~1e3 per unit: the
          // cross terms are round-off, ~1e-9 of a unit (before: up to 1.3e-2 in/rad).
          EXPECT_LT(std::abs(h(other)), 1e-7)
              << "dof " << dof << " into " << other << " at " << f << " Hz";
        }
      }
      if (feedforward == Feedforward::kWeight) {
        std::printf("%.1f Hz: sway per commanded roll %.3g in/rad\n", f,
                    std::abs(responses(lin, 0, f)(4)));
      }
    }
  }
}

TEST(WeightFeedforward, ARollStepLeavesSwayTheGeometrysQuadraticShare) {
  // Simulated: a roll step of a rad moves the other degrees of freedom only through the
  // geometry (lengths along a straight length path are not a straight pose path), odd in a
  // (rolled the other way, the platform sways the other way), so cubic: 3.0e-6 in/rad of sway
  // at 0.001 rad, 7.5e-3 at 0.05 rad (times 50^2). A linear coupling, as the commanded pose's
  // weight left, would be the same share at both.
  const Platform platform = default_platform();
  std::vector<double> share;
  for (const double amplitude : {0.001, 0.05}) {
    sim::ServoOptions options;
    options.servo.feedforward = Feedforward::kWeight;
    options.command.kind = sim::ServoCommand::Kind::kStep;
    options.command.dof = 0;
    options.command.amplitude = amplitude;
    options.end_time_s = 1.0;
    options.communication_interval_s = 1e-3;
    options.full_report = false;
    double sway = 0.0;
    const sim::SimulationResult result =
        sim::run_servo(platform, options, [&](const sim::ServoSample& s) {
          sway = std::max(sway, std::abs(s.state.pose.offset.y()));
        });
    ASSERT_EQ(result.status, Status::kOk);
    share.push_back(sway / amplitude);
    std::printf("roll step %.3g rad: max |Y| / a = %.4g in/rad\n", amplitude, sway / amplitude);
  }
  EXPECT_LT(share[0], 1e-5);
  // Cubic: the share grows with the square of the amplitude, 50^2 times within 5 %.
  EXPECT_NEAR(share[1] / share[0], 2500.0, 125.0);
}

}  // namespace
}  // namespace tmbs
