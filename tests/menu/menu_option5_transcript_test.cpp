// Option 5's numbers in the golden transcripts against the core: the pose of the lengths, its
// certificate and the other modes, what did not converge, the count mode.

#include "transcript_support.hpp"

namespace tmbs {
namespace {

using namespace transcript_testing;

struct Option5Case {
  std::string case_name;
  Pose pose;       // the pose whose lengths the script gives (to 1e-10 in on the TMBS of 9 in
                   // half spacings, computed apart from tmbs from the spec's formulas; they
                   // round to Table 5-2's lengths; within 2e-7 in on CONFIG's literal angles)
  bool converged;  // whether the printed result must be the pose
};

/// The transcripts of option 5 whose lengths come from a known pose.
std::vector<Option5Case> option5_cases() {
  return {
      {"option5_neutral", Pose::neutral(), true},
      {"option5_count_converging", pose_of(0.349, 0, 0, 0, 0, 0), true},
      {"option5_tolerance_roll", pose_of(0.349, 0, 0, 0, 0, 0), true},
      {"option5_tolerance_exact_zero", pose_of(0.349, 0, 0, 0, 0, 0), true},
      {"option5_tolerance_heave", pose_of(0, 0, 0, 0, 0, 30), true},
      {"input_split_lines", pose_of(0.349, 0, 0, 0, 0, 0), true},
      {"input_several_per_line", pose_of(0.349, 0, 0, 0, 0, 0), true},
      {"option5_count_short", pose_of(0.349, 0, 0, 0, 0, 0), false},
  };
}

TEST(MenuTranscript, Option5RecoversThePoseOfTheLengths) {
  const Geometry geometry = tmbs_geometry();
  const std::vector<Option5Case> cases = option5_cases();
  for (const Option5Case& c : cases) {
    SCOPED_TRACE(c.case_name);
    const std::vector<std::string> lines = read_transcript(c.case_name);
    const auto length_rows = lines_starting(lines, " L= ");
    const auto w_rows = result_w_rows(lines);
    ASSERT_EQ(length_rows.size(), 1U);
    ASSERT_EQ(w_rows.size(), 1U);
    ASSERT_EQ(length_rows[0].size(), 6U);
    ASSERT_EQ(w_rows[0].size(), 6U);
    Vector6d printed_length;
    Vector6d printed_pose;
    for (int k = 0; k < 6; ++k) {
      printed_length(k) = length_rows[0][static_cast<std::size_t>(k)];
      printed_pose(k) = w_rows[0][static_cast<std::size_t>(k)];
    }
    const Vector6d true_length = actuator_lengths(geometry, c.pose);
    EXPECT_EIGEN_NEAR(printed_length, true_length, kHalfUlpF12_4 + kParseSlack);
    if (c.converged) {
      // The scripts give the lengths of the poses to 1e-10 in on the TMBS of 9 in half
      // spacings, which are within 2e-7 in of those on CONFIG's literal DELB and DELP
      // (docs/geometry.md), and the pose follows them at most one for one in inches (less in
      // radians: |Pp| = 100 in per radian): the pose to its printing and 2e-7.
      EXPECT_EIGEN_NEAR(printed_pose, c.pose.to_vector(), kHalfUlpF_6 + 2e-7 + kParseSlack);
      // Round trip through the core: each printed coordinate is off by half an ulp, and a
      // length moves at most |Pp| = 100 in per radian and 1 in per inch.
      const Vector6d length_back = actuator_lengths(geometry, Pose::from_vector(printed_pose));
      EXPECT_EIGEN_NEAR(length_back, true_length, 3 * (100.0 + 1.0) * kHalfUlpF_6);
    } else {
      // Three updates (a limit of 2) from the original guess are not there yet: at least a
      // thousandth of an inch of length is still wrong (the transcript must show an
      // unconverged result; the printing moves a length by under 1e-4 in).
      const Vector6d length_back = actuator_lengths(geometry, Pose::from_vector(printed_pose));
      EXPECT_GT((length_back - true_length).cwiseAbs().maxCoeff(), 1e-3);
    }
  }
}

/// Option 5's last line (tmbs's, not the original's): the certificate and the other modes.
struct CertificationLine {
  bool certified = false;
  double radius = 0.0;  // [in]
  int other_modes = -1;
  bool no_mode = false;  // "no real assembly mode has these lengths"
};

CertificationLine certification_line(const std::vector<std::string>& lines) {
  CertificationLine parsed;
  int found = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    const bool certified = line.rfind(" CERTIFIED: one pose in a box of +-", 0) == 0;
    if (!certified && line.rfind(" NOT CERTIFIED: ", 0) != 0) {
      continue;
    }
    ++found;
    // Right after the result (the Fi line or the words of a failure), before the pause.
    EXPECT_EQ(lines.at(i + 1), " HIT RETURN TO CONTINUE");
    parsed.certified = certified;
    if (certified) {
      parsed.radius = std::strtod(line.c_str() + line.find("+-") + 2, nullptr);
    }
    parsed.no_mode = line.find("; no real assembly mode has these lengths") != std::string::npos;
    const std::size_t semicolon = line.find("; ");
    if (!parsed.no_mode && semicolon != std::string::npos &&
        line.find(" other real assembly mode", semicolon) != std::string::npos) {
      parsed.other_modes = std::atoi(line.c_str() + semicolon + 2);
    }
  }
  EXPECT_EQ(found, 1);
  return parsed;
}

TEST(MenuTranscript, Option5SaysWhetherThePoseIsCertifiedAndCountsTheOtherModes) {
  const Geometry geometry = tmbs_geometry();
  const AssemblySolver solver(geometry);
  const std::vector<Option5Case> cases = option5_cases();
  for (const Option5Case& c : cases) {
    SCOPED_TRACE(c.case_name);
    const CertificationLine line = certification_line(read_transcript(c.case_name));
    const AssemblyModes modes = solver.solve(actuator_lengths(geometry, c.pose));
    ASSERT_EQ(modes.status, AssemblyStatus::kComplete);
    // The TMBS's modes come in mirror pairs (tests/assembly/assemblies_test.cpp); the result is
    // one of them, so the others are an odd number.
    EXPECT_EQ(line.other_modes, modes.count - 1);
    EXPECT_EQ(line.other_modes % 2, 1);
    EXPECT_TRUE(line.certified);
    const std::vector<std::vector<double>> w_rows = result_w_rows(read_transcript(c.case_name));
    ASSERT_EQ(w_rows.size(), 1U);
    Vector6d printed;
    for (int k = 0; k < 6; ++k) {
      printed(k) = w_rows[0][static_cast<std::size_t>(k)];
    }
    const Vector6d error = (printed - c.pose.to_vector()).cwiseAbs();
    if (c.converged) {
      // Krawczyk's smallest boxes: a few Newton steps of a converged pose, far below 1e-6 in.
      EXPECT_LT(line.radius, 1e-6);
    } else {
      // The unconverged iterate is visibly off the pose the lengths came from (more than its
      // printing, 6 decimals), and its box holds that pose: within the radius in the offsets
      // and the radius over the joint radius in the angles (the radius printed with one digit,
      // E7.1: at least the printed value less half a unit of that digit).
      EXPECT_GT(error.maxCoeff(), kHalfUlpF_6);
      const double radius = line.radius - 0.5 * std::pow(10.0, std::floor(std::log10(line.radius)));
      const double joint_radius = geometry.p_PoPi_P.colwise().norm().maxCoeff();
      EXPECT_LE(error.head<3>().maxCoeff(), radius / joint_radius + kHalfUlpF_6);
      EXPECT_LE(error.tail<3>().maxCoeff(), radius + kHalfUlpF_6);
    }
  }
  // Lengths no pose has (option5_no_pose: 10 in each) and the first iterate of count mode at
  // a limit of 0 (160 in each: the iterate is no mode, so every mode is another).
  const CertificationLine no_pose = certification_line(read_transcript("option5_no_pose"));
  EXPECT_FALSE(no_pose.certified);
  EXPECT_TRUE(no_pose.no_mode);
  EXPECT_EQ(solver.solve(Vector6d::Constant(10.0)).count, 0);
  const CertificationLine first = certification_line(read_transcript("option5_count_zero"));
  EXPECT_FALSE(first.certified);
  EXPECT_EQ(first.other_modes, solver.solve(Vector6d::Constant(160.0)).count);
}

TEST(MenuTranscript, Option5ReportsWhatDidNotConverge) {
  const std::vector<std::string> exact_zero = read_transcript("option5_tolerance_exact_zero");
  const std::vector<std::string> no_pose = read_transcript("option5_no_pose");
  auto contains = [](const std::vector<std::string>& lines, const std::string& text) {
    for (const std::string& line : lines) {
      if (line.find(text) != std::string::npos) {
        return true;
      }
    }
    return false;
  };
  // Epsilons of 1e-300, below round-off, are met all the same once every Fi = LGUESS**2 - L**2
  // is exactly zero: the step is then exactly zero, and the listing (and tmbs) stop there.
  EXPECT_FALSE(contains(exact_zero, "NOT MET"));
  EXPECT_TRUE(contains(exact_zero, " ITERATION =    12"));
  EXPECT_TRUE(contains(exact_zero,
                       " Fi=   0.0000E+00  0.0000E+00  0.0000E+00  0.0000E+00  0.0000E+00  "
                       "0.0000E+00"));
  EXPECT_TRUE(contains(no_pose, "NOT MET IN 100 ITERATIONS"));
  // The 100th update of lengths no pose has still moves every element by its epsilon or
  // more: the six lines of the listing's FORMAT, one per element, just before the result.
  const std::vector<std::string> before_result = [&] {
    std::vector<std::string> block;
    for (const std::string& line : no_pose) {
      if (line.rfind(" ITERATION =", 0) == 0) {
        break;
      }
      if (line.rfind(" w=", 0) == 0) {
        block.clear();
      } else if (line.rfind(" Iteration ", 0) == 0) {
        block.push_back(line);
      }
    }
    return block;
  }();
  ASSERT_EQ(before_result.size(), 6U);
  for (int k = 1; k <= 6; ++k) {
    EXPECT_EQ(before_result[static_cast<std::size_t>(k - 1)],
              " Iteration " + std::to_string(k) + " element of w exceeded");
  }
  EXPECT_FALSE(contains(read_transcript("option5_tolerance_roll"), "NOT MET"));
}

/// Option 5, mode 1, as the listing counts: ITERATION starts at 1 and is compared (.LE.) with
/// the limit after each update, so a limit of N makes N + 1 updates; the printed Fi is TMATRIX's
/// at the iterate the last update started from. Checked against the core's Newton-Raphson.
TEST(MenuTranscript, Option5CountModeMakesLimitPlusOneUpdatesAndPrintsTheResidualBefore) {
  const Geometry geometry = tmbs_geometry();
  struct CountCase {
    std::string case_name;
    Vector6d length;  // what the script answers
    int limit;
  };
  const std::vector<CountCase> cases = {
      // The lengths as the script gives them (Table 5-2's to 1e-10 in, of 9 in half spacings).
      {"option5_count_short",
       (Vector6d() << 136.6019114815, 137.9424687235, 157.9222368633, 162.7489838512,
        186.1055703972, 180.8851625398)
           .finished(),
       2},
      {"option5_count_zero", Vector6d::Constant(160.0), 0},
  };
  for (const auto& [case_name, length, limit] : cases) {
    SCOPED_TRACE(case_name);
    const std::vector<std::string> lines = read_transcript(case_name);
    ForwardKinematicsOptions options;
    options.mode = IterationMode::kFixedCount;
    options.iteration_count = limit + 1;
    options.record_iterates = true;
    const ForwardKinematicsResult core = solve_forward_kinematics(geometry, length, options);
    ASSERT_EQ(core.iterations, limit + 1);
    const auto iteration_rows = lines_starting(lines, " ITERATION =");
    ASSERT_EQ(iteration_rows.size(), 1U);
    EXPECT_EQ(iteration_rows[0], std::vector<double>{static_cast<double>(limit + 1)});
    // The trace: the N intermediate iterates w_1 .. w_N (VERT itself), F10.6.
    std::vector<std::vector<double>> trace;
    for (const std::string& line : lines_after(lines, "Enter limit on iterations")) {
      if (line.rfind(" ITERATION =", 0) == 0) {
        break;
      }
      if (line.rfind(" w=", 0) == 0) {
        trace.push_back(numbers_in(line.substr(3)));
      }
    }
    ASSERT_EQ(trace.size(), static_cast<std::size_t>(limit));
    for (std::size_t n = 0; n < trace.size(); ++n) {
      for (int k = 0; k < 6; ++k) {
        EXPECT_NEAR(trace[n][static_cast<std::size_t>(k)], core.iterates[n + 1](k),
                    kHalfUlpF_6 + kParseSlack);
      }
    }
    const auto w_rows = result_w_rows(lines);
    ASSERT_EQ(w_rows.size(), 1U);
    const Vector6d dof = core.pose.to_vector();
    for (int k = 0; k < 6; ++k) {
      EXPECT_NEAR(w_rows[0][static_cast<std::size_t>(k)], dof(k), kHalfUlpF_6 + kParseSlack);
    }
    const auto fi_rows = lines_starting(lines, " Fi= ");
    ASSERT_EQ(fi_rows.size(), 1U);
    ASSERT_EQ(fi_rows[0].size(), 6U);
    const Vector6d before =
        length_residuals(geometry, core.iterates[static_cast<std::size_t>(limit)], length);
    const Vector6d at_result = length_residuals(geometry, core.w, length);
    for (int i = 0; i < 6; ++i) {
      const double printed = fi_rows[0][static_cast<std::size_t>(i)];
      // E11.4 keeps four significant digits: half a unit of the fourth, relative 5e-4.
      EXPECT_NEAR(printed, before(i), 5e-4 * std::abs(before(i)) + kParseSlack);
    }
    // And not the residual at the printed w (these differ by far more than the rounding).
    EXPECT_GT((before - at_result).cwiseAbs().maxCoeff(), 1.0);
  }
}

}  // namespace
}  // namespace tmbs
