// tmbs_plain_pose: the baseline `tmbs pose` is timed against (pipeline_bench.cpp), built with
// the benchmarks only. A plain port of the report's lengths-to-pose program: Newton-Raphson on
// F_i(w) = |R(EU) Pp_i + (X, Y, VERT) - Bb_i|^2 - L_i^2 (report Eq 46-52) from the report's
// initial guess (zero angles and offsets, VERT the mean length) for every row, T = dF/dw in
// closed form, Eigen's PartialPivLU, steps below 1e-12 or 100 iterations; lengths read with
// std::from_chars, the rows written with fmt in shortest round-trip form. No row policy, no
// length checks, no certificate: the same 19 fields as `tmbs pose` less start and branch
// (L1..L6, EUx..Z, iterations, residual, converged, certified, unique_within, error_bound,
// status), the certificate's cells written as not certified.
// Usage: tmbs_plain_pose LENGTHS.csv > POSES.csv (a header line, then six lengths a line).

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "tmbs/model/geometry.hpp"

namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Matrix36 = Eigen::Matrix<double, 3, 6>;

struct Solve {
  Vector6 w;
  Vector6 residual;
  int iterations = 0;
  bool converged = false;
};

/// F and T = dF/dw at w (report Eq 46-76).
void residual_and_jacobian(const Matrix36& base, const Matrix36& platform, const Vector6& length,
                           const Vector6& w, Vector6& F, Matrix6& T) {
  const double cx = std::cos(w(0)), sx = std::sin(w(0));
  const double cy = std::cos(w(1)), sy = std::sin(w(1));
  const double cz = std::cos(w(2)), sz = std::sin(w(2));
  Eigen::Matrix3d R;
  R << cz * cy, cz * sy * sx - sz * cx, sz * sx + cz * sy * cx,  // R = Rz Ry Rx (Eq 4)
      sz * cy, cz * cx + sz * sy * sx, sz * sy * cx - cz * sx,   //
      -sy, cy * sx, cy * cx;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d p = platform.col(i);
    const Eigen::Vector3d q = R * p;
    const Eigen::Vector3d l = q + w.tail<3>() - base.col(i);
    F(i) = l.squaredNorm() - length(i) * length(i);
    const Eigen::Vector3d d_x = R * Eigen::Vector3d(0.0, -p(2), p(1));
    const Eigen::Vector3d d_y(cz * q(2), sz * q(2), -(sz * q(1) + cz * q(0)));
    const Eigen::Vector3d d_z(-q(1), q(0), 0.0);
    T.row(i) << 2.0 * l.dot(d_x), 2.0 * l.dot(d_y), 2.0 * l.dot(d_z), 2.0 * l.transpose();
  }
}

Solve solve(const Matrix36& base, const Matrix36& platform, const Vector6& length) {
  Solve s;
  s.w.setZero();
  s.w(5) = length.mean();
  Matrix6 T;
  for (; s.iterations < 100; ++s.iterations) {
    residual_and_jacobian(base, platform, length, s.w, s.residual, T);
    const Vector6 step = Eigen::PartialPivLU<Matrix6>(T).solve(s.residual);
    s.w -= step;
    if ((step.array().abs() < 1e-12).all()) {
      ++s.iterations;
      s.converged = true;
      break;
    }
  }
  residual_and_jacobian(base, platform, length, s.w, s.residual, T);
  return s;
}

/// The six numbers of a line, or false.
bool parse_line(const char* begin, const char* end, Vector6& length) {
  for (int i = 0; i < 6; ++i) {
    const auto [next, error] = std::from_chars(begin, end, length(i));
    if (error != std::errc()) {
      return false;
    }
    begin = next + 1;  // past the comma or the newline
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: tmbs_plain_pose LENGTHS.csv\n");
    return 2;
  }
  std::FILE* input = std::fopen(argv[1], "rb");
  if (input == nullptr) {
    std::fprintf(stderr, "tmbs_plain_pose: cannot read %s\n", argv[1]);
    return 2;
  }
  std::string text;
  char chunk[1 << 16];
  for (std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, input)) > 0;) {
    text.append(chunk, n);
  }
  std::fclose(input);
  const tmbs::Geometry geometry = tmbs::tmbs_geometry();
  const Matrix36 base = geometry.p_BoBi_B;
  const Matrix36 platform = geometry.p_PoPi_P;
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out),
                 "L1 [in],L2 [in],L3 [in],L4 [in],L5 [in],L6 [in],EUx [rad],EUy [rad],EUz [rad],"
                 "X [in],Y [in],Z [in],iterations,residual [in^2],converged,certified,"
                 "unique_within [in],error_bound [in],status\n");
  std::size_t at = text.find('\n') + 1;  // past the header
  for (std::size_t end; at < text.size(); at = end + 1) {
    end = text.find('\n', at);
    if (end == std::string::npos) {
      end = text.size();
    }
    Vector6 length;
    if (!parse_line(text.data() + at, text.data() + end, length)) {
      continue;
    }
    const Solve s = solve(base, platform, length);
    fmt::format_to(std::back_inserter(out),
                   "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},false,,,{}\n", length(0),
                   length(1), length(2), length(3), length(4), length(5), s.w(0), s.w(1), s.w(2),
                   s.w(3), s.w(4), s.w(5) - geometry.hgt, s.iterations,
                   s.residual.cwiseAbs().maxCoeff(), s.converged, s.converged ? "ok" : "no pose");
    if (out.size() > (1 << 20)) {
      std::fwrite(out.data(), 1, out.size(), stdout);
      out.clear();
    }
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}
