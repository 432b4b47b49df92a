#include "tmbs/motion/sampled_motion.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace tmbs {

std::string_view describe(SampleError error) {
  switch (error) {
    case SampleError::kNone:
      return "ok";
    case SampleError::kInvalidScheme:
      return "the half window must be 1 to 50 samples and the degree 2 to min(2 half window, 6)";
    case SampleError::kNonFinite:
      return "a time or pose is not a finite number";
    case SampleError::kTimeNotIncreasing:
      return "the time is not after the previous row's";
    case SampleError::kTooFewSamples:
      return "fewer than 3 rows: rates and accelerations need 3 or more";
    case SampleError::kRowsPending:
      return "a row is ready and must be taken first";
    case SampleError::kFinished:
      return "no sample may follow the last";
    case SampleError::kNoRow:
      return "no row is ready";
    case SampleError::kRotationTooLarge:
      return "the platform turns more than 90 deg within the samples around this row";
  }
  return "unknown sample error";
}

namespace {

/// Weights of the derivatives 0..2 at tau = 0 of the polynomial interpolating (tau_j, y_j),
/// j < n, by Fornberg's recurrence (Math. Comp. 51, 1988): c[j][k] for derivative k. false
/// when two tau coincide.
bool interpolation_weights(const double* tau, int n, double* d1, double* d2) {
  std::array<std::array<double, 3>, kMaxSchemeDegree + 1> c{};
  c[0][0] = 1.0;
  double c1 = 1.0;
  double c4 = tau[0];
  for (int i = 1; i < n; ++i) {
    const auto si = static_cast<std::size_t>(i);
    const int top = std::min(i, 2);
    double c2 = 1.0;
    const double c5 = c4;
    c4 = tau[i];
    for (int j = 0; j < i; ++j) {
      const auto sj = static_cast<std::size_t>(j);
      const double c3 = tau[i] - tau[j];
      if (c3 == 0.0) {
        return false;
      }
      c2 *= c3;
      if (j == i - 1) {
        for (int k = top; k >= 1; --k) {
          const auto sk = static_cast<std::size_t>(k);
          c[si][sk] = c1 * (k * c[si - 1][sk - 1] - c5 * c[si - 1][sk]) / c2;
        }
        c[si][0] = -c1 * c5 * c[si - 1][0] / c2;
      }
      for (int k = top; k >= 1; --k) {
        const auto sk = static_cast<std::size_t>(k);
        c[sj][sk] = (c4 * c[sj][sk] - k * c[sj][sk - 1]) / c3;
      }
      c[sj][0] = c4 * c[sj][0] / c3;
    }
    c1 = c2;
  }
  for (int j = 0; j < n; ++j) {
    d1[j] = c[static_cast<std::size_t>(j)][1];
    d2[j] = c[static_cast<std::size_t>(j)][2];
  }
  return true;
}

}  // namespace

bool polynomial_derivative_weights(const double* tau, int n, int degree, double* d1, double* d2) {
  if (degree + 1 == n) {
    return interpolation_weights(tau, n, d1, d2);  // the interpolant: no least squares needed
  }
  const int m = degree + 1;
  // Thin QR of the Vandermonde matrix V (n x m, V_jc = tau_j^c) by modified Gram-Schmidt with
  // a second pass, column-major in fixed storage.
  std::array<double, kMaxWindow*(kMaxSchemeDegree + 1)> q{};
  std::array<double, (kMaxSchemeDegree + 1) * (kMaxSchemeDegree + 1)> r{};  // r[c * m + row]
  for (int j = 0; j < n; ++j) {
    double power = 1.0;
    for (int c = 0; c < m; ++c) {
      q[static_cast<std::size_t>(c * n + j)] = power;
      power *= tau[j];
    }
  }
  for (int c = 0; c < m; ++c) {
    double* column = &q[static_cast<std::size_t>(c * n)];
    for (int pass = 0; pass < 2; ++pass) {
      for (int b = 0; b < c; ++b) {
        const double* basis = &q[static_cast<std::size_t>(b * n)];
        double dot = 0.0;
        for (int j = 0; j < n; ++j) {
          dot += basis[j] * column[j];
        }
        for (int j = 0; j < n; ++j) {
          column[j] -= dot * basis[j];
        }
        r[static_cast<std::size_t>(c * m + b)] += dot;
      }
    }
    double norm = 0.0;
    for (int j = 0; j < n; ++j) {
      norm += column[j] * column[j];
    }
    norm = std::sqrt(norm);
    // Distinct tau of order 1 give norms of order 1 or more; 1e-10 means dependent columns.
    if (!(norm > 1e-10)) {
      return false;
    }
    r[static_cast<std::size_t>(c * m + c)] = norm;
    for (int j = 0; j < n; ++j) {
      column[j] /= norm;
    }
  }
  // Coefficient c of the fit is e_c^T R^-1 Q^T y = (Q z_c)^T y with R^T z_c = e_c.
  const auto weights = [&](int c, double scale, double* out) {
    std::array<double, kMaxSchemeDegree + 1> z{};
    for (int row = 0; row < m; ++row) {  // forward substitution with R^T (lower triangular)
      double sum = row == c ? 1.0 : 0.0;
      for (int b = 0; b < row; ++b) {
        sum -= r[static_cast<std::size_t>(row * m + b)] * z[static_cast<std::size_t>(b)];
      }
      z[static_cast<std::size_t>(row)] = sum / r[static_cast<std::size_t>(row * m + row)];
    }
    for (int j = 0; j < n; ++j) {
      double sum = 0.0;
      for (int b = 0; b < m; ++b) {
        sum += q[static_cast<std::size_t>(b * n + j)] * z[static_cast<std::size_t>(b)];
      }
      out[j] = scale * sum;
    }
  };
  weights(1, 1.0, d1);  // y'(0) = c_1
  weights(2, 2.0, d2);  // y''(0) = 2 c_2
  return true;
}

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  if (q.w() < 0.0) {
    q.coeffs() = -q.coeffs();
  }
  const double sin_half = q.vec().norm();
  if (sin_half == 0.0) {
    return Eigen::Vector3d::Zero();
  }
  // angle = 2 atan2(|v|, w) is accurate for small angles too, unlike 2 acos(w).
  return q.vec() * (2.0 * std::atan2(sin_half, q.w()) / sin_half);
}

MotionDifferentiator::MotionDifferentiator(const DifferentiationScheme& scheme) : scheme_(scheme) {
  const int h = scheme.half_window;
  if (h < 1 || h > kMaxHalfWindow || scheme.degree < 2 ||
      scheme.degree > std::min(2 * h, kMaxSchemeDegree)) {
    scheme_error_ = SampleError::kInvalidScheme;
    return;
  }
  window_ = 2 * h + 1;
}

SampleError MotionDifferentiator::push(double time_s, const Pose& pose) {
  if (scheme_error_ != SampleError::kNone) {
    return scheme_error_;
  }
  if (finished_) {
    return SampleError::kFinished;
  }
  if (has_next()) {
    return SampleError::kRowsPending;
  }
  if (!std::isfinite(time_s) || !pose.to_vector().allFinite()) {
    return SampleError::kNonFinite;
  }
  if (count_ > 0 && !(time_s > slot(count_ - 1).time_s)) {
    return SampleError::kTimeNotIncreasing;
  }
  ring_[static_cast<std::size_t>(count_ % window_)] = {time_s, pose, rotation_BP(pose.euler)};
  ++count_;
  return SampleError::kNone;
}

SampleError MotionDifferentiator::finish() {
  if (scheme_error_ != SampleError::kNone) {
    return scheme_error_;
  }
  finished_ = true;
  return count_ < 3 ? SampleError::kTooFewSamples : SampleError::kNone;
}

bool MotionDifferentiator::has_next() const {
  if (scheme_error_ != SampleError::kNone || next_ >= count_) {
    return false;
  }
  if (finished_) {
    return count_ >= 3;
  }
  const int h = scheme_.half_window;
  return count_ >= window_ && next_ + h < count_;
}

SampleError MotionDifferentiator::next(DerivedSample& row) {
  if (!has_next()) {
    return SampleError::kNoRow;
  }
  const long long k = next_++;
  const int n = static_cast<int>(std::min<long long>(window_, count_));
  const int degree = std::min(scheme_.degree, n - 1);
  const long long start = std::min(std::max(0LL, k - scheme_.half_window), count_ - n);
  const Slot& centre = slot(k);

  // tau in [-1, 1] (centred) or [0, 2] (one-sided): the Vandermonde columns stay of order 1.
  const double scale_s = 0.5 * (slot(start + n - 1).time_s - slot(start).time_s);
  std::array<double, kMaxWindow> tau{};
  std::array<double, kMaxWindow> d1{};
  std::array<double, kMaxWindow> d2{};
  for (int j = 0; j < n; ++j) {
    tau[static_cast<std::size_t>(j)] = (slot(start + j).time_s - centre.time_s) / scale_s;
  }
  row.index = k;
  row.time_s = centre.time_s;
  row.motion.pose = centre.pose;
  if (!polynomial_derivative_weights(tau.data(), n, degree, d1.data(), d2.data())) {
    return SampleError::kTimeNotIncreasing;  // distinct increasing times always fit
  }
  const Eigen::Matrix3d R_PB = centre.R_BP.transpose();
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  Eigen::Vector3d wd = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  bool too_large = false;
  for (int j = 0; j < n; ++j) {
    const Slot& sample = slot(start + j);
    // phi_j = Log(R_k^T R_j): sample j's attitude seen from the row's, platform frame.
    const Eigen::Vector3d phi =
        start + j == k ? Eigen::Vector3d::Zero().eval() : rotation_log(R_PB * sample.R_BP);
    too_large = too_large || !(phi.norm() <= kMaxWindowRotationRad);
    const Eigen::Vector3d dp = sample.pose.offset - centre.pose.offset;
    const double w1 = d1[static_cast<std::size_t>(j)];
    const double w2 = d2[static_cast<std::size_t>(j)];
    w += w1 * phi;
    wd += w2 * phi;
    v += w1 * dp;
    a += w2 * dp;
  }
  const double inv_scale = 1.0 / scale_s;
  row.motion.w_BP_P = w * inv_scale;
  row.motion.wd_BP_P = wd * (inv_scale * inv_scale);
  row.motion.v_BPo_B = v * inv_scale;
  row.motion.a_BPo_B = a * (inv_scale * inv_scale);
  return too_large ? SampleError::kRotationTooLarge : SampleError::kNone;
}

}  // namespace tmbs
