// The path tracking of the assembly modes' homotopies: a segment of parameters, the polishing
// of a root, its point of P^7.

#include <Eigen/LU>

#include "assembly_homotopy.hpp"
#include "vector_clones.hpp"

namespace tmbs::detail {

TMBS_VECTOR_CLONES
void evaluate(const StartSystem& system, const Vector6c& lambda, const Vector7c& y, Vector7c& F,
              Jacobian7& J, Complex& ee) {
  // Py = P y, lane-wise over the 64 rows (the same operations in every clone).
  alignas(64) double py_re[64];
  alignas(64) double py_im[64];
  for (int r = 0; r < 64; ++r) {
    py_re[r] = 0.0;
    py_im[r] = 0.0;
  }
  for (int j = 0; j < 7; ++j) {
    const double yr = y(j).real();
    const double yi = y(j).imag();
    const double* column_re = system.P_re.data() + 64 * j;
    const double* column_im = system.P_im.data() + 64 * j;
    for (int r = 0; r < 64; ++r) {
      py_re[r] += column_re[r] * yr - column_im[r] * yi;
      py_im[r] += column_re[r] * yi + column_im[r] * yr;
    }
  }
  // Half-gradients P_i y + q_i of the eight quadrics (the last, D's, is K y + q_7).
  alignas(64) double half_re[8][8];
  alignas(64) double half_im[8][8];
  for (int i = 0; i < 8; ++i) {
    for (int c = 0; c < 8; ++c) {
      half_re[i][c] =
          py_re[8 * i + c] + system.q_re[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)];
      half_im[i][c] =
          py_im[8 * i + c] + system.q_im[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)];
    }
  }
  // z^T Q_i z = y . (P_i y + 2 q_i) + r_i.
  const auto quadric = [&](int i) {
    double sum_re = system.r(i).real();
    double sum_im = system.r(i).imag();
    for (int c = 0; c < 7; ++c) {
      const auto ci = static_cast<std::size_t>(c);
      const double a_re = half_re[i][c] + system.q_re[static_cast<std::size_t>(i)][ci];
      const double a_im = half_im[i][c] + system.q_im[static_cast<std::size_t>(i)][ci];
      sum_re += y(c).real() * a_re - y(c).imag() * a_im;
      sum_im += y(c).real() * a_im + y(c).imag() * a_re;
    }
    return Complex(sum_re, sum_im);
  };
  ee = quadric(7);
  for (int i = 0; i < 7; ++i) {
    const double l_re = i < 6 ? lambda(i).real() : 0.0;
    const double l_im = i < 6 ? lambda(i).imag() : 0.0;
    for (int c = 0; c < 8; ++c) {
      J.re[i][c] = 2.0 * (half_re[i][c] - (l_re * half_re[7][c] - l_im * half_im[7][c]));
      J.im[i][c] = 2.0 * (half_im[i][c] - (l_re * half_im[7][c] + l_im * half_re[7][c]));
    }
    F(i) = i < 6 ? quadric(i) - lambda(i) * ee : quadric(i);
  }
}

// A row of [A b]: 8 real or imaginary parts (GCC's vector extension: one register with
// AVX-512, two with AVX2, four with SSE2; local to the functions below).
using Row8 = double __attribute__((vector_size(64)));

TMBS_VECTOR_CLONES
bool solve_in_place(const Jacobian7& A, Vector7c& b, Vector7c* second) {
  // Row i of [A b] in re[i], im[i]; the second right-hand side in lane 0 of re2[i], im2[i].
  Row8 re[7];
  Row8 im[7];
  Row8 re2[7] = {};
  Row8 im2[7] = {};
  for (int i = 0; i < 7; ++i) {
    __builtin_memcpy(&re[i], A.re[i], sizeof(Row8));
    __builtin_memcpy(&im[i], A.im[i], sizeof(Row8));
    re[i][7] = b(i).real();
    im[i][7] = b(i).imag();
    if (second != nullptr) {
      re2[i][0] = (*second)(i).real();
      im2[i][0] = (*second)(i).imag();
    }
  }
  double inverse_re[7];  // 1 / A(k, k) after the pivoting
  double inverse_im[7];
  for (int k = 0; k < 7; ++k) {
    int pivot = k;
    double largest = re[k][k] * re[k][k] + im[k][k] * im[k][k];
    for (int i = k + 1; i < 7; ++i) {
      const double size = re[i][k] * re[i][k] + im[i][k] * im[i][k];
      if (size > largest) {
        largest = size;
        pivot = i;
      }
    }
    if (!(largest > 0.0)) {
      return false;
    }
    if (pivot != k) {
      std::swap(re[k], re[pivot]);
      std::swap(im[k], im[pivot]);
      std::swap(re2[k], re2[pivot]);
      std::swap(im2[k], im2[pivot]);
    }
    const Row8 pivot_re = re[k];
    const Row8 pivot_im = im[k];
    const Row8 pivot_re2 = re2[k];
    const Row8 pivot_im2 = im2[k];
    const double reciprocal = 1.0 / largest;
    inverse_re[k] = pivot_re[k] * reciprocal;
    inverse_im[k] = -pivot_im[k] * reciprocal;
    for (int i = k + 1; i < 7; ++i) {
      const double factor_re = re[i][k] * inverse_re[k] - im[i][k] * inverse_im[k];
      const double factor_im = re[i][k] * inverse_im[k] + im[i][k] * inverse_re[k];
      re[i] -= factor_re * pivot_re - factor_im * pivot_im;
      im[i] -= factor_re * pivot_im + factor_im * pivot_re;
      re2[i] -= factor_re * pivot_re2 - factor_im * pivot_im2;
      im2[i] -= factor_re * pivot_im2 + factor_im * pivot_re2;
    }
  }
  for (int k = 6; k >= 0; --k) {
    double sum_re = re[k][7];
    double sum_im = im[k][7];
    double sum_re2 = re2[k][0];
    double sum_im2 = im2[k][0];
    for (int j = k + 1; j < 7; ++j) {
      sum_re -= re[k][j] * re[j][7] - im[k][j] * im[j][7];
      sum_im -= re[k][j] * im[j][7] + im[k][j] * re[j][7];
      sum_re2 -= re[k][j] * re2[j][0] - im[k][j] * im2[j][0];
      sum_im2 -= re[k][j] * im2[j][0] + im[k][j] * re2[j][0];
    }
    re[k][7] = sum_re * inverse_re[k] - sum_im * inverse_im[k];
    im[k][7] = sum_re * inverse_im[k] + sum_im * inverse_re[k];
    re2[k][0] = sum_re2 * inverse_re[k] - sum_im2 * inverse_im[k];
    im2[k][0] = sum_re2 * inverse_im[k] + sum_im2 * inverse_re[k];
  }
  for (int i = 0; i < 7; ++i) {
    b(i) = Complex(re[i][7], im[i][7]);
    if (second != nullptr) {
      (*second)(i) = Complex(re2[i][0], im2[i][0]);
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
  for (int iteration = 0; iteration < 6; ++iteration) {
    evaluate(system, lambda, y, F, J, ee);
    Vector7c delta = -F;
    if (!solve_in_place(J, delta)) {
      return false;
    }
    y += delta;
    if (delta.norm() <= 1e-15 * (1.0 + y.norm())) {
      break;
    }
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
