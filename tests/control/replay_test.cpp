// Drive-file iteration (sim::identify_response, sim::replay): the response identified by the
// multisine against the closed loop's linearisation, written here (central differences of
// the vector field in the state and in the commanded pose and rate, H = C (sI - A)^-1
// (B0 + s B1)); a replay near the loop's bandwidth ten times better than the target as the
// command; the error's scale.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/LU>

#include "tmbs/control/servo.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/sim/replay.hpp"

namespace tmbs::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kJointRadius = 100.0;  // the TMBS platform circle, RP (data/tmbs.toml)

using Matrix30d = Eigen::Matrix<double, kServoStateSize, kServoStateSize>;
using Matrix306d = Eigen::Matrix<double, kServoStateSize, 6>;

/// The closed loop's vector field with the command p (pose) and p' (its rate) at rest.
ServoVector field(const Platform& platform, const ServoController& controller,
                  const ServoParameters& parameters, const ServoVector& x, const Vector6d& p,
                  const Vector6d& p_rate) {
  CommandedMotion motion = CommandedMotion::at_rest(Pose::from_vector(p));
  motion.euler_rate = p_rate.head<3>();
  motion.offset_rate = p_rate.tail<3>();
  const LengthCommand command =
      length_command(platform.geometry, platform.mass, parameters, motion);
  return servo_evaluate(platform.geometry, platform.mass, controller, command, x).derivative;
}

/// The linear response from commanded to achieved pose at frequency f [Hz].
struct Linearisation {
  Matrix30d A;
  Matrix306d B0;  // d(x')/d(commanded pose)
  Matrix306d B1;  // d(x')/d(commanded rate)

  Matrix6cd at(double f_hz) const {
    using Complex = std::complex<double>;
    const Complex s(0.0, 2.0 * kPi * f_hz);
    const Eigen::Matrix<Complex, kServoStateSize, kServoStateSize> M =
        s * Eigen::Matrix<Complex, kServoStateSize, kServoStateSize>::Identity() -
        A.cast<Complex>();
    const Eigen::Matrix<Complex, kServoStateSize, 6> B =
        B0.cast<Complex>() + s * B1.cast<Complex>();
    const Eigen::Matrix<Complex, kServoStateSize, 6> X = M.partialPivLu().solve(B);
    return X.topRows<6>();
  }
};

Linearisation linearise(const Platform& platform, const ServoParameters& parameters) {
  const ServoController controller =
      make_servo_controller(platform.geometry, platform.mass, parameters);
  ServoVector x0;
  EXPECT_EQ(servo_equilibrium(platform.geometry, platform.mass, controller, Pose::neutral(), x0),
            Status::kOk);
  Linearisation lin;
  const Vector6d zero = Vector6d::Zero();
  // Central differences: steps of 1e-6 of the states' scales leave a truncation error of
  // order 1e-12 relative and a round-off of 1e-16 / 1e-6 = 1e-10 relative.
  for (int k = 0; k < kServoStateSize; ++k) {
    const double h = 1e-6 * std::max(1.0, std::abs(x0(k)));
    ServoVector plus = x0;
    ServoVector minus = x0;
    plus(k) += h;
    minus(k) -= h;
    lin.A.col(k) = (field(platform, controller, parameters, plus, zero, zero) -
                    field(platform, controller, parameters, minus, zero, zero)) /
                   (2.0 * h);
  }
  for (int j = 0; j < 6; ++j) {
    const double h = 1e-6;
    Vector6d step = Vector6d::Zero();
    step(j) = h;
    lin.B0.col(j) = (field(platform, controller, parameters, x0, step, zero) -
                     field(platform, controller, parameters, x0, -step, zero)) /
                    (2.0 * h);
    lin.B1.col(j) = (field(platform, controller, parameters, x0, zero, step) -
                     field(platform, controller, parameters, x0, zero, -step)) /
                    (2.0 * h);
  }
  return lin;
}

/// max |S (H_a - H_b) S^-1| with angles as arcs at the joint radius.
double scaled_difference(const Matrix6cd& a, const Matrix6cd& b) {
  Vector6d arc;
  arc << kJointRadius, kJointRadius, kJointRadius, 1, 1, 1;
  return (arc.asDiagonal() * (a - b) * arc.cwiseInverse().asDiagonal()).cwiseAbs().maxCoeff();
}

IdentificationOptions small_excitation(double band_hz) {
  IdentificationOptions options;
  options.sample_interval_s = 0.002;
  options.band_hz = band_hz;
  // Lines 0.25 Hz apart (40 up to 10 Hz): the identity of H and the linearisation holds at
  // every line whatever their spacing, and a period of 4 s is 20 time constants of the
  // slowest loop here (5 Hz, damping 0.7: 1 / (zeta wn) = 45 ms), so the first settles.
  options.period_s = 4.0;
  // 0.05 in and 0.5 mrad (0.05 in of arc) RMS: small against the platform's dimensions.
  options.rms << 5e-4, 5e-4, 5e-4, 0.05, 0.05, 0.05;
  return options;
}

void expect_identified_is_linearised(const ServoOptions& loop, double band_hz, double tolerance) {
  const Platform platform = default_platform();
  Status status = Status::kOk;
  const FrequencyResponse identified =
      identify_response(platform, loop, small_excitation(band_hz), status);
  ASSERT_EQ(status, Status::kOk);
  ASSERT_FALSE(identified.frequency_hz.empty());
  EXPECT_NEAR(identified.band_hz, band_hz, 1.0 / small_excitation(band_hz).period_s);
  const Linearisation lin = linearise(platform, loop.servo);
  double worst = 0.0;
  for (std::size_t k = 0; k < identified.frequency_hz.size(); ++k) {
    const double f_hz = identified.frequency_hz[k];
    const double difference = scaled_difference(identified.response[k], lin.at(f_hz));
    worst = std::max(worst, difference);
    EXPECT_LE(difference, tolerance) << "at " << f_hz << " Hz";
    // A deterministic run repeats itself period after period.
    EXPECT_GE(identified.coherence[k].diagonal().minCoeff(), 0.999) << f_hz;
  }
  ::testing::Test::RecordProperty("worst_difference", std::to_string(worst));
}

TEST(ReplayIdentification, TheIdealDecoupledLoopIsItsLinearisation) {
  ServoOptions loop;
  loop.servo.feedforward = Feedforward::kWeight;
  loop.relative_tolerance = 1e-9;
  loop.absolute_tolerance = 1e-9;
  // Every line is measured (no interpolation); what separates the run from the linearisation
  // is the loop's nonlinearity at 0.05 in of excitation: second-order terms of the rotation
  // and of S, of order the excitation over the platform's size (0.05 / 100 = 5e-4) times the
  // gains; 5e-3 of H leaves a factor of about five over the 1e-3 measured.
  expect_identified_is_linearised(loop, 10.0, 5e-3);
}

TEST(ReplayIdentification, TheLagActuatorLoopIsItsLinearisation) {
  ServoOptions loop;
  loop.servo.feedforward = Feedforward::kWeight;
  loop.servo.actuator = ActuatorType::kLag;
  loop.servo.scheme = ControlScheme::kDecentralized;
  loop.relative_tolerance = 1e-9;
  loop.absolute_tolerance = 1e-9;
  expect_identified_is_linearised(loop, 10.0, 5e-3);
}

TEST(ReplayErrorScale, EachDofAgainstItsRmsOrATenthOfTheLargest) {
  std::vector<Vector6d> target(4, Vector6d::Zero());
  for (std::size_t s = 0; s < target.size(); ++s) {
    target[s](5) = s % 2 == 0 ? 1.0 : -1.0;    // Z: RMS 1 in
    target[s](1) = s % 2 == 0 ? 0.02 : -0.02;  // EUy: RMS 0.02 rad = 2 in of arc
  }
  const Vector6d scale = replay_error_scale(target, kJointRadius);
  EXPECT_DOUBLE_EQ(scale(5), 1.0);
  EXPECT_DOUBLE_EQ(scale(1), 0.02);
  // The others: 10 % of the largest, 2 in of arc: 0.2 in, or 2e-3 rad.
  EXPECT_DOUBLE_EQ(scale(3), 0.2);
  EXPECT_DOUBLE_EQ(scale(0), 2e-3);
}

}  // namespace
}  // namespace tmbs::sim
