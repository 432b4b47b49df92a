// The path tracking of the assembly modes' homotopies: a segment of parameters, the polishing
// of a root, its point of P^7.

#include <cstdint>
#include <limits>

#include <Eigen/LU>

#include "assembly/assembly_homotopy.hpp"
#include "fast/vector_clones.hpp"

namespace tmbs::detail {

// A row of [A b]: 8 real or imaginary parts (GCC's vector extension: one register with
// AVX-512, two with AVX2, four with SSE2; local to the functions below), and a lane mask.
using Row8 = double __attribute__((vector_size(64)));
using Mask8 = std::int64_t __attribute__((vector_size(64)));

namespace {

/// The sums of each vector's 8 lanes, as the lanes of one vector (a transposition of pair
/// sums: the same additions in the same order in every clone).
[[gnu::always_inline]] inline void lane_sums(const Row8 (&v)[8], Row8& sums) {
  Row8 pairs[4];
  for (int k = 0; k < 4; ++k) {
    pairs[k] = __builtin_shufflevector(v[2 * k], v[2 * k + 1], 0, 8, 2, 10, 4, 12, 6, 14) +
               __builtin_shufflevector(v[2 * k], v[2 * k + 1], 1, 9, 3, 11, 5, 13, 7, 15);
  }
  Row8 quads[2];
  for (int k = 0; k < 2; ++k) {
    quads[k] = __builtin_shufflevector(pairs[2 * k], pairs[2 * k + 1], 0, 1, 8, 9, 4, 5, 12, 13) +
               __builtin_shufflevector(pairs[2 * k], pairs[2 * k + 1], 2, 3, 10, 11, 6, 7, 14, 15);
  }
  sums = __builtin_shufflevector(quads[0], quads[1], 0, 1, 2, 3, 8, 9, 10, 11) +
         __builtin_shufflevector(quads[0], quads[1], 4, 5, 6, 7, 12, 13, 14, 15);
}

/// The half-gradients P_i y + q_i of a chart's eight quadrics, lane c of half_re[i] the real
/// part of component c (lane 7 is 0), and lane i of quadric_re the real part of
/// y . (P_i y + 2 q_i), the quadric's value less r_i: P y lane-wise over 64 rows.
[[gnu::always_inline]] inline void quadric_parts(const ChartQuadrics& quadrics, const Vector7c& y,
                                                 Row8 (&half_re)[8], Row8 (&half_im)[8],
                                                 Row8& quadric_re, Row8& quadric_im) {
  for (int i = 0; i < 8; ++i) {
    __builtin_memcpy(&half_re[i], quadrics.q_re[static_cast<std::size_t>(i)].data(), sizeof(Row8));
    __builtin_memcpy(&half_im[i], quadrics.q_im[static_cast<std::size_t>(i)].data(), sizeof(Row8));
  }
  Row8 y_re = {};
  Row8 y_im = {};
  for (int j = 0; j < 7; ++j) {
    y_re[j] = y(j).real();
    y_im[j] = y(j).imag();
    const double yr = y(j).real();
    const double yi = y(j).imag();
    for (int i = 0; i < 8; ++i) {
      Row8 column_re;
      Row8 column_im;
      const auto offset = static_cast<std::size_t>(64 * j + 8 * i);
      __builtin_memcpy(&column_re, quadrics.P_re.data() + offset, sizeof(Row8));
      __builtin_memcpy(&column_im, quadrics.P_im.data() + offset, sizeof(Row8));
      half_re[i] += column_re * yr - column_im * yi;
      half_im[i] += column_re * yi + column_im * yr;
    }
  }
  // z^T Q_i z - r_i = y . (P_i y + 2 q_i), all eight at once.
  Row8 product_re[8];
  Row8 product_im[8];
  for (int i = 0; i < 8; ++i) {
    Row8 q_re;
    Row8 q_im;
    __builtin_memcpy(&q_re, quadrics.q_re[static_cast<std::size_t>(i)].data(), sizeof(Row8));
    __builtin_memcpy(&q_im, quadrics.q_im[static_cast<std::size_t>(i)].data(), sizeof(Row8));
    const Row8 a_re = half_re[i] + q_re;
    const Row8 a_im = half_im[i] + q_im;
    product_re[i] = y_re * a_re - y_im * a_im;
    product_im[i] = y_re * a_im + y_im * a_re;
  }
  lane_sums(product_re, quadric_re);
  lane_sums(product_im, quadric_im);
}

/// F (legs less lambda_i e . e, then Study's quadric) and its Jacobian 2 (half_i - lambda_i
/// half_7) from the half-gradients and the quadrics' values.
[[gnu::always_inline]] inline void legs_and_study(const Vector6c& lambda, const Row8 (&half_re)[8],
                                                  const Row8 (&half_im)[8],
                                                  const std::array<Complex, 8>& quadric,
                                                  Vector7c& F, Jacobian7& J) {
  const Complex ee = quadric[7];
  for (int i = 0; i < 7; ++i) {
    const double l_re = i < 6 ? lambda(i).real() : 0.0;
    const double l_im = i < 6 ? lambda(i).imag() : 0.0;
    const Row8 row_re = 2.0 * (half_re[i] - (l_re * half_re[7] - l_im * half_im[7]));
    const Row8 row_im = 2.0 * (half_im[i] - (l_re * half_im[7] + l_im * half_re[7]));
    __builtin_memcpy(J.re[i], &row_re, sizeof(Row8));
    __builtin_memcpy(J.im[i], &row_im, sizeof(Row8));
    F(i) = i < 6 ? quadric[static_cast<std::size_t>(i)] - lambda(i) * ee
                 : quadric[static_cast<std::size_t>(i)];
  }
}

}  // namespace

TMBS_VECTOR_CLONES
void evaluate(const StartSystem& system, const Vector6c& lambda, const Vector7c& y, Vector7c& F,
              Jacobian7& J, Complex& ee) {
  Row8 half_re[8];
  Row8 half_im[8];
  Row8 quadric_re;
  Row8 quadric_im;
  quadric_parts(system.quadrics, y, half_re, half_im, quadric_re, quadric_im);
  std::array<Complex, 8> quadric;
  for (int i = 0; i < 8; ++i) {
    quadric[static_cast<std::size_t>(i)] = Complex(quadric_re[i] + system.quadrics.r(i).real(),
                                                   quadric_im[i] + system.quadrics.r(i).imag());
  }
  ee = quadric[7];
  legs_and_study(lambda, half_re, half_im, quadric, F, J);
}

TMBS_VECTOR_CLONES
void evaluate_path(const GeometryPath& path, const Vector6c& lambda, const Vector7c& y, Complex s,
                   Complex ds_dt, Vector7c& H, Jacobian7& H_y, Vector7c& H_t) {
  // Each coefficient set's half-gradients and values, then the polynomial in s,
  // constant + s (linear + s quadratic), and its derivative (linear + 2 s quadratic) ds/dt.
  Row8 half_re[3][8];
  Row8 half_im[3][8];
  Row8 value_re[3];
  Row8 value_im[3];
  quadric_parts(path.constant, y, half_re[0], half_im[0], value_re[0], value_im[0]);
  quadric_parts(path.linear, y, half_re[1], half_im[1], value_re[1], value_im[1]);
  quadric_parts(path.quadratic, y, half_re[2], half_im[2], value_re[2], value_im[2]);
  const double s_re = s.real();
  const double s_im = s.imag();
  Row8 at_re[8];
  Row8 at_im[8];
  for (int i = 0; i < 8; ++i) {
    const Row8 inner_re = half_re[1][i] + (s_re * half_re[2][i] - s_im * half_im[2][i]);
    const Row8 inner_im = half_im[1][i] + (s_re * half_im[2][i] + s_im * half_re[2][i]);
    at_re[i] = half_re[0][i] + (s_re * inner_re - s_im * inner_im);
    at_im[i] = half_im[0][i] + (s_re * inner_im + s_im * inner_re);
  }
  std::array<Complex, 8> quadric;
  for (int i = 0; i < 8; ++i) {
    const auto value = [&](int k) {
      const ChartQuadrics& set = k == 0 ? path.constant : k == 1 ? path.linear : path.quadratic;
      return Complex(value_re[k][i] + set.r(i).real(), value_im[k][i] + set.r(i).imag());
    };
    quadric[static_cast<std::size_t>(i)] = value(0) + s * (value(1) + s * value(2));
    if (i < 7) {
      H_t(i) = (value(1) + 2.0 * s * value(2)) * ds_dt;
    }
  }
  legs_and_study(lambda, at_re, at_im, quadric, H, H_y);
}

namespace {

/// The rows of [A b] and the second right-hand side during the elimination.
struct Rows {
  Row8 re[7];
  Row8 im[7];
  double re2[7];
  double im2[7];
};

/// Step K of the elimination: the pivot of column K among rows K..6 moved to row K by lane
/// masks (no indexing by the pivot, so that the rows can stay in registers), then row K's
/// multiples subtracted from the rows below. False when the column is zero.
template <int K>
[[gnu::always_inline]] inline bool eliminate(Rows& rows, double (&inverse_re)[7],
                                             double (&inverse_im)[7]) {
  int pivot = K;
  double largest = rows.re[K][K] * rows.re[K][K] + rows.im[K][K] * rows.im[K][K];
#pragma GCC unroll 8
  for (int i = K + 1; i < 7; ++i) {
    const double size = rows.re[i][K] * rows.re[i][K] + rows.im[i][K] * rows.im[i][K];
    const bool larger = size > largest;
    largest = larger ? size : largest;
    pivot = larger ? i : pivot;
  }
  if (!(largest > 0.0)) {
    return false;
  }
  const Row8 old_re = rows.re[K];
  const Row8 old_im = rows.im[K];
  const double old_re2 = rows.re2[K];
  const double old_im2 = rows.im2[K];
#pragma GCC unroll 8
  for (int i = K + 1; i < 7; ++i) {
    const bool here = pivot == i;
    const Mask8 mask = Mask8{} - static_cast<std::int64_t>(here);
    rows.re[K] = mask ? rows.re[i] : rows.re[K];
    rows.im[K] = mask ? rows.im[i] : rows.im[K];
    rows.re[i] = mask ? old_re : rows.re[i];
    rows.im[i] = mask ? old_im : rows.im[i];
    rows.re2[K] = here ? rows.re2[i] : rows.re2[K];
    rows.im2[K] = here ? rows.im2[i] : rows.im2[K];
    rows.re2[i] = here ? old_re2 : rows.re2[i];
    rows.im2[i] = here ? old_im2 : rows.im2[i];
  }
  const Row8 pivot_re = rows.re[K];
  const Row8 pivot_im = rows.im[K];
  const double reciprocal = 1.0 / largest;
  inverse_re[K] = pivot_re[K] * reciprocal;
  inverse_im[K] = -pivot_im[K] * reciprocal;
#pragma GCC unroll 8
  for (int i = K + 1; i < 7; ++i) {
    const double a_re = rows.re[i][K];
    const double a_im = rows.im[i][K];
    const double factor_re = a_re * inverse_re[K] - a_im * inverse_im[K];
    const double factor_im = a_re * inverse_im[K] + a_im * inverse_re[K];
    rows.re[i] -= factor_re * pivot_re - factor_im * pivot_im;
    rows.im[i] -= factor_re * pivot_im + factor_im * pivot_re;
    rows.re2[i] -= factor_re * rows.re2[K] - factor_im * rows.im2[K];
    rows.im2[i] -= factor_re * rows.im2[K] + factor_im * rows.re2[K];
  }
  return true;
}

}  // namespace

TMBS_VECTOR_CLONES
bool solve_in_place(const Jacobian7& A, Vector7c& b, Vector7c* second) {
  Rows rows;
  for (int i = 0; i < 7; ++i) {
    __builtin_memcpy(&rows.re[i], A.re[i], sizeof(Row8));
    __builtin_memcpy(&rows.im[i], A.im[i], sizeof(Row8));
    rows.re[i][7] = b(i).real();
    rows.im[i][7] = b(i).imag();
    rows.re2[i] = second != nullptr ? (*second)(i).real() : 0.0;
    rows.im2[i] = second != nullptr ? (*second)(i).imag() : 0.0;
  }
  double inverse_re[7];  // 1 / U(k, k)
  double inverse_im[7];
  if (!(eliminate<0>(rows, inverse_re, inverse_im) && eliminate<1>(rows, inverse_re, inverse_im) &&
        eliminate<2>(rows, inverse_re, inverse_im) && eliminate<3>(rows, inverse_re, inverse_im) &&
        eliminate<4>(rows, inverse_re, inverse_im) && eliminate<5>(rows, inverse_re, inverse_im) &&
        eliminate<6>(rows, inverse_re, inverse_im))) {
    return false;
  }
  double x_re[7];
  double x_im[7];
  double x_re2[7];
  double x_im2[7];
#pragma GCC unroll 8
  for (int k = 6; k >= 0; --k) {
    double sum_re = rows.re[k][7];
    double sum_im = rows.im[k][7];
    double sum_re2 = rows.re2[k];
    double sum_im2 = rows.im2[k];
#pragma GCC unroll 8
    for (int j = k + 1; j < 7; ++j) {
      sum_re -= rows.re[k][j] * x_re[j] - rows.im[k][j] * x_im[j];
      sum_im -= rows.re[k][j] * x_im[j] + rows.im[k][j] * x_re[j];
      sum_re2 -= rows.re[k][j] * x_re2[j] - rows.im[k][j] * x_im2[j];
      sum_im2 -= rows.re[k][j] * x_im2[j] + rows.im[k][j] * x_re2[j];
    }
    x_re[k] = sum_re * inverse_re[k] - sum_im * inverse_im[k];
    x_im[k] = sum_re * inverse_im[k] + sum_im * inverse_re[k];
    x_re2[k] = sum_re2 * inverse_re[k] - sum_im2 * inverse_im[k];
    x_im2[k] = sum_re2 * inverse_im[k] + sum_im2 * inverse_re[k];
  }
  for (int i = 0; i < 7; ++i) {
    b(i) = Complex(x_re[i], x_im[i]);
    if (second != nullptr) {
      (*second)(i) = Complex(x_re2[i], x_im2[i]);
    }
  }
  return b.allFinite() && (second == nullptr || second->allFinite());
}

/// Tracks y along the straight segment of parameters from `from` to `to`.
PathOutcome track_parameters(const StartSystem& system, const Vector6c& from, const Vector6c& to,
                             Vector7c& y, const TrackSettings& settings) {
  const Vector6c direction = to - from;
  const auto homotopy = [&](const Vector7c& at, double s, Vector7c& H, Jacobian7& H_y,
                            Vector7c& H_s) {
    Complex ee;
    evaluate(system, from + s * direction, at, H, H_y, ee);
    H_s.head<6>() = -ee * direction;
    H_s(6) = 0.0;
  };
  int steps = 0;
  return track(homotopy, y, settings, steps);
}

/// A few Newton iterations on F(y; lambda) = 0 (to round-off); false when an update fails.
bool polish(const StartSystem& system, const Vector6c& lambda, Vector7c& y) {
  Vector7c F;
  Jacobian7 J;
  Complex ee;
  double previous = std::numeric_limits<double>::infinity();
  for (int iteration = 0; iteration < 6; ++iteration) {
    evaluate(system, lambda, y, F, J, ee);
    Vector7c delta = -F;
    if (!solve_in_place(J, delta)) {
      return false;
    }
    y += delta;
    const double size = delta.norm() / (1.0 + y.norm());
    // At round-off, or stalled there: an update below 1e-12 that does not halve the one before
    // (the updates at round-off wander above 1e-15, and Newton's quadratic convergence, or the
    // halving at a double root, shrinks every update before it by 2 or more).
    if (size <= 1e-15 || (size <= 1e-12 && size > 0.5 * previous)) {
      break;
    }
    previous = size;
  }
  return true;
}

/// z = z_p + N y divided by its largest coordinate: the same point of P^7 for every chart.
Vector8c normalized_point(const StartSystem& system, const Vector7c& y) {
  const Vector8c z = system.z_p + system.N * y;
  Eigen::Index largest = 0;
  z.cwiseAbs().maxCoeff(&largest);
  return z / z(largest);
}

/// The mirror of a normalized point of P^7 across the base plane, normalized.
Vector8c mirror_point(const Vector8c& u) {
  Vector8c v = u;
  for (const int k : {1, 2, 4, 7}) {
    v(k) = -v(k);
  }
  Eigen::Index largest = 0;
  v.cwiseAbs().maxCoeff(&largest);
  return v / v(largest);
}

}  // namespace tmbs::detail
