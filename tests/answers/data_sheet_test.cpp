// The data sheet says what it computes: one force sign convention (a positive force pushes,
// the actuator extending against its load), a payload that is not positive a failed row with
// its reason, the force and torque capacities with the platform's weight held and, labelled,
// without it, and the mass of jacobian's D named in its output (the platform's).

// GCC 12 warns falsely (-Wrestrict) in std::string's operator+ of a literal and a temporary
// when it inlines it here; the warning is off for this file (before <string> is included).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "answers_support.hpp"

namespace tmbs::cli::testing {
namespace {

std::size_t sheet_row(const CsvTable& table, const std::string& dof) {
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    if (table.text(r, "dof") == dof) {
      return r;
    }
  }
  ADD_FAILURE() << "no row " << dof;
  return 0;
}

TEST(DataSheet, OneForceSignConventionInTheHelpAndTheMessages) {
  const RunResult help = run_tmbs("workspace --help");
  EXPECT_EQ(help.err.find("compression negative") + help.out.find("compression negative"),
            2 * std::string::npos);
  EXPECT_NE(help.out.find("positive pushes"), std::string::npos) << help.out;
  const RunResult bad = run_tmbs("workspace --stroke 130,190 --force 5000,30000");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("a positive force pushes"), std::string::npos) << bad.err;
  // The convention the numbers follow: hold pushes up (every Q positive at neutral), and the
  // payload is what a larger push allows.
  const RunResult hold = run_tmbs("hold -f csv");
  const CsvTable forces = parse_csv(hold.out);
  for (int i = 1; i <= 6; ++i) {
    EXPECT_GT(forces.number(0, "Q" + std::to_string(i)), 0.0);
  }
}

TEST(DataSheet, APayloadThatCannotBeHeldIsAFailedRowWithItsReason) {
  // Generated force limits whose largest push cannot hold the platform (max_force below the
  // hold forces) and some that can: the payload row fails exactly when it is not positive.
  const RunResult hold = run_tmbs("hold -f csv");
  const CsvTable held = parse_csv(hold.out);
  double largest_hold = 0.0;
  for (int i = 1; i <= 6; ++i) {
    largest_hold = std::max(largest_hold, held.number(0, "Q" + std::to_string(i)));
  }
  for (const double max_force :
       {0.5 * largest_hold, 0.9 * largest_hold, 5000.0, 1.2 * largest_hold, 40000.0}) {
    const std::string limits = "--stroke 130,190 --force -30000," + shortest(max_force);
    const RunResult csv = run_tmbs("workspace -f csv " + limits);
    const CsvTable table = parse_csv(csv.out);
    const std::size_t payload = sheet_row(table, "payload");
    // The payload of the free capacity: max FZ without the weight, less the weight, as the
    // hold forces scale (hold's Q for a heavier platform), independent of the held columns.
    const double weight = 192.0 * 32.2 * 12.0;
    const double free_max = table.number(sheet_row(table, "Z"), "force_max_no_weight");
    const double payload_lb = free_max - weight;
    if (payload_lb > 0.0) {
      EXPECT_EQ(csv.status, 0) << limits << csv.err;
      EXPECT_EQ(table.text(payload, "status"), "ok");
      EXPECT_TRUE(close(table.number(payload, "force_max"), payload_lb, 1e-9)) << limits;
    } else {
      EXPECT_EQ(csv.status, 1) << limits;
      EXPECT_EQ(table.text(payload, "force_max"), "");
      EXPECT_NE(table.text(payload, "status").find("no payload: the force limits hold at most"),
                std::string::npos)
          << table.text(payload, "status");
      const RunResult text = run_tmbs("workspace -f text " + limits);
      EXPECT_EQ(text.status, 1);
      EXPECT_NE(text.out.find("Payload held at rest: none:"), std::string::npos) << text.out;
    }
  }
  // A force range whose payload comes out negative (-50,615 lb): not a payload with status ok.
  const RunResult example = run_tmbs("workspace -f csv --stroke 130,190 --force -30000,5000");
  EXPECT_EQ(example.status, 1);
  EXPECT_EQ(parse_csv(example.out).text(sheet_row(parse_csv(example.out), "payload"), "force_max"),
            "");
}

TEST(DataSheet, CapacitiesWithTheWeightHeldAndWithoutIt) {
  for (const std::string force : {"-40000,40000", "-20000,60000", "-50000,25000"}) {
    const RunResult csv = run_tmbs("workspace -f csv --stroke 130,190 --force " + force);
    ASSERT_EQ(csv.status, 0) << csv.err;
    const CsvTable table = parse_csv(csv.out);
    const double weight = 192.0 * 32.2 * 12.0;  // mass_dynamics g [lb]
    // Heave: holding the weight takes W of the push: the range shifts down by W exactly.
    const std::size_t z = sheet_row(table, "Z");
    EXPECT_TRUE(
        close(table.number(z, "force_max"), table.number(z, "force_max_no_weight") - weight, 1e-9));
    EXPECT_TRUE(
        close(table.number(z, "force_min"), table.number(z, "force_min_no_weight") - weight, 1e-9));
    // Every direction: holding the weight is possible (f = 0 feasible), so 0 is in the range.
    for (const std::string dof : {"EUx", "EUy", "EUz", "X", "Y", "Z"}) {
      const std::size_t r = sheet_row(table, dof);
      EXPECT_LE(table.number(r, "force_min"), 0.0) << dof;
      EXPECT_GE(table.number(r, "force_max"), 0.0) << dof;
    }
  }
  // The README's sheet: Z +-188,591 lb without the weight, -262,780 .. +114,402 with it.
  const RunResult text = run_tmbs("workspace -f text --stroke 130,190 --force -40000,40000");
  EXPECT_NE(text.out.find("weight held"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("without the weight"), std::string::npos) << text.out;
  const CsvTable table =
      parse_csv(run_tmbs("workspace -f csv --stroke 130,190 --force -40000,40000").out);
  const std::size_t z = sheet_row(table, "Z");
  EXPECT_NEAR(table.number(z, "force_max_no_weight"), 188591.0, 1.0);
  EXPECT_NEAR(table.number(z, "force_min"), -262780.0, 1.0);
  EXPECT_NEAR(table.number(z, "force_max"), 114402.0, 1.0);
}

/// D = S^-T diag(Ix, Iy, Iz, m, m, m) S^-1 (Eq 40-43), from the printed S^-1.
Eigen::Matrix<double, 6, 6> d_from(const CsvTable& table, double mass) {
  Eigen::Matrix<double, 6, 6> s_inv;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      s_inv(i, j) = table.number(0, fmt::format("Sinv{}{}", i + 1, j + 1));
    }
  }
  Eigen::Matrix<double, 6, 1> diagonal;
  diagonal << 59000.0, 59000.0, 118000.0, mass, mass, mass;
  return s_inv.transpose() * diagonal.asDiagonal() * s_inv;
}

TEST(DataSheet, JacobianNamesTheMassOfD) {
  for (const double mass : {192.0, 300.0, 468.75}) {
    const std::string config =
        tmbs_config("mass.toml", "", "mass_dynamics = 192.0", "mass_dynamics = " + shortest(mass));
    const RunResult run =
        run_tmbs("jacobian -f csv --config " + config + " --pose 0.1,-0.05,0.2,3,-2,5");
    ASSERT_EQ(run.status, 0) << run.err;
    const CsvTable table = parse_csv(run.out);
    EXPECT_EQ(table.number(0, "D_mass"), mass);
    const Eigen::Matrix<double, 6, 6> expected = d_from(table, mass);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        // The product of printed round-trip numbers: round-off of a 6x6 product, 1e-12 of
        // its largest entry.
        EXPECT_NEAR(table.number(0, fmt::format("D{}{}", i + 1, j + 1)), expected(i, j),
                    1e-12 * expected.cwiseAbs().maxCoeff())
            << mass << " D" << i + 1 << j + 1;
      }
    }
  }
  const RunResult text = run_tmbs("jacobian -f text --pose 0,0,0,0,0,0");
  EXPECT_NE(text.out.find("platform's mass m = 192 lb s^2/in"), std::string::npos) << text.out;
}

}  // namespace
}  // namespace tmbs::cli::testing
