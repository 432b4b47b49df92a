#pragma once
// Trajectories of poses that run up to a singularity of S and through it, in each assembly
// mode of a set of lengths: the poses whose conditioning the pose rows must survive
// (cond S from about 1e2 to 1e6 and beyond), and the checks every solved row must pass.

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/LU>

#include "tmbs/assembly/assemblies.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/pose.hpp"

namespace tmbs::testing {

/// The sign of det S at a pose (report Eq 35-38): +1, -1, or 0 where S is singular.
inline int det_S_sign(const Geometry& geometry, const Pose& pose) {
  const double det =
      Eigen::PartialPivLU<Matrix6d>(rate_matrix(geometry, actuator_state(geometry, pose)))
          .determinant();
  return det > 0.0 ? 1 : (det < 0.0 ? -1 : 0);
}

/// cond S at a pose.
inline double cond_S(const Geometry& geometry, const Pose& pose) {
  return condition_number(rate_matrix(geometry, actuator_state(geometry, pose)));
}

/// One trajectory: its poses in order, all of one assembly mode up to the singularity.
struct SingularSweep {
  int mode = 0;              // the assembly mode it starts in (index in solve_assemblies)
  std::vector<Pose> poses;   // up to the singular pose, then beyond it
  std::size_t crossing = 0;  // the first pose beyond the singular one
};

/// For each real mode above the base of the lengths of `start`, a straight line from the mode
/// along a seeded random direction on which det S changes sign; the singular parameter s* is
/// found by bisection, and the poses are s* - delta_k (delta shrinking by 0.98 a row from where
/// cond S is about 1e2 (or the mode itself, where it is more) to where it passes 2e6, cond S ~ 1 /
/// delta near a simple root of det S), then s* + delta_k back out. Modes for which no such line is
/// found in 200 tries are skipped.
inline std::vector<SingularSweep> singular_sweeps(const Geometry& geometry, const Pose& start,
                                                  std::uint64_t seed) {
  std::vector<SingularSweep> sweeps;
  const AssemblyModes modes = solve_assemblies(geometry, actuator_lengths(geometry, start));
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int m = 0; m < modes.count; ++m) {
    const AssemblyMode& mode = modes.modes[static_cast<std::size_t>(m)];
    if (!mode.above_base) {
      continue;
    }
    const Vector6d p0 = mode.pose.to_vector();
    for (int attempt = 0; attempt < 200; ++attempt) {
      Vector6d direction;
      direction << 1.6 * unit(generator), 1.6 * unit(generator), 1.6 * unit(generator),
          10.0 * unit(generator), 10.0 * unit(generator), 10.0 * unit(generator);
      const auto at = [&](double s) { return Pose::from_vector(p0 + s * direction); };
      const int sign0 = det_S_sign(geometry, at(0.0));
      double low = 0.0;
      double high = -1.0;
      for (int k = 1; k <= 100 && high < 0.0; ++k) {
        const double s = 0.01 * k;
        if (!(geometry.hgt + at(s).offset.z() > 10.0)) {
          break;  // keep well above the base
        }
        if (det_S_sign(geometry, at(s)) != sign0) {
          high = s;
        } else {
          low = s;
        }
      }
      if (high < 0.0) {
        continue;
      }
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (low + high);
        (det_S_sign(geometry, at(mid)) == sign0 ? low : high) = mid;
      }
      const double singular = 0.5 * (low + high);
      // From where cond S is about 1e2 (or the mode itself) inwards, then outwards.
      double delta = singular;
      while (delta > 1e-12 && cond_S(geometry, at(singular - delta)) < 1e2) {
        delta *= 0.9;
      }
      if (!(delta > 1e-12)) {
        continue;
      }
      SingularSweep sweep;
      sweep.mode = m;
      std::vector<double> deltas;
      for (double d = delta; cond_S(geometry, at(singular - d)) < 2e6; d *= 0.98) {
        deltas.push_back(d);
      }
      for (const double d : deltas) {
        sweep.poses.push_back(at(singular - d));
      }
      sweep.crossing = sweep.poses.size();
      for (auto d = deltas.rbegin(); d != deltas.rend(); ++d) {
        sweep.poses.push_back(at(singular + *d));
      }
      sweeps.push_back(std::move(sweep));
      break;
    }
  }
  return sweeps;
}

/// The distance between two poses [in]: the largest change of the offsets and of r_P times
/// an element of R_BP (the rotation, whichever spelling of its angles).
inline double pose_distance(double radius_P, const Pose& a, const Pose& b) {
  const Vector6d va = a.to_vector();
  const Vector6d vb = b.to_vector();
  const double rotation =
      (rotation_BP(Eigen::Vector3d(va.head<3>())) - rotation_BP(Eigen::Vector3d(vb.head<3>())))
          .cwiseAbs()
          .maxCoeff();
  return std::max(radius_P * rotation, (va.tail<3>() - vb.tail<3>()).cwiseAbs().maxCoeff());
}

}  // namespace tmbs::testing
