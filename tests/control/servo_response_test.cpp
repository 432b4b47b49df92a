// The closed loop's linearised frequency response (servo_response.hpp) against closed forms:
// without gravity the decoupled law with the weight fed forward makes every length loop the
// design Kp / (s^2 + Kd s + Kp) (a first-order lag actuator adds its pole), at any pose, so
// that each degree of freedom follows its command through the same transfer function; with the
// motion fed forward it follows exactly. With gravity, against the simulated sweep.

#include "tmbs/control/servo_response.hpp"

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "hydraulic_example.hpp"
#include "tmbs/control/servo.hpp"
#include "tmbs/model/platform.hpp"
#include "tmbs/sim/servo.hpp"

namespace tmbs {
namespace {

constexpr double kPi = std::numbers::pi;

/// The design's length loop, with a lag actuator of corner a [rad/s] when a > 0.
std::complex<double> design(const ServoParameters& p, double f_hz, double a) {
  const double wn = 2 * kPi * p.natural_frequency_hz;
  const double kp = wn * wn;
  const double kd = 2 * p.damping * wn;
  const std::complex<double> s(0.0, 2 * kPi * f_hz);
  return a > 0 ? a * kp / (s * s * s + a * s * s + a * kd * s + a * kp)
               : kp / (s * s + kd * s + kp);
}

/// The design's phase [deg], continuous from 0 at 0 Hz: the second order's in (-180, 0], the
/// third order's in (-270, 0] (its arg wraps past -180 only above the crossover it reaches).
double design_phase_deg(std::complex<double> H, bool third_order) {
  double phase = std::arg(H) * 180 / kPi;
  if (third_order && phase > 0.0) {
    phase -= 360.0;
  }
  return phase;
}

TEST(ServoResponse, WithoutGravityEveryDegreeOfFreedomIsTheDesignAtAnyPose) {
  Platform platform = default_platform();
  platform.mass.gravity = 0.0;  // no hold forces: no open-loop stiffness against the loop
  const std::vector<double> frequencies = {0.1, 1.0, 3.0, 5.0, 7.0, 12.0, 30.0, 80.0};
  for (const bool lag : {false, true}) {
    for (const Vector6d& q :
         {Vector6d::Zero().eval(), (Vector6d() << 0.1, -0.05, 0.2, 5.0, -3.0, 8.0).finished()}) {
      ServoParameters p;
      p.feedforward = Feedforward::kWeight;
      p.natural_frequency_hz = 4.0;
      p.damping = 0.5;
      p.actuator = lag ? ActuatorType::kLag : ActuatorType::kIdeal;
      const double a = lag ? 2 * kPi * p.actuator_bandwidth_hz : 0.0;
      const ServoController controller = make_servo_controller(platform.geometry, platform.mass, p);
      const ServoCommandLinearization lin = linearize_servo_command(
          platform.geometry, platform.mass, controller, Pose::from_vector(q));
      ASSERT_EQ(lin.loop.status, Status::kOk);
      ASSERT_TRUE(lin.stable);
      const std::vector<ServoGainPhase> response = servo_gain_phase(lin, frequencies);
      for (std::size_t k = 0; k < frequencies.size(); ++k) {
        const std::complex<double> H = design(p, frequencies[k], a);
        const double gain_db = 20 * std::log10(std::abs(H));
        const double phase_deg = design_phase_deg(H, lag);
        for (int j = 0; j < 6; ++j) {
          // Central differences of steps 1e-6 in a field that is smooth in the state and the
          // command: truncation ~1e-12 relative, round-off ~1e-16 / 1e-6 = 1e-10 relative of
          // each derivative; 1e-6 dB and 1e-5 deg leave a factor of 100 over both.
          EXPECT_NEAR(response[k].gain_db(j), gain_db, 1e-6)
              << (lag ? "lag" : "ideal") << " dof " << j << " at " << frequencies[k] << " Hz";
          EXPECT_NEAR(response[k].phase_deg(j), phase_deg, 1e-5)
              << (lag ? "lag" : "ideal") << " dof " << j << " at " << frequencies[k] << " Hz";
        }
      }
      std::printf("%s at pose %g..: 5 Hz gain %.6f dB phase %.5f deg (design %.6f, %.5f)\n",
                  lag ? "lag" : "ideal", q(0), response[3].gain_db(5), response[3].phase_deg(5),
                  20 * std::log10(std::abs(design(p, 5.0, a))),
                  design_phase_deg(design(p, 5.0, a), lag));
    }
  }
}

TEST(ServoResponse, MotionFeedforwardFollowsExactlyWithIdealActuators) {
  const Platform platform = default_platform();  // with gravity: the feedforward holds it
  ServoParameters p;
  p.feedforward = Feedforward::kMotion;
  const ServoController controller = make_servo_controller(platform.geometry, platform.mass, p);
  const ServoCommandLinearization lin =
      linearize_servo_command(platform.geometry, platform.mass, controller,
                              Pose::from_vector((Vector6d() << 0, 0.1, 0, 0, 0, 10).finished()));
  ASSERT_TRUE(lin.stable);
  const std::vector<double> frequencies = {0.5, 5.0, 50.0};
  for (const ServoGainPhase& point : servo_gain_phase(lin, frequencies)) {
    for (int j = 0; j < 6; ++j) {
      // The inverse dynamics fed forward is the platform's: H = 1 up to the differences'
      // 1e-9 relative (1e-7 dB, 1e-7 deg), whatever the frequency.
      EXPECT_NEAR(point.gain_db(j), 0.0, 1e-6) << j << " at " << point.frequency_hz;
      EXPECT_NEAR(point.phase_deg(j), 0.0, 1e-5) << j << " at " << point.frequency_hz;
    }
  }
}

TEST(ServoResponse, IsTheSimulatedSweepsWithGravityAndHydraulics) {
  const Platform platform = default_platform();
  struct Case {
    const char* name;
    ActuatorType actuator;
    int dof;
    double f_hz;
  };
  for (const Case& c : {Case{"ideal Z", ActuatorType::kIdeal, 5, 4.0},
                        Case{"ideal EUx", ActuatorType::kIdeal, 0, 7.0},
                        Case{"hydraulic Z", ActuatorType::kHydraulic, 5, 2.0}}) {
    sim::ServoOptions base;
    base.servo.feedforward = Feedforward::kWeight;
    base.servo.actuator = c.actuator;
    base.servo.hydraulic = testing::example_hydraulics(true);
    sim::SweepOptions one;
    one.dof = c.dof;
    one.from_hz = one.to_hz = c.f_hz;
    one.points = 1;
    // The hydraulic loop's spool rests at the small opening that passes the leakage; a sine of
    // 1e-3 in swings it through zero, where the valve's slope jumps from Kv sqrt(Ps - PL) to
    // Kv sqrt(Ps + PL) (0.007 dB away from the linearisation); 1e-5 in stays on its side.
    one.amplitude = c.actuator == ActuatorType::kHydraulic ? 1e-5 : 1e-3;
    const sim::SweepResult simulated = sim::sweep(platform, base, one);
    ASSERT_EQ(simulated.status, Status::kOk) << c.name << ": " << simulated.error;
    const ServoController controller =
        make_servo_controller(platform.geometry, platform.mass, base.servo);
    const ServoCommandLinearization lin =
        linearize_servo_command(platform.geometry, platform.mass, controller, Pose::neutral());
    ASSERT_TRUE(lin.stable) << c.name;
    const std::vector<double> f = {c.f_hz};
    const ServoGainPhase linear = servo_gain_phase(lin, f)[0];
    std::printf("%s at %g Hz: simulated %.5f dB %.4f deg, linearised %.5f dB %.4f deg\n", c.name,
                c.f_hz, simulated.points[0].gain_db, simulated.points[0].phase_deg,
                linear.gain_db(c.dof), linear.phase_deg(c.dof));
    // A 1e-3 sine: the loop's nonlinearity (the valve law's square root, L(q)'s curvature)
    // moves the gain by ~1e-3 relative at most; the sweep's fit over whole cycles after a
    // settling to e^-9.2 = 1e-4 of the transient: 1e-3 dB and 0.01 deg cover both.
    EXPECT_NEAR(linear.gain_db(c.dof), simulated.points[0].gain_db, 1e-3) << c.name;
    EXPECT_NEAR(linear.phase_deg(c.dof), simulated.points[0].phase_deg, 1e-2) << c.name;
  }
}

TEST(ServoResponse, AnUnstableLoopHasNoGainOrPhase) {
  // The decentralized law on the example hydraulics: poles at +30.7 +/- 495 i 1/s.
  const Platform platform = default_platform();
  ServoParameters p;
  p.scheme = ControlScheme::kDecentralized;
  p.actuator = ActuatorType::kHydraulic;
  p.hydraulic = testing::example_hydraulics(true);
  const ServoController controller = make_servo_controller(platform.geometry, platform.mass, p);
  const ServoCommandLinearization lin =
      linearize_servo_command(platform.geometry, platform.mass, controller, Pose::neutral());
  ASSERT_EQ(lin.loop.status, Status::kOk);
  EXPECT_FALSE(lin.stable);
  const std::vector<double> f = {1.0};
  const ServoGainPhase point = servo_gain_phase(lin, f)[0];
  EXPECT_TRUE(point.gain_db.array().isNaN().all());
  EXPECT_TRUE(point.phase_deg.array().isNaN().all());
}

}  // namespace
}  // namespace tmbs
