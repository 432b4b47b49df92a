#pragma once
// The lengths of a row as the row policy (pose_solve.cpp) tests them before any solve: their
// range, the quick path of check_lengths and the bound beyond which no warm start can be
// proven.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tmbs/certify/pose_solve.hpp"

namespace tmbs::detail {

/// The extremes of six lengths (meaningful when all are finite) and whether all are finite.
struct LengthRange {
  double low;
  double high;
  bool finite;
};

[[gnu::always_inline]] inline LengthRange length_range(const Vector6d& length) {
  // x - x is 0 for finite x and NaN otherwise, so the sum is 0 exactly when all are finite: one
  // vector reduction (a test of each value would branch on each).
  return {length.minCoeff(), length.maxCoeff(), (length - length).sum() == 0.0};
}

/// check_lengths's quick path: every length finite and positive, and no difference L_i - L_j
/// above the range max L - min L, which is within the smallest pair limit: rounding is
/// monotone, so fl(L_i - L_j) <= fl(max - min) <= pair_limit(i, j) <= the pair test's right
/// side (its allowance is nonnegative), and no pair test can fail.
[[gnu::always_inline]] inline bool lengths_plain(const PoseRowSetup& setup,
                                                 const LengthRange& range) {
  return range.finite && range.low > 0.0 && range.high - range.low <= setup.smallest_pair_limit;
}

/// Whether the lengths are too far from previous_length, the lengths of the previous row's
/// unknowns w_prev, for the Kantorovich test of a warm solve to pass (decided before any
/// solve, in a few operations): true only where continuity_proven (and so continuity_evident)
/// would reject every converged result w1 of these lengths. In the scaled unknowns u (max
/// norm, s = r_P >= |p_PoPi_P|, c = 3 + sqrt 3), |dl_i/du_k| <= |Pp_i| / s <= 1 for the angles
/// and the offsets' columns are the identity, so ||l_i(w1)| - |l_i(w_prev)|| <= c d, d =
/// |u(w1) - u(w_prev)|; both rows converged (|F_i| <= 1e-12 L_i^2), so d >= (max_i |L_i -
/// L'_i| - slop) / c. Passing needs d P < root <= 1 with P = beta K >= beta_e K = g (radii_at).
/// Lower bound of g: T_u(q) e_VERT = (2 l_iz(q))_i at q = jacobian_w, so ||T_u(q)^-1|| >=
/// 1 / (2 max_i |l_i(q)|), and beta_e, twice the computed norm, is at least that (the doubling
/// covers |Y T - I| <= 1/2, as radii_at presumes); |l_i(q)| <= M + c offset with M >= every
/// length bound of radii_at, and drift < 1/2 asks offset < 1 / (2 g), so beta_e >= 1 / (2 M +
/// c / g). K >= N + 18 c ball / s with N = A + 18 max L / s, A = 2 (12 + 6 sqrt 3), and ball >=
/// 2 / (beta_e L0), L0 <= A + 18 M / s, so g >= beta_e N + Q, Q = 36 c / (s (A + 18 M / s)).
/// Then (g - Q) (2 M + c / g) >= N gives g >= (N - c) / (2 M) + Q: a row with d_low g_low >=
/// 1.0625 cannot pass, the margin far above the round-off of either computation (~1e-14).
/// For the TMBS (s = 100 in): max |L_i - L'_i| above 21 in at L <= 160 in, 24 in at L <= 200 in.
[[gnu::always_inline]] inline bool too_far_for_warm_start(double radius_P, const LengthRange& range,
                                                          const Vector6d& length,
                                                          const Vector6d& previous_length) {
  const double s = radius_P;
  const double sqrt3 = std::numbers::sqrt3;
  const double c = 3.0 + sqrt3;
  const double a = 2.0 * (12.0 + 6.0 * sqrt3);
  const double gap = (length - previous_length).cwiseAbs().maxCoeff();
  // Each row's |l_i| within 1e-12 L_i of its L_i, the previous lengths at most high + gap.
  const double slop = 1e-9 * (2.0 * range.high + gap);
  const double upper = range.high * (1.0 + 1e-9);  // M
  const double g_low =
      (a - c + 18.0 * range.high / s) / (2.0 * upper) + 36.0 * c / (s * (a + 18.0 * upper / s));
  return (gap - slop) * g_low >= 1.0625 * c;  // false for NaN
}

}  // namespace tmbs::detail
