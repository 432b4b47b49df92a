// Checks the numbers in the golden transcripts (tests/golden/cases/*.out) against the core
// library, against mathematics independent of the code that printed them, and against the
// report's Table 5-2, so that a transcript recorded wrong cannot pass the golden tests.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "eigen_testing.hpp"
#include "tmbs/assemblies.hpp"
#include "tmbs/euler.hpp"
#include "tmbs/forward_kinematics.hpp"
#include "tmbs/geometry.hpp"
#include "tmbs/jacobian.hpp"
#include "tmbs/kinematics.hpp"
#include "tmbs/pose.hpp"

namespace tmbs {
namespace {

// Half a unit in the last printed place of each format.
constexpr double kHalfUlpF12_4 = 0.5e-4;  // F12.4, F9.4
constexpr double kHalfUlpF9_3 = 0.5e-3;   // F9.3
constexpr double kHalfUlpF9_2 = 0.5e-2;   // F9.2
constexpr double kHalfUlpF_6 = 0.5e-6;    // the pose of option 5 (six decimals)
// Slack for the decimal-to-binary conversion of a printed value (far below any half ulp).
constexpr double kParseSlack = 1e-9;

std::vector<std::string> read_transcript(const std::string& case_name) {
  const std::string path =
      std::string(TMBS_SOURCE_DIR) + "/tests/golden/cases/" + case_name + ".out";
  std::ifstream file(path);
  EXPECT_TRUE(file.good()) << "cannot open " << path;
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);) {
    lines.push_back(line);
  }
  return lines;
}

/// Every blank-separated token of a line that is a whole number.
std::vector<double> numbers_in(const std::string& line) {
  std::vector<double> numbers;
  std::istringstream tokens(line);
  for (std::string token; tokens >> token;) {
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (end == token.c_str() + token.size() && !token.empty()) {
      numbers.push_back(value);
    }
  }
  return numbers;
}

/// The `rows` lines after each line containing `marker` that hold at least `min_numbers`
/// numbers (skipping headers and blank lines), as rows of numbers.
std::vector<std::vector<std::vector<double>>> blocks_after(const std::vector<std::string>& lines,
                                                           const std::string& marker, int rows,
                                                           std::size_t min_numbers) {
  std::vector<std::vector<std::vector<double>>> blocks;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find(marker) == std::string::npos) {
      continue;
    }
    std::vector<std::vector<double>> block;
    for (std::size_t j = i + 1; j < lines.size() && static_cast<int>(block.size()) < rows; ++j) {
      std::vector<double> numbers = numbers_in(lines[j]);
      if (numbers.size() >= min_numbers) {
        block.push_back(std::move(numbers));
      }
    }
    EXPECT_EQ(static_cast<int>(block.size()), rows) << "short block after " << marker;
    blocks.push_back(std::move(block));
  }
  return blocks;
}

/// Lines starting with `prefix` (after the leading blank), as numbers.
std::vector<std::vector<double>> lines_starting(const std::vector<std::string>& lines,
                                                const std::string& prefix) {
  std::vector<std::vector<double>> rows;
  for (const std::string& line : lines) {
    if (line.rfind(prefix, 0) == 0) {
      rows.push_back(numbers_in(line.substr(prefix.size())));
    }
  }
  return rows;
}

/// The lines after the first line containing `marker`.
std::vector<std::string> lines_after(const std::vector<std::string>& lines,
                                     const std::string& marker) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find(marker) != std::string::npos) {
      return {lines.begin() + static_cast<std::ptrdiff_t>(i) + 1, lines.end()};
    }
  }
  ADD_FAILURE() << "no line with " << marker;
  return {};
}

/// Option 5's result rows ` w=` (the pose, VERT - HGT): the first after each ` ITERATION =`
/// (the trace's intermediate iterates print ` w=` too, with VERT).
std::vector<std::vector<double>> result_w_rows(const std::vector<std::string>& lines) {
  std::vector<std::vector<double>> rows;
  bool after_iteration = false;
  for (const std::string& line : lines) {
    if (line.rfind(" ITERATION =", 0) == 0) {
      after_iteration = true;
    } else if (after_iteration && line.rfind(" w= ", 0) == 0) {
      rows.push_back(numbers_in(line.substr(4)));
      after_iteration = false;
    }
  }
  return rows;
}

Pose pose_of(double eux, double euy, double euz, double x, double y, double z) {
  Vector6d dof;
  dof << eux, euy, euz, x, y, z;
  return Pose::from_vector(dof);
}

/// Option 1: the printed lengths and leg commands against the core, the printed actuator
/// vectors and the base joints.
void check_option1(const std::string& case_name, const std::vector<Pose>& poses) {
  SCOPED_TRACE(case_name);
  const Geometry geometry = tmbs_geometry();
  const std::vector<std::string> lines = read_transcript(case_name);
  const auto lengths = blocks_after(lines, "***** ACTUATOR LENGTHS *****", 6, 2);
  const auto swivels = blocks_after(lines, "SWIVEL POINT VECTORS", 6, 3);
  const auto vectors = blocks_after(lines, "ACTUATOR VECTORS - BASE CORDINATES", 6, 3);
  ASSERT_EQ(lengths.size(), poses.size());
  ASSERT_EQ(vectors.size(), poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const ActuatorState state = actuator_state(geometry, poses[k]);
    for (int i = 0; i < kActuatorCount; ++i) {
      const auto row = static_cast<std::size_t>(i);
      const double command = lengths[k][row][0];
      const double length = lengths[k][row][1];
      EXPECT_NEAR(length, state.length(i), kHalfUlpF12_4 + kParseSlack);
      // Both printed values are rounded: two half ulps apart at most.
      EXPECT_NEAR(command, length - geometry.dneutral, 2 * kHalfUlpF12_4 + kParseSlack);
      // The printed actuator vector is the printed swivel point minus the base joint, and
      // its norm the printed length: three components each rounded by half an ulp.
      const Eigen::Vector3d swivel(swivels[k][row][0], swivels[k][row][1], swivels[k][row][2]);
      const Eigen::Vector3d vector(vectors[k][row][0], vectors[k][row][1], vectors[k][row][2]);
      EXPECT_EIGEN_NEAR(swivel - geometry.p_BoBi_B.col(i), vector, 2 * kHalfUlpF12_4 + kParseSlack);
      EXPECT_NEAR(vector.norm(), length, (std::sqrt(3.0) + 1.0) * kHalfUlpF12_4 + kParseSlack);
    }
  }
}

TEST(MenuTranscript, Option1LengthsAgreeWithTheCoreAndTheActuatorVectors) {
  check_option1("option1_neutral", {Pose::neutral()});
  check_option1("option1_roll", {pose_of(0.349, 0, 0, 0, 0, 0)});
  check_option1("option1_heave", {pose_of(0, 0, 0, 0, 0, 30)});
  check_option1("no_pause_option1", {pose_of(0.349, 0, 0, 0, 0, 0)});
  // The list-directed input forms, each with the pose it must have produced.
  check_option1("input_split_lines", {pose_of(0.349, 0, 0, 0, 0, 0)});
  check_option1("input_repeat", {pose_of(0, 0, 0, 0, 0, 30)});
  check_option1("input_null_values",
                {pose_of(0.349, 0, 0, 0, 0, 30), pose_of(0.349, 0.1, 0, 0, 0, 30),
                 pose_of(0.349, 0.1, 0.2, 0, 0, 30)});
  check_option1("input_slash", {pose_of(0.2, 0, 0, 0, 0, 10), pose_of(0.2, 0, 0, 5, 0, 10)});
  check_option1("input_exponents", {pose_of(0.349, 0, 0, 5, -5, 15)});
  check_option1("input_exponent_without_letter", {pose_of(0.349, 0, 0, 5, -5, 15)});
  check_option1("input_byte_order_mark", {pose_of(0.349, 0, 0, 0, 0, 0)});
}

TEST(MenuTranscript, Option1MatchesTable5_2) {
  // Report Table 5-2, one decimal: the neutral pose, EUx = 0.349 rad, Z = 30 in.
  struct Row {
    std::string case_name;
    std::vector<double> table;
  };
  const std::vector<Row> rows = {
      {"option1_neutral", {160.0, 160.0, 160.0, 160.0, 160.0, 160.0}},
      {"option1_roll", {136.6, 137.9, 157.9, 162.7, 186.1, 180.9}},
      {"option1_heave", {184.5, 184.5, 184.5, 184.5, 184.5, 184.5}},
  };
  for (const Row& row : rows) {
    SCOPED_TRACE(row.case_name);
    const auto lengths =
        blocks_after(read_transcript(row.case_name), "***** ACTUATOR LENGTHS *****", 6, 2);
    ASSERT_EQ(lengths.size(), 1U);
    for (std::size_t i = 0; i < 6; ++i) {
      // The table rounds to one decimal, the transcript to four.
      EXPECT_NEAR(lengths[0][i][1], row.table[i], 0.05 + kHalfUlpF12_4);
    }
  }
}

/// Option 3: the printed actuator velocities against the core and against a central
/// difference of the lengths along the motion.
void check_option3(const std::string& case_name, const Pose& pose, const Eigen::Vector3d& w_BP_P,
                   const Eigen::Vector3d& v_BPo_B) {
  SCOPED_TRACE(case_name);
  const Geometry geometry = tmbs_geometry();
  const std::vector<std::string> lines = read_transcript(case_name);
  const auto velocities = lines_starting(lines, " ACTUATOR(");
  // The swivel and actuator vector tables come first (12 rows), then the 6 velocity rows.
  ASSERT_EQ(velocities.size(), 18U);
  const ActuatorState state = actuator_state(geometry, pose);
  const ActuatorRates rates = actuator_rates(geometry, state, w_BP_P, v_BPo_B);
  // dL/dt by central differences: the pose moves with the Euler-angle rates of w_BP_P.
  Vector6d pose_rate;
  pose_rate << euler_rates(pose.euler, w_BP_P), v_BPo_B;
  constexpr double h = 1e-5;  // [s]: truncation h^2 L''' ~ 1e-9, round-off eps 200 / h ~ 4e-9
  const Vector6d length_plus =
      actuator_lengths(geometry, Pose::from_vector(pose.to_vector() + h * pose_rate));
  const Vector6d length_minus =
      actuator_lengths(geometry, Pose::from_vector(pose.to_vector() - h * pose_rate));
  const Vector6d difference_rate = (length_plus - length_minus) / (2 * h);
  for (int i = 0; i < kActuatorCount; ++i) {
    const std::vector<double>& row = velocities[static_cast<std::size_t>(12 + i)];
    ASSERT_EQ(row.size(), 4U);
    const Eigen::Vector3d v_printed(row[0], row[1], row[2]);
    EXPECT_EIGEN_NEAR(v_printed, rates.v_BPi_B.col(i), kHalfUlpF12_4 + kParseSlack);
    EXPECT_NEAR(row[3], rates.length_rate(i), kHalfUlpF12_4 + kParseSlack);
    EXPECT_NEAR(row[3], difference_rate(i), kHalfUlpF12_4 + 1e-7);
  }
}

TEST(MenuTranscript, Option3RatesAgreeWithTheCoreAndWithFiniteDifferences) {
  check_option3("option3_neutral", Pose::neutral(), {0.1, 0, 0}, {0, 0, 1});
  check_option3("option3_roll", pose_of(0.349, 0, 0, 0, 0, 0), {0.01, 0.02, 0.03}, {1, 2, 3});
  check_option3("option3_heave", pose_of(0, 0, 0, 0, 0, 30), {0.01, 0.02, 0.03}, {1, 2, 3});
}

Matrix6d matrix_of(const std::vector<std::vector<double>>& rows) {
  Matrix6d matrix;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      matrix(r, c) = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
    }
  }
  return matrix;
}

/// Option 4: S, S inverse and D against the core; printed S times printed S inverse is the
/// identity to the rounding of the printed entries; D is symmetric; the rate rows are unit
/// vectors.
void check_option4(const std::string& case_name, const Pose& pose) {
  SCOPED_TRACE(case_name);
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const std::vector<std::string> lines = read_transcript(case_name);
  const auto s_blocks = blocks_after(lines, "** S MATRIX **", 6, 6);
  const auto s_inv_blocks = blocks_after(lines, "S INVERSE MATRIX", 6, 6);
  const auto d_blocks = blocks_after(lines, "D-MATRIX", 6, 6);
  ASSERT_EQ(s_blocks.size(), 1U);
  ASSERT_EQ(s_inv_blocks.size(), 1U);
  ASSERT_EQ(d_blocks.size(), 1U);
  const Matrix6d S = matrix_of(s_blocks[0]);
  const Matrix6d S_inv = matrix_of(s_inv_blocks[0]);
  const Matrix6d D = matrix_of(d_blocks[0]);
  const RateMatrices core =
      rate_matrices(geometry, actuator_state(geometry, pose), mass.inertia_P, mass.mass_menu);
  ASSERT_EQ(core.status, Status::kOk);
  EXPECT_EIGEN_NEAR(S, core.S, kHalfUlpF12_4 + kParseSlack);
  EXPECT_EIGEN_NEAR(S_inv, core.S_inv, kHalfUlpF12_4 + kParseSlack);
  EXPECT_EIGEN_NEAR(D, core.D, kHalfUlpF12_4 + kParseSlack);
  // (S + dS)(S^-1 + dS^-1) - I: each entry off by at most half an ulp times the row and column
  // sums of the printed magnitudes (plus the product of the errors).
  const Matrix6d product = S * S_inv;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      const double bound = kHalfUlpF12_4 * (S.row(r).cwiseAbs().sum() +
                                            S_inv.col(c).cwiseAbs().sum() + 6 * kHalfUlpF12_4);
      EXPECT_NEAR(product(r, c), r == c ? 1.0 : 0.0, bound + kParseSlack)
          << "(S S^-1)(" << r << "," << c << ")";
    }
  }
  EXPECT_EIGEN_NEAR(D, D.transpose(), 2 * kHalfUlpF12_4 + kParseSlack);
  for (int r = 0; r < 6; ++r) {
    EXPECT_NEAR(S.row(r).tail<3>().norm(), 1.0, std::sqrt(3.0) * kHalfUlpF12_4 + kParseSlack);
  }
}

TEST(MenuTranscript, Option4MatricesAgreeWithTheCoreAndInvertEachOther) {
  check_option4("option4_neutral", Pose::neutral());
  check_option4("option4_roll", pose_of(0.349, 0, 0, 0, 0, 0));
  check_option4("option4_heave", pose_of(0, 0, 0, 0, 0, 30));
}

TEST(MenuTranscript, LengthsOutsideTheStrokeAreFlagged) {
  // stroke_flag runs with [geometry.stroke] 140..185 in: options 1 and 3 at the roll pose of
  // Table 5-2 (L1 136.6, L2 137.9, L5 186.1 outside), then option 1 at neutral (none).
  const std::vector<std::string> lines = read_transcript("stroke_flag");
  const Geometry geometry = tmbs_geometry();
  const Vector6d roll = actuator_lengths(geometry, pose_of(0.349, 0, 0, 0, 0, 0));
  const Vector6d neutral = actuator_lengths(geometry, Pose::neutral());
  std::vector<bool> flags_option1;
  std::vector<bool> flags_option3;
  for (const std::string& line : lines) {
    const bool flagged = line.find("OUTSIDE THE STROKE 140.00 TO 185.00 IN") != std::string::npos;
    if (line.rfind(" ACTUATOR LEG COMMAND", 0) == 0) {
      flags_option1.push_back(flagged);
    } else if (line.rfind(" ACT ", 0) == 0) {
      flags_option3.push_back(flagged);
    }
  }
  ASSERT_EQ(flags_option1.size(), 12U);
  ASSERT_EQ(flags_option3.size(), 6U);
  for (int i = 0; i < 6; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const bool outside = roll(i) < 140.0 || roll(i) > 185.0;
    EXPECT_EQ(flags_option1[k], outside) << "L" << i + 1;
    EXPECT_EQ(flags_option3[k], outside) << "L" << i + 1;
    EXPECT_FALSE(flags_option1[6 + k]) << "neutral L" << i + 1 << " = " << neutral(i);
  }
  EXPECT_EQ(std::count(flags_option1.begin(), flags_option1.end(), true), 3);
}

TEST(MenuTranscript, ContravesNullAnswersKeepOption3sSharedVariables) {
  // Option 3 answered w = 0, v = (0, 0, 1); CONTRAVES (2) answered only null values, so its
  // ANGVLp(1,.) and XVLb,YVLb,ZVLb are option 3's: L' = S [0; 0; 0; 0; 0; 1] at the neutral
  // pose, each element the z component of the actuator's unit vector.
  const auto rates = lines_starting(read_transcript("null_answers_shared_variables"), " L (");
  ASSERT_EQ(rates.size(), 6U);
  const Geometry geometry = tmbs_geometry();
  const ActuatorState state = actuator_state(geometry, Pose::neutral());
  for (int i = 0; i < 6; ++i) {
    ASSERT_EQ(rates[static_cast<std::size_t>(i)].size(), 1U);
    EXPECT_NEAR(rates[static_cast<std::size_t>(i)][0], state.u_BiPi_B(2, i),
                kHalfUlpF9_2 + kParseSlack);
    EXPECT_GT(rates[static_cast<std::size_t>(i)][0], 0.5) << "not the zeros of unanswered rates";
  }
}

TEST(MenuTranscript, ContravesActuatorRatesEqualOption3ForTheSameInput) {
  // The report: "different method but produces same results". Option 3 prints F12.4 and
  // CONTRAVES (2) F9.2: the two roundings differ by at most the sum of their half ulps.
  for (const std::string suffix : {"roll", "heave"}) {
    SCOPED_TRACE(suffix);
    const auto option3 = lines_starting(read_transcript("option3_" + suffix), " ACTUATOR(");
    const auto contraves = lines_starting(read_transcript("option4_" + suffix), " L (");
    ASSERT_EQ(option3.size(), 18U);
    ASSERT_EQ(contraves.size(), 6U);
    for (std::size_t i = 0; i < 6; ++i) {
      ASSERT_EQ(contraves[i].size(), 1U);
      EXPECT_NEAR(contraves[i][0], option3[12 + i][3], kHalfUlpF9_2 + kHalfUlpF12_4 + kParseSlack);
    }
  }
}

TEST(MenuTranscript, ContravesDegreeRatesAgreeWithTheCore) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  const std::vector<std::string> lines = read_transcript("option4_roll");
  const RateMatrices core =
      rate_matrices(geometry, actuator_state(geometry, pose_of(0.349, 0, 0, 0, 0, 0)),
                    mass.inertia_P, mass.mass_menu);
  Vector6d length_rate;
  length_rate << 1, 2, 3, 4, 5, 6;  // the answer in option4_roll.in
  const Vector6d expected = core.S_inv * length_rate;
  // The RATES screen: X, Y, Z RAD/SEC, then X, Y, Z IN/SEC.
  std::vector<double> printed;
  for (const std::string& line : lines) {
    if (line.find("RAD/SEC") != std::string::npos || line.find("IN/SEC") != std::string::npos) {
      printed.push_back(numbers_in(line).at(0));
    }
  }
  ASSERT_EQ(printed.size(), 6U);
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(printed[static_cast<std::size_t>(k)], expected(k), kHalfUlpF9_3 + kParseSlack);
  }
  // And S times the printed platform rates gives back the actuator rates, to the rounding of
  // the printed rates times the row sums of |S|.
  Vector6d printed_rates;
  printed_rates << printed[0], printed[1], printed[2], printed[3], printed[4], printed[5];
  const Vector6d back = core.S * printed_rates;
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(back(i), length_rate(i), kHalfUlpF9_3 * core.S.row(i).cwiseAbs().sum());
  }
}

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
    // The TMBS's modes come in mirror pairs (tests/unit/assemblies_test.cpp); the result is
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
