// A certificate shared by neighbouring rows of a trajectory (certification.hpp): Krawczyk's
// test on a kept box, for new lengths at the cost of Y F(c; L') only.

#include <algorithm>
#include <cmath>
#include <limits>

#include "certification_internal.hpp"
#include "interval.hpp"
#include "tmbs/certification.hpp"

namespace tmbs {
namespace {

using detail::Interval;
using detail::round_down;
using detail::round_up;

constexpr int kN = kActuatorCount;

using detail::box_half_widths;
using detail::finite_positive;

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
  certificate.certified = true;
  certificate.radius = radius;
  certificate.half_width_w = h;
  return certificate;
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
  ++boxes_built_;
  certificate.certified = true;
  certificate.radius = best;
  certificate.half_width_w = half_width_;
  return certificate;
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
