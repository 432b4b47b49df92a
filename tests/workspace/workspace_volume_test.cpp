// The workspace's volumes, path intervals and slices against solids with a closed form and
// against Monte Carlo.

#include "workspace_support.hpp"

namespace tmbs {
namespace {

using namespace workspace_testing;

// ---------------------------------------------------------------------------------------------
// Volumes and areas against solids with a closed form. With every platform joint at the
// platform origin and the base joints at two points A and B (three each), the constant-
// orientation workspace with lengths <= R is the intersection of two balls of radius R (a
// lens), cut by the base plane through A and B: half the lens.

Geometry lens_platform(double separation, double hgt) {
  Geometry geometry;
  geometry.p_PoPi_P.setZero();
  for (int i = 0; i < kActuatorCount; ++i) {
    geometry.p_BoBi_B.col(i) << (i < 3 ? 0.5 : -0.5) * separation, 0.0, 0.0;
  }
  geometry.hgt = hgt;
  geometry.dneutral = 0.0;
  return geometry;
}

/// The volume of the intersection of two balls of radius R with centres d apart.
double lens_volume(double R, double d) {
  return kPi * (4 * R + d) * (2 * R - d) * (2 * R - d) / 12.0;
}

/// The area of the intersection of two discs of radius r with centres d apart.
double lens_area(double r, double d) {
  return 2 * r * r * std::acos(d / (2 * r)) - 0.5 * d * std::sqrt(4 * r * r - d * d);
}

TEST(WorkspaceVolume, ConvergesToHalfALensAndItsStatedErrorHolds) {
  constexpr double kRadius = 100.0;
  constexpr double kSeparation = 60.0;
  const Geometry geometry = lens_platform(kSeparation, 50.0);
  const StrokeLimits stroke{0.0, kRadius};
  const double exact = 0.5 * lens_volume(kRadius, kSeparation);
  // The rule's error is irregular across the kinks (the lens's rim, its cut by the base
  // plane), so the check is on the stated error: it holds at each resolution and shrinks.
  double previous_stated = std::numeric_limits<double>::infinity();
  double error = 0.0;
  for (const int cells : {8, 16, 32, 48}) {
    const WorkspaceVolume v =
        workspace_volume(geometry, stroke, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), cells);
    ASSERT_EQ(v.status, Status::kOk);
    error = std::abs(v.volume - exact);
    std::cout << "cells " << cells << ": volume " << v.volume << " exact " << exact << " error "
              << error << " stated " << v.volume_error << "\n";
    EXPECT_LE(error, v.volume_error) << "cells " << cells;
    EXPECT_LT(v.volume_error, previous_stated) << "cells " << cells;
    previous_stated = v.volume_error;
  }
  // At 48 cells the stated error is under 0.05 %, the true one within it.
  EXPECT_LT(previous_stated, 5e-4 * exact);
}

TEST(WorkspaceVolume, IsAHemisphereForOneBall) {
  const Geometry geometry = lens_platform(0.0, 30.0);
  const WorkspaceVolume v = workspace_volume(geometry, StrokeLimits{0.0, 80.0},
                                             Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 48);
  ASSERT_EQ(v.status, Status::kOk);
  const double exact = 2.0 / 3.0 * kPi * 80.0 * 80.0 * 80.0;
  EXPECT_LE(std::abs(v.volume - exact), v.volume_error);
  EXPECT_LT(std::abs(v.volume - exact), 5e-3 * exact);  // as above
}

/// Every joint pair at one point 50 in above the base origin: lengths are distances from the
/// platform origin to that point, so the workspace is a spherical shell cut by the base plane.
Geometry shell_platform() {
  Geometry geometry = lens_platform(0.0, 50.0);
  geometry.p_BoBi_B.row(2).setConstant(50.0);
  return geometry;
}

TEST(PathIntervals, FindTheHoleOfASphericalShell) {
  // From 40 in beside the centre along +x: inside for t in [0, 20], in the hole of radius 20
  // for t in (20, 60), inside again up to the outer radius 80 at t = 120.
  const PathIntervals path = inside_intervals_along(shell_platform(), StrokeLimits{20.0, 80.0},
                                                    (Vector6d() << 0, 0, 0, -40, 0, 0).finished(),
                                                    Vector6d::Unit(3), 500.0);
  ASSERT_EQ(path.status, Status::kOk);
  ASSERT_EQ(path.count, 2);
  EXPECT_EQ(path.enter[0], 0.0);
  // Each end within the bisection tolerance of its crossing (the lengths change at 1 in/in).
  EXPECT_NEAR(path.leave[0], 20.0, kWorkspaceTolerance);
  EXPECT_NEAR(path.enter[1], 60.0, kWorkspaceTolerance);
  EXPECT_NEAR(path.leave[1], 120.0, kWorkspaceTolerance);
  EXPECT_EQ(path.leave_limit[0].bound, WorkspaceBound::kMinLength);
  EXPECT_EQ(path.leave_limit[1].bound, WorkspaceBound::kMaxLength);
}

TEST(WorkspaceVolume, CountsWhatTheCentreCannotSeeInACutShell) {
  // The shell 20..80 in about a point 50 in above the base plane, less the cap below the plane
  // (height 30 of the outer sphere), seen from beside the hole: rays through the hole leave and
  // enter again.
  const double exact = 4.0 / 3.0 * kPi * (80.0 * 80.0 * 80.0 - 20.0 * 20.0 * 20.0) -
                       kPi * 30.0 * 30.0 * (3 * 80.0 - 30.0) / 3.0;
  const WorkspaceVolume v =
      workspace_volume(shell_platform(), StrokeLimits{20.0, 80.0}, Eigen::Vector3d::Zero(),
                       Eigen::Vector3d(-40.0, 0.0, 0.0), 32);
  ASSERT_EQ(v.status, Status::kOk);
  std::cout << "shell: volume " << v.volume << " exact " << exact << " stated error "
            << v.volume_error << ", " << v.hidden_rays << " of " << v.rays
            << " rays leave and enter again\n";
  EXPECT_GT(v.hidden_rays, 0);
  EXPECT_LE(std::abs(v.volume - exact), v.volume_error);
  EXPECT_LT(v.volume_error, 1e-2 * exact);
}

TEST(WorkspaceVolume, AgreesWithMonteCarloForTheTmbs) {
  // Uniform points in a box around the TMBS's constant-orientation workspace (stroke 130..190
  // in, neutral orientation): the fraction inside times the box volume, within four standard
  // errors plus the traced volume's stated error (a false alarm about once in 16000 runs).
  // Monte Carlo counts every inside point, the rays only what the centre sees: their
  // agreement also shows that the part hidden from the centre is within that interval.
  const Geometry geometry = tmbs_geometry();
  const StrokeLimits stroke{130.0, 190.0};
  const WorkspaceVolume v =
      workspace_volume(geometry, stroke, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 32);
  ASSERT_EQ(v.status, Status::kOk);
  const Eigen::Vector3d low(-80.0, -80.0, -45.0);
  const Eigen::Vector3d high(80.0, 80.0, 45.0);
  const std::uint64_t seed = testing::test_seed();
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr int kSamples = 1600000;
  int inside = 0;
  Eigen::Vector3d inside_low = high;
  Eigen::Vector3d inside_high = low;
  for (int n = 0; n < kSamples; ++n) {
    Vector6d q = Vector6d::Zero();
    for (int k = 0; k < 3; ++k) {
      q(3 + k) = low(k) + unit(generator) * (high(k) - low(k));
    }
    if (reference_inside(geometry, stroke, q)) {
      ++inside;
      inside_low = inside_low.cwiseMin(q.tail<3>());
      inside_high = inside_high.cwiseMax(q.tail<3>());
    }
  }
  // The box holds the whole workspace: no inside point comes near its faces.
  EXPECT_TRUE(((inside_low - low).array() > 2.0).all()) << inside_low.transpose();
  EXPECT_TRUE(((high - inside_high).array() > 2.0).all()) << inside_high.transpose();
  const double box = (high - low).prod();
  const double fraction = static_cast<double>(inside) / kSamples;
  const double monte_carlo = box * fraction;
  const double standard_error = box * std::sqrt(fraction * (1 - fraction) / kSamples);
  std::cout << "traced " << v.volume << " +/- " << v.volume_error << " in^3, Monte Carlo "
            << monte_carlo << " +/- " << standard_error << " (1 sigma)\n";
  EXPECT_NEAR(v.volume, monte_carlo, 4 * standard_error + v.volume_error);
  // cond S at the sampled points (the centre, the neutral pose, among them): finite inside, and
  // the smallest no larger than the neutral pose's.
  const double neutral_condition =
      condition_number(rate_matrix(geometry, actuator_state(geometry, Pose::neutral())));
  EXPECT_LE(v.min_condition, neutral_condition);
  EXPECT_GE(v.min_condition, 1.0);
  EXPECT_TRUE(std::isfinite(v.max_condition));
  EXPECT_GE(v.max_condition, v.min_condition);
}

TEST(Slices, AreaOfALensSliceConvergesAndItsStatedErrorHolds) {
  constexpr double kRadius = 100.0;
  constexpr double kSeparation = 60.0;
  const Geometry geometry = lens_platform(kSeparation, 50.0);
  const StrokeLimits stroke{0.0, kRadius};
  // At Z = 10 the plane is 60 in above A and B: discs of radius sqrt(100^2 - 60^2) = 80.
  const double exact = lens_area(80.0, kSeparation);
  double previous_error = std::numeric_limits<double>::infinity();
  for (const int rays : {16, 64, 256, 1024}) {
    const Slice slice = trace_slice(geometry, stroke, Eigen::Vector3d::Zero(),
                                    Eigen::Vector3d(0.0, 0.0, 10.0), SlicePlane::kXY, rays);
    ASSERT_EQ(slice.status, Status::kOk);
    const double error = std::abs(slice.area - exact);
    EXPECT_LE(error, slice.area_error) << "rays " << rays;
    EXPECT_LT(error, previous_error) << "rays " << rays;
    previous_error = error;
    // Every traced point is on one of the two circles, to the bisection tolerance.
    for (const Eigen::Vector2d& point : slice.boundary) {
      const double to_a = std::hypot(point.x() - 30.0, point.y());
      const double to_b = std::hypot(point.x() + 30.0, point.y());
      EXPECT_NEAR(std::max(to_a, to_b), 80.0, 2 * kWorkspaceTolerance);
    }
  }
  EXPECT_LT(previous_error, 1e-3 * exact);  // second order at 1024 rays
}

TEST(Slices, TheBoundaryOfTheTmbsHasOneActuatorAtItsLimit) {
  const Geometry geometry = tmbs_geometry();
  const StrokeLimits stroke{130.0, 190.0};
  for (const SlicePlane plane : {SlicePlane::kXY, SlicePlane::kXZ, SlicePlane::kYZ}) {
    const Slice slice = trace_slice(geometry, stroke, Eigen::Vector3d(0.0, 0.0, 0.1),
                                    Eigen::Vector3d(0.0, 0.0, 5.0), plane, 64);
    ASSERT_EQ(slice.status, Status::kOk);
    ASSERT_EQ(slice.boundary.size(), 64u);
    for (std::size_t j = 0; j < slice.boundary.size(); ++j) {
      Vector6d q;
      q << 0.0, 0.0, 0.1, 0.0, 0.0, 5.0;
      const int u = plane == SlicePlane::kYZ ? 4 : 3;
      const int v = plane == SlicePlane::kXY ? 4 : 5;
      q(u) = slice.boundary[j].x();
      q(v) = slice.boundary[j].y();
      ASSERT_TRUE(reference_inside(geometry, stroke, q));
      const LimitHit& hit = slice.limit[j];
      ASSERT_GE(hit.actuator, 0);
      const double bound =
          hit.bound == WorkspaceBound::kMinLength ? stroke.min_length : stroke.max_length;
      // 1e-9 in along a ray moves a length by at most 1e-9 in, plus rounding of 200 in.
      EXPECT_NEAR(reference_lengths(geometry, q)(hit.actuator), bound,
                  kWorkspaceTolerance + 64 * kEps * 200.0);
    }
  }
}

TEST(Slices, TheGridMarksInsideNodesAndTheirConditionNumbers) {
  const Geometry geometry = tmbs_geometry();
  const StrokeLimits stroke{130.0, 190.0};
  const Slice slice = trace_slice(geometry, stroke, Eigen::Vector3d::Zero(),
                                  Eigen::Vector3d::Zero(), SlicePlane::kXY, 64);
  const SliceGrid grid = slice_grid(geometry, stroke, Eigen::Vector3d::Zero(), slice, 21);
  ASSERT_EQ(grid.condition.size(), 21u * 21u);
  int inside = 0;
  for (std::size_t row = 0; row < 21; ++row) {
    for (std::size_t column = 0; column < 21; ++column) {
      Vector6d q = Vector6d::Zero();
      q(3) = grid.u[column];
      q(4) = grid.v[row];
      const double condition = grid.condition[row * 21 + column];
      EXPECT_EQ(reference_inside(geometry, stroke, q), !std::isnan(condition));
      if (!std::isnan(condition)) {
        ++inside;
        EXPECT_GE(condition, grid.min_condition);
      }
    }
  }
  EXPECT_EQ(inside, grid.inside_nodes);
  EXPECT_GT(inside, 100);
  // The grid's nodes fill the bounding box of the traced boundary (2 % wider each way).
  EXPECT_LT(grid.u.front(), slice.boundary[32].x());  // the ray at 180 deg
  EXPECT_GT(grid.u.back(), slice.boundary[0].x());
}

TEST(Slices, RefuseACentreOutsideAndABadRayCount) {
  const Geometry geometry = tmbs_geometry();
  EXPECT_EQ(trace_slice(geometry, {130.0, 190.0}, Eigen::Vector3d::Zero(),
                        Eigen::Vector3d(0.0, 0.0, 80.0), SlicePlane::kXY, 16)
                .status,
            Status::kOutsideStroke);
  EXPECT_EQ(trace_slice(geometry, {130.0, 190.0}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                        SlicePlane::kXY, 7)
                .status,
            Status::kInvalidArgument);
  EXPECT_EQ(workspace_volume(geometry, {130.0, 190.0}, Eigen::Vector3d::Zero(),
                             Eigen::Vector3d::Zero(), 5)
                .status,
            Status::kInvalidArgument);
}

}  // namespace
}  // namespace tmbs
