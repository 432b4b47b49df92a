#pragma once
// EXPECT_EIGEN_NEAR(A, B, tol): element-wise |A - B| <= tol, printing both and the difference.

#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Core>

namespace tmbs::testing {

template <typename A, typename B>
::testing::AssertionResult eigen_near(const char* a_expr, const char* b_expr, const char*,
                                      const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b,
                                      double tolerance) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure() << a_expr << " and " << b_expr << " differ in size";
  }
  const double max_difference = (a - b).cwiseAbs().maxCoeff();
  if (max_difference <= tolerance) {  // false for NaN
    return ::testing::AssertionSuccess();
  }
  const Eigen::IOFormat format(Eigen::FullPrecision, 0, ", ", "\n", "  [", "]");
  std::ostringstream message;
  message << "max |" << a_expr << " - " << b_expr << "| = " << max_difference << " > " << tolerance
          << "\n"
          << a_expr << " =\n"
          << a.format(format) << "\n"
          << b_expr << " =\n"
          << b.format(format) << "\ndifference =\n"
          << (a - b).format(format);
  return ::testing::AssertionFailure() << message.str();
}

}  // namespace tmbs::testing

#define EXPECT_EIGEN_NEAR(a, b, tol) EXPECT_PRED_FORMAT3(::tmbs::testing::eigen_near, a, b, tol)
#define ASSERT_EIGEN_NEAR(a, b, tol) ASSERT_PRED_FORMAT3(::tmbs::testing::eigen_near, a, b, tol)
