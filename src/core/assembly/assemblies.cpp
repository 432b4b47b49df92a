#include "tmbs/assembly/assemblies.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "tmbs/certify/pose_solve.hpp"
#include "tmbs/fast/fast_forward_kinematics.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/canonical_angles.hpp"

#include "assembly/assembly_homotopy.hpp"

namespace tmbs {

using detail::build_start_system;
using detail::careful_settings;
using detail::normal_settings;
using detail::normalized_point;
using detail::PathOutcome;
using detail::polish;
using detail::polish_real;
using detail::pose_of_point;
using detail::track_parameters;
using detail::TrackSettings;
using detail::Vector6c;
using detail::Vector7c;
using detail::Vector8c;
using detail::Vector8d;

namespace detail {

/// The tracker's settings of the first attempts along the straight segment.
TrackSettings normal_settings() {
  TrackSettings normal;
  // The step follows RK4's local error (3e-3 relative as the first correction, a tenth of the
  // largest accepted), the corrector may take six contracting iterations and stops when
  // Newton's quadratic convergence puts the next update below the tolerance: over the
  // benchmarks' poses and Dietmaier's case this makes 30% fewer evaluations than doubling the
  // step after each success (most rejections were predictors landing beyond 3e-2) and four
  // iterations confirmed by a fifth, and the retries lose no path.
  normal.step_target = 3e-3;
  normal.max_corrections = 6;
  normal.estimate_convergence = true;
  // A rejected step is retried at 0.9 of the length its first correction asks for (0.9 of
  // its own when the corrector did not contract): Dietmaier's case makes 51.7 evaluations a
  // path instead of 62.7 (2.9 rejected steps instead of 5.0), the TMBS 31.8 instead of 32.1
  // (over the 10,000 random poses, retries included), and the retries lose no path there or
  // over 5,000 random sets of lengths of each. (Halving the step retried a step clipped at
  // t = 1 unchanged.) The alternating 100/300 lengths of the tests lose two paths to the
  // retries at some fractions (0.6, 0.75, 0.8, 0.88, 0.92, not 0.65, 0.7, 0.85, 0.9, 0.95,
  // nor halving): the careful retry, run alone, lands on the same conjugate-less endpoints.
  normal.retry_fraction = 0.9;
  // The corrector meets 1e-6 (relative) on the steps before t = 1 and the full 1e-9 on the
  // last: distinct paths are O(1e-3) apart, so 1e-6 keeps each step on its path, and the next
  // step's first correction (the step's gauge, 3e-3) hardly sees it. Fewer corrector
  // iterations; the same modes over the 10,000 random TMBS poses, Dietmaier's 40, and no
  // path lost over 5,000 random sets of lengths of each geometry.
  normal.path_tolerance = 1e-6;
  return normal;
}

/// The tracker's settings of the retries: steps ten times smaller and a closer predictor.
TrackSettings careful_settings() {
  TrackSettings careful;
  careful.initial_step = 0.002;
  careful.max_step = 0.01;
  careful.max_first_correction = 1e-6;
  careful.successes_to_grow = 3;
  careful.max_steps = 40000;
  return careful;
}

}  // namespace detail

namespace {

/// Endpoints of every path for one set of lengths.
struct Endpoints {
  std::array<Vector8c, kMaxAssemblyModes> point;  // normalized in P^7
  std::array<bool, kMaxAssemblyModes> bad = {};
  std::array<bool, kMaxAssemblyModes> mirrored = {};  // the mirror of another's endpoint
};

/// Marks failed, duplicated and conjugate-less endpoints as bad; returns how many are bad.
int check_endpoints(int count, Endpoints& endpoints) {
  // Real when every normalized coordinate has |Im| <= 1e-7 (generic roots are accurate to
  // ~1e-13; a near-double root to ~sqrt(eps) = 1e-8).
  constexpr double kReal = 1e-7;
  constexpr double kSame = 1e-8;  // distinct roots of a real target lie far above this
  int bad = 0;
  for (int k = 0; k < count; ++k) {
    auto& bad_k = endpoints.bad[static_cast<std::size_t>(k)];
    const Vector8c& u = endpoints.point[static_cast<std::size_t>(k)];
    if (bad_k || !u.allFinite()) {
      bad_k = true;
      ++bad;
      continue;
    }
    bool duplicate = false;
    bool conjugate = u.imag().cwiseAbs().maxCoeff() <= kReal;
    for (int j = 0; j < count; ++j) {
      if (j == k) {
        continue;
      }
      const Vector8c& v = endpoints.point[static_cast<std::size_t>(j)];
      duplicate = duplicate || (u - v).norm() <= kSame;
      conjugate = conjugate || (u.conjugate() - v).norm() <= 1e-6;
    }
    if (duplicate || !conjugate) {
      bad_k = true;
      ++bad;
    }
  }
  return bad;
}

/// Whether a pose is (R_BP, p_BoPo_B [in]) to a relative tolerance: every entry of the
/// rotations within `relative`, the origins within `relative` * `length_scale` [in].
bool same_pose(const Geometry& geometry, const Pose& pose, const Eigen::Matrix3d& R_BP,
               const Eigen::Vector3d& p_BoPo_B, double relative, double length_scale) {
  return (rotation_BP(pose.euler) - R_BP).cwiseAbs().maxCoeff() <= relative &&
         (platform_origin_B(geometry, pose) - p_BoPo_B).norm() <= relative * length_scale;
}

/// Tracks every path of the start system to the lengths' parameters `lambda1`, in stages
/// (mirror pairs, then path by path, then carefully, then through the detour), each stage
/// retrying the paths the one before left bad; counts the path failures, the lost paths and
/// the mirrored endpoints into `result`.
Endpoints track_endpoints(const AssemblySolver::StartSystem& system, const Vector6c& lambda1,
                          AssemblyModes& result) {
  const int count = system.count;
  Endpoints endpoints;
  // Tracks root k along the segment; with `mirror`, root k's partner's endpoint is the mirror
  // of its endpoint (StartSystem::mirror).
  const auto finish = [&](int k, Vector7c y, PathOutcome outcome, bool mirror) {
    const auto index = static_cast<std::size_t>(k);
    endpoints.bad[index] = outcome != PathOutcome::kReached;
    if (!endpoints.bad[index]) {
      polish(system, lambda1, y);
    }
    endpoints.point[index] = normalized_point(system, y);
    endpoints.mirrored[index] = false;
    const auto j = static_cast<std::size_t>(system.mirror[index]);
    if (mirror && j != index) {
      endpoints.bad[j] = endpoints.bad[index];
      endpoints.point[j] = detail::mirror_point(endpoints.point[index]);
      endpoints.mirrored[j] = true;
    }
    if (endpoints.bad[index]) {
      ++result.path_failures;
    }
  };
  const TrackSettings normal = normal_settings();
  const TrackSettings careful = careful_settings();
  std::fill(endpoints.bad.begin(), endpoints.bad.begin() + count, true);
  int bad = count;
  // First attempt, for a planar geometry: one path of each mirror pair along the straight
  // segment, its partner's endpoint the mirror of its own.
  if (system.symmetric) {
    for (int k = 0; k < count; ++k) {
      if (system.mirror[static_cast<std::size_t>(k)] >= k) {
        Vector7c y = system.roots[static_cast<std::size_t>(k)];
        finish(k, y, track_parameters(system, system.lambda0, lambda1, y, normal), true);
      }
    }
    bad = check_endpoints(count, endpoints);
  }
  // Then every path not yet good, one by one, along the straight segment (all of them without
  // mirror pairs). A jump between neighbouring paths that only permutes their endpoints is
  // harmless when each path is tracked, but leaves a mirrored pair on duplicates: those pairs
  // are tracked here path by path.
  if (bad > 0) {
    for (int k = 0; k < count; ++k) {
      if (endpoints.bad[static_cast<std::size_t>(k)]) {
        Vector7c y = system.roots[static_cast<std::size_t>(k)];
        finish(k, y, track_parameters(system, system.lambda0, lambda1, y, normal), false);
      }
    }
    bad = check_endpoints(count, endpoints);
  }
  // Next: the bad paths again with steps ten times smaller and a closer predictor.
  if (bad > 0) {
    for (int k = 0; k < count; ++k) {
      if (endpoints.bad[static_cast<std::size_t>(k)]) {
        Vector7c y = system.roots[static_cast<std::size_t>(k)];
        finish(k, y, track_parameters(system, system.lambda0, lambda1, y, careful), false);
      }
    }
    bad = check_endpoints(count, endpoints);
  }
  // Last: every path through the detour parameters, carefully.
  if (bad > 0) {
    for (int k = 0; k < count; ++k) {
      Vector7c y = system.roots[static_cast<std::size_t>(k)];
      PathOutcome outcome = track_parameters(system, system.lambda0, system.detour, y, careful);
      if (outcome == PathOutcome::kReached) {
        outcome = track_parameters(system, system.detour, lambda1, y, careful);
      }
      finish(k, y, outcome, false);
    }
    bad = check_endpoints(count, endpoints);
  }
  result.paths_lost = bad;
  result.mirrored = static_cast<int>(
      std::count(endpoints.mirrored.begin(), endpoints.mirrored.begin() + count, true));
  return endpoints;
}

/// The real endpoints, polished and verified, as assembly modes of `result`, nearest first.
void collect_real_modes(const AssemblySolver::StartSystem& system, const Vector6d& length,
                        const Endpoints& endpoints, AssemblyModes& result) {
  const Geometry& geometry = system.geometry;
  const int count = system.count;
  const double length_scale = length.maxCoeff();
  for (int k = 0; k < count; ++k) {
    const auto index = static_cast<std::size_t>(k);
    const Vector8c& u = endpoints.point[index];
    if (endpoints.bad[index]) {
      continue;
    }
    if (u.imag().cwiseAbs().maxCoeff() > 1e-7) {  // the kReal of check_endpoints
      ++result.complex_roots;
      continue;
    }
    Eigen::Matrix3d R_BP;
    Eigen::Vector3d p_BoPo_B;
    pose_of_point(u.real(), system.scale, R_BP, p_BoPo_B);
    const Eigen::Matrix3d R_start = R_BP;
    const Eigen::Vector3d p_start = p_BoPo_B;
    const double residual = polish_real(geometry, length, R_BP, p_BoPo_B);
    // Verified: lengths within 1e-9 of the largest (a few thousand eps: the polished residual
    // is at round-off, ~1e-14 relative, and a complex root off the real axis by more than
    // the kReal 1e-7 cannot meet it), and the polish stayed near its endpoint (it did not
    // slide to another mode): 1e-5 relative, far below the spacing of distinct modes.
    if (!(residual <= 1e-9 * length_scale) || (R_BP - R_start).cwiseAbs().maxCoeff() > 1e-5 ||
        (p_BoPo_B - p_start).norm() > 1e-5 * length_scale) {
      ++result.complex_roots;
      continue;
    }
    // Both roots of a conjugate pair within kReal of the axis give one mode.
    const bool known = std::any_of(
        result.modes.begin(), result.modes.begin() + result.count, [&](const AssemblyMode& other) {
          return same_pose(geometry, other.pose, R_BP, p_BoPo_B, 1e-7, length_scale);
        });
    if (known) {
      continue;
    }
    AssemblyMode& mode = result.modes[static_cast<std::size_t>(result.count++)];
    mode.pose.euler = euler_from_rotation(R_BP);
    mode.pose.offset = p_BoPo_B - Eigen::Vector3d(0.0, 0.0, geometry.hgt);
    const Matrix36d l_BiPi_B = ((rotation_BP(mode.pose.euler) * geometry.p_PoPi_P).colwise() +
                                platform_origin_B(geometry, mode.pose)) -
                               geometry.p_BoBi_B;
    mode.residual = (l_BiPi_B.colwise().norm().transpose() - length).cwiseAbs().maxCoeff();
    mode.cond_S =
        condition_number_by_rotations(rate_matrix(geometry, actuator_state(geometry, mode.pose)));
    mode.above_base = p_BoPo_B.z() > 0.0;
    const double angle = std::acos(std::clamp(0.5 * (R_BP.trace() - 1.0), -1.0, 1.0));
    mode.distance = mode.pose.offset.norm() + system.platform_radius * angle;
  }
  std::sort(result.modes.begin(), result.modes.begin() + result.count,
            [](const AssemblyMode& a, const AssemblyMode& b) { return a.distance < b.distance; });
}

/// Marks the mode a cold `tmbs pose` solve finds (`nearest`), or counts it as missed.
void match_newton_mode(const Geometry& geometry, const Vector6d& length, AssemblyModes& result) {
  const double length_scale = length.maxCoeff();
  // The mode `tmbs pose --cold` returns (its row policy with the fast solver and default
  // options). A converged solve that matches no mode is a missed root. 1e-6: the Newton-Raphson
  // pose is converged to 1e-12 in w, the modes to round-off.
  const PoseRow newton = solve_pose_row(geometry, length, original_initial_guess(length), nullptr,
                                        ForwardKinematicsOptions{}, &solve_forward_kinematics_fast);
  if (newton.converged) {
    const Eigen::Matrix3d R_newton = rotation_BP(newton.result.pose.euler);
    const Eigen::Vector3d p_newton = platform_origin_B(geometry, newton.result.pose);
    bool matched = false;
    for (int j = 0; j < result.count; ++j) {
      AssemblyMode& mode = result.modes[static_cast<std::size_t>(j)];
      if (same_pose(geometry, mode.pose, R_newton, p_newton, 1e-6, length_scale)) {
        mode.nearest = newton.solved;
        matched = true;
      }
    }
    if (!matched) {
      result.modes_missed = 1;
    }
  }
}

/// Each mode's certificate: Krawczyk's test in a box around it.
void certify_modes(const Geometry& geometry, const Vector6d& length, AssemblyModes& result) {
  for (int j = 0; j < result.count; ++j) {
    AssemblyMode& mode = result.modes[static_cast<std::size_t>(j)];
    const Certificate certificate = certify_pose(geometry, length, mode.pose);
    mode.certified = certificate.certified;
    mode.certified_radius = certificate.radius;
    mode.error_bound = certificate.error_bound;
  }
}

}  // namespace

AssemblySolver::AssemblySolver(const Geometry& geometry, std::uint64_t seed) {
  auto system = std::make_shared<StartSystem>();
  system->geometry = geometry;
  if (geometry.p_BoBi_B.allFinite() && geometry.p_PoPi_P.allFinite() &&
      std::isfinite(geometry.hgt) && geometry.hgt > 0.0) {
    build_start_system(*system, seed);
  }
  start_ = std::move(system);
}

AssemblySolver::AssemblySolver(std::shared_ptr<const StartSystem> start)
    : start_(std::move(start)) {}

const Geometry& AssemblySolver::geometry() const { return start_->geometry; }
int AssemblySolver::root_count() const { return start_->count; }
bool AssemblySolver::ready() const { return start_->ready; }

AssemblyModes AssemblySolver::solve(const Vector6d& length) const {
  const StartSystem& system = *start_;
  AssemblyModes result;
  if (!system.ready) {
    result.status = AssemblyStatus::kNoStartSystem;
    return result;
  }
  if (!length.allFinite() || !(length.minCoeff() > 0.0)) {
    result.status = AssemblyStatus::kInvalidLengths;
    return result;
  }
  result.paths = system.count;
  Vector6c lambda1;
  for (int i = 0; i < 6; ++i) {
    const double scaled = length(i) / system.scale;
    lambda1(i) = scaled * scaled;
  }
  const Endpoints endpoints = track_endpoints(system, lambda1, result);
  collect_real_modes(system, length, endpoints, result);
  match_newton_mode(system.geometry, length, result);
  certify_modes(system.geometry, length, result);
  if (result.paths_lost > 0 || result.modes_missed > 0) {
    result.status = AssemblyStatus::kIncomplete;
  }
  return result;
}

AssemblyModes solve_assemblies(const Geometry& geometry, const Vector6d& length) {
  thread_local std::unique_ptr<AssemblySolver> cached;
  const auto same = [&](const Geometry& other) {
    return other.p_BoBi_B == geometry.p_BoBi_B && other.p_PoPi_P == geometry.p_PoPi_P &&
           other.hgt == geometry.hgt;
  };
  if (!cached || !same(cached->geometry())) {
    cached = std::make_unique<AssemblySolver>(geometry);
  }
  return cached->solve(length);
}

PoseAmongModes pose_among_modes(const AssemblySolver& solver, const Vector6d& length,
                                const Vector6d& w) {
  const Geometry& geometry = solver.geometry();
  PoseAmongModes out;
  out.certificate = certify_solution(geometry, length, w);
  const AssemblyModes modes = solver.solve(length);
  out.status = modes.status;
  out.modes = modes.count;
  const Pose pose = pose_from_unknowns(geometry, w);
  const Eigen::Matrix3d R_BP = rotation_BP(pose.euler);
  const Eigen::Vector3d p_BoPo_B = platform_origin_B(geometry, pose);
  const Eigen::Vector3d center_euler = canonical_euler(w.head<3>());
  const auto in_box = [&](const AssemblyMode& mode) {
    const Vector6d mode_w = unknowns_from_pose(geometry, mode.pose);
    const Vector6d& half_width = out.certificate.half_width_w;
    for (int k = 0; k < 3; ++k) {
      const double turn = 2.0 * std::numbers::pi;
      if (!(std::abs(std::remainder(mode_w(k) - center_euler(k), turn)) <= half_width(k)) ||
          !(std::abs(mode_w(3 + k) - w(3 + k)) <= half_width(3 + k))) {
        return false;
      }
    }
    return true;
  };
  int at_w = 0;
  for (int k = 0; k < modes.count; ++k) {
    const AssemblyMode& mode = modes.modes[static_cast<std::size_t>(k)];
    const bool is_w = out.certificate.certified
                          ? in_box(mode)
                          : same_pose(geometry, mode.pose, R_BP, p_BoPo_B, 1e-6, length.maxCoeff());
    at_w += is_w ? 1 : 0;
  }
  out.other_modes = modes.count - at_w;
  return out;
}

}  // namespace tmbs