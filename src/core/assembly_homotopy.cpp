// The path tracking of the assembly modes' homotopies: a segment of parameters, the polishing
// of a root, its point of P^7.

#include <Eigen/LU>

#include "assembly_homotopy.hpp"
#include "vector_clones.hpp"

namespace tmbs::detail {

TMBS_VECTOR_CLONES
void evaluate(const StartSystem& system, const Vector6c& lambda, const Vector7c& y, Vector7c& F,
              Matrix7c& J, Complex& ee) {
  // Py = P y, lane-wise over the 56 rows (the same operations in every clone).
  double py_re[56] = {};
  double py_im[56] = {};
  for (int j = 0; j < 7; ++j) {
    const double yr = y(j).real();
    const double yi = y(j).imag();
    const double* column_re = system.P_re.data() + 56 * j;
    const double* column_im = system.P_im.data() + 56 * j;
    for (int r = 0; r < 56; ++r) {
      py_re[r] += column_re[r] * yr - column_im[r] * yi;
      py_im[r] += column_re[r] * yi + column_im[r] * yr;
    }
  }
  const auto py = [&](int row) { return Complex(py_re[row], py_im[row]); };
  Vector7c Ky;
  for (int c = 0; c < 7; ++c) {
    Ky(c) = py(49 + c) + system.q(c, 7);
  }
  ee = system.r(7);
  for (int c = 0; c < 7; ++c) {
    ee += y(c) * (Ky(c) + system.q(c, 7));
  }
  for (int i = 0; i < 7; ++i) {
    Complex value = system.r(i);
    for (int c = 0; c < 7; ++c) {
      const Complex half_gradient = py(7 * i + c) + system.q(c, i);
      value += y(c) * (half_gradient + system.q(c, i));
      J(i, c) = 2.0 * (i < 6 ? half_gradient - lambda(i) * Ky(c) : half_gradient);
    }
    F(i) = i < 6 ? value - lambda(i) * ee : value;
  }
}

// A row of [A b]: 8 real or imaginary parts (GCC's vector extension: one register with
// AVX-512, two with AVX2, four with SSE2; local to the functions below).
using Row8 = double __attribute__((vector_size(64)));

TMBS_VECTOR_CLONES
bool solve_in_place(const Matrix7c& A, Vector7c& b, Vector7c* second) {
  // Row i of [A b] in re[i], im[i]; the second right-hand side in lane 0 of re2[i], im2[i].
  Row8 re[7];
  Row8 im[7];
  Row8 re2[7] = {};
  Row8 im2[7] = {};
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) {
      re[i][j] = A(i, j).real();
      im[i][j] = A(i, j).imag();
    }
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
  const auto homotopy = [&](const Vector7c& at, double s, Vector7c& H, Matrix7c& H_y,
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
  Matrix7c J;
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
