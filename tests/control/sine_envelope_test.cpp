// The envelope of one degree of freedom's sine against closed forms for the symmetric TMBS at
// neutral, where heave and yaw share their motion and their load equally among the six legs.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hydraulic_example.hpp"
#include "tmbs/control/hydraulics.hpp"

namespace tmbs {
namespace {

using testing::example_hydraulics;

TEST(SineEnvelope, HeaveAndYawAtNeutralAreTheirClosedForms) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const HydraulicParameters h = example_hydraulics();
  const double f_hz = 10.0;
  const SineEnvelope envelope = sine_envelope(geometry, mass, h, Pose::neutral(), f_hz);
  ASSERT_EQ(envelope.status, Status::kOk);
  // Leg 1's share of heave (HGT / L) and of yaw ((Pp x (Po + Pp - Bb))_z / L), the same for
  // every leg of the three-fold TMBS.
  const Eigen::Vector3d p = geometry.p_PoPi_P.col(0);
  const Eigen::Vector3d v = Eigen::Vector3d(0, 0, geometry.hgt) + p - geometry.p_BoBi_B.col(0);
  const double dz = v.z() / v.norm();
  const double dyaw = std::abs(p.cross(v).z()) / v.norm();
  const double omega = 2 * std::numbers::pi * f_hz;
  const double rated = h.valve_gain * std::sqrt(h.supply_pressure_psi) / h.piston_area_in2;
  const double hold = mass.mass_dynamics * mass.gravity / (6 * dz);  // each leg's [lb]
  const double room = h.total_volume_in3 / (2 * h.piston_area_in2);  // 30 in either way
  // Heave: stroke, flow, force; yaw: the torque Iz w' shared by six moment arms.
  // Round-off of S, its solve and a quotient: 1e-12 relative with a margin.
  const auto expect_close = [](double actual, double expected) {
    EXPECT_NEAR(actual, expected, 1e-12 * std::abs(expected));
  };
  expect_close(envelope.stroke_amplitude(5), room / dz);
  expect_close(envelope.flow_amplitude(5), rated / (omega * dz));
  expect_close(envelope.force_amplitude(5),
               (150000.0 - hold) / (omega * omega * mass.mass_dynamics / (6 * dz)));
  expect_close(envelope.stroke_amplitude(2), room / dyaw);
  expect_close(envelope.flow_amplitude(2), rated / (omega * dyaw));
  expect_close(envelope.force_amplitude(2),
               (150000.0 - hold) / (omega * omega * mass.inertia_P.z() / (6 * dyaw)));
  // The numbers as the example hydraulics are described: heave at 10 Hz limited by the flow
  // to about 0.55 in, by the force to about 0.84 in (half of the last quoted digit).
  EXPECT_NEAR(envelope.flow_amplitude(5), 0.55, 0.01);
  EXPECT_NEAR(envelope.force_amplitude(5), 0.84, 0.005);
  EXPECT_EQ(envelope.limit[5], SineLimit::kValveFlow);
  expect_close(envelope.amplitude(5), envelope.flow_amplitude(5));
  for (int j = 0; j < 6; ++j) {
    const double smallest = std::min(
        {envelope.stroke_amplitude(j), envelope.flow_amplitude(j), envelope.force_amplitude(j)});
    EXPECT_EQ(envelope.amplitude(j), smallest);
  }
}

TEST(SineEnvelope, TheFlowLimitFallsAsOneOverTheFrequencyTheForceLimitAsItsSquare) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const HydraulicParameters h = example_hydraulics();
  const SineEnvelope at_1 = sine_envelope(geometry, mass, h, Pose::neutral(), 1.0);
  const SineEnvelope at_4 = sine_envelope(geometry, mass, h, Pose::neutral(), 4.0);
  for (int j = 0; j < 6; ++j) {
    // Exact scalings of the same quotients: a few eps.
    EXPECT_NEAR(at_4.flow_amplitude(j), at_1.flow_amplitude(j) / 4, 1e-13 * at_1.flow_amplitude(j));
    EXPECT_NEAR(at_4.force_amplitude(j), at_1.force_amplitude(j) / 16,
                1e-13 * at_1.force_amplitude(j));
    EXPECT_EQ(at_4.stroke_amplitude(j), at_1.stroke_amplitude(j));
  }
  // Stroke limits closer than the cylinder's 30 in bound the excursion: 10 in of room either
  // way about the neutral length (exact differences of the same lengths).
  Geometry limited = geometry;
  const double neutral = actuator_state(geometry, Pose::neutral()).length(0);
  limited.stroke = StrokeLimits{neutral - 10.0, neutral + 10.0};
  const SineEnvelope within = sine_envelope(limited, mass, h, Pose::neutral(), 1.0);
  EXPECT_NEAR(within.stroke_amplitude(5), at_1.stroke_amplitude(5) / 3.0,
              1e-12 * at_1.stroke_amplitude(5));
  // At 0.05 Hz the stroke limits heave.
  EXPECT_EQ(sine_envelope(geometry, mass, h, Pose::neutral(), 0.05).limit[5], SineLimit::kStroke);
  EXPECT_EQ(sine_envelope(geometry, mass, h, Pose::neutral(), 0.0).status,
            Status::kInvalidArgument);
}

}  // namespace
}  // namespace tmbs
