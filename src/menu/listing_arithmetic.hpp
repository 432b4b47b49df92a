#pragma once
// The arithmetic of the TMBS_KINEMATICS listing (report Appendices B and D), operation for
// operation, for the numbers the menu prints: its subroutines ACTUATOR and NORM, option 2's
// sums, option 3's rates, SMATRIX, INVERSE_MATRIX (Numerical Recipes' LUDCMP and LUBKSB),
// DMATRIX, RATES, TMATRIX and option 5's Newton-Raphson update, each sum in the listing's order
// (from 0., left to right) and each product as the listing writes it, so that the menu prints
// the listing's last digits and the signs of its zeros (tests/listing compares the two).
// The core computes the same quantities faster, in its own order (Eigen's products, partial
// pivoting): within a few ulps of these, and what the batch commands use. Not installed.

#include <vector>

#include <Eigen/Core>

#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/kinematics/statics.hpp"
#include "tmbs/model/geometry.hpp"
#include "tmbs/model/notation.hpp"
#include "tmbs/model/pose.hpp"
#include "tmbs/model/status.hpp"

namespace tmbs::menu::listing {

/// TRANS_MAT: R_BP = Rz(EUz) Ry(EUy) Rx(EUx) in the listing's closed form (report Eq 4).
Eigen::Matrix3d trans_mat(const Eigen::Vector3d& euler);

/// ACTUATOR, then NORM for each actuator: the swivel points, actuator vectors, lengths, unit
/// vectors and leg commands of options 1 to 4 (report Eq 6-10).
ActuatorState actuator(const Geometry& geometry, const Pose& pose);

/// Option 2: the forces of the actuators, their torques about the platform origin (REVERSE_TRANS
/// and CROSS) and the two sums (report Eq 11, 13-15).
PlatformWrench wrench(const Geometry& geometry, const ActuatorState& state,
                      const Vector6d& force_lb);

/// Option 2: ANGACp(1,k) = TORQUp(k) / INERTp(k).
Eigen::Vector3d angular_accelerations(const PlatformWrench& wrench,
                                      const Eigen::Vector3d& inertia_P);

/// Option 3: the swivel point velocities PVLb + R (w x Pp_i) and the actuator velocities
/// (report Eq 19, 20), with `state` from actuator() at the same pose.
ActuatorRates rates(const Geometry& geometry, const ActuatorState& state,
                    const Eigen::Vector3d& w_BP_P, const Eigen::Vector3d& v_BPo_B);

/// SMATRIX's S at a pose, from the state actuator() gives there (report Eq 35-38).
Matrix6d smatrix(const Geometry& geometry, const Pose& pose, const ActuatorState& state);

/// INVERSE_MATRIX: A^-1 by LUDCMP (Crout, implicit partial pivoting) and LUBKSB, column by
/// column. `zero_pivot`: a pivot was exactly zero and LUDCMP put 1E-20 (TINY) in its place, or a
/// row of A was zero (LUDCMP's PAUSE 'Singular matrix.'): A is singular and the inverse is
/// the listing's meaningless one.
struct Inverse {
  Matrix6d inverse;
  bool zero_pivot = false;
};
Inverse inverse_matrix(const Matrix6d& A);

/// DMATRIX: D = S^-T diag(Ix, Iy, Iz, m, m, m) S^-1 by MATRIX_MULT_6X6 twice (report Eq 40-43).
Matrix6d dmatrix(const Matrix6d& S_inv, const Eigen::Vector3d& inertia_P, double mass);

/// RATES, ICHOICE 1: the degree rates S^-1 LD (report Eq 39).
Vector6d degree_rates(const Matrix6d& S_inv, const Vector6d& length_rate);

/// RATES, ICHOICE 2: the actuator rates S RATE (report Eq 23).
Vector6d actuator_rates(const Matrix6d& S, const Vector6d& platform_rates);

/// TMATRIX at the unknowns w = (EUx, EUy, EUz, X, Y, VERT): T = dF/dw and Fi = LGUESS**2 -
/// L**2, LGUESS the lengths at w by NORM (a square root, then squared; report Eq 46-76).
struct TMatrix {
  Matrix6d T;
  Vector6d Fi;
};
TMatrix tmatrix(const Geometry& geometry, const Vector6d& length, const Vector6d& w);

/// Option 5's initial guess: w = (0, 0, 0, 0, 0, AVERAGE), SUM of the lengths from 0. over 6.
Vector6d initial_guess(const Vector6d& length);

/// How option 5's iterations are governed.
struct SolveRules {
  bool tolerance_mode = false;          // IGOV = 2: until no element moves by its epsilon or more
  int iteration_limit = 0;              // ITERLM (mode 1): ITERLM + 1 updates
  Vector6d epsilon = Vector6d::Zero();  // wEPS (mode 2)
  int iteration_cap = 100;              // mode 2: tmbs stops here (the listing never does)
};

/// Option 5's Newton-Raphson as the listing iterates it (TMATRIX, INVERSE_MATRIX, NEXTw = w -
/// Tinmat Fi), with tmbs's stops where the listing would go on without end or from nonsense.
struct Solve {
  // kOk: mode 1 made its updates, or mode 2 met its epsilons;
  // kNotConverged: mode 2 reached iteration_cap without meeting them;
  // kSingularMatrix: the last update was computed from a T with a zero pivot (LUDCMP's TINY):
  //   it was made, as the listing makes it, and the iteration stopped after it;
  // kNonFinite: the next update is not a finite number: not made, the iteration stopped.
  Status status = Status::kOk;
  std::vector<Vector6d> iterates;  // w_0 (the guess), w_1, ..., w_n: w_n is the result
  int iterations = 0;              // n, the updates made (the listing's ITERATION)
  Vector6d Fi;                     // TMATRIX's Fi at the last point it saw: w_(n-1), or w_n
                                   // when the iteration stopped before an update
};
Solve solve(const Geometry& geometry, const Vector6d& length, const SolveRules& rules);

}  // namespace tmbs::menu::listing
