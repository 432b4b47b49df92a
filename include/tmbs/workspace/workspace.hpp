#pragma once
/// \file
/// The motion base's workspace and data sheet: excursions along each degree of freedom within
/// the actuator stroke, the speeds S allows (report Eq 35-38), the largest pure forces and
/// torques the wrench map allows within the actuator force limits (Eq 11-15), and
/// constant-orientation slices and volume traced exactly by bisection along rays.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"
#include "tmbs/model/pose.hpp"
#include "tmbs/model/status.hpp"

namespace tmbs {

/// Optional actuator force limits (a positive Q pushes, the actuator extending against its
/// load, as Q in Eq 11; a negative Q pulls).
struct ForceLimits {
  double min_force;  // smallest allowed actuator force (the hardest pull, <= 0) [lb]
  double max_force;  // largest allowed actuator force (the hardest push) [lb]
};

/// What stops a motion: an actuator at one of its stroke bounds, the platform origin reaching
/// the base plane, or nothing within the searched range.
enum class WorkspaceBound {
  kNone,         ///< no limit (e.g. a speed or force row whose column is zero)
  kMinLength,    ///< actuator at its shortest length
  kMaxLength,    ///< actuator at its longest length
  kBasePlane,    ///< the platform origin at the base plane (HGT + Z = 0)
  kSearchRange,  ///< nothing met within the search range (a half turn for an angle)
  kMaxSpeed,     ///< actuator at its largest rate
  kMinForce,     ///< actuator at its smallest force
  kMaxForce,     ///< actuator at its largest force
};

/// A short name of a bound, for tables ("max_length", ...).
const char* bound_name(WorkspaceBound bound);

/// The limit that stops a motion and the actuator (0..5) it belongs to (-1 for none).
struct LimitHit {
  WorkspaceBound bound = WorkspaceBound::kNone;
  int actuator = -1;
};

/// Bisection tolerance of the excursions and boundaries [rad or in].
inline constexpr double kWorkspaceTolerance = 1e-9;

/// The smallest bracketing step along a path [rad or in]: the bracketing steps by the margin
/// to the nearest limit over a Lipschitz bound of the lengths, never less than this, so a
/// violation can be stepped over only if it lasts less than this along the path.
inline constexpr double kMinBracketStep = 1e-4;

/// The first limit met along the straight path pose(t) = start + t direction, 0 < t <= t_max.
struct PathLimit {
  Status status = Status::kOk;  // kOk; kOutsideStroke when start is not inside; kNonFinite
  double t = 0.0;               // the last t found inside (within kWorkspaceTolerance of the limit)
  LimitHit hit;                 // the limit just beyond t (kSearchRange: t = t_max)
};

/// Whether every actuator length lies within the stroke and the origin is above the base.
bool inside_workspace(const Geometry& geometry, const StrokeLimits& stroke, const Pose& pose);

/// Brackets and bisects the first stroke or base-plane limit along a straight path in pose
/// space (lengths by Eq 6-9), to kWorkspaceTolerance in t.
PathLimit first_limit_along(const Geometry& geometry, const StrokeLimits& stroke,
                            const Vector6d& start, const Vector6d& direction, double t_max);

/// Most inside intervals a path search reports (a straight path crosses each of the six
/// length bounds' spheres at most twice, and the base plane once).
inline constexpr int kMaxPathIntervals = 16;

/// Every stretch of a straight path from an inside start that lies inside: [enter_k, leave_k],
/// enter_0 = 0, each end within kWorkspaceTolerance of its crossing and inside.
struct PathIntervals {
  Status status = Status::kOk;  // as PathLimit
  int count = 0;
  std::array<double, kMaxPathIntervals> enter{};
  std::array<double, kMaxPathIntervals> leave{};
  std::array<LimitHit, kMaxPathIntervals> leave_limit{};
  bool truncated = false;  // more than kMaxPathIntervals stretches (not expected)
};

/// The inside stretches of pose(t) = start + t direction, 0 <= t <= t_max, each crossing
/// bracketed and bisected as in first_limit_along (lengths by Eq 6-9).
PathIntervals inside_intervals_along(const Geometry& geometry, const StrokeLimits& stroke,
                                     const Vector6d& start, const Vector6d& direction,
                                     double t_max);

/// Excursion of one degree of freedom alone from a pose: [min, max] and what stops each side.
struct Excursion {
  double min = 0.0;  // most negative value of the degree of freedom reached [rad or in]
  double max = 0.0;  // most positive value [rad or in]
  LimitHit min_limit;
  LimitHit max_limit;
};

/// Excursions of EUx, EUy, EUz, X, Y, Z, each alone from a pose (the others held).
struct Excursions {
  Status status = Status::kOk;  // kOutsideStroke when the pose is not inside the workspace
  std::array<Excursion, 6> dof;
};

/// The excursions from a pose within the stroke (Eq 6-9, bisection to kWorkspaceTolerance).
Excursions excursions(const Geometry& geometry, const StrokeLimits& stroke, const Pose& pose);

/// The largest rate of each degree of freedom alone with every |LD_i| <= max_speed: from
/// L' = S [w_BP_P; v_BPo_B] (Eq 23, 35-38), max_speed / max_i |S_i,dof|. The angular rates are
/// w_BP_P (the Euler rates at EUx = EUy = 0).
struct Speeds {
  Status status = Status::kOk;  // kNonFinite for a non-finite pose or speed
  Vector6d speed;               // [rad/s] x3, [in/s] x3 (infinity when S's column is zero)
  std::array<LimitHit, 6> limit;
};

/// The speeds at a pose for an actuator rate limit [in/s] (report Eq 23, 35-38).
Speeds speeds(const Geometry& geometry, const Pose& pose, double max_speed);

/// The largest pure force (base frame) or torque (platform frame) in each direction that the
/// actuators can apply within their force limits: max f subject to W Q = f e_k,
/// min_force <= Q_i <= max_force, with W the wrench map (Eq 11-15). W is square, so the linear
/// program is one-dimensional, Q = f W^-1 e_k, and its optimum is in closed form for any limits.
/// Directions in the order of the degrees of freedom: torques about x, y, z of P (TX, TY, TZ),
/// then forces along X, Y, Z of B (FX, FY, FZ). A positive force Q pushes: the actuator
/// extends against its load. `max`, `min` are about zero force (without the weight);
/// `held_max`, `held_min` with the platform's weight held at rest (Q = Q_hold + f W^-1 e_k),
/// what the actuators can apply beyond holding it (NaN when they cannot hold it).
struct PureWrenches {
  Status status = Status::kOk;  // kSingularMatrix when W is singular; kInvalidArgument when
                                // min_force > max_force; kNonFinite
  Vector6d max;                 // largest f per direction [in lb] x3, [lb] x3
  Vector6d min;                 // smallest (most negative) f per direction
  std::array<LimitHit, 6> max_limit;
  std::array<LimitHit, 6> min_limit;
  Vector6d held_max;  // as max, with the weight held
  Vector6d held_min;
  std::array<LimitHit, 6> held_max_limit;
  std::array<LimitHit, 6> held_min_limit;
  Matrix6d force_per_unit;  // column k: Q for a unit wrench in direction k [lb per in lb or lb]
  double payload_lb = 0.0;  // the weight beyond the platform's own that can be held at rest
                            // (max FZ - m g, the hold forces for a heavier platform) [lb]
  LimitHit payload_limit;
};

/// The pure wrenches and the payload at a pose (report Eq 11-15; hold at rest with Eq 12).
PureWrenches pure_wrenches(const Geometry& geometry, const Pose& pose, const ForceLimits& limits,
                           double mass, double gravity);

/// A plane of constant orientation through the workspace: the coordinates of its two axes
/// (0 = X, 1 = Y, 2 = Z) and the third held at `level`.
enum class SlicePlane { kXY, kXZ, kYZ };

/// A constant-orientation slice traced by bisection along rays from its centre.
struct Slice {
  Status status = Status::kOk;  // kOutsideStroke when the centre is outside the workspace
  SlicePlane plane = SlicePlane::kXY;
  Eigen::Vector3d center;                 // the rays' origin (X, Y, Z offsets) [in]
  std::vector<double> angle;              // ray angles from the plane's first axis [rad]
  std::vector<double> radius;             // boundary distance along each ray [in]
  std::vector<LimitHit> limit;            // what stops each ray
  std::vector<Eigen::Vector2d> boundary;  // boundary points in the plane's two coordinates [in]
  double area = 0.0;  // (1/2) sum (r_leave^2 - r_enter^2) dtheta over the inside stretches [in^2]
  double area_error = 0.0;  // |area - area with every other ray| [in^2]
  int hidden_rays = 0;      // rays that leave the workspace and enter it again
};

/// The slice through `center` (offsets) at an orientation with `rays` rays (a multiple of 2)
/// (lengths by Eq 6-9). The boundary is each ray's first exit; the area counts every inside
/// stretch of each ray, so parts hidden from the centre behind an exit count too.
Slice trace_slice(const Geometry& geometry, const StrokeLimits& stroke,
                  const Eigen::Vector3d& euler, const Eigen::Vector3d& center, SlicePlane plane,
                  int rays);

/// A grid over a slice's bounding box: whether each node is inside the workspace and cond S
/// there (NaN outside).
struct SliceGrid {
  std::vector<double> u;             // first coordinate of the columns [in]
  std::vector<double> v;             // second coordinate of the rows [in]
  std::vector<double> condition;     // row-major v x u: 2-norm cond S, NaN outside
  double min_condition = 0.0;        // the smallest cond S over the inside nodes
  Eigen::Vector3d min_condition_at;  // where [in]
  int inside_nodes = 0;
};

/// The grid of `nodes` x `nodes` over a traced slice (report Eq 35-38 for S).
SliceGrid slice_grid(const Geometry& geometry, const StrokeLimits& stroke,
                     const Eigen::Vector3d& euler, const Slice& slice, int nodes);

/// The constant-orientation workspace's volume: (1/3) of the integral over the directions from
/// a centre of r_leave^3 - r_enter^3 summed over each ray's inside stretches, every crossing
/// traced by bisection.
struct WorkspaceVolume {
  Status status = Status::kOk;       // kOutsideStroke when the centre is outside
  double volume = 0.0;               // [in^3]
  double volume_error = 0.0;         // change from half the bands + spread of two frames [in^3]
  double min_condition = 0.0;        // smallest cond S at the sampled points inside
  Eigen::Vector3d min_condition_at;  // where (offsets) [in]
  double max_condition = 0.0;        // largest cond S at the sampled points inside
  int rays = 0;
  int hidden_rays = 0;  // rays that leave the workspace and enter it again
};

/// The volume from rays through the cells of a cube around the centre (`cells` x `cells`, even,
/// per face: 6 cells^2 rays, each weighted by its cell's exact solid angle), averaged over two
/// orientations of the cube; its error is the change from half as many cells plus the
/// difference between the orientations. cond S at the centre and at 1/4, 1/2, 3/4 and the end
/// of each ray of the first orientation (report Eq 6-9, 35-38).
WorkspaceVolume workspace_volume(const Geometry& geometry, const StrokeLimits& stroke,
                                 const Eigen::Vector3d& euler, const Eigen::Vector3d& center,
                                 int cells);

}  // namespace tmbs
