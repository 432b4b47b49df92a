// The generic roots of a new geometry from those of the generic complex geometry: the
// coefficient-parameter homotopy along the straight path of geometries between them, at the
// start parameters of the default seed (assembly_homotopy.hpp, geometry_path_roots).

#include <array>

#include "assembly/assembly_homotopy.hpp"

namespace tmbs::detail {
namespace {

/// The tracker's settings along the path of geometries: those of the parameter homotopy
/// (assemblies.cpp), but a rejected step halved and a path given up below steps of 1e-7: the
/// paths of a degenerate geometry's missing roots end singular (on e = 0, or at a multiple
/// root), and a tracker that shrank its step by 0.9 there spent 700 evaluations on each
/// (TMBS-like geometries) instead of 300.
TrackSettings path_settings() {
  TrackSettings settings = normal_settings();
  settings.retry_fraction = 0.5;
  settings.min_step = 1e-7;
  return settings;
}

/// The settings of a path tracked again: careful_settings, given up below steps of 1e-9.
TrackSettings careful_path_settings() {
  TrackSettings careful = careful_settings();
  careful.min_step = 1e-9;
  return careful;
}

}  // namespace

GeometryPath geometry_path(const StartSystem& generic, const GenericJoints& joints,
                           const StartSystem& system) {
  std::array<Matrix8c, 8> linear;
  std::array<Matrix8c, 8> quadratic;
  linear.fill(Matrix8c::Zero());
  quadratic.fill(Matrix8c::Zero());
  const Geometry& geometry = system.geometry;
  for (int i = 0; i < 6; ++i) {
    const Matrix48c M_0 = leg_matrix(joints.x_P.col(i), joints.X_B.col(i));
    const Vector3c x_P = (geometry.p_PoPi_P.col(i) / system.scale).cast<Complex>();
    const Vector3c X_B = (geometry.p_BoBi_B.col(i) / system.scale).cast<Complex>();
    const Matrix48c D = leg_matrix(x_P, X_B) - M_0;
    linear[static_cast<std::size_t>(i)] = M_0.transpose() * D + D.transpose() * M_0;
    quadratic[static_cast<std::size_t>(i)] = D.transpose() * D;
  }
  GeometryPath path;
  path.constant = generic.quadrics;
  path.linear = chart_quadrics(system.z_p, system.N, linear);
  path.quadratic = chart_quadrics(system.z_p, system.N, quadratic);
  return path;
}

namespace {

/// Every path's endpoint along one arc of the complex line of geometries, s(t) = t + i bulge
/// t (1 - t) (the segment for bulge 0), the paths on a shared endpoint tracked again carefully;
/// each regular endpoint not yet in `roots` is added. False when paths still share an endpoint.
bool track_arc(const StartSystem& generic, const GeometryPath& path, double bulge,
               StartSystem& system, std::array<Vector7c, kMaxAssemblyModes>& roots, int& count,
               GeometryPathReport& counts) {
  const auto homotopy = [&](const Vector7c& at, double t, Vector7c& H, Jacobian7& H_y,
                            Vector7c& H_t) {
    ++counts.evaluations;
    evaluate_path(path, system.lambda0, at, Complex(t, bulge * t * (1.0 - t)),
                  Complex(1.0, bulge * (1.0 - 2.0 * t)), H, H_y, H_t);
  };
  // Endpoint k of path k, and whether it is a finite regular root of the new geometry.
  std::array<Vector7c, kMaxAssemblyModes> endpoint;
  std::array<bool, kMaxAssemblyModes> regular = {};
  const auto run = [&](int k, const TrackSettings& settings) {
    const auto index = static_cast<std::size_t>(k);
    Vector7c y = generic.roots[index];
    int steps = 0;
    const bool reached = track(homotopy, y, settings, steps) == PathOutcome::kReached;
    regular[index] = reached && polish(system, system.lambda0, y) && regular_point(system, y);
    counts.singular += regular[index] ? 0 : 1;
    endpoint[index] = y;
  };
  // Whether path k's regular endpoint is another's too: a nonsingular root ends one path only,
  // so one of them jumped.
  const auto duplicated = [&](int k) {
    const auto index = static_cast<std::size_t>(k);
    for (int j = 0; j < generic.count; ++j) {
      const auto other = static_cast<std::size_t>(j);
      if (j != k && regular[index] && regular[other] &&
          (endpoint[index] - endpoint[other]).norm() <= 1e-7 * (1.0 + endpoint[index].norm())) {
        return true;
      }
    }
    return false;
  };
  const TrackSettings settings = path_settings();
  for (int k = 0; k < generic.count; ++k) {
    run(k, settings);
  }
  std::array<bool, kMaxAssemblyModes> again = {};
  for (int k = 0; k < generic.count; ++k) {
    again[static_cast<std::size_t>(k)] = duplicated(k);
  }
  const TrackSettings careful = careful_path_settings();
  for (int k = 0; k < generic.count; ++k) {
    if (again[static_cast<std::size_t>(k)]) {
      ++counts.retried;
      run(k, careful);
    }
  }
  for (int k = 0; k < generic.count; ++k) {
    const auto index = static_cast<std::size_t>(k);
    if (duplicated(k)) {
      return false;
    }
    if (regular[index] && !contains(roots, count, endpoint[index])) {
      if (count == kMaxAssemblyModes) {
        return false;  // more than 40 roots: not a system of this form
      }
      roots[static_cast<std::size_t>(count++)] = endpoint[index];
    }
  }
  return true;
}

}  // namespace

bool geometry_path_roots(StartSystem& system, std::uint64_t seed, GeometryPathReport* report) {
  StartSystem generic;
  build_generic_system(generic, seed, StartRoots::kStoredWhereKnown);
  if (!generic.ready || generic.z_p != system.z_p || generic.N != system.N ||
      generic.lambda0 != system.lambda0) {
    return false;
  }
  const GeometryPath path = geometry_path(generic, generic_joints(seed), system);
  GeometryPathReport local;
  GeometryPathReport& counts = report != nullptr ? *report : local;
  counts = GeometryPathReport{};
  counts.paths = generic.count;
  int count = 0;
  std::array<Vector7c, kMaxAssemblyModes> roots;
  // Along the segment; when fewer than all paths end at regular roots (a degenerate geometry,
  // or a path lost), along an arc too, and the union of both: every root ends a path of each.
  counts.arcs = 1;
  if (!track_arc(generic, path, 0.0, system, roots, count, counts)) {
    return false;
  }
  if (count < generic.count) {
    counts.arcs = 2;
    if (!track_arc(generic, path, 1.0, system, roots, count, counts)) {
      return false;
    }
  }
  counts.roots = count;
  system.roots = roots;
  system.count = count;
  return count > 0;
}

}  // namespace tmbs::detail
