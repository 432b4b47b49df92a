// The batch commands run as a user runs them: the built tmbs with arguments and files.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "cli_support.hpp"
#include "eigen_testing.hpp"
#include "tmbs/config/config.hpp"
#include "tmbs/forward_kinematics.hpp"
#include "tmbs/jacobian.hpp"
#include "tmbs/kinematics.hpp"
#include "tmbs/statics.hpp"

namespace tmbs::cli::testing {
namespace {

/// Removes the scratch folder when the test program ends.
const struct ScratchCleanup {
  ~ScratchCleanup() {
    std::error_code ignored;
    const std::string dir = scratch_dir_path();
    if (dir != "/tmp") {
      std::filesystem::remove_all(dir, ignored);
    }
  }
} kScratchCleanup;

const std::array<const char*, 6> kPoseNames = {"EUx", "EUy", "EUz", "X", "Y", "Z"};

/// Report Table 5-2: poses and their lengths to one decimal.
struct Table52Row {
  Vector6d pose;
  Vector6d length;
};
std::vector<Table52Row> table_5_2() {
  Vector6d neutral = Vector6d::Zero();
  Vector6d roll = Vector6d::Zero();
  roll(0) = 0.349;
  Vector6d heave = Vector6d::Zero();
  heave(5) = 30.0;
  Vector6d neutral_length = Vector6d::Constant(160.0);
  Vector6d roll_length;
  roll_length << 136.6, 137.9, 157.9, 162.7, 186.1, 180.9;
  return {{neutral, neutral_length}, {roll, roll_length}, {heave, Vector6d::Constant(184.5)}};
}

std::string csv_of(const Vector6d& values) {
  return fmt::format("{},{},{},{},{},{}", values(0), values(1), values(2), values(3), values(4),
                     values(5));
}

std::string pose_file(const std::vector<Vector6d>& poses) {
  std::string text = "EUx,EUy,EUz,X,Y,Z\n";
  for (const Vector6d& pose : poses) {
    text += csv_of(pose) + "\n";
  }
  return text;
}

Vector6d row_vector(const CsvTable& table, std::size_t row, const std::string& prefix,
                    int first = 1) {
  Vector6d values;
  for (int k = 0; k < 6; ++k) {
    values(k) = table.number(row, prefix + std::to_string(first + k));
  }
  return values;
}

Vector6d row_pose(const CsvTable& table, std::size_t row) {
  Vector6d pose;
  for (int k = 0; k < 6; ++k) {
    pose(k) = table.number(row, kPoseNames[static_cast<std::size_t>(k)]);
  }
  return pose;
}

Vector6d json_six(const nlohmann::json& row, const std::string& prefix) {
  Vector6d values;
  for (int k = 0; k < 6; ++k) {
    values(k) = row.at(prefix + std::to_string(k + 1)).get<double>();
  }
  return values;
}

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

// --- tmbs pose -------------------------------------------------------------------------------

TEST(PoseFromLengths, Table52LengthsGiveTheirPoses) {
  const Geometry geometry = tmbs_geometry();
  for (const Table52Row& row : table_5_2()) {
    for (const char* format : {"csv", "json"}) {
      const RunResult result =
          run_tmbs(fmt::format("pose -f {} --lengths {}", format, csv_of(row.length)));
      ASSERT_EQ(result.status, 0) << result.err;
      Vector6d pose;
      if (std::string(format) == "csv") {
        const CsvTable table = parse_csv(result.out);
        pose = row_pose(table, 0);
        EXPECT_EQ(table.text(0, "converged"), "true");
      } else {
        const nlohmann::json json = nlohmann::json::parse(result.out).at(0);
        for (int k = 0; k < 6; ++k) {
          pose(k) = json.at(kPoseNames[static_cast<std::size_t>(k)]).get<double>();
        }
        EXPECT_EQ(json.at("converged"), true);
        EXPECT_LE(json.at("iterations").get<int>(), 10);
      }
      // Round trip: the pose's lengths are the given ones (Newton-Raphson to 1e-12 steps; the
      // residual of |L|^2 ~ 3e4 in^2 is round-off, lengths to ~1e-12 in).
      EXPECT_EIGEN_NEAR(actuator_lengths(geometry, Pose::from_vector(pose)), row.length, 1e-9);
      // The table's lengths are rounded to 0.05 in; over levers of ~100 in that moves the pose
      // by ~1e-3 rad and ~0.1 in.
      EXPECT_EIGEN_NEAR(pose.head<3>(), row.pose.head<3>(), 2e-3);
      EXPECT_EIGEN_NEAR(pose.tail<3>(), row.pose.tail<3>(), 0.2);
    }
  }
}

TEST(PoseFromLengths, TextFormatAndFixedIterationCount) {
  const RunResult text = run_tmbs("pose -f text --lengths 160,160,160,160,160,160");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("iterations"), std::string::npos);
  EXPECT_NE(text.out.find("yes"), std::string::npos);
  const RunResult fixed =
      run_tmbs("pose -f csv --iterations 2 --lengths 136.6,137.9,157.9,162.7,186.1,180.9");
  // Two updates do not reach 1e-12, so the row is not converged and therefore not ok.
  EXPECT_EQ(fixed.status, 1) << fixed.err;
  const CsvTable table = parse_csv(fixed.out);
  EXPECT_EQ(table.number(0, "iterations"), 2.0);
  EXPECT_EQ(table.text(0, "converged"), "false");
  EXPECT_EQ(table.text(0, "status"), "no pose: did not converge after 2 iterations");
  EXPECT_TRUE(std::isnan(table.number(0, "EUx")));  // a failed row has no pose
}

TEST(PoseFromLengths, AnUnreachableRowFailsAndTheOtherRowsAreStillRight) {
  const Geometry geometry = tmbs_geometry();
  const Vector6d roll = table_5_2()[1].pose;
  const Vector6d heave = table_5_2()[2].pose;
  const Vector6d roll_length = actuator_lengths(geometry, Pose::from_vector(roll));
  const Vector6d heave_length = actuator_lengths(geometry, Pose::from_vector(heave));
  const std::string input = "L1,L2,L3,L4,L5,L6\n" + csv_of(roll_length) +
                            "\n1000,160,160,160,160,160\n" + csv_of(heave_length) + "\n";
  const RunResult result = run_tmbs("pose -f csv --input " + write_file("unreachable.csv", input));
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find("the first on line 3"), std::string::npos) << result.err;
  const CsvTable table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), 3u);
  EXPECT_EQ(table.text(1, "converged"), "false");
  EXPECT_NE(table.text(1, "status").find("no pose"), std::string::npos);
  EXPECT_TRUE(std::isnan(table.number(1, "EUx")));  // a failed row has no pose
  // L1 - L2 = 840 in breaks the triangle inequality of the joints, so the row is refused
  // before any iteration.
  EXPECT_NE(table.text(1, "status").find("L1 - L2 = 840 in exceeds"), std::string::npos);
  EXPECT_EQ(table.number(1, "iterations"), 0.0);
  // Exact lengths: the poses come back to Newton-Raphson's round-off (1e-12 steps; 1e-10 rad
  // and in allows for the conditioning of T, rcond ~ 1e-3).
  EXPECT_EIGEN_NEAR(row_pose(table, 0), roll, 1e-10);
  EXPECT_EIGEN_NEAR(row_pose(table, 2), heave, 1e-10);
  EXPECT_EQ(table.text(2, "status"), "ok");
}

TEST(PoseFromLengths, OptionsAreChecked) {
  EXPECT_EQ(run_tmbs("pose --lengths 160,160,160,160,160").status, 2);
  EXPECT_EQ(run_tmbs("pose --lengths 160,160,160,160,160,160 --tolerance 0").status, 2);
  EXPECT_EQ(run_tmbs("pose --lengths 160,160,160,160,160,160 --tolerance 1,2").status, 2);
  EXPECT_EQ(run_tmbs("pose --lengths 160,160,160,160,160,160 --max-iterations 0").status, 2);
  EXPECT_EQ(
      run_tmbs("pose --lengths 160,160,160,160,160,160 --iterations 3 --max-iterations 5").status,
      2);
  const RunResult six = run_tmbs(
      "pose -f csv --lengths 160,160,160,160,160,160 --tolerance 1e-9,1e-9,1e-9,1e-6,1e-6,1e-6 "
      "--initial-guess 0.01,0,0,0,0,1");
  EXPECT_EQ(six.status, 0) << six.err;
}

TEST(PoseFromLengths, ATrajectoryOfTenThousandRowsPipedFromLengthsComesBack) {
  // A smooth trajectory through the workspace, fixed seed for the phases.
  std::mt19937 random(20261212);
  std::uniform_real_distribution<double> phase(0.0, 6.283185307179586);
  Vector6d phases;
  for (int k = 0; k < 6; ++k) {
    phases(k) = phase(random);
  }
  const Vector6d amplitude = (Vector6d() << 0.3, 0.25, 0.4, 20.0, 20.0, 25.0).finished();
  constexpr int kRows = 10000;
  std::vector<Vector6d> poses;
  poses.reserve(kRows);
  for (int n = 0; n < kRows; ++n) {
    const double t = 0.01 * n;
    Vector6d pose;
    for (int k = 0; k < 6; ++k) {
      pose(k) = amplitude(k) * std::sin((0.3 + 0.1 * k) * t + phases(k));
    }
    poses.push_back(pose);
  }
  const std::string path = write_file("trajectory.csv", pose_file(poses));
  const RunResult result = run_tmbs("lengths -f csv --input '" + path + "' | '" +
                                    std::string(TMBS_EXECUTABLE) + "' pose -f csv --input -");
  ASSERT_EQ(result.status, 0) << result.err;
  ASSERT_TRUE(result.err.empty()) << result.err;  // neither command complained
  const CsvTable table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), static_cast<std::size_t>(kRows));
  double max_angle_error = 0.0;
  double max_offset_error = 0.0;
  double max_iterations = 0.0;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const Vector6d pose = row_pose(table, r);
    // The input pose passes through lengths and pose as in_EUx ... in_Z.
    Vector6d passed;
    for (int k = 0; k < 6; ++k) {
      passed(k) = table.number(r, std::string("in_") + kPoseNames[static_cast<std::size_t>(k)]);
    }
    ASSERT_EQ(passed, poses[r]);
    max_angle_error = std::max(max_angle_error, (pose - poses[r]).head<3>().cwiseAbs().maxCoeff());
    max_offset_error =
        std::max(max_offset_error, (pose - poses[r]).tail<3>().cwiseAbs().maxCoeff());
    if (r > 0) {  // the first row starts from the original guess
      max_iterations = std::max(max_iterations, table.number(r, "iterations"));
    }
  }
  RecordProperty("max_angle_error_rad", fmt::format("{:.3g}", max_angle_error));
  RecordProperty("max_offset_error_in", fmt::format("{:.3g}", max_offset_error));
  std::cout << fmt::format(
      "{} rows: max error {:.3g} rad, {:.3g} in; warm starts need at most "
      "{} iterations\n",
      kRows, max_angle_error, max_offset_error, max_iterations);
  // The lengths pass between the commands exactly; the pose is Newton-Raphson's converged
  // iterate (updates below 1e-12), so the error is round-off amplified by the conditioning of
  // T (cond ~ 1e3): 1e-10 rad and in leave a margin of 100.
  EXPECT_LE(max_angle_error, 1e-10);
  EXPECT_LE(max_offset_error, 1e-10);
  // Warm starts from the previous row (steps of 0.01 s, under 0.01 rad and 0.3 in) converge
  // quadratically in a few updates; the original guess needs about six.
  EXPECT_LE(max_iterations, 4.0);
}

// --- input errors ----------------------------------------------------------------------------

TEST(BadInput, BadRowsGiveStatusTwoWithTheLineAndKeepTheRowsBefore) {
  struct Case {
    const char* what;
    const char* bad_row;
    const char* message;
  };
  const Case cases[] = {
      {"not a number", "0,abc,0,0,0,0", "line 4, column EUy: \"abc\" is not a number"},
      {"too few fields", "0,0,0,0,0", "line 4: 5 fields, but the header has 6 columns"},
      {"too many fields", "0,0,0,0,0,0,0", "line 4: 7 fields, but the header has 6 columns"},
      {"empty field", "0,0,0,0,,0", "line 4, column Y: is empty"},
  };
  for (const Case& test : cases) {
    const std::string input = std::string("EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0\n# comment\n") +
                              test.bad_row + "\n0,0,0,0,0,0\n";
    const RunResult result = run_tmbs("lengths -f csv -i -", input);
    EXPECT_EQ(result.status, 2) << test.what;
    EXPECT_NE(result.err.find(test.message), std::string::npos) << test.what << ": " << result.err;
    EXPECT_EQ(parse_csv(result.out).rows.size(), 1u) << test.what;
  }
  // nan and inf, as tmbs writes a failed row's numbers, make a failed row: the rest still runs.
  for (const char* bad_row : {"0,0,nan,0,0,0", "0,0,0,inf,0,0"}) {
    const RunResult result =
        run_tmbs("lengths -f csv -i -",
                 std::string("EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0\n") + bad_row + "\n0,0,0,0,0,0\n");
    EXPECT_EQ(result.status, 1) << bad_row;
    const CsvTable table = parse_csv(result.out);
    ASSERT_EQ(table.rows.size(), 3u) << bad_row;
    EXPECT_NE(table.text(1, "status"), "ok");
    EXPECT_EQ(table.text(2, "status"), "ok");
  }
  // JSON stays a valid document when a bad row stops the run.
  const RunResult json = run_tmbs("lengths -f json -i -", "EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0\nx\n");
  EXPECT_EQ(json.status, 2);
  EXPECT_EQ(nlohmann::json::parse(json.out).size(), 1u);
}

TEST(BadInput, UsageErrorsGiveStatusTwoAndAMessage) {
  struct Case {
    const char* arguments;
    const char* message;
  };
  const Case cases[] = {
      {"lengths", "give --pose or --input FILE"},
      {"lengths --pose 1,2,3", "--pose: expected 6 numbers, found 3"},
      {"lengths --pose 0,0,0,0,0,x", "--pose: value 6 \"x\" is not a number"},
      {"lengths --pose 0,0,0,0,0,0 --format xml", "--format"},
      {"lengths --input /nonexistent.csv", "cannot open input \"/nonexistent.csv\""},
      {"wrench --pose 0,0,0,0,0,0", "give --forces or --input FILE"},
      {"rates --pose 0,0,0,0,0,0", "give --rates or --input FILE"},
      {"lengths --bogus", "bogus"},
  };
  for (const Case& test : cases) {
    const RunResult result = run_tmbs(test.arguments);
    EXPECT_EQ(result.status, 2) << test.arguments;
    EXPECT_NE(result.err.find(test.message), std::string::npos)
        << test.arguments << ": " << result.err;
    EXPECT_TRUE(result.out.empty()) << test.arguments;
  }
}

TEST(BadInput, HeaderProblemsAreNamed) {
  const RunResult missing = run_tmbs("pose -i -", "L1,L2,L3,L4,L5\n1,2,3,4,5\n");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("the header has no column L6"), std::string::npos) << missing.err;
  const RunResult none = run_tmbs("pose -i -", "# nothing\n");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("no header row"), std::string::npos) << none.err;
  const RunResult both = run_tmbs("wrench -i - --forces 1,1,1,1,1,1",
                                  "EUx,EUy,EUz,X,Y,Z,Q1,Q2,Q3,Q4,Q5,Q6\n0,0,0,0,0,0,1,1,1,1,1,1\n");
  EXPECT_EQ(both.status, 2);
  EXPECT_NE(both.err.find("give one or the other"), std::string::npos) << both.err;
  // An option supplies a group that the file lacks: constant forces over a file of poses.
  const RunResult constant =
      run_tmbs("wrench -f csv -i - --forces 1,1,1,1,1,1", "EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0\n");
  EXPECT_EQ(constant.status, 0) << constant.err;
  EXPECT_EQ(parse_csv(constant.out).number(0, "Q6"), 1.0);
}

TEST(Help, EverySubcommandHasAWorkedExample) {
  for (const char* command : {"lengths", "wrench", "rates", "jacobian", "pose"}) {
    const RunResult result = run_tmbs(std::string(command) + " --help");
    EXPECT_EQ(result.status, 0) << command;
    EXPECT_NE(result.out.find("Example"), std::string::npos) << command;
    EXPECT_NE(result.out.find(std::string("tmbs ") + command + " --"), std::string::npos)
        << command;
  }
}

// --- configuration files ---------------------------------------------------------------------

std::string scaled_tmbs_toml() {
  // The TMBS scaled by two: radii, HGT and DNEUTRAL doubled, CONFIG's half angles kept.
  return "[geometry]\nhgt = 251.45999999999998\ndneutral = 320.0066\n"
         "[geometry.circles]\nbase_radius = 250.0\nplatform_radius = 200.0\n"
         "base_half_angle_deg = 4.1288687\nplatform_half_angle_deg = 5.1636072\n"
         "base_start_angle_deg = 0.0\nplatform_start_angle_deg = -60.0\n"
         "[mass]\ninertia = [59000.0, 59000.0, 118000.0]\nmass_menu = 468.75\n"
         "mass_dynamics = 192.0\ngravity = 386.40000000000003\n";
}

TEST(ConfigOption, AScaledTmbsHasExactlyTwiceTheLengthsBeforeOrAfterTheSubcommand) {
  const std::string config = write_file("scaled.toml", scaled_tmbs_toml());
  const Vector6d pose = (Vector6d() << 0.1, -0.2, 0.3, 4.0, -5.0, 6.0).finished();
  const Vector6d doubled = (Vector6d() << 0.1, -0.2, 0.3, 8.0, -10.0, 12.0).finished();
  const CsvTable tmbs = parse_csv(run_tmbs("lengths -f csv --pose " + csv_of(pose)).out);
  for (const std::string& arguments :
       {"--config " + config + " lengths -f csv --pose " + csv_of(doubled),
        "lengths --config " + config + " -f csv --pose " + csv_of(doubled)}) {
    const RunResult result = run_tmbs(arguments);
    ASSERT_EQ(result.status, 0) << result.err;
    // Scaling by a power of two is exact in binary floating point.
    EXPECT_EQ(row_vector(parse_csv(result.out), 0, "L"), 2.0 * row_vector(tmbs, 0, "L"));
  }
}

TEST(ConfigOption, DataTmbsTomlGivesTheSameOutputAsTheDefault) {
  const std::string data = std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml";
  for (const char* command : {"jacobian --pose 0.349,0,0,0,0,30",
                              "pose --lengths 150,160,170,"
                              "160,150,170"}) {
    const RunResult with_file = run_tmbs(fmt::format("{} -f csv --config {}", command, data));
    const RunResult embedded = run_tmbs(fmt::format("{} -f csv", command));
    EXPECT_EQ(with_file.status, 0) << with_file.err;
    EXPECT_EQ(with_file.out, embedded.out);
  }
}

TEST(ConfigOption, InvalidConfigurationsGiveStatusTwoAndNameTheKey) {
  std::string unknown = scaled_tmbs_toml();
  unknown.insert(unknown.find("gravity"), "gravty = 1.0\n");
  std::string bad_type = scaled_tmbs_toml();
  bad_type.replace(bad_type.find("320.0066"), 8, "[1, 2]");
  const std::pair<std::string, std::string> cases[] = {
      {unknown, "key 'mass.gravty': unknown key"},
      {bad_type, "key 'geometry.dneutral': expected a number, found an array"},
      {"geometry = 1\n", "key 'geometry': expected a table"},
  };
  for (const auto& [text, message] : cases) {
    const std::string path = write_file("invalid.toml", text);
    for (const std::string& arguments :
         {"--config " + path + " lengths --pose 0,0,0,0,0,0", "menu --config " + path}) {
      const RunResult result = run_tmbs(arguments);
      EXPECT_EQ(result.status, 2) << arguments;
      EXPECT_NE(result.err.find(message), std::string::npos) << result.err;
      EXPECT_NE(result.err.find(path), std::string::npos) << result.err;
    }
  }
  const RunResult missing = run_tmbs("--config /nonexistent.toml lengths --pose 0,0,0,0,0,0");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("cannot read configuration file \"/nonexistent.toml\""),
            std::string::npos);
}

TEST(ConfigOption, PosesOutsideTheStrokeLimitsAreFlaggedPerRow) {
  std::string text = read_file(std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml");
  // The stroke table belongs to [geometry]: insert it before [mass].
  text.insert(text.find("[mass]"), "[geometry.stroke]\nmin_length = 140.0\nmax_length = 182.0\n");
  const std::string config = write_file("stroke.toml", text);
  std::vector<Vector6d> poses;
  for (const Table52Row& row : table_5_2()) {
    poses.push_back(row.pose);
  }
  const RunResult result = run_tmbs("lengths -f csv --config " + config + " --input " +
                                    write_file("stroke-poses.csv", pose_file(poses)));
  // A limit given to a computing command: a row outside it is not ok, exit status 1.
  EXPECT_EQ(result.status, 1) << result.err;
  const CsvTable table = parse_csv(result.out);
  ASSERT_EQ(table.rows.size(), 3u);
  EXPECT_EQ(table.text(0, "within_stroke"), "true");   // 160.0 x 6
  EXPECT_EQ(table.text(1, "within_stroke"), "false");  // 136.6 < 140 and 186.1 > 182
  EXPECT_EQ(table.text(2, "within_stroke"), "false");  // 184.5 > 182
  EXPECT_EQ(table.text(0, "status"), "ok");
  EXPECT_NE(table.text(1, "status").find("L1 = 136.602 < min_length 140 in"), std::string::npos)
      << table.text(1, "status");
  // Every command that takes a pose flags it; pose flags the given lengths.
  for (const char* command :
       {"wrench --forces 1,1,1,1,1,1 --pose 0.349,0,0,0,0,0",
        "rates --rates 0,0,0,0,0,1 --pose 0.349,0,0,0,0,0", "jacobian --pose 0.349,0,0,0,0,0",
        "pose --lengths 136.6,137.9,157.9,162.7,186.1,180.9"}) {
    const RunResult flagged = run_tmbs(fmt::format("{} -f csv --config {}", command, config));
    EXPECT_EQ(flagged.status, 1) << command << ": " << flagged.err;
    EXPECT_EQ(parse_csv(flagged.out).text(0, "within_stroke"), "false") << command;
    EXPECT_NE(parse_csv(flagged.out).text(0, "status").find("outside the stroke"),
              std::string::npos)
        << command;
  }
}

}  // namespace
}  // namespace tmbs::cli::testing

namespace tmbs::cli::testing {
namespace {

TEST(BadOutput, AFullDiskIsAnErrorNotSilentLoss) {
  const std::string command = std::string("'") + TMBS_EXECUTABLE +
                              "' lengths --pose 0,0,0,0,0,0 -f csv > /dev/full 2> '" +
                              scratch_dir() + "/full.txt'";
  const int raw = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2);
  EXPECT_NE(read_file(scratch_dir() + "/full.txt").find("cannot write the output"),
            std::string::npos);
}

TEST(BadOutput, AnInputErrorAfterAFailedWriteReportsTheWriteAndCountsNoRows) {
  // Two good rows, then a bad number: the rows before it never reach /dev/full, so the
  // message must be the failed write, not "(2 rows written before it)".
  const std::string input =
      write_file("bad_after_two.csv", "EUx,EUy,EUz,X,Y,Z\n0,0,0,0,0,0\n0,0,0,1,0,0\n0,0,x,0,0,0\n");
  const std::string command = std::string("'") + TMBS_EXECUTABLE + "' lengths --input '" + input +
                              "' -f json > /dev/full 2> '" + scratch_dir() + "/full_input.txt'";
  const int raw = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2);
  const std::string message = read_file(scratch_dir() + "/full_input.txt");
  EXPECT_NE(message.find("cannot write the output"), std::string::npos) << message;
  EXPECT_EQ(message.find("written before it"), std::string::npos) << message;
}

}  // namespace
}  // namespace tmbs::cli::testing
