// The oil-column modes against a computation written again here: the legs' stiffness from the
// chamber volumes, a stiffness matrix from central differences of the leg lengths (not the
// library's S) and Eigen's generalised eigensolver against diag(I, m).

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "eigen_testing.hpp"
#include "hydraulic_example.hpp"
#include "random_poses.hpp"
#include "reference_kinematics.hpp"
#include "tmbs/control/hydraulics.hpp"

namespace tmbs {
namespace {

struct ReferenceModes {
  Vector6d frequency_hz;
  Matrix6d K;  // d^2 V / dq^2 of the oil springs [lb/in, in lb, in lb/rad ...]
  Matrix6d M;  // diag(I, m)
};

/// The modes from the leg lengths alone: J = dL/dq by central differences of small rotations
/// about the platform's axes (R exp([dq])) and small translations in the base frame, each leg a
/// spring beta A^2 (1/V1 + 1/V2) with V1,2 = Vt/2 +- A (L - L_mid).
ReferenceModes reference_modes(const Geometry& geometry, const MassProperties& mass,
                               const HydraulicParameters& h, const Pose& pose, double l_mid_in) {
  const ActuatorState state = actuator_state(geometry, pose);
  const Vector6d length = testing::lengths_at(geometry, state.R_BP, state.p_BoPo_B);
  const double step = 1e-5;  // [rad], [in]: truncation ~ step^2, rounding ~ eps L / step
  Matrix6d J;
  for (int c = 0; c < 6; ++c) {
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    axis(c % 3) = 1.0;
    Vector6d plus;
    Vector6d minus;
    if (c < 3) {
      plus = testing::lengths_at(geometry, state.R_BP * Eigen::AngleAxisd(step, axis).matrix(),
                                 state.p_BoPo_B);
      minus = testing::lengths_at(geometry, state.R_BP * Eigen::AngleAxisd(-step, axis).matrix(),
                                  state.p_BoPo_B);
    } else {
      plus = testing::lengths_at(geometry, state.R_BP, state.p_BoPo_B + step * axis);
      minus = testing::lengths_at(geometry, state.R_BP, state.p_BoPo_B - step * axis);
    }
    J.col(c) = (plus - minus) / (2.0 * step);
  }
  Vector6d k;
  for (int i = 0; i < 6; ++i) {
    const double d = length(i) - l_mid_in;
    const double a = h.piston_area_in2;
    k(i) = h.bulk_modulus_psi * a * a *
           (1.0 / (h.total_volume_in3 / 2 + a * d) + 1.0 / (h.total_volume_in3 / 2 - a * d));
  }
  ReferenceModes reference;
  reference.K = J.transpose() * k.asDiagonal() * J;
  reference.M.setZero();
  reference.M.diagonal() << mass.inertia_P, Eigen::Vector3d::Constant(mass.mass_dynamics);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix6d> solver(reference.K, reference.M);
  reference.frequency_hz = solver.eigenvalues().cwiseSqrt() / (2.0 * std::numbers::pi);
  return reference;
}

/// The library's modes against the reference: the frequencies, each mode an eigenvector of
/// the reference's K against M, the modes M-orthonormal, the shares the modes' energies.
void expect_modes_match(const OilColumnModes& modes, const ReferenceModes& reference) {
  ASSERT_EQ(modes.status, Status::kOk);
  // Central differences with a 1e-5 step: truncation ~ 1e-10 and rounding ~ eps 160 in / 1e-5
  // = 4e-9 of J, twice that in K: 1e-7 of a frequency leaves a margin of 10.
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(modes.frequency_hz(j), reference.frequency_hz(j), 1e-7 * reference.frequency_hz(j))
        << "mode " << j + 1;
    const Vector6d phi = modes.shape.col(j);
    const double omega2 = std::pow(2.0 * std::numbers::pi * modes.frequency_hz(j), 2);
    // The residual in the symmetric form M^-1/2 (K - omega^2 M) phi, for the M-normalised
    // phi: a relative error e of K moves it by up to e times the largest eigenvalue (the same
    // 1e-7, which is 1e-5 of the lowest mode's for the TMBS's spread of 55).
    const Vector6d residual = (reference.K * phi - omega2 * reference.M * phi)
                                  .cwiseQuotient(reference.M.diagonal().cwiseSqrt());
    const double largest = std::pow(2.0 * std::numbers::pi * reference.frequency_hz(5), 2);
    EXPECT_LE(residual.norm(), 1e-7 * largest) << "mode " << j + 1;
    const Vector6d share = phi.cwiseProduct(reference.M.diagonal()).cwiseProduct(phi.cwiseAbs());
    // A share is M_ii phi_i^2, computed from the same phi: round-off of a few eps.
    EXPECT_EIGEN_NEAR(modes.energy_share.col(j), share, 1e-14);
    EXPECT_NEAR(modes.energy_share.col(j).cwiseAbs().sum(), 1.0, 1e-12);
  }
  // M-orthonormal modes: a repeated frequency's pair is a basis of its plane (eigensolver
  // round-off, 1e-13 of the unit diagonal with a margin).
  EXPECT_EIGEN_NEAR(modes.shape.transpose() * reference.M * modes.shape, Matrix6d::Identity(),
                    1e-12);
}

TEST(OilColumnModes, TheExampleHydraulicsAtNeutralHaveTheModesOfTheIndependentModel) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const HydraulicParameters h = testing::example_hydraulics(true);
  const OilColumnModes modes = oil_column_modes(geometry, mass, h, Pose::neutral());
  ASSERT_EQ(modes.status, Status::kOk);
  // At mid-stroke (the default L_mid is the neutral length) every leg is 4 beta A^2 / Vt.
  const double k_mid =
      4.0 * h.bulk_modulus_psi * h.piston_area_in2 * h.piston_area_in2 / h.total_volume_in3;
  EXPECT_NEAR(k_mid, 333333.333, 1e-3);
  EXPECT_EIGEN_NEAR(modes.legs.k_leg_lb_per_in, Vector6d::Constant(k_mid), 1e-9 * k_mid);
  EXPECT_EIGEN_NEAR(modes.legs.piston_in, Vector6d::Zero(), 1e-12);
  expect_modes_match(modes, reference_modes(geometry, mass, h, Pose::neutral(),
                                            actuator_state(geometry, Pose::neutral()).length(0)));
  // The modes as the TMBS's hydraulics are described: 6.94 Hz twice, 12.76, 39.6, 51.5 twice,
  // each within half of its last quoted digit.
  EXPECT_NEAR(modes.frequency_hz(0), 6.94, 0.005);
  EXPECT_NEAR(modes.frequency_hz(1), 6.94, 0.005);
  EXPECT_NEAR(modes.frequency_hz(2), 12.76, 0.005);
  EXPECT_NEAR(modes.frequency_hz(3), 39.6, 0.05);
  EXPECT_NEAR(modes.frequency_hz(4), 51.5, 0.05);
  EXPECT_NEAR(modes.frequency_hz(5), 51.5, 0.05);
  // The repeated pairs come out with the coordinates apart: surge (X with pitch, EUy), then
  // sway (Y with roll, EUx); heave all Z; yaw all EUz; roll, then pitch. The pairs' partners
  // share nothing (symmetry of the three-fold platform: zero to round-off, 1e-12).
  const Matrix6d& s = modes.energy_share;
  EXPECT_GT(s(3, 0), 0.5);
  EXPECT_NEAR(s(4, 0), 0.0, 1e-12);
  EXPECT_NEAR(s(0, 0), 0.0, 1e-12);
  EXPECT_GT(s(4, 1), 0.5);
  EXPECT_NEAR(s(3, 1), 0.0, 1e-12);
  EXPECT_NEAR(s(5, 2), 1.0, 1e-12);
  EXPECT_NEAR(s(2, 3), 1.0, 1e-12);
  EXPECT_GT(std::abs(s(0, 4)), 0.5);
  EXPECT_GT(std::abs(s(1, 5)), 0.5);
}

TEST(OilColumnModes, GeneratedPosesAwayFromMidStrokeMatchTheIndependentModel) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  HydraulicParameters h = testing::example_hydraulics(true);
  // Within +/-0.2 rad and 12 in the pistons stay inside +/-30 in of mid-stroke, the stroke of
  // Vt / (2 A); two mid-strokes: the neutral length, and 8 in longer.
  const double l_neutral = actuator_state(geometry, Pose::neutral()).length(0);
  for (const double shift : {0.0, 8.0}) {
    h.mid_stroke_length_in = l_neutral + shift;
    int poses = 0;
    for (const Pose& pose : testing::random_poses(40, testing::test_seed(), 0.2, 12.0)) {
      const OilColumnModes modes = oil_column_modes(geometry, mass, h, pose);
      if (modes.status == Status::kOutsideStroke) {
        continue;  // an end of stroke; the test below checks those rows
      }
      SCOPED_TRACE(::testing::Message() << "pose " << pose.to_vector().transpose() << " L_mid "
                                        << *h.mid_stroke_length_in);
      EXPECT_GT(modes.legs.piston_in.cwiseAbs().maxCoeff(), 0.1);
      expect_modes_match(modes, reference_modes(geometry, mass, h, pose, *h.mid_stroke_length_in));
      ++poses;
    }
    EXPECT_GE(poses, 25) << "too few of the 40 poses within the stroke";
  }
}

TEST(OilColumnModes, AnEmptyChamberIsAnEndOfStrokeWithoutNumbers) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const HydraulicParameters h = testing::example_hydraulics(true);
  // Z = +40 in lengthens every leg by about 40 x 0.79 = 31 in, past Vt / (2 A) = 30 in.
  Pose pose = Pose::neutral();
  pose.offset.z() = 40.0;
  const OilColumnModes modes = oil_column_modes(geometry, mass, h, pose);
  EXPECT_EQ(modes.status, Status::kOutsideStroke);
  EXPECT_TRUE(modes.frequency_hz.array().isNaN().all());
  EXPECT_LE(modes.legs.volume_b_in3.maxCoeff(), 0.0);
  EXPECT_TRUE(modes.legs.k_leg_lb_per_in.array().isNaN().all());
  // A leg's stiffness is the series pair of its chambers: at 20 in from mid-stroke it is
  // beta A^2 (1/2500 + 1/500) = 6e5 lb/in (exact in binary to a few eps).
  Vector6d length = Vector6d::Constant(200.0);
  length(1) = 220.0;
  const LegOil oil = leg_oil(h, Vector6d::Constant(200.0), length);
  ASSERT_EQ(oil.status, Status::kOk);
  EXPECT_NEAR(oil.k_leg_lb_per_in(1), 6.0e5, 1e-9 * 6.0e5);
  EXPECT_NEAR(oil.volume_a_in3(1), 2500.0, 1e-12);
  EXPECT_NEAR(oil.volume_b_in3(1), 500.0, 1e-12);
}

TEST(OilColumnModes, TheMidStrokeDefaultsToTheMiddleOfTheStrokeThenTheNeutralLength) {
  Geometry geometry = tmbs_geometry();
  HydraulicParameters h = testing::example_hydraulics(true);
  const Vector6d neutral = actuator_state(geometry, Pose::neutral()).length;
  EXPECT_EIGEN_NEAR(mid_stroke_lengths(geometry, h), neutral, 0.0);
  geometry.stroke = StrokeLimits{130.0, 190.0};
  EXPECT_EIGEN_NEAR(mid_stroke_lengths(geometry, h), Vector6d::Constant(160.0), 0.0);
  h.mid_stroke_length_in = 150.0;
  EXPECT_EIGEN_NEAR(mid_stroke_lengths(geometry, h), Vector6d::Constant(150.0), 0.0);
}

}  // namespace
}  // namespace tmbs
