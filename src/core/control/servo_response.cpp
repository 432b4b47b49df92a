// The closed loop's frequency response from its linearisation in the state and the command.

#include "tmbs/control/servo_response.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/LU>

namespace tmbs {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kDegrees = 180.0 / std::numbers::pi;

using Complex = std::complex<double>;
using BoundedComplexMatrix =
    Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic, 0, kServoStateSize, kServoStateSize>;
using BoundedComplexInput = Eigen::Matrix<Complex, Eigen::Dynamic, 6, 0, kServoStateSize, 6>;
using Response = Eigen::Matrix<Complex, 6, 1>;

/// The part of a commanded motion that an input matrix differentiates.
enum class CommandPart { kPose, kRate, kAccel };

/// Coordinate j (EUx .. Z) of a part of a commanded motion.
double& command_coordinate(CommandedMotion& motion, CommandPart part, int j) {
  switch (part) {
    case CommandPart::kPose:
      return j < 3 ? motion.pose.euler(j) : motion.pose.offset(j - 3);
    case CommandPart::kRate:
      return j < 3 ? motion.euler_rate(j) : motion.offset_rate(j - 3);
    case CommandPart::kAccel:
      break;
  }
  return j < 3 ? motion.euler_accel(j) : motion.offset_accel(j - 3);
}

/// d(x')/d(part of the command) at the equilibrium, by central differences: steps of 1e-6 of
/// the coordinates' units, as linearize_servo's in the platform's states (the field is linear
/// in the rates and accelerations at rest, smooth in the pose).
ServoCommandLinearization::InputMatrix input_matrix(const Geometry& geometry,
                                                    const MassProperties& mass,
                                                    const ServoController& controller,
                                                    const Pose& pose, const ServoVector& x,
                                                    CommandPart part) {
  constexpr double kStep = 1e-6;
  const ServoParameters& p = controller.parameters;
  const int size = servo_state_count(p);
  ServoCommandLinearization::InputMatrix B = ServoCommandLinearization::InputMatrix::Zero();
  for (int j = 0; j < 6; ++j) {
    CommandedMotion plus = CommandedMotion::at_rest(pose);
    CommandedMotion minus = plus;
    command_coordinate(plus, part, j) += kStep;
    command_coordinate(minus, part, j) -= kStep;
    const ServoVector f_plus =
        servo_evaluate(geometry, mass, controller, length_command(geometry, mass, p, plus), x)
            .derivative;
    const ServoVector f_minus =
        servo_evaluate(geometry, mass, controller, length_command(geometry, mass, p, minus), x)
            .derivative;
    for (int row = 0; row < size; ++row) {
      const int i = servo_state_index(row, p);
      B(row, j) = (f_plus(i) - f_minus(i)) / (2.0 * kStep);
    }
  }
  return B;
}

/// The responses at angular frequency w [rad/s] (w = 0: the steady state).
Response response_at(const ServoCommandLinearization& lin, double w) {
  const int n = lin.loop.size;
  const Complex s(0.0, w);
  BoundedComplexMatrix M = -lin.loop.A.topLeftCorner(n, n).cast<Complex>();
  M.diagonal().array() += s;
  const BoundedComplexInput B = lin.B_pose.topRows(n).cast<Complex>() +
                                s * lin.B_rate.topRows(n).cast<Complex>() +
                                (s * s) * lin.B_accel.topRows(n).cast<Complex>();
  const BoundedComplexInput X = Eigen::PartialPivLU<BoundedComplexMatrix>(M).solve(B);
  Response H;
  for (int j = 0; j < 6; ++j) {
    H(j) = X(j, j);  // the first six states are the pose, in the command's order
  }
  return H;
}

/// The angle a - b wrapped to (-180, 180] [deg].
double wrapped(double a_deg, double b_deg) { return std::remainder(a_deg - b_deg, 360.0); }

}  // namespace

ServoCommandLinearization linearize_servo_command(const Geometry& geometry,
                                                  const MassProperties& mass,
                                                  const ServoController& controller,
                                                  const Pose& pose) {
  ServoCommandLinearization lin;
  lin.loop = linearize_servo(geometry, mass, controller, pose);
  if (lin.loop.status != Status::kOk) {
    return lin;
  }
  const ServoVector& x = lin.loop.equilibrium;
  lin.B_pose = input_matrix(geometry, mass, controller, pose, x, CommandPart::kPose);
  lin.B_rate = input_matrix(geometry, mass, controller, pose, x, CommandPart::kRate);
  lin.B_accel = input_matrix(geometry, mass, controller, pose, x, CommandPart::kAccel);
  lin.stable = true;
  for (int i = 0; i < lin.loop.size; ++i) {
    lin.stable = lin.stable && lin.loop.poles(i).real() < 0.0;
  }
  return lin;
}

Eigen::Matrix<std::complex<double>, 6, 1> servo_frequency_response(
    const ServoCommandLinearization& lin, double frequency_hz) {
  if (lin.loop.status != Status::kOk) {
    return Response::Constant(Complex(kNaN, kNaN));
  }
  return response_at(lin, kTwoPi * frequency_hz);
}

std::vector<ServoGainPhase> servo_gain_phase(const ServoCommandLinearization& lin,
                                             std::span<const double> frequencies_hz) {
  std::vector<ServoGainPhase> out(frequencies_hz.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].frequency_hz = frequencies_hz[k];
    out[k].gain_db.setConstant(kNaN);
    out[k].phase_deg.setConstant(kNaN);
  }
  if (lin.loop.status != Status::kOk || !lin.stable || out.empty()) {
    return out;
  }
  // From 0 Hz, where H is real, to a hundredth of the slowest pole: each pole turns the phase
  // by less than atan(0.01) = 0.6 deg there, so the steady state's arg is the phase's start.
  double slowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < lin.loop.size; ++i) {
    slowest = std::min(slowest, std::abs(lin.loop.poles(i)));
  }
  Vector6d phase;
  const Response steady = response_at(lin, 0.0);
  for (int j = 0; j < 6; ++j) {
    phase(j) = std::arg(steady(j)) * kDegrees;
  }
  double f = std::min(frequencies_hz.front(), 0.01 * slowest / kTwoPi);
  const auto advance = [&](double f_next, const Response& H) {
    for (int j = 0; j < 6; ++j) {
      phase(j) += wrapped(std::arg(H(j)) * kDegrees, phase(j));
    }
    f = f_next;
  };
  advance(f, response_at(lin, kTwoPi * f));
  for (std::size_t k = 0; k < out.size(); ++k) {
    const double target = frequencies_hz[k];
    while (f < target) {
      // Steps of at most 25 % in frequency, halved (in log f) until every phase moves by 45 deg
      // or less: a pole pair of damping zeta turns its phase by 180 deg over about 2 zeta of
      // its frequency, which the halving resolves down to zeta ~ 1e-9.
      double f_next = std::min(target, 1.25 * f);
      Response H = response_at(lin, kTwoPi * f_next);
      for (int halving = 0; halving < 40; ++halving) {
        double largest = 0.0;
        for (int j = 0; j < 6; ++j) {
          largest = std::max(largest, std::abs(wrapped(std::arg(H(j)) * kDegrees, phase(j))));
        }
        if (largest <= 45.0) {
          break;
        }
        f_next = std::sqrt(f * f_next);
        H = response_at(lin, kTwoPi * f_next);
      }
      advance(f_next, H);
    }
    const Response H = response_at(lin, kTwoPi * target);
    for (int j = 0; j < 6; ++j) {
      out[k].gain_db(j) = 20.0 * std::log10(std::abs(H(j)));
      out[k].phase_deg(j) = phase(j) + wrapped(std::arg(H(j)) * kDegrees, phase(j));
    }
  }
  return out;
}

}  // namespace tmbs
