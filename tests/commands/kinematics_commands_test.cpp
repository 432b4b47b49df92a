// tmbs lengths, wrench, rates and jacobian run as a user runs them: the built tmbs with
// arguments and files, against the core.

#include "batch_support.hpp"

namespace tmbs::cli::testing {
namespace {

// --- tmbs lengths ----------------------------------------------------------------------------

TEST(Lengths, Table52RowsInCsvAreTheCoreLengthsBitForBit) {
  const Geometry geometry = tmbs_geometry();
  std::vector<Vector6d> poses;
  for (const Table52Row& row : table_5_2()) {
    poses.push_back(row.pose);
  }
  const RunResult result =
      run_tmbs("lengths --format csv --input " + write_file("poses.csv", pose_file(poses)));
  ASSERT_EQ(result.status, 0) << result.err;
  const CsvTable table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), 3u);
  EXPECT_EQ(table.titles[6], "L1 [in]");
  const std::vector<Table52Row> rows = table_5_2();
  for (std::size_t r = 0; r < 3; ++r) {
    const Table52Row& expected = rows[r];
    const Vector6d length = row_vector(table, r, "L");
    // Shortest round-trip decimals read back to exactly the computed doubles.
    EXPECT_EQ(length, actuator_lengths(geometry, Pose::from_vector(expected.pose)));
    // The report prints one decimal: half a unit of 0.1 in.
    EXPECT_EIGEN_NEAR(length, expected.length, 0.05);
    EXPECT_EQ(row_vector(table, r, "CMD"), (length.array() - 160.0033).matrix());
    EXPECT_EQ(table.text(r, "status"), "ok");
  }
}

TEST(Lengths, JsonOfTheRollPoseParsesBackBitForBit) {
  const RunResult result = run_tmbs("lengths --format json --pose 0.349,0,0,0,0,0");
  ASSERT_EQ(result.status, 0) << result.err;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  ASSERT_EQ(json.size(), 1u);
  Vector6d pose = Vector6d::Zero();
  pose(0) = 0.349;
  EXPECT_EQ(json_six(json[0], "L"), actuator_lengths(tmbs_geometry(), Pose::from_vector(pose)));
  EXPECT_EQ(json[0].at("EUx").get<double>(), 0.349);
  EXPECT_EQ(json[0].at("status"), "ok");
}

TEST(Lengths, TextIsAlignedWithFourDecimals) {
  const RunResult result = run_tmbs("lengths --format text --pose 0,0,0,0,0,30");
  ASSERT_EQ(result.status, 0) << result.err;
  const std::size_t header_end = result.out.find('\n');
  ASSERT_NE(header_end, std::string::npos);
  const std::string header = result.out.substr(0, header_end);
  const std::string row = result.out.substr(header_end + 1);
  EXPECT_EQ(row.size(), header.size() + 1);  // same width, and the row's line break
  EXPECT_NE(header.find("L1 [in]"), std::string::npos);
  // 184.5124705 in, Table 5-2's 184.5.
  EXPECT_NE(row.find("184.5125"), std::string::npos) << row;
}

TEST(Lengths, ExtraColumnsArePassedThroughInOrder) {
  const std::string input =
      "# a trajectory\n"
      "t [s],EUx,EUy,EUz,X,Y,Z,note\n"
      "0.5,0,0,0,0,0,0,\"start, neutral\"\n"
      "\n"
      "1.0,0,0,0,0,0,30,heave\n";
  const RunResult result =
      run_tmbs("lengths --format csv --input " + write_file("passthrough.csv", input));
  ASSERT_EQ(result.status, 0) << result.err;
  const CsvTable table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.titles[0], "t [s]");
  EXPECT_EQ(table.titles[1], "note");
  EXPECT_EQ(table.text(0, "note"), "start, neutral");
  EXPECT_EQ(table.text(1, "t"), "1.0");
  EXPECT_NEAR(table.number(1, "L3"), 184.5, 0.05);  // Table 5-2, one decimal
}

TEST(Lengths, ReadsStandardInput) {
  const RunResult result = run_tmbs("lengths -f csv --input -", "EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0\n");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NEAR(parse_csv(result.out).number(0, "L1"), 160.0, 0.05);  // Table 5-2, one decimal
}

// --- tmbs wrench -----------------------------------------------------------------------------

TEST(Wrench, EqualForcesAtTheNeutralPoseGiveNoTorqueInEveryFormat) {
  for (const char* format : {"csv", "json", "text"}) {
    const RunResult result = run_tmbs(fmt::format(
        "wrench -f {} --pose 0,0,0,0,0,0 --forces 1000,1000,1000,1000,1000,1000", format));
    ASSERT_EQ(result.status, 0) << format << ": " << result.err;
    if (std::string(format) == "text") {
      EXPECT_NE(result.out.find("TZ [in lb]"), std::string::npos);
      continue;
    }
    Eigen::Vector3d torque;
    Eigen::Vector3d force;
    if (std::string(format) == "csv") {
      const CsvTable table = parse_csv(result.out);
      torque << table.number(0, "TX"), table.number(0, "TY"), table.number(0, "TZ");
      force << table.number(0, "FX"), table.number(0, "FY"), table.number(0, "FZ");
    } else {
      const nlohmann::json row = nlohmann::json::parse(result.out).at(0);
      torque << row.at("TX").get<double>(), row.at("TY").get<double>(), row.at("TZ").get<double>();
      force << row.at("FX").get<double>(), row.at("FY").get<double>(), row.at("FZ").get<double>();
    }
    // Report 5.10.1: zero net torque. Each actuator's torque is about 1000 lb * 100 in = 1e5
    // in lb; their sum cancels to round-off, a few eps * 1e5 ~ 1e-10.
    EXPECT_EIGEN_NEAR(torque, Eigen::Vector3d::Zero(), 1e-9);
    // The same force bit for bit as the core computes.
    const Geometry geometry = tmbs_geometry();
    const ActuatorState state = actuator_state(geometry, Pose::neutral());
    EXPECT_EQ(force, platform_wrench(geometry, state, Vector6d::Constant(1000.0)).net_force_B);
  }
}

TEST(Wrench, WeightSubtractsMassTimesGravityFromFz) {
  const std::string common = "wrench -f csv --pose 0.349,0,0,0,0,0 --forces 1,2,3,4,5,6";
  const CsvTable plain = parse_csv(run_tmbs(common).out);
  const CsvTable weighed = parse_csv(run_tmbs(common + " --weight").out);
  const MassProperties mass = tmbs_mass_properties();
  EXPECT_EQ(weighed.number(0, "FZ"), plain.number(0, "FZ") - mass.mass_dynamics * mass.gravity);
  EXPECT_EQ(weighed.number(0, "FX"), plain.number(0, "FX"));
  // ANGAC = T / I.
  EXPECT_EQ(plain.number(0, "ANGACZ"), plain.number(0, "TZ") / mass.inertia_P.z());
}

// --- tmbs rates ------------------------------------------------------------------------------

TEST(Rates, ActuatorRatesAgreeWithTheRateMatrixAndAFiniteDifference) {
  const Vector6d pose = (Vector6d() << 0.349, -0.1, 0.2, 3.0, -2.0, 10.0).finished();
  const Vector6d rates = (Vector6d() << 0.1, -0.2, 0.05, 1.5, -3.0, 2.0).finished();
  const RunResult result =
      run_tmbs("rates -f json --pose " + csv_of(pose) + " --rates " + csv_of(rates));
  ASSERT_EQ(result.status, 0) << result.err;
  const nlohmann::json row = nlohmann::json::parse(result.out).at(0);
  const Vector6d length_rate = json_six(row, "LD");
  const Geometry geometry = tmbs_geometry();
  const ActuatorState state = actuator_state(geometry, Pose::from_vector(pose));
  // The report's other method, L' = S [w; v] (Eq 23): rates of order 10 in/s, round-off
  // 1e-13; 1e-12 in/s.
  EXPECT_EIGEN_NEAR(length_rate, rate_matrix(geometry, state) * rates, 1e-12);
  // A central difference along the motion: with w in the platform frame, R' = R [w]x.
  // Step 1e-6 s: truncation ~ h^2 L''' ~ 1e-11, cancellation ~ eps * 160 / h ~ 4e-8 in/s.
  const double h = 1e-6;
  const auto pose_at = [&](double t) {
    const Eigen::Matrix3d R =
        rotation_BP(pose.head<3>()) *
        Eigen::AngleAxisd(rates.head<3>().norm() * t, rates.head<3>().normalized()).matrix();
    Matrix36d l = (R * geometry.p_PoPi_P).colwise() +
                  (platform_origin_B(geometry, Pose::from_vector(pose)) + rates.tail<3>() * t);
    l -= geometry.p_BoBi_B;
    return Vector6d(l.colwise().norm().transpose());
  };
  EXPECT_EIGEN_NEAR(length_rate, (pose_at(h) - pose_at(-h)) / (2 * h), 1e-7);
  EXPECT_DOUBLE_EQ(row.at("SV1X").get<double>(),
                   actuator_rates(geometry, state, rates.head<3>(), rates.tail<3>()).v_BPi_B(0, 0));
}

TEST(Rates, CsvAndTextFormats) {
  const RunResult csv = run_tmbs("rates -f csv --pose 0,0,0,0,0,0 --rates 0,0,0,0,0,2");
  ASSERT_EQ(csv.status, 0) << csv.err;
  const CsvTable table = parse_csv(csv.out);
  // Pure heave at the neutral pose: LD_i = 2 in/s times the vertical part of the unit vector,
  // the same for every actuator by symmetry (to round-off, 1e-15 relative).
  for (int i = 2; i <= 6; ++i) {
    EXPECT_NEAR(table.number(0, "LD" + std::to_string(i)), table.number(0, "LD1"), 1e-14);
  }
  EXPECT_NEAR(table.number(0, "LD1"), 2.0 * 125.73 / 160.0, 1e-4);  // |L| = 160.0 to 1 decimal
  const RunResult text = run_tmbs("rates -f text --pose 0,0,0,0,0,0 --rates 0,0,0,0,0,2");
  ASSERT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("LD6 [in/s]"), std::string::npos);
}

// --- tmbs jacobian ---------------------------------------------------------------------------

TEST(Jacobian, SItsInverseDAndTheEigenvaluesOfD) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  for (const Table52Row& row : table_5_2()) {
    const RunResult result = run_tmbs("jacobian -f json --pose " + csv_of(row.pose));
    ASSERT_EQ(result.status, 0) << result.err;
    const nlohmann::json json = nlohmann::json::parse(result.out).at(0);
    Matrix6d S;
    Matrix6d S_inv;
    Matrix6d D;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        const std::string index = std::to_string(i + 1) + std::to_string(j + 1);
        S(i, j) = json.at("S" + index).get<double>();
        S_inv(i, j) = json.at("Sinv" + index).get<double>();
        D(i, j) = json.at("D" + index).get<double>();
      }
    }
    const ActuatorState state = actuator_state(geometry, Pose::from_vector(row.pose));
    EXPECT_EQ(S, rate_matrix(geometry, state));
    // S has entries up to 100 in and S^-1 up to ~1/10: products ~ 10, round-off ~ 1e-14.
    EXPECT_EIGEN_NEAR(S * S_inv, Matrix6d::Identity(), 1e-12);
    // D = S^-T A S^-1 is symmetric (exactly, up to the order of the sums: 1e-12 relative).
    EXPECT_LE((D - D.transpose()).cwiseAbs().maxCoeff(), 1e-12 * D.cwiseAbs().maxCoeff());
    Vector6d eigenvalues = json_six(json, "DE");
    const Eigen::SelfAdjointEigenSolver<Matrix6d> solver(D);
    // Eigenvalues of the printed D, to 1e-9 relative of the largest (D ~ 1e5, eps * cond).
    EXPECT_EIGEN_NEAR(eigenvalues, solver.eigenvalues(), 1e-9 * solver.eigenvalues().maxCoeff());
    EXPECT_GT(eigenvalues.minCoeff(), 0.0);  // D is positive definite where S is regular
    EXPECT_EQ(json.at("cond_S").get<double>(), condition_number(S));
    (void)mass;
  }
}

TEST(Jacobian, ASingularRowFailsWithItsMessageAndSIsStillPrinted) {
  // The platform in the base plane (Z = -HGT): every actuator is horizontal, so S's column of
  // vertical velocity is zero and S is singular.
  const std::string input =
      pose_file({Vector6d::Zero(), (Vector6d() << 0, 0, 0, 0, 0, -tmbs_geometry().hgt).finished()});
  const RunResult result = run_tmbs("jacobian -f csv --input " + write_file("singular.csv", input));
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find("1 of 2 rows failed (the first on line 3)"), std::string::npos)
      << result.err;
  const CsvTable table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.text(0, "status"), "ok");
  EXPECT_NE(table.text(1, "status").find("S is singular"), std::string::npos);
  EXPECT_EQ(table.number(1, "S16"), 0.0);
  EXPECT_TRUE(std::isfinite(table.number(1, "S11")));
  EXPECT_TRUE(std::isnan(table.number(1, "Sinv11")));
  EXPECT_TRUE(std::isnan(table.number(1, "DE1")));
}

TEST(Jacobian, TextShowsTheMatricesAsBlocks) {
  const RunResult text = run_tmbs("jacobian -f text --pose 0.349,0,0,0,0,0");
  ASSERT_EQ(text.status, 0) << text.err;
  const RunResult json = run_tmbs("jacobian -f json --pose 0.349,0,0,0,0,0");
  const nlohmann::json row = nlohmann::json::parse(json.out).at(0);
  for (const char* title : {"S MATRIX", "S INVERSE MATRIX", "D MATRIX", "eigenvalues of D"}) {
    EXPECT_NE(text.out.find(title), std::string::npos) << title;
  }
  // Six significant digits of the same numbers.
  EXPECT_NE(text.out.find(fmt::format("{:.6g}", row.at("S11").get<double>())), std::string::npos);
  EXPECT_NE(text.out.find(fmt::format("{:.6g}", row.at("D66").get<double>())), std::string::npos);
  EXPECT_NE(text.out.find(fmt::format("cond(S) = {:.6g}", row.at("cond_S").get<double>())),
            std::string::npos);
}

}  // namespace
}  // namespace tmbs::cli::testing
