// The start system of a new geometry from the stored roots of the generic complex geometry,
// carried along the path of geometries (src/core/assembly/assembly_geometry_path.cpp): the
// path's homotopy is the system at both ends and its derivatives are those of finite
// differences; its roots are those the total-degree homotopy and the monodromy loops compute;
// and the solvers over both give the same modes, among them the poses the lengths came from.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "assembly/assembly_homotopy.hpp"
#include "dietmaier.hpp"
#include "random_poses.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/canonical_angles.hpp"
#include "tmbs/model/geometry.hpp"

namespace tmbs {
namespace {

using System = AssemblySolver::StartSystem;
using detail::Complex;
using detail::Vector7c;

/// The start system of `geometry` at the default seed with its roots from `roots`.
std::shared_ptr<System> start_system(const Geometry& geometry, detail::StartRoots roots) {
  auto system = std::make_shared<System>();
  system->geometry = geometry;
  detail::build_start_system(*system, kAssemblySeed, roots);
  return system;
}

/// max_i |a_i - b_i| over the seven equations and the Jacobian's 49 entries.
double difference(const Vector7c& F_a, const detail::Jacobian7& J_a, const Vector7c& F_b,
                  const detail::Jacobian7& J_b) {
  return std::max((F_a - F_b).cwiseAbs().maxCoeff(),
                  (J_a.matrix() - J_b.matrix()).cwiseAbs().maxCoeff());
}

TEST(GeometryPath, IsTheSystemAtItsEndsWithTheDerivativesOfFiniteDifferences) {
  System generic;
  detail::build_generic_system(generic, kAssemblySeed, detail::StartRoots::kStoredWhereKnown);
  ASSERT_TRUE(generic.ready);
  const auto target = start_system(testing::dietmaier_geometry(), detail::StartRoots::kComputed);
  const detail::GeometryPath path =
      detail::geometry_path(generic, detail::generic_joints(kAssemblySeed), *target);
  const Vector7c y = generic.roots[3] + Vector7c::Constant(Complex(0.1, -0.2));
  Vector7c H;
  Vector7c H_t;
  detail::Jacobian7 H_y;
  Vector7c F;
  detail::Jacobian7 J;
  Complex ee;
  // At s = 0 the generic system, at s = 1 Dietmaier's, both evaluated from their own
  // quadrics: entries O(10), the path's coefficients summed in another order, so round-off
  // of a few eps * 10 * (1 + |s|)^2; 1e-12.
  detail::evaluate_path(path, generic.lambda0, y, 0.0, 1.0, H, H_y, H_t);
  detail::evaluate(generic, generic.lambda0, y, F, J, ee);
  EXPECT_LE(difference(H, H_y, F, J), 1e-12);
  detail::evaluate_path(path, target->lambda0, y, 1.0, 1.0, H, H_y, H_t);
  detail::evaluate(*target, target->lambda0, y, F, J, ee);
  EXPECT_LE(difference(H, H_y, F, J), 1e-12);
  // On the arc s(t) = t + i t (1 - t) at t = 0.3: dH/dy and dH/dt against central differences
  // of step 1e-5: truncation h^2 |H'''| / 6 and rounding eps |H| / h, both ~1e-9 for entries
  // |H| ~ 10-100 (H is quartic in t); 1e-8 times 1 + the derivative's largest entry.
  const double t = 0.3;
  const auto s = [](double at) { return Complex(at, at * (1.0 - at)); };
  const Complex ds_dt(1.0, 1.0 - 2.0 * t);
  detail::evaluate_path(path, target->lambda0, y, s(t), ds_dt, H, H_y, H_t);
  const double h = 1e-5;
  Vector7c plus;
  Vector7c minus;
  Vector7c unused;
  detail::Jacobian7 J_unused;
  detail::evaluate_path(path, target->lambda0, y, s(t + h), ds_dt, plus, J_unused, unused);
  detail::evaluate_path(path, target->lambda0, y, s(t - h), ds_dt, minus, J_unused, unused);
  EXPECT_LE(((plus - minus) / (2.0 * h) - H_t).cwiseAbs().maxCoeff(),
            1e-8 * (1.0 + H_t.cwiseAbs().maxCoeff()));
  const detail::Matrix7c jacobian = H_y.matrix();
  for (int j = 0; j < 7; ++j) {
    Vector7c step = Vector7c::Zero();
    step(j) = h;
    detail::evaluate_path(path, target->lambda0, y + step, s(t), ds_dt, plus, J_unused, unused);
    detail::evaluate_path(path, target->lambda0, y - step, s(t), ds_dt, minus, J_unused, unused);
    EXPECT_LE(((plus - minus) / (2.0 * h) - jacobian.col(j)).cwiseAbs().maxCoeff(),
              1e-8 * (1.0 + jacobian.cwiseAbs().maxCoeff()))
        << "column " << j;
  }
}

/// Whether every computed root is a root of the geometry path, as a point of P^7 (1e-7: the
/// roots are accurate to ~1e-13 and O(1) apart), and, with `same`, the two are the same set
/// with the same mirror pairing. (Near-degenerate geometries, such as joints on circles with
/// a small half angle, have roots near e = 0 whose rcond lies near regular_point's 1e-9 and
/// that the monodromy loops may miss; the geometry path finds them.)
void expect_same_roots(const System& path, const System& computed, bool same,
                       const std::string& name) {
  ASSERT_TRUE(path.ready && computed.ready) << name;
  EXPECT_GE(path.count, computed.count) << name;
  if (same) {
    EXPECT_EQ(path.count, computed.count) << name;
    EXPECT_EQ(path.symmetric, computed.symmetric) << name;
  }
  for (int k = 0; k < computed.count; ++k) {
    const detail::Vector8c u =
        detail::normalized_point(computed, computed.roots[static_cast<std::size_t>(k)]);
    bool found = false;
    for (int j = 0; j < path.count; ++j) {
      found =
          found ||
          (detail::normalized_point(path, path.roots[static_cast<std::size_t>(j)]) - u).norm() <=
              1e-7;
    }
    EXPECT_TRUE(found) << name << ": computed root " << k << " has no path root";
  }
}

/// Whether two sets of modes are the same: count, status, and each mode's pose (rotation
/// entries within 1e-9, origin within 1e-9 in: both are polished to round-off, ~1e-14 times a
/// condition number up to 1e4) and flags.
void expect_same_modes(const Geometry& geometry, const AssemblyModes& path,
                       const AssemblyModes& computed, const std::string& name) {
  ASSERT_EQ(path.count, computed.count) << name;
  EXPECT_EQ(path.status, computed.status) << name;
  for (int k = 0; k < computed.count; ++k) {
    const AssemblyMode& mode = computed.modes[static_cast<std::size_t>(k)];
    const Eigen::Matrix3d R_BP = rotation_BP(mode.pose.euler);
    const Eigen::Vector3d p_BoPo_B = platform_origin_B(geometry, mode.pose);
    int matches = 0;
    for (int j = 0; j < path.count; ++j) {
      const AssemblyMode& other = path.modes[static_cast<std::size_t>(j)];
      if ((rotation_BP(other.pose.euler) - R_BP).cwiseAbs().maxCoeff() <= 1e-9 &&
          (platform_origin_B(geometry, other.pose) - p_BoPo_B).cwiseAbs().maxCoeff() <= 1e-9) {
        ++matches;
        EXPECT_EQ(other.certified, mode.certified) << name << ", mode " << k + 1;
        EXPECT_EQ(other.nearest, mode.nearest) << name << ", mode " << k + 1;
        EXPECT_EQ(other.above_base, mode.above_base) << name << ", mode " << k + 1;
      }
    }
    EXPECT_EQ(matches, 1) << name << ", mode " << k + 1 << " of the computed start system";
  }
}

/// Whether a pose is among the modes (the tolerances of expect_same_modes).
bool among(const Geometry& geometry, const AssemblyModes& modes, const Pose& pose) {
  for (int k = 0; k < modes.count; ++k) {
    const Pose& mode = modes.modes[static_cast<std::size_t>(k)].pose;
    if ((rotation_BP(mode.euler) - rotation_BP(pose.euler)).cwiseAbs().maxCoeff() <= 1e-9 &&
        (platform_origin_B(geometry, mode) - platform_origin_B(geometry, pose))
                .cwiseAbs()
                .maxCoeff() <= 1e-9) {
      return true;
    }
  }
  return false;
}

/// A named geometry with the size of its poses' offsets [in] and angles [rad].
struct Case {
  std::string name;
  Geometry geometry;
  double offset = 0.3;
  double angle = 0.4;
};

/// Dietmaier's and the TMBS's geometries and ten random ones: four general (joints in a cube),
/// three planar (both joint sets in z = 0), two on circles in pairs as the TMBS (random radii,
/// half angles and start angles: planar, 28 roots), one of those with its base joints raised
/// (not planar, 28 roots).
std::vector<Case> cases(std::mt19937_64& generator) {
  std::vector<Case> out;
  out.push_back({"Dietmaier", testing::dietmaier_geometry(), 0.05, 0.05});
  out.push_back({"TMBS", tmbs_geometry(), 20.0, 0.3});
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int g = 0; g < 7; ++g) {
    Geometry geometry;
    for (int i = 0; i < 6; ++i) {
      for (int k = 0; k < 3; ++k) {
        geometry.p_BoBi_B(k, i) = unit(generator);
        geometry.p_PoPi_P(k, i) = 0.7 * unit(generator);
      }
    }
    if (g >= 4) {
      geometry.p_BoBi_B.row(2).setZero();
      geometry.p_PoPi_P.row(2).setZero();
    }
    geometry.hgt = 1.0;
    geometry.dneutral = 1.0;
    out.push_back({(g < 4 ? "general " : "planar ") + std::to_string(g), geometry});
  }
  std::uniform_real_distribution<double> radius(40.0, 150.0);
  std::uniform_real_distribution<double> half_angle(2.0, 25.0);
  std::uniform_real_distribution<double> start(-180.0, 180.0);
  for (int g = 0; g < 3; ++g) {
    ConfigParameters parameters = tmbs_config_parameters();
    parameters.base_radius = radius(generator);
    parameters.platform_radius = radius(generator);
    parameters.base_half_angle_deg = half_angle(generator);
    parameters.platform_half_angle_deg = half_angle(generator);
    parameters.base_start_angle_deg = start(generator);
    parameters.platform_start_angle_deg = start(generator);
    parameters.hgt = radius(generator);
    Geometry geometry = make_geometry(parameters);
    if (g == 2) {
      geometry.p_BoBi_B.row(2).array() += 10.0 * unit(generator);
    }
    out.push_back({(g < 2 ? "circles " : "raised circles ") + std::to_string(g), geometry, 10.0});
  }
  return out;
}

TEST(GeometryPath, GivesTheRootsAndModesOfTheComputedStartSystem) {
  std::mt19937_64 generator(testing::test_seed());
  int modes_compared = 0;
  for (const Case& c : cases(generator)) {
    const auto path = start_system(c.geometry, detail::StartRoots::kGeometryPath);
    const auto computed = start_system(c.geometry, detail::StartRoots::kComputed);
    // A general geometry has 40 roots (the most there are): the same set. Those on circles
    // have 28 (the TMBS's), at a distance from e = 0 that is the circles' choice.
    expect_same_roots(*path, *computed, computed->count == 40 || c.name == "TMBS", c.name);
    std::printf("%s: %d roots\n", c.name.c_str(), computed->count);
    const AssemblySolver from_path(path);
    const AssemblySolver from_computed(computed);
    for (const Pose& pose : testing::random_poses(3, generator(), c.angle, c.offset)) {
      const Vector6d length = actuator_lengths(c.geometry, pose);
      const AssemblyModes modes = from_path.solve(length);
      expect_same_modes(c.geometry, modes, from_computed.solve(length), c.name);
      // The round trip: the pose the lengths came from is a mode.
      EXPECT_TRUE(among(c.geometry, modes, pose))
          << c.name << ", pose " << pose.to_vector().transpose();
      modes_compared += modes.count;
    }
  }
  std::printf("%d modes compared\n", modes_compared);
}

TEST(GeometryPath, IsTheStartSystemOfANewGeometry) {
  // Dietmaier's geometry: the roots of the geometry path, bit for bit, not computed ones.
  const auto built =
      start_system(testing::dietmaier_geometry(), detail::StartRoots::kStoredWhereKnown);
  const auto path = start_system(testing::dietmaier_geometry(), detail::StartRoots::kGeometryPath);
  ASSERT_EQ(built->count, 40);
  ASSERT_EQ(path->count, 40);
  for (int k = 0; k < 40; ++k) {
    EXPECT_EQ(built->roots[static_cast<std::size_t>(k)], path->roots[static_cast<std::size_t>(k)]);
  }
  // Its 40 roots along the segment alone; the TMBS's 28 (of 40 paths) along the arc too.
  detail::GeometryPathReport report;
  System again = *start_system(testing::dietmaier_geometry(), detail::StartRoots::kComputed);
  ASSERT_TRUE(detail::geometry_path_roots(again, kAssemblySeed, &report));
  EXPECT_EQ(report.paths, 40);
  EXPECT_EQ(report.arcs, 1);
  EXPECT_EQ(report.roots, 40);
  System tmbs = *start_system(tmbs_geometry(), detail::StartRoots::kComputed);
  ASSERT_TRUE(detail::geometry_path_roots(tmbs, kAssemblySeed, &report));
  EXPECT_EQ(report.arcs, 2);
  EXPECT_EQ(report.roots, 28);
  EXPECT_GE(report.singular, 2 * (40 - 28));  // the paths of the roots the TMBS lacks
  // Another seed has no stored generic roots: its roots are computed.
  System other;
  other.geometry = testing::dietmaier_geometry();
  detail::build_start_system(other, kAssemblySeed + 1, detail::StartRoots::kComputed);
  EXPECT_FALSE(detail::geometry_path_roots(other, kAssemblySeed + 1));
}

}  // namespace
}  // namespace tmbs
