// A certificate shared by neighbouring rows of a trajectory (certification.hpp): Krawczyk's
// test on a kept box, for new lengths at the cost of Y F(c; L') only.

#include <algorithm>
#include <cmath>
#include <limits>

#include "certify/certification_internal.hpp"
#include "certify/interval.hpp"
#include "certify/interval_lanes.hpp"
#include "fast/sin_cos_kernel.hpp"
#include "fast/vector_clones.hpp"
#include "tmbs/certify/certification.hpp"

namespace tmbs {
namespace {

using detail::Interval;
using detail::round_down;
using detail::round_up;

constexpr int kN = kActuatorCount;

using detail::box_half_widths;
using detail::finite_positive;

/// |l_i(w)|^2 (report Eq 46) in floating point with a bound of its error: squares[i] = m_i
/// +- r_i, for the mean value bound of a warm row (an interval evaluation would cost several
/// times more). The batch kernel's sines and cosines are within 2^-50 |x| + 2^-80 <= eps_t =
/// 2^-49.9 of the exact ones (as certification.cpp's center_sin_cos takes them). Each entry
/// of R = Rz Ry Rx (Eq 4) is a sum of at most two products of at most three of them, each at
/// most 1 in magnitude: from the inputs at most 6.02 eps_t, from the rounding at most 2
/// gamma_3, below eps_R = 2^-46 (Higham, Accuracy and Stability of Numerical Algorithms, Eq
/// 3.13; with or without fused multiply-adds). Then q = R p within eps_R |p|_1 + gamma_3
/// sum_j |R_aj| |p_j|; l = q + t - b within that plus gamma_2 (|q| + |t| + |b|); |l|^2
/// within sum_a (2 |l_a| + dl_a) dl_a + gamma_3 |l|^2. Each bound, a sum of non-negative
/// terms a few operations deep, is doubled for its own rounding. False beyond the kernel's
/// range (|angle| > kSinCosReducedLimit) or when a value is not finite.
TMBS_VECTOR_CLONES
bool point_squares(const Geometry& geometry, const Vector6d& w, Interval (&squares)[kN]) {
  double s[3];
  double c[3];
  for (int k = 0; k < 3; ++k) {
    if (!(std::abs(w(k)) <= detail::kSinCosReducedLimit)) {
      return false;
    }
    detail::sin_cos_reduced(w(k), s[k], c[k]);
  }
  constexpr double kU = 0x1p-53;
  constexpr double kGamma2 = 3.0 * kU;  // > 2u / (1 - 2u)
  constexpr double kGamma3 = 4.0 * kU;
  constexpr double kRotationError = 0x1p-46;
  const double sx = s[0], sy = s[1], sz = s[2];
  const double cx = c[0], cy = c[1], cz = c[2];
  const double R[3][3] = {{cz * cy, sy * cz * sx - sz * cx, sz * sx + sy * cz * cx},
                          {cy * sz, cz * cx + sz * sy * sx, sz * sy * cx - cz * sx},
                          {-sy, cy * sx, cy * cx}};
  // The six legs in the lanes of one vector (interval_lanes.hpp's joint_row), each lane the
  // operations of a leg in the order written, so the bits of the legs one by one.
  using detail::broadcast;
  using detail::joint_row;
  using detail::lanes_abs;
  using Lanes = detail::IntervalLaneValues;
  const Lanes p[3] = {joint_row(geometry.p_PoPi_P, 0), joint_row(geometry.p_PoPi_P, 1),
                      joint_row(geometry.p_PoPi_P, 2)};
  const Lanes p_sum = lanes_abs(p[0]) + lanes_abs(p[1]) + lanes_abs(p[2]);
  Lanes square = broadcast(0.0);
  Lanes square_error = broadcast(0.0);
  Lanes square_size = broadcast(0.0);
  for (int a = 0; a < 3; ++a) {
    const Lanes r0p = broadcast(R[a][0]) * p[0];
    const Lanes r1p = broadcast(R[a][1]) * p[1];
    const Lanes r2p = broadcast(R[a][2]) * p[2];
    const Lanes q = r0p + r1p + r2p;
    const Lanes q_error =
        kRotationError * p_sum + kGamma3 * (lanes_abs(r0p) + lanes_abs(r1p) + lanes_abs(r2p));
    const double t = w(3 + a);
    const Lanes b = joint_row(geometry.p_BoBi_B, a);
    const Lanes l = q + t - b;  // Eq 46
    const Lanes l_error = 2.0 * (q_error + kGamma2 * (lanes_abs(q) + std::abs(t) + lanes_abs(b)));
    square += l * l;
    square_size += l * l;
    square_error += (2.0 * lanes_abs(l) + l_error) * l_error;
  }
  const Lanes r = 2.0 * (square_error + kGamma3 * square_size);
  const Lanes lo = detail::lanes_round_down(square - r);
  const Lanes hi = detail::lanes_round_up(square + r);
  bool finite = true;
  for (int i = 0; i < kN; ++i) {
    squares[i] = {lo[i], hi[i]};
    finite = finite && std::isfinite(squares[i].lo) && std::isfinite(squares[i].hi);
  }
  return finite;
}

/// What the kept box gives a row's error bound.
struct BoxTerms {
  const Matrix6d& Y;
  const Matrix6d& abs_Y;
  double underflow;
  const Vector6d& spread;      // row bounds of (I - Y T(X)) (X - c)
  const Vector6d& half_width;  // h, X = c +- h
  double scale;                // r_P
  double hgt;
};

/// A bound on the error of w much tighter than K(X)'s, for w in the kept box X, whose one
/// solution w* of `length` it also holds; squares[i] encloses |l_i(w)|^2. By the mean value
/// theorem F(w*) - F(w) = J (w* - w), each row of J the row of T = dF/dw at a point of the
/// segment from w to w*, inside X, so J lies in T(X)'s enclosure; with F(w*) = 0,
/// w* - w = -Y F(w) + (I - Y J) (w* - w). In the scaled max norm |v| = max_j s_j |v_j| (s_j =
/// r_P for the angles, 1 for the offsets) |w* - w| <= |Y F(w)| + q |w* - w|, q = max_i s_i
/// sum_j |(I - Y J)_ij| / s_j <= max_i s_i spread_i / min_j s_j h_j (spread_i >= sum_j
/// |(I - Y J)_ij| h_j); so |w* - w| <= |Y F(w)| / (1 - q) when q < 1. Every step rounded up;
/// Z's rounding from VERT added as in enclosure_error. Infinity when q >= 1 or an enclosure
/// is not finite.
double mean_value_error(const BoxTerms& box, const Vector6d& length, const Vector6d& w,
                        const Interval (&squares)[kN]) {
  Vector6d f_mid;
  Vector6d f_rad;
  for (int i = 0; i < kN; ++i) {
    const Interval F = squares[i] - detail::square(Interval::point(length(i)));
    f_mid(i) = 0.5 * (F.lo + F.hi);
    f_rad(i) = std::max(round_up(F.hi - f_mid(i)), round_up(f_mid(i) - F.lo));
  }
  Interval newton[kN];
  detail::newton_enclosure(box.Y, box.abs_Y, box.underflow, f_mid, f_rad, newton);
  double step = 0.0;                 // |Y F(w)|, scaled
  double row = 0.0;                  // max_i s_i spread_i
  double width = box.half_width(3);  // min_j s_j h_j
  for (int j = 0; j < kN; ++j) {
    const double s = j < 3 ? box.scale : 1.0;
    const double n = std::max(std::abs(newton[j].lo), std::abs(newton[j].hi));
    step = std::max(step, j < 3 ? round_up(n * s) : n);
    row = std::max(row, j < 3 ? round_up(box.spread(j) * s) : box.spread(j));
    width = std::min(width, j < 3 ? round_down(box.half_width(j) * s) : box.half_width(j));
  }
  const double q = round_up(row / width);
  if (!(q < 1.0) || !std::isfinite(step)) {
    return std::numeric_limits<double>::infinity();
  }
  const double error = round_up(step / round_down(1.0 - q));
  return round_up(error + (std::abs(w(5)) + std::abs(box.hgt)) * 0x1p-52);
}

}  // namespace

SharedCertificate::SharedCertificate(const Geometry& geometry, const SharedBoxSizes& sizes)
    : geometry_(&geometry), sizes_(sizes), scale_(detail::certificate_scale(geometry)) {}

bool SharedCertificate::contracts(const Vector6d& length, Vector6d& k_lo, Vector6d& k_hi) const {
  // F(c; L') = |l_i(c)|^2 - L'_i^2 within f_mid +- f_rad (as certify_solution's F(c)).
  Vector6d f_mid;
  Vector6d f_rad;
  for (int i = 0; i < kN; ++i) {
    const Interval F =
        Interval{square_lo_(i), square_hi_(i)} - detail::square(Interval::point(length(i)));
    f_mid(i) = 0.5 * (F.lo + F.hi);
    f_rad(i) = std::max(round_up(F.hi - f_mid(i)), round_up(f_mid(i) - F.lo));
  }
  Interval newton[kN];
  detail::newton_enclosure(Y_, abs_Y_, underflow_, f_mid, f_rad, newton);
  for (int i = 0; i < kN; ++i) {
    // K_i = c_i - (Y F(c; L'))_i + [-spread_i, spread_i], inside the open (c - h, c + h).
    const Interval k = Interval::point(center_(i)) - newton[i] + Interval{-spread_(i), spread_(i)};
    if (!(std::isfinite(k.lo) && std::isfinite(k.hi) && k.lo > box_lo_(i) && k.hi < box_hi_(i))) {
      return false;
    }
    k_lo(i) = k.lo;
    k_hi(i) = k.hi;
  }
  return true;
}

Certificate SharedCertificate::certify_from_box(const Vector6d& length, const Vector6d& w) const {
  Certificate certificate;
  certificate.center_w = w;
  if (!has_box_ || !finite_positive(length) || !w.allFinite()) {
    return certificate;
  }
  // r: the largest scaled radius of a box around w inside X, less 1e-9 of it for the
  // round-off of the differences (the inclusions are then checked with outward rounding).
  double radius = std::numeric_limits<double>::infinity();
  for (int j = 0; j < kN; ++j) {
    const double gap = half_width_(j) - std::abs(w(j) - center_(j));
    radius = std::min(radius, j < 3 ? gap * scale_ : gap);
  }
  radius *= 1.0 - 1e-9;
  if (!(radius > 0.0)) {
    return certificate;
  }
  Vector6d k_lo;
  Vector6d k_hi;
  if (!contracts(length, k_lo, k_hi)) {
    return certificate;
  }
  const Vector6d h = box_half_widths(radius, scale_);
  for (int j = 0; j < kN; ++j) {
    const double lo = w(j) - h(j);
    const double hi = w(j) + h(j);
    // The box B = w +- h inside X (B's bounds rounded outward, X's inward), and K(X; L')
    // inside B (B's bounds rounded inward): the one solution in X is then the one in B.
    const bool inside_x = round_down(lo) >= round_up(center_(j) - half_width_(j)) &&
                          round_up(hi) <= round_down(center_(j) + half_width_(j));
    if (!(inside_x && k_lo(j) >= round_up(lo) && k_hi(j) <= round_down(hi))) {
      return certificate;
    }
  }
  // The error: K(X; L')'s farthest point, or tighter, the mean value bound at w.
  Interval squares[kN];
  double error = detail::enclosure_error(w, k_lo, k_hi, scale_, geometry_->hgt);
  if (point_squares(*geometry_, w, squares) || detail::center_squares(*geometry_, w, squares)) {
    const BoxTerms box{Y_, abs_Y_, underflow_, spread_, half_width_, scale_, geometry_->hgt};
    error = std::min(error, mean_value_error(box, length, w, squares));
  }
  return detail::proven_certificate(w, radius, h, error);
}

Certificate SharedCertificate::build_box(const Vector6d& length, const Vector6d& w) {
  has_box_ = false;
  Certificate certificate;
  certificate.center_w = w;
  Interval squares[kN];
  if (!finite_positive(length) || !w.allFinite() || !detail::krawczyk_inverse(*geometry_, w, Y_) ||
      !detail::center_squares(*geometry_, w, squares)) {
    return certificate;
  }
  center_ = w;
  // The box w +- h of scaled radius r, and its bounds rounded toward w for the test.
  const auto set_box = [&](double radius_in) {
    half_width_ = box_half_widths(radius_in, scale_);
    for (int j = 0; j < kN; ++j) {
      box_lo_(j) = round_up(w(j) - half_width_(j));
      box_hi_(j) = round_down(w(j) + half_width_(j));
    }
  };
  abs_Y_ = Y_.cwiseAbs();
  underflow_ = 0x1p-1000 * (1.0 + abs_Y_.maxCoeff());
  for (int i = 0; i < kN; ++i) {
    square_lo_(i) = squares[i].lo;
    square_hi_(i) = squares[i].hi;
  }
  // The growing sizes, until one fails; the last that passed is kept.
  double best = 0.0;
  Vector6d best_spread = Vector6d::Zero();
  double best_error = 0.0;  // the error bound from the enclosure K(X; L) of the box kept
  Vector6d k_lo;
  Vector6d k_hi;
  double radius = sizes_.first_radius * scale_;
  for (int k = 0; k < sizes_.tries && radius > 0.0 && std::isfinite(radius); ++k) {
    set_box(radius);
    if (!detail::krawczyk_spread(*geometry_, w, half_width_, Y_, spread_)) {
      break;
    }
    if (!contracts(length, k_lo, k_hi)) {
      break;
    }
    // A box whose spread takes more than half its width leaves the rows little room to move
    // (the next row passes only while |w - c| + spread < h): larger boxes are not tried.
    const bool roomy = (spread_.array() <= 0.5 * half_width_.array()).all();
    if (best == 0.0 || roomy) {
      best = radius;
      best_spread = spread_;
      best_error = detail::enclosure_error(w, k_lo, k_hi, scale_, geometry_->hgt);
    }
    if (!roomy) {
      break;
    }
    radius *= sizes_.growth;
  }
  if (best == 0.0) {
    return certify_solution(*geometry_, length, w);
  }
  set_box(best);
  spread_ = best_spread;
  has_box_ = true;
  // The box's center is w: F(w) from the squares kept, for the mean value bound.
  const BoxTerms box{Y_, abs_Y_, underflow_, spread_, half_width_, scale_, geometry_->hgt};
  best_error = std::min(best_error, mean_value_error(box, length, w, squares));
  ++boxes_built_;
  return detail::proven_certificate(w, best, half_width_, best_error);
}

Certificate SharedCertificate::certify(const Vector6d& length, const Vector6d& w) {
  if (has_box_) {
    const Certificate from_box = certify_from_box(length, w);
    if (from_box.certified) {
      ++rows_from_box_;
      return from_box;
    }
  }
  return build_box(length, w);
}

}  // namespace tmbs
