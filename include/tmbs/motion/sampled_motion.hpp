#pragma once
/// \file
/// Platform rates and accelerations from sampled poses, streamed through a window of samples.
///
/// Around each sample t_k the scheme fits a polynomial of degree p to the n samples of a window
/// (n = 2 h + 1: the h samples on each side; at the first and last h rows the first or last n
/// samples) by least squares, exactly when n = p + 1, and differentiates it at t_k. Sample
/// times need not be uniform. The angular quantities come from rotation matrices, not from
/// Euler-angle differences: with phi_j = Log(R_k^T R_j), the rotation vector of sample j
/// relative to sample k in the platform frame, R(t) = R_k Exp(phi(t)) gives w_BP_P(t_k) =
/// phi'(t_k) and wd_BP_P(t_k) = phi''(t_k) exactly (the right Jacobian of Exp is I - [phi]x / 2
/// + ..., and phi' x phi' = 0), so w and w' have the order of the polynomial scheme.
///
/// Orders (the error as the spacing h shrinks, for smooth motions): interpolation (the default,
/// n = 5, p = 4): rates O(h^4), accelerations O(h^3), and O(h^4) at interior rows of uniform
/// samples (the stencil is symmetric). Least squares of degree p over a fixed n: rates O(h^p),
/// accelerations O(h^(p-1)). With fewer samples than the window, all of them are used and p is
/// at most their number less one.

#include <array>
#include <string_view>

#include <Eigen/Core>

#include "tmbs/model/pose.hpp"
#include "tmbs/motion/inverse_dynamics.hpp"

namespace tmbs {

/// The largest half window (samples on each side of a row) and polynomial degree.
inline constexpr int kMaxHalfWindow = 50;
inline constexpr int kMaxWindow = 2 * kMaxHalfWindow + 1;
inline constexpr int kMaxSchemeDegree = 6;

/// The rotation across a window beyond which phi_j = Log(R_k^T R_j) is refused: Log is smooth
/// up to pi, and a quarter turn between the samples of one window is no sampled motion [rad].
inline constexpr double kMaxWindowRotationRad = 1.5707963267948966;

/// The local polynomial of each row.
struct DifferentiationScheme {
  int half_window = 2;  // h: samples on each side of a row (the window is 2 h + 1)
  int degree = 4;       // p: 2 h interpolates; fewer is least squares (smoothing)

  /// Interpolation through five samples (rates O(h^4), accelerations O(h^3)).
  static DifferentiationScheme interpolating() { return {2, 4}; }
  /// A cubic fitted by least squares to 2 h + 1 samples, for noisy data (rates O(h^3),
  /// accelerations O(h^2)).
  static DifferentiationScheme smoothing(int half_window) { return {half_window, 3}; }
};

/// Why a sample or a row was refused.
enum class SampleError {
  kNone,               ///< accepted
  kInvalidScheme,      ///< half window outside 1..kMaxHalfWindow, degree outside 2..min(2 h, 6)
  kNonFinite,          ///< a time or pose is not finite
  kTimeNotIncreasing,  ///< a time is not after the previous sample's
  kTooFewSamples,      ///< fewer than 3 samples: no second derivative
  kRowsPending,        ///< push while a row is ready: take the rows first
  kFinished,           ///< push after finish
  kNoRow,              ///< next while no row is ready
  kRotationTooLarge,   ///< the platform turns over kMaxWindowRotationRad within a window
};

/// A short English description of a SampleError, for messages.
std::string_view describe(SampleError error);

/// A row of derived motion.
struct DerivedSample {
  long long index = 0;  // 0-based number of the sample
  double time_s = 0.0;  // its time [s]
  PlatformMotion motion;
};

/// Streams samples in and rows of derived motion out, holding at most one window of samples:
/// push a sample, then take every row that is ready (next) before the following push; after
/// the last sample, finish, and take the rest. Rows come out in order, h samples behind.
class MotionDifferentiator {
 public:
  /// A differentiator with a scheme (see scheme_error for whether it is valid).
  explicit MotionDifferentiator(const DifferentiationScheme& scheme = {});

  /// kNone, or kInvalidScheme.
  SampleError scheme_error() const { return scheme_error_; }

  /// Adds the next sample: kNone, or why it was refused (the sample is then not kept).
  SampleError push(double time_s, const Pose& pose);

  /// Marks the end of the samples (kTooFewSamples with fewer than 3).
  SampleError finish();

  /// Whether a row is ready.
  bool has_next() const;

  /// The next row (kNoRow when none is ready, kRotationTooLarge; the row is consumed either way).
  SampleError next(DerivedSample& row);

  /// Samples pushed so far.
  long long sample_count() const { return count_; }

 private:
  struct Slot {
    double time_s;
    Pose pose;
    Eigen::Matrix3d R_BP;
  };
  const Slot& slot(long long index) const {
    return ring_[static_cast<std::size_t>(index % window_)];
  }

  DifferentiationScheme scheme_;
  SampleError scheme_error_ = SampleError::kNone;
  int window_ = 5;
  std::array<Slot, kMaxWindow> ring_{};
  long long count_ = 0;
  long long next_ = 0;
  bool finished_ = false;
};

/// Weights of the first and second derivatives at tau = 0 of the degree-p polynomial fitted by
/// least squares to (tau_j, y_j), j < n: y'(0) = sum d1_j y_j, y''(0) = sum d2_j y_j.
/// false when the fit is not unique (fewer than p + 1 distinct tau). n <= kMaxWindow,
/// p <= kMaxSchemeDegree, p < n.
bool polynomial_derivative_weights(const double* tau, int n, int degree, double* d1, double* d2);

/// The rotation vector phi with Exp([phi]x) = R (|phi| <= pi), from the unit quaternion of R.
Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R);

}  // namespace tmbs
