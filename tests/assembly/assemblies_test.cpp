#include "tmbs/assembly/assemblies.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <variant>
#include <vector>

#include "dietmaier.hpp"
#include "eigen_testing.hpp"
#include "random_poses.hpp"
#include "tmbs/certify/certification.hpp"
#include "tmbs/certify/pose_solve.hpp"
#include "tmbs/config/config.hpp"
#include "tmbs/fast/fast_forward_kinematics.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/canonical_angles.hpp"

namespace tmbs {
namespace {

using testing::dietmaier_geometry;
using testing::dietmaier_lengths;

/// Whether a pose is among the modes: rotation and origin within the tolerances.
bool among_modes(const Geometry& geometry, const AssemblyModes& modes, const Eigen::Matrix3d& R,
                 const Eigen::Vector3d& p, double rotation_tolerance, double offset_tolerance) {
  for (int k = 0; k < modes.count; ++k) {
    const Pose& pose = modes.modes[static_cast<std::size_t>(k)].pose;
    if ((rotation_BP(pose.euler) - R).cwiseAbs().maxCoeff() <= rotation_tolerance &&
        (platform_origin_B(geometry, pose) - p).cwiseAbs().maxCoeff() <= offset_tolerance) {
      return true;
    }
  }
  return false;
}

TEST(Assemblies, DietmaierHasFortyRealModes) {
  const Geometry geometry = dietmaier_geometry();
  const AssemblySolver solver(geometry);
  ASSERT_TRUE(solver.ready());
  EXPECT_EQ(solver.root_count(), 40);
  const Vector6d length = dietmaier_lengths();
  const AssemblyModes modes = solver.solve(length);
  std::cout << "paths " << modes.paths << ", real modes " << modes.count << ", complex "
            << modes.complex_roots << ", path failures " << modes.path_failures << "\n";
  EXPECT_EQ(modes.status, AssemblyStatus::kComplete);
  EXPECT_EQ(modes.count, 40);
  for (int k = 0; k < modes.count; ++k) {
    const AssemblyMode& mode = modes.modes[static_cast<std::size_t>(k)];
    // The published lengths have 6 decimals, and the modes are exact roots of them: the
    // residual is round-off of lengths ~1 (a few eps), independently recomputed here.
    const Vector6d recomputed = actuator_lengths(geometry, mode.pose);
    EXPECT_LE((recomputed - length).cwiseAbs().maxCoeff(), 1e-13) << "mode " << k + 1;
    EXPECT_LE(mode.residual, 1e-13);
    // cond_S by rotations against the SVD: both are backward stable, so each singular value
    // is within a few eps sigma_max of the exact one and the ratio within a few eps cond_S
    // relative (measured: 0.3 eps cond_S at most); 16 eps cond_S relative.
    const double svd = condition_number(rate_matrix(geometry, actuator_state(geometry, mode.pose)));
    EXPECT_NEAR(mode.cond_S, svd, 16.0 * std::numeric_limits<double>::epsilon() * svd * svd)
        << "mode " << k + 1;
    if (k > 0) {
      EXPECT_LE(modes.modes[static_cast<std::size_t>(k - 1)].distance, mode.distance);
    }
  }
  // The published mode, given to 15 digits; its lengths are rounded to 6, so it agrees with
  // the exact root of the rounded lengths to ~1e-6 / cond: 1e-9 is the agreement asked for and
  // what the 15-digit data supports.
  EXPECT_TRUE(among_modes(geometry, modes, testing::dietmaier_published_R_BP(),
                          testing::dietmaier_published_p_BoPo_B(), 1e-9, 1e-9));
}

TEST(Assemblies, DietmaierFileIsTheGeometryOfThePaper) {
  const auto loaded = config::load_config_file(TMBS_SOURCE_DIR "/data/dietmaier.toml");
  ASSERT_TRUE(loaded.ok()) << loaded.message();
  const Geometry& geometry = loaded.value().geometry;
  const Geometry expected = dietmaier_geometry();
  EXPECT_EQ(geometry.p_BoBi_B, expected.p_BoBi_B);
  EXPECT_EQ(geometry.p_PoPi_P, expected.p_PoPi_P);
  EXPECT_EQ(geometry.hgt, 1.0);
  // Dietmaier's leg R x_i + t - X_i with the published mode (R, t) is tmbs's leg at the pose
  // (Euler angles of R, t - (0, 0, HGT)): its lengths are the published ones (6 decimals).
  Pose pose;
  pose.euler = euler_from_rotation(testing::dietmaier_published_R_BP());
  pose.offset = testing::dietmaier_published_p_BoPo_B() - Eigen::Vector3d(0.0, 0.0, geometry.hgt);
  // Lengths published to 6 decimals: half a unit of the 6th.
  EXPECT_EIGEN_NEAR(actuator_lengths(geometry, pose), dietmaier_lengths(), 5e-7);
}

/// A random rotation (uniform unit quaternion).
Eigen::Matrix3d random_rotation(std::mt19937_64& generator) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(generator), normal(generator), normal(generator), normal(generator));
  return q.normalized().toRotationMatrix();
}

/// Independent multistart: Newton-Raphson on |l_i|^2 - L_i^2 in a Cayley parametrisation
/// R = Cay(c) R_0, from random rotations and origins; returns the converged poses.
std::vector<std::pair<Eigen::Matrix3d, Eigen::Vector3d>> multistart(const Geometry& geometry,
                                                                    const Vector6d& length,
                                                                    int starts, double box,
                                                                    std::mt19937_64& generator) {
  std::uniform_real_distribution<double> offset(-box, box);
  std::vector<std::pair<Eigen::Matrix3d, Eigen::Vector3d>> found;
  for (int start = 0; start < starts; ++start) {
    Eigen::Matrix3d R = random_rotation(generator);
    Eigen::Vector3d p(offset(generator), offset(generator), offset(generator));
    bool converged = false;
    for (int iteration = 0; iteration < 60 && !converged; ++iteration) {
      Vector6d F;
      Matrix6d J;
      for (int i = 0; i < 6; ++i) {
        const Eigen::Vector3d r = R * geometry.p_PoPi_P.col(i);
        const Eigen::Vector3d l = r + p - geometry.p_BoBi_B.col(i);
        F(i) = l.squaredNorm() - length(i) * length(i);
        // d(R x) = c x (R x) * 2 / (1 + |c|^2) ~ 2 c x r at c = 0 for the Cayley map.
        J.block<1, 3>(i, 0) = 4.0 * r.cross(l).transpose();
        J.block<1, 3>(i, 3) = 2.0 * l.transpose();
      }
      const Vector6d delta = J.fullPivLu().solve(-F);
      if (!delta.allFinite() || delta.norm() > 10.0 * (box + 1.0)) {
        break;
      }
      const Eigen::Vector3d c = delta.head<3>();
      Eigen::Matrix3d C;
      C << 0, -c(2), c(1), c(2), 0, -c(0), -c(1), c(0), 0;
      const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
      R = (I - C).inverse() * (I + C) * R;  // Cayley: orthogonal for every c
      p += delta.tail<3>();
      // Converged: the update at round-off of the coordinates (~1e-12 relative).
      converged = delta.norm() <= 1e-12 * (1.0 + p.norm());
    }
    if (!converged) {
      continue;
    }
    const Matrix36d l = ((R * geometry.p_PoPi_P).colwise() + p) - geometry.p_BoBi_B;
    // A root: every length within 1e-9 relative (a converged Newton-Raphson gets ~1e-14).
    if ((l.colwise().norm().transpose() - length).cwiseAbs().maxCoeff() <=
        1e-9 * length.maxCoeff()) {
      found.emplace_back(R, p);
    }
  }
  return found;
}

/// Checks a solve: complete, every mode a root (recomputed here), modes distinct, and every
/// root a multistart Newton finds among them. Returns how many distinct roots it found.
int check_modes(const Geometry& geometry, const Vector6d& length, const AssemblyModes& modes,
                int starts, double box, std::mt19937_64& generator) {
  EXPECT_EQ(modes.status, AssemblyStatus::kComplete) << describe(modes.status);
  const double scale = length.maxCoeff();
  for (int k = 0; k < modes.count; ++k) {
    const AssemblyMode& mode = modes.modes[static_cast<std::size_t>(k)];
    // Round-off of lengths polished by Newton-Raphson: 1e-12 relative (~50 eps).
    EXPECT_LE((actuator_lengths(geometry, mode.pose) - length).cwiseAbs().maxCoeff(), 1e-12 * scale)
        << "mode " << k + 1;
    for (int j = 0; j < k; ++j) {
      const AssemblyMode& other = modes.modes[static_cast<std::size_t>(j)];
      // Distinct modes: far apart compared with their 1e-12 accuracy.
      EXPECT_GT((rotation_BP(mode.pose.euler) - rotation_BP(other.pose.euler)).norm() +
                    (mode.pose.offset - other.pose.offset).norm() / scale,
                1e-6)
          << "modes " << j + 1 << " and " << k + 1;
    }
  }
  const auto found = multistart(geometry, length, starts, box, generator);
  int distinct = 0;
  std::vector<bool> seen(static_cast<std::size_t>(modes.count), false);
  for (const auto& [R, p] : found) {
    bool matched = false;
    for (int k = 0; k < modes.count; ++k) {
      const Pose& pose = modes.modes[static_cast<std::size_t>(k)].pose;
      // Both are roots to round-off; 1e-7 allows conditioning up to 1e5.
      if ((rotation_BP(pose.euler) - R).cwiseAbs().maxCoeff() <= 1e-7 &&
          (platform_origin_B(geometry, pose) - p).cwiseAbs().maxCoeff() <= 1e-7 * scale) {
        matched = true;
        if (!seen[static_cast<std::size_t>(k)]) {
          seen[static_cast<std::size_t>(k)] = true;
          ++distinct;
        }
      }
    }
    EXPECT_TRUE(matched) << "multistart found a mode the solver missed: R =\n"
                         << R << "\np = " << p.transpose();
  }
  return distinct;
}

TEST(Assemblies, MultistartFindsNoDietmaierModeTheSolverMisses) {
  const Geometry geometry = dietmaier_geometry();
  const Vector6d length = dietmaier_lengths();
  const AssemblyModes modes = solve_assemblies(geometry, length);
  std::mt19937_64 generator(testing::test_seed());
  const int distinct = check_modes(geometry, length, modes, 3000, 2.0, generator);
  std::cout << "multistart found " << distinct << " of the " << modes.count << " modes\n";
  EXPECT_GT(distinct, 0);
}

/// A random general (non-planar) geometry: joints in a ball of radius 1.
Geometry random_geometry(std::mt19937_64& generator) {
  Geometry geometry;
  geometry.p_BoBi_B = testing::random_vector<18>(generator, 1.0).reshaped(3, 6);
  geometry.p_PoPi_P = testing::random_vector<18>(generator, 0.7).reshaped(3, 6);
  geometry.hgt = 1.0;
  geometry.dneutral = 1.0;
  return geometry;
}

TEST(Assemblies, RandomGeometriesHaveFortyRootsAndTheGeneratingPose) {
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> offset(-0.5, 0.5);
  int total_modes = 0;
  for (int g = 0; g < 3; ++g) {
    const Geometry geometry = random_geometry(generator);
    const AssemblySolver solver(geometry, seed + static_cast<std::uint64_t>(g));
    ASSERT_TRUE(solver.ready());
    // A general 6-6 geometry has 40 finite roots (Husty 1996, Raghavan 1993).
    EXPECT_EQ(solver.root_count(), 40) << "geometry " << g;
    for (int k = 0; k < 8; ++k) {
      Pose pose;
      pose.euler = euler_from_rotation(random_rotation(generator));
      pose.offset = Eigen::Vector3d(offset(generator), offset(generator), offset(generator));
      const Vector6d length = actuator_lengths(geometry, pose);
      const AssemblyModes modes = solver.solve(length);
      // The generating pose is a root: among the modes to the modes' accuracy.
      EXPECT_TRUE(among_modes(geometry, modes, rotation_BP(pose.euler),
                              platform_origin_B(geometry, pose), 1e-8, 1e-8))
          << "geometry " << g << ", pose " << pose.to_vector().transpose();
      check_modes(geometry, length, modes, k == 0 ? 1500 : 200, 2.0, generator);
      EXPECT_EQ(modes.count % 2, 0) << "real roots come with an even number of complex ones";
      total_modes += modes.count;
    }
  }
  std::cout << "modes over 24 random cases: " << total_modes << "\n";
}

TEST(Assemblies, TmbsModesComeInMirrorPairsAcrossTheBasePlane) {
  const Geometry geometry = tmbs_geometry();
  const AssemblySolver solver(geometry);
  ASSERT_TRUE(solver.ready());
  std::cout << "TMBS finite roots: " << solver.root_count() << "\n";
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 generator(seed + 1);
  const Eigen::Matrix3d M = Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();
  for (const Pose& pose : testing::random_poses(12, seed, 0.5, 30.0)) {
    const Vector6d length = actuator_lengths(geometry, pose);
    const AssemblyModes modes = solver.solve(length);
    EXPECT_TRUE(among_modes(geometry, modes, rotation_BP(pose.euler),
                            platform_origin_B(geometry, pose), 1e-9, 1e-7))
        << "pose " << pose.to_vector().transpose();
    int above = 0;
    int nearest = 0;
    for (int k = 0; k < modes.count; ++k) {
      const AssemblyMode& mode = modes.modes[static_cast<std::size_t>(k)];
      above += mode.above_base ? 1 : 0;
      nearest += mode.nearest ? 1 : 0;
      // Both joint sets lie in z = 0, so the reflection z -> -z maps a pose (R, p) to
      // (M R M, M p) with the same lengths: its mirror mode.
      EXPECT_TRUE(among_modes(geometry, modes, M * rotation_BP(mode.pose.euler) * M,
                              M * platform_origin_B(geometry, mode.pose), 1e-9, 1e-7))
          << "mode " << k + 1 << " has no mirror";
      EXPECT_EQ(mode.above_base, platform_origin_B(geometry, mode.pose).z() > 0.0);
      EXPECT_GE(mode.cond_S, 1.0);
    }
    EXPECT_EQ(2 * above, modes.count);
    // tmbs pose --cold (its row policy, the fast solver) converges from its initial guess for
    // these poses: that pose is exactly one of the modes, the one marked nearest.
    const PoseRow newton =
        solve_pose_row(geometry, length, original_initial_guess(length), nullptr,
                       ForwardKinematicsOptions{}, &solve_forward_kinematics_fast);
    ASSERT_TRUE(newton.solved);
    EXPECT_EQ(nearest, 1);
    for (int k = 0; k < modes.count; ++k) {
      const AssemblyMode& mode = modes.modes[static_cast<std::size_t>(k)];
      if (mode.nearest) {
        // Newton-Raphson converged to 1e-12 in w; the modes are polished to round-off.
        EXPECT_EIGEN_NEAR(mode.pose.to_vector(), newton.result.pose.to_vector(), 1e-9);
      }
    }
    check_modes(geometry, length, modes, 300, 150.0, generator);
  }
}

// The planar route (one path of each mirror pair tracked) against the general one: the TMBS
// with its base joints raised 10 in is no longer planar in z = 0, so every path is tracked, and
// its modes are the TMBS's with the platform origin 10 in higher (leg R x + p - X unchanged).
TEST(Assemblies, MirroredPathsGiveTheModesOfEveryPathTracked) {
  const Geometry geometry = tmbs_geometry();
  Geometry raised = geometry;
  const double rise = 10.0;  // [in]
  raised.p_BoBi_B.row(2).array() += rise;
  const AssemblySolver solver(geometry);
  const AssemblySolver general(raised);
  ASSERT_TRUE(solver.ready() && general.ready());
  const std::uint64_t seed = testing::test_seed();
  const auto poses = testing::random_poses(20, seed, 0.5, 30.0);
  int mirrored = 0;
  for (const Pose& pose : poses) {
    const Vector6d length = actuator_lengths(geometry, pose);
    const AssemblyModes modes = solver.solve(length);
    const AssemblyModes all = general.solve(length);
    ASSERT_EQ(modes.status, AssemblyStatus::kComplete);
    ASSERT_EQ(all.status, AssemblyStatus::kComplete);
    // The TMBS's 28 start roots form 14 mirror pairs (none is its own mirror).
    EXPECT_EQ(modes.paths, 28);
    EXPECT_LE(modes.mirrored, 14);
    EXPECT_EQ(all.mirrored, 0);
    mirrored += modes.mirrored;
    ASSERT_EQ(modes.count, all.count) << "pose " << pose.to_vector().transpose();
    for (int k = 0; k < all.count; ++k) {
      const Pose& other = all.modes[static_cast<std::size_t>(k)].pose;
      // Both are polished to round-off: the tolerances of the generating pose's test.
      EXPECT_TRUE(among_modes(geometry, modes, rotation_BP(other.euler),
                              platform_origin_B(raised, other) - Eigen::Vector3d(0, 0, rise), 1e-9,
                              1e-7))
          << "mode " << k + 1 << " of every path is not among the mirrored route's";
    }
  }
  // A jump in the first attempt sends its pair back to be tracked path by path (0.1% of the
  // pairs over the benchmarks' 10,000 poses); a wrong mirror map pairs no start roots at all.
  std::cout << mirrored << " of " << 14 * poses.size() << " endpoints mirrored\n";
  EXPECT_GE(mirrored, 13 * static_cast<int>(poses.size()));
}

TEST(Assemblies, EveryRandomTmbsPoseIsAmongItsModes) {
  const Geometry geometry = tmbs_geometry();
  const AssemblySolver solver(geometry);
  const std::uint64_t seed = testing::test_seed();
  int failures = 0;
  int modes_found = 0;
  const auto poses = testing::random_poses(400, seed, 0.5, 30.0);
  for (const Pose& pose : poses) {
    const Vector6d length = actuator_lengths(geometry, pose);
    const AssemblyModes modes = solver.solve(length);
    ASSERT_EQ(modes.status, AssemblyStatus::kComplete) << pose.to_vector().transpose();
    // The generating pose: the modes are polished to round-off, the pose's lengths to ~1e-14.
    EXPECT_TRUE(among_modes(geometry, modes, rotation_BP(pose.euler),
                            platform_origin_B(geometry, pose), 1e-9, 1e-7))
        << "pose " << pose.to_vector().transpose();
    failures += modes.path_failures;
    modes_found += modes.count;
  }
  std::cout << poses.size() << " poses: " << modes_found << " modes, " << failures
            << " path failures (all retried)\n";
}

}  // namespace
}  // namespace tmbs
