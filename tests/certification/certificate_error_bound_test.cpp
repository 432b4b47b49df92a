// tmbs pose through the executable: the certificate's two numbers. error_bound must bound the
// distance from the printed pose to the exact solution of the printed lengths (found here by
// Newton's method in long double, independent of tmbs's solver and interval code), on cold
// and on warm rows; unique_within is the box of uniqueness, not an error; a certificate that
// cannot be computed leaves both cells empty and the row ok.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "cli_support.hpp"
#include "tmbs/model/platform.hpp"

namespace tmbs::cli::testing {
namespace {

using Vector6l = Eigen::Matrix<long double, 6, 1>;
using Matrix6l = Eigen::Matrix<long double, 6, 6>;

/// F_i(w) = |R(w) p_i + (X, Y, VERT) - b_i|^2 - L_i^2 (report Eq 46, 52) in long double,
/// R = Rz Ry Rx (Eq 4).
Vector6l residual(const Geometry& geometry, const Vector6l& w, const Vector6l& length) {
  const long double sx = sinl(w(0)), cx = cosl(w(0));
  const long double sy = sinl(w(1)), cy = cosl(w(1));
  const long double sz = sinl(w(2)), cz = cosl(w(2));
  Eigen::Matrix<long double, 3, 3> R;
  R << cz * cy, sy * cz * sx - sz * cx, sz * sx + sy * cz * cx, cy * sz, cz * cx + sz * sy * sx,
      sz * sy * cx - cz * sx, -sy, cy * sx, cy * cx;
  Vector6l F;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Matrix<long double, 3, 1> l = R * geometry.p_PoPi_P.col(i).cast<long double>() +
                                               w.tail<3>() -
                                               geometry.p_BoBi_B.col(i).cast<long double>();
    F(i) = l.squaredNorm() - length(i) * length(i);
  }
  return F;
}

/// The exact solution nearest w0 of the lengths, to long double precision: Newton's method
/// with a central-difference Jacobian (its error, ~1e-14 relative, only slows the convergence:
/// each step still gains about 13 digits).
Vector6l exact_solution(const Geometry& geometry, const Vector6l& w0, const Vector6l& length) {
  Vector6l w = w0;
  for (int iteration = 0; iteration < 6; ++iteration) {
    Matrix6l T;
    for (int j = 0; j < 6; ++j) {
      const long double h = 1e-6L * (1.0L + fabsl(w(j)));
      Vector6l plus = w;
      Vector6l minus = w;
      plus(j) += h;
      minus(j) -= h;
      T.col(j) = (residual(geometry, plus, length) - residual(geometry, minus, length)) / (2 * h);
    }
    w -= T.partialPivLu().solve(residual(geometry, w, length));
  }
  return w;
}

struct Checked {
  int rows = 0;
  int warm = 0;
  double largest_ratio = 0.0;  // error / error_bound
};

/// Every row of `tmbs pose` output: certified, the error of the printed pose (in the norm of
/// the bound: offsets [in], angles times r_P) within error_bound, error_bound within
/// unique_within.
Checked check_rows(const CsvTable& table, bool expect_warm) {
  const Geometry geometry = default_platform().geometry;
  const double r_P = geometry.p_PoPi_P.colwise().norm().maxCoeff();
  Checked checked;
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    EXPECT_EQ(table.text(row, "status"), "ok") << "row " << row;
    EXPECT_EQ(table.text(row, "certified"), "true") << "row " << row;
    Vector6l length;
    Vector6l w;
    int j = 0;
    for (const char* name : {"L1", "L2", "L3", "L4", "L5", "L6"}) {
      length(j++) = table.number(row, name);
    }
    j = 0;
    for (const char* name : {"EUx", "EUy", "EUz", "X", "Y", "Z"}) {
      w(j++) = table.number(row, name);
    }
    w(5) += geometry.hgt;  // VERT = Z + HGT, exact in long double
    const Vector6l exact = exact_solution(geometry, w, length);
    EXPECT_LT(residual(geometry, exact, length).cwiseAbs().maxCoeff(), 1e-12L) << "row " << row;
    const Vector6l difference = (exact - w).cwiseAbs();
    const double error = static_cast<double>(
        std::max(difference.head<3>().maxCoeff() * r_P, difference.tail<3>().maxCoeff()));
    const double bound = table.number(row, "error_bound");
    const double unique = table.number(row, "unique_within");
    EXPECT_LE(error, bound) << "row " << row << " (" << table.text(row, "start") << ")";
    EXPECT_LT(bound, unique) << "row " << row;
    const bool warm = table.text(row, "start") == "warm";
    if (warm) {
      ++checked.warm;
      // The mean value bound over the shared box: about round-off (the box's own K(X), up to
      // 1 in, would be a bound too, but not one to act on).
      EXPECT_LT(bound, 1e-9) << "row " << row;
      EXPECT_GT(unique, 1e-3) << "row " << row;
    } else {
      // A cold row's box is a few Newton steps; the enclosure about its round-off.
      EXPECT_LT(bound, 1e-10) << "row " << row;
      EXPECT_LT(unique, 1e-6) << "row " << row;
    }
    checked.largest_ratio = std::max(checked.largest_ratio, error / bound);
    ++checked.rows;
  }
  EXPECT_EQ(checked.warm > 0, expect_warm);
  return checked;
}

TEST(CertificateErrorBound, BoundsTheErrorOfColdRowsOfRandomPoses) {
  std::mt19937_64 generator(20261223);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::string poses = "EUx,EUy,EUz,X,Y,Z\n";
  for (int k = 0; k < 200; ++k) {
    poses += fmt::format("{},{},{},{},{},{}\n", 0.5 * unit(generator), 0.5 * unit(generator),
                         0.8 * unit(generator), 30 * unit(generator), 30 * unit(generator),
                         30 * unit(generator));
  }
  const RunResult result = run_shell("{tmbs} lengths --input " + write_file("cold.csv", poses) +
                                     " | {tmbs} pose -f csv --cold --input -");
  ASSERT_EQ(result.status, 0) << result.err;
  const Checked checked = check_rows(parse_csv(result.out), /*expect_warm=*/false);
  EXPECT_EQ(checked.rows, 200);
  std::printf("cold rows: largest error / error_bound %.3g\n", checked.largest_ratio);
}

TEST(CertificateErrorBound, BoundsTheErrorOfWarmRowsAlongATrajectory) {
  // A 1 kHz sampled motion in every degree of freedom: warm rows sharing boxes.
  std::string poses = "EUx,EUy,EUz,X,Y,Z\n";
  for (int k = 0; k < 400; ++k) {
    const double t = 1e-3 * k;
    poses += fmt::format("{},{},{},{},{},{}\n", 0.3 * std::sin(2.1 * t), 0.2 * std::sin(3.3 * t),
                         0.4 * std::sin(1.7 * t), 20 * std::sin(2.9 * t), 15 * std::sin(1.3 * t),
                         -10 + 25 * std::sin(4.1 * t));
  }
  const RunResult result = run_shell("{tmbs} lengths --input " + write_file("warm.csv", poses) +
                                     " | {tmbs} pose -f csv --input -");
  ASSERT_EQ(result.status, 0) << result.err;
  const Checked checked = check_rows(parse_csv(result.out), /*expect_warm=*/true);
  EXPECT_GT(checked.warm, 390);
  std::printf("warm rows %d: largest error / error_bound %.3g\n", checked.warm,
              checked.largest_ratio);
}

TEST(CertificateErrorBound, ACertificateThatCannotBeComputedIsEmptyAndTheRowKeepsItsPose) {
  // Lengths so long that the certificate's intervals are not finite or T(c) is too badly
  // scaled: the pose converges (residual 0), the certificate proves nothing.
  const double hgt = default_platform().geometry.hgt;
  int uncertified = 0;
  for (const char* length : {"1e6", "3e7", "1e8", "3e8", "2e9"}) {
    const RunResult csv = run_tmbs(fmt::format("pose --lengths 6*{} -f csv", length));
    const CsvTable table = parse_csv(csv.out);
    ASSERT_EQ(table.rows.size(), 1U) << length << csv.err;
    const bool certified = table.text(0, "certified") == "true";
    if (certified) {
      EXPECT_TRUE(std::isfinite(table.number(0, "error_bound"))) << length;
      EXPECT_TRUE(std::isfinite(table.number(0, "unique_within"))) << length;
      continue;
    }
    EXPECT_EQ(csv.status, 0) << length << ": " << csv.err;
    EXPECT_EQ(table.text(0, "status"), "ok") << length;
    EXPECT_EQ(table.text(0, "unique_within"), "") << length;
    EXPECT_EQ(table.text(0, "error_bound"), "") << length;
    ++uncertified;
    // The pose: straight up, VERT = sqrt(L^2 - d^2) = L - d^2 / 2L (d ~ 1e2 in, the joints'
    // horizontal distance), Z = VERT - HGT.
    EXPECT_NEAR(table.number(0, "Z"), std::stod(length) - hgt, 1e-9 * std::stod(length)) << length;
    const RunResult json = run_tmbs(fmt::format("pose --lengths 6*{} -f json", length));
    EXPECT_EQ(json.status, 0) << length;
    EXPECT_NE(json.out.find("\"certified\": false, \"unique_within\": null, \"error_bound\": null"),
              std::string::npos)
        << json.out;
  }
  EXPECT_GE(uncertified, 3);
  const RunResult example = run_tmbs("pose --lengths 6*1e8 -f csv");
  EXPECT_EQ(example.status, 0) << example.err;
  EXPECT_EQ(parse_csv(example.out).text(0, "certified"), "false");
}

}  // namespace
}  // namespace tmbs::cli::testing
