#include "tmbs/motion/sampled_motion.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "analytic_motion.hpp"
#include "eigen_testing.hpp"
#include "random_poses.hpp"

namespace tmbs {
namespace {

using testing::AnalyticMotion;

/// Runs every sample through a differentiator, taking rows as they are ready.
std::vector<DerivedSample> differentiate(const std::vector<double>& times,
                                         const std::function<Pose(double)>& pose_at,
                                         const DifferentiationScheme& scheme = {}) {
  MotionDifferentiator differentiator(scheme);
  std::vector<DerivedSample> rows;
  DerivedSample row;
  for (const double t : times) {
    EXPECT_EQ(differentiator.push(t, pose_at(t)), SampleError::kNone);
    while (differentiator.has_next()) {
      EXPECT_EQ(differentiator.next(row), SampleError::kNone);
      rows.push_back(row);
    }
  }
  EXPECT_EQ(differentiator.finish(), SampleError::kNone);
  while (differentiator.has_next()) {
    EXPECT_EQ(differentiator.next(row), SampleError::kNone);
    rows.push_back(row);
  }
  return rows;
}

TEST(PolynomialWeights, DifferentiatePolynomialsUpToTheDegreeExactly) {
  std::mt19937_64 generator(testing::test_seed());
  std::uniform_real_distribution<double> coefficient(-2.0, 2.0);
  std::uniform_real_distribution<double> spacing(0.3, 1.0);
  for (int degree = 2; degree <= kMaxSchemeDegree; ++degree) {
    for (const int n : {degree + 1, degree + 4, 21}) {
      // Increasing non-uniform tau, shifted so that tau = 0 is one of them (as at a row).
      std::array<double, kMaxWindow> tau{};
      double t = 0.0;
      for (int j = 0; j < n; ++j) {
        tau[static_cast<std::size_t>(j)] = t;
        t += spacing(generator);
      }
      const double origin = tau[static_cast<std::size_t>(n / 3)];
      const double span = tau[static_cast<std::size_t>(n - 1)] - tau[0];
      for (int j = 0; j < n; ++j) {  // of order 1, as the differentiator scales them
        tau[static_cast<std::size_t>(j)] = 2.0 * (tau[static_cast<std::size_t>(j)] - origin) / span;
      }
      std::vector<double> c(static_cast<std::size_t>(degree + 1));
      for (double& value : c) {
        value = coefficient(generator);
      }
      std::array<double, kMaxWindow> y{};
      for (int j = 0; j < n; ++j) {
        double power = 1.0;
        for (const double value : c) {
          y[static_cast<std::size_t>(j)] += value * power;
          power *= tau[static_cast<std::size_t>(j)];
        }
      }
      std::array<double, kMaxWindow> d1{};
      std::array<double, kMaxWindow> d2{};
      ASSERT_TRUE(polynomial_derivative_weights(tau.data(), n, degree, d1.data(), d2.data()));
      double first = 0.0;
      double second = 0.0;
      for (int j = 0; j < n; ++j) {
        first += d1[static_cast<std::size_t>(j)] * y[static_cast<std::size_t>(j)];
        second += d2[static_cast<std::size_t>(j)] * y[static_cast<std::size_t>(j)];
      }
      // Vandermonde of degree 6 on [-2, 2] (cond ~1e4) with values of order 1e2: 1e-9.
      EXPECT_NEAR(first, c[1], 1e-9) << "degree " << degree << " n " << n;
      EXPECT_NEAR(second, 2.0 * c[2], 1e-9) << "degree " << degree << " n " << n;
    }
  }
}

TEST(RotationLog, InvertsTheExponentialUpToPi) {
  std::mt19937_64 generator(testing::test_seed());
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Vector3d axis(unit(generator), unit(generator), unit(generator));
    axis.normalize();
    for (const double angle : {1e-9, 1e-4, 0.3, 2.0, 3.1}) {
      const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      // The matrix entries carry eps; phi absolute error a few eps, relative at small angles.
      EXPECT_EIGEN_NEAR(rotation_log(R), angle * axis, 1e-14) << "angle " << angle;
    }
  }
  EXPECT_EIGEN_NEAR(rotation_log(Eigen::Matrix3d::Identity()), Eigen::Vector3d::Zero(), 0.0);
}

TEST(MotionDifferentiator, TranslationsOfDegreeFourAreExactAtNonUniformTimes) {
  // Interpolation through five samples is exact for quartics: v and a to round-off.
  std::vector<double> times;
  for (double t = 0.0; t < 2.0; t += (times.size() % 2 == 0 ? 0.01 : 0.023)) {
    times.push_back(t);
  }
  const auto offset = [](double t) {
    return Eigen::Vector3d(3 + t - 2 * t * t + 0.5 * std::pow(t, 4), 4 * t * t * t,
                           -1 + 0.25 * std::pow(t, 4));
  };
  const auto velocity = [](double t) {
    return Eigen::Vector3d(1 - 4 * t + 2 * t * t * t, 12 * t * t, t * t * t);
  };
  const auto accel = [](double t) { return Eigen::Vector3d(-4 + 6 * t * t, 24 * t, 3 * t * t); };
  const std::vector<DerivedSample> rows = differentiate(times, [&](double t) {
    return Pose{Eigen::Vector3d(0.1, -0.2, 0.3), offset(t)};
  });
  ASSERT_EQ(rows.size(), times.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].index, static_cast<long long>(k));
    EXPECT_EQ(rows[k].time_s, times[k]);
    // Offsets ~10 in differenced over ~0.03 s: eps * 10 / 0.03 ~ 1e-13 in/s, / 0.03^2 ~ 3e-12.
    EXPECT_EIGEN_NEAR(rows[k].motion.v_BPo_B, velocity(times[k]), 1e-10) << "row " << k;
    EXPECT_EIGEN_NEAR(rows[k].motion.a_BPo_B, accel(times[k]), 1e-8) << "row " << k;
    // A constant attitude has no rates.
    EXPECT_EIGEN_NEAR(rows[k].motion.w_BP_P, Eigen::Vector3d::Zero(), 1e-12);
  }
}

/// Largest errors of the derived rates and accelerations against the analytic motion, over
/// the interior rows and over the two rows at each end.
struct Errors {
  double interior_rate = 0, interior_accel = 0, end_rate = 0, end_accel = 0;
};

Errors errors_of(const AnalyticMotion& path, const std::vector<double>& times,
                 const DifferentiationScheme& scheme = {}) {
  const std::vector<DerivedSample> rows = differentiate(
      times, [&](double t) { return path.at(t).pose; }, scheme);
  Errors e;
  const std::size_t h = static_cast<std::size_t>(scheme.half_window);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const PlatformMotion exact = path.at(rows[k].time_s);
    const PlatformMotion& got = rows[k].motion;
    // Angular (rad/s) and linear (in/s) errors scaled to one number: 100 in of moment arm.
    const double rate = std::max(100.0 * (got.w_BP_P - exact.w_BP_P).cwiseAbs().maxCoeff(),
                                 (got.v_BPo_B - exact.v_BPo_B).cwiseAbs().maxCoeff());
    const double accel = std::max(100.0 * (got.wd_BP_P - exact.wd_BP_P).cwiseAbs().maxCoeff(),
                                  (got.a_BPo_B - exact.a_BPo_B).cwiseAbs().maxCoeff());
    const bool end = k < h || k + h >= rows.size();
    (end ? e.end_rate : e.interior_rate) = std::max(end ? e.end_rate : e.interior_rate, rate);
    (end ? e.end_accel : e.interior_accel) = std::max(end ? e.end_accel : e.interior_accel, accel);
  }
  return e;
}

/// Times over [0, 3 s] with spacing h, or alternating h and 1.6 h.
std::vector<double> sample_times(double h, bool alternating) {
  std::vector<double> times;
  double t = 0.0;
  for (std::size_t k = 0; t <= 3.0; ++k) {
    times.push_back(t);
    t += alternating && k % 2 == 1 ? 1.6 * h : h;
  }
  return times;
}

TEST(MotionDifferentiator, OrdersAreTheStatedOnesWhenTheIntervalIsHalved) {
  // Stated in sampled_motion.hpp: rates O(h^4); accelerations O(h^3), O(h^4) at interior rows
  // of uniform samples. Halving h divides an O(h^p) error by 2^p: the observed order is
  // log2(e(h) / e(h/2)). The errors here (1e-3 .. 1e-7) are far above round-off (~1e-11), and
  // h is small enough for the leading term to dominate: 0.5 of order is the allowance.
  const AnalyticMotion path;
  const auto order = [](double coarse, double fine) { return std::log2(coarse / fine); };
  for (const bool alternating : {false, true}) {
    const Errors coarse = errors_of(path, sample_times(0.04, alternating));
    const Errors fine = errors_of(path, sample_times(0.02, alternating));
    SCOPED_TRACE(alternating ? "non-uniform (h, 1.6 h)" : "uniform");
    EXPECT_NEAR(order(coarse.interior_rate, fine.interior_rate), 4.0, 0.5);
    EXPECT_NEAR(order(coarse.end_rate, fine.end_rate), 4.0, 0.5);
    EXPECT_NEAR(order(coarse.interior_accel, fine.interior_accel), alternating ? 3.0 : 4.0, 0.5);
    EXPECT_NEAR(order(coarse.end_accel, fine.end_accel), 3.0, 0.5);
    std::cout << (alternating ? "non-uniform" : "uniform") << ": rate errors "
              << coarse.interior_rate << " -> " << fine.interior_rate << ", acceleration errors "
              << coarse.interior_accel << " -> " << fine.interior_accel << " (interior)\n";
  }
}

TEST(MotionDifferentiator, ForcesFromPosesAloneHaveTheOrderOfTheAccelerations) {
  // Q = W^-1 [m (A + g e_z); I w' + w x I w]: its error is dominated by that of A and w', so it
  // halves with the order of the accelerations: 3 at non-uniform times (h, 1.6 h).
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const AnalyticMotion path;
  const auto force_error = [&](double h) {
    double largest = 0.0;
    const std::vector<double> times = sample_times(h, true);
    for (const DerivedSample& row :
         differentiate(times, [&](double t) { return path.at(t).pose; })) {
      const InverseDynamicsResult got =
          inverse_dynamics(geometry, mass, DynamicsModel{}, row.motion);
      const InverseDynamicsResult exact =
          inverse_dynamics(geometry, mass, DynamicsModel{}, path.at(row.time_s));
      EXPECT_EQ(got.status, Status::kOk);
      largest = std::max(largest, (got.force_lb - exact.force_lb).cwiseAbs().maxCoeff());
    }
    return largest;
  };
  const double coarse = force_error(0.04);
  const double fine = force_error(0.02);
  std::cout << "largest force error: " << coarse << " lb at h = 0.04 s, " << fine
            << " lb at h = 0.02 s\n";
  EXPECT_NEAR(std::log2(coarse / fine), 3.0, 0.5);  // as in the order test above
}

TEST(MotionDifferentiator, AnglesThatWrapDoNotDisturbTheRates) {
  // EUz passes 180 deg and is given wrapped to [-pi, pi): differences of Euler angles would
  // jump by 2 pi; the rotation matrices do not.
  AnalyticMotion path;
  path.centre(2) = 3.1;
  path.amplitude(2) = 0.2;
  const std::vector<double> times = sample_times(0.01, false);
  const auto wrapped = [&](double t) {
    Pose pose = path.at(t).pose;
    pose.euler.z() = std::remainder(pose.euler.z(), 2.0 * 3.14159265358979323846);
    return pose;
  };
  bool wrapped_somewhere = false;
  for (const double t : times) {
    wrapped_somewhere = wrapped_somewhere || wrapped(t).euler.z() < 0.0;
  }
  ASSERT_TRUE(wrapped_somewhere);
  const std::vector<DerivedSample> rows = differentiate(times, wrapped);
  for (const DerivedSample& row : rows) {
    const PlatformMotion exact = path.at(row.time_s);
    // O(h^4) and O(h^3) at h = 0.01 with derivatives of order 1: 1e-6 and 1e-4 are generous.
    EXPECT_EIGEN_NEAR(row.motion.w_BP_P, exact.w_BP_P, 1e-6) << "t " << row.time_s;
    EXPECT_EIGEN_NEAR(row.motion.wd_BP_P, exact.wd_BP_P, 1e-4) << "t " << row.time_s;
  }
}

TEST(MotionDifferentiator, SmoothingReducesTheNoiseOfMeasuredPoses) {
  const AnalyticMotion path;
  std::mt19937_64 generator(testing::test_seed());
  std::normal_distribution<double> noise(0.0, 1e-4);  // 0.1 mil and 0.1 mrad
  const std::vector<double> times = sample_times(0.005, false);
  std::vector<Pose> noisy;
  for (const double t : times) {
    Pose pose = path.at(t).pose;
    for (int k = 0; k < 3; ++k) {
      pose.euler(k) += noise(generator);
      pose.offset(k) += noise(generator);
    }
    noisy.push_back(pose);
  }
  std::size_t index = 0;
  const auto at = [&](double) { return noisy[index++]; };
  const auto rms_accel_error = [&](const DifferentiationScheme& scheme) {
    index = 0;
    const std::vector<DerivedSample> rows = differentiate(times, at, scheme);
    double sum = 0.0;
    for (const DerivedSample& row : rows) {
      sum += (row.motion.a_BPo_B - path.at(row.time_s).a_BPo_B).squaredNorm();
    }
    return std::sqrt(sum / static_cast<double>(rows.size()));
  };
  const double raw = rms_accel_error(DifferentiationScheme::interpolating());
  const double smoothed = rms_accel_error(DifferentiationScheme::smoothing(10));
  std::cout << "rms acceleration error: interpolating " << raw << ", smoothed " << smoothed
            << " in/s^2\n";
  // Raw: noise 1e-4 in times |(-1, 16, -30, 16, -1)| / (12 h^2) = 1.25e5 /s^2 on each of three
  // axes: ~22 in/s^2. A cubic over 21 samples (0.1 s): noise ~0.06 in/s^2, bias ~ |x''''| (0.05
  // s)^2 / 10 ~ 650 * 2.5e-4 / 10 ~ 0.02 in/s^2 on each axis; together well under raw / 30.
  EXPECT_LT(smoothed, raw / 30.0);
}

TEST(MotionDifferentiator, ACubicFitIsExactForCubics) {
  std::vector<double> times;
  for (int k = 0; k < 60; ++k) {
    times.push_back(0.02 * k + 0.007 * (k % 3));
  }
  const std::vector<DerivedSample> rows = differentiate(
      times,
      [](double t) {
        return Pose{Eigen::Vector3d::Zero(), Eigen::Vector3d(t * t * t, -2 * t * t, 5 * t)};
      },
      DifferentiationScheme::smoothing(7));
  ASSERT_EQ(rows.size(), times.size());
  for (const DerivedSample& row : rows) {
    const double t = row.time_s;
    // Least squares over 15 samples of values ~10: round-off ~1e-12 / h^2.
    EXPECT_EIGEN_NEAR(row.motion.v_BPo_B, Eigen::Vector3d(3 * t * t, -4 * t, 5), 1e-9);
    EXPECT_EIGEN_NEAR(row.motion.a_BPo_B, Eigen::Vector3d(6 * t, -4, 0), 1e-7);
  }
}

TEST(MotionDifferentiator, StreamsWithRowsAtMostAHalfWindowBehind) {
  const AnalyticMotion path;
  MotionDifferentiator differentiator(DifferentiationScheme::smoothing(10));
  DerivedSample row;
  long long expected = 0;
  for (int k = 0; k < 20000; ++k) {
    const double t = 1e-3 * k;
    ASSERT_EQ(differentiator.push(t, path.at(t).pose), SampleError::kNone);
    EXPECT_EQ(differentiator.push(t - 1.0, path.at(t).pose), differentiator.has_next()
                                                                 ? SampleError::kRowsPending
                                                                 : SampleError::kTimeNotIncreasing);
    while (differentiator.has_next()) {
      ASSERT_EQ(differentiator.next(row), SampleError::kNone);
      EXPECT_EQ(row.index, expected++);
    }
    // Rows wait for the window: the 21st sample releases the first 11 rows, then one a sample.
    EXPECT_EQ(expected, k < 20 ? 0 : k - 9);
  }
  EXPECT_EQ(differentiator.next(row), SampleError::kNoRow);
  ASSERT_EQ(differentiator.finish(), SampleError::kNone);
  EXPECT_EQ(differentiator.push(200.0, Pose::neutral()), SampleError::kFinished);
  while (differentiator.has_next()) {
    ASSERT_EQ(differentiator.next(row), SampleError::kNone);
    EXPECT_EQ(row.index, expected++);
  }
  EXPECT_EQ(expected, 20000);
}

TEST(MotionDifferentiator, RefusesBadSamples) {
  MotionDifferentiator differentiator;
  EXPECT_EQ(differentiator.push(0.0, Pose::neutral()), SampleError::kNone);
  EXPECT_EQ(differentiator.push(0.0, Pose::neutral()), SampleError::kTimeNotIncreasing);
  EXPECT_EQ(differentiator.push(-1.0, Pose::neutral()), SampleError::kTimeNotIncreasing);
  EXPECT_EQ(differentiator.push(std::nan(""), Pose::neutral()), SampleError::kNonFinite);
  Pose bad = Pose::neutral();
  bad.offset.x() = HUGE_VAL;
  EXPECT_EQ(differentiator.push(1.0, bad), SampleError::kNonFinite);
  EXPECT_EQ(differentiator.push(1.0, Pose::neutral()), SampleError::kNone);
  EXPECT_EQ(differentiator.sample_count(), 2);
  EXPECT_EQ(differentiator.finish(), SampleError::kTooFewSamples);
  EXPECT_FALSE(differentiator.has_next());

  for (const DifferentiationScheme scheme :
       {DifferentiationScheme{0, 2}, DifferentiationScheme{2, 5}, DifferentiationScheme{1, 1},
        DifferentiationScheme{51, 3}, DifferentiationScheme{10, 7}}) {
    EXPECT_EQ(MotionDifferentiator(scheme).scheme_error(), SampleError::kInvalidScheme);
  }
}

TEST(MotionDifferentiator, ThreeSamplesGiveTheQuadraticThroughThem) {
  const std::vector<DerivedSample> rows = differentiate({0.0, 0.1, 0.25}, [](double t) {
    return Pose{Eigen::Vector3d::Zero(), Eigen::Vector3d(2 * t * t - t, 0, 1)};
  });
  ASSERT_EQ(rows.size(), 3U);
  for (const DerivedSample& row : rows) {
    // The quadratic through three samples is exact for quadratics; values ~0.1 in over 0.1 s.
    EXPECT_NEAR(row.motion.v_BPo_B.x(), 4 * row.time_s - 1, 1e-12);
    EXPECT_NEAR(row.motion.a_BPo_B.x(), 4.0, 1e-10);
  }
}

TEST(MotionDifferentiator, RefusesAQuarterTurnWithinAWindow) {
  MotionDifferentiator differentiator;
  for (int k = 0; k < 5; ++k) {
    ASSERT_EQ(differentiator.push(k, Pose{Eigen::Vector3d(0.5 * k, 0, 0), Eigen::Vector3d::Zero()}),
              SampleError::kNone);
  }
  DerivedSample row;
  ASSERT_TRUE(differentiator.has_next());
  EXPECT_EQ(differentiator.next(row), SampleError::kRotationTooLarge);  // 2 rad to sample 4
}

}  // namespace
}  // namespace tmbs
