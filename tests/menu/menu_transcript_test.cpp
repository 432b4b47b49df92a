// Checks the numbers in the golden transcripts (tests/golden/cases/*.out) against the core
// library, against mathematics independent of the code that printed them, and against the
// report's Table 5-2, so that a transcript recorded wrong cannot pass the golden tests.

// Options 1, 3 and 4 and the CONTRAVES options here; option 5 in menu_option5_transcript_test.

#include "transcript_support.hpp"

namespace tmbs {
namespace {

using namespace transcript_testing;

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

}  // namespace
}  // namespace tmbs
