// Fw.d, Ew.d and Iw against gfortran 12's output for the same values (PRINT '(F12.4)', ...),
// and the port's one departure: a field widens instead of filling with asterisks.

#include "tmbs/menu/fortran_format.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace tmbs::menu {
namespace {

TEST(FortranFormat, FixedPointAsGfortranPrintsIt) {
  EXPECT_EQ(format_f(160.0032867603, 12, 4), "    160.0033");
  EXPECT_EQ(format_f(1e-9, 12, 4), "      0.0000");
  EXPECT_EQ(format_f(-1e-9, 12, 4), "     -0.0000");  // gfortran keeps the sign
  EXPECT_EQ(format_f(-0.0, 12, 4), "     -0.0000");   // gfortran: -0.0000
  EXPECT_EQ(format_f(0.0, 12, 4), "      0.0000");
  EXPECT_EQ(format_f(-0.5, 6, 3), "-0.500");
  EXPECT_EQ(format_f(-0.5, 5, 3), "-.500");  // gfortran drops the optional zero to fit
  EXPECT_EQ(format_f(0.5, 4, 3), ".500");
  EXPECT_EQ(format_f(2.5, 9, 0), "       2.");  // ties to even as gfortran, and the point
  EXPECT_EQ(format_f(3.5, 9, 0), "       4.");
  EXPECT_EQ(format_f(0.125, 9, 2), "     0.12");
  EXPECT_EQ(format_f(0.375, 9, 2), "     0.38");
  EXPECT_EQ(format_f(125.0, 6, 2), "125.00");
}

TEST(FortranFormat, ATooWideNumberWidensTheFieldInsteadOfAsterisks) {
  EXPECT_EQ(format_f(123.456, 6, 3), "123.456");  // gfortran: ******
  EXPECT_EQ(format_f(-1010835.54871, 12, 4), "-1010835.5487");
  EXPECT_EQ(format_f(1e20, 9, 2), "100000000000000000000.00");
}

TEST(FortranFormat, NonFiniteValuesAsGfortranSpellsThem) {
  EXPECT_EQ(format_f(std::numeric_limits<double>::infinity(), 12, 4), "    Infinity");
  EXPECT_EQ(format_f(-std::numeric_limits<double>::infinity(), 12, 4), "   -Infinity");
  EXPECT_EQ(format_f(std::numeric_limits<double>::quiet_NaN(), 12, 4), "         NaN");
  EXPECT_EQ(format_e(std::numeric_limits<double>::quiet_NaN(), 12, 4), "         NaN");
}

TEST(FortranFormat, ExponentFormAsGfortranPrintsIt) {
  EXPECT_EQ(format_e(123.456, 12, 4), "  0.1235E+03");
  EXPECT_EQ(format_e(-1.23456e-10, 12, 4), " -0.1235E-09");
  EXPECT_EQ(format_e(0.0, 12, 4), "  0.0000E+00");
  EXPECT_EQ(format_e(1.5e200, 12, 4), "  0.1500+201");  // three exponent digits drop the E
  EXPECT_EQ(format_e(9.99996, 12, 4), "  0.1000E+02");  // rounding carries into the exponent
  EXPECT_EQ(format_e(0.1, 12, 4), "  0.1000E+00");
  EXPECT_EQ(format_e(-3.638e-12, 11, 4), "-0.3638E-11");
  EXPECT_EQ(format_e(-3.638e-12, 10, 4), "-.3638E-11");
}

TEST(FortranFormat, Integers) {
  EXPECT_EQ(format_i(5, 3), "  5");
  EXPECT_EQ(format_i(-12345, 3), "-12345");
}

TEST(FortranFormat, FixedPointRoundTripsToHalfAUnitInTheLastPlace) {
  std::mt19937_64 random(20261212);  // fixed seed
  std::uniform_real_distribution<double> exponent(-8.0, 8.0);
  std::bernoulli_distribution negative(0.5);
  for (int trial = 0; trial < 2000; ++trial) {
    const double magnitude = std::pow(10.0, exponent(random));
    const double value = negative(random) ? -magnitude : magnitude;
    for (int decimals : {2, 4, 6}) {
      const std::string text = format_f(value, 12, decimals);
      ASSERT_GE(text.size(), 12U);
      const double back = std::stod(text);
      // Half a unit in the last place, plus the binary rounding of the printed decimal.
      const double tolerance = 0.5 * std::pow(10.0, -decimals) * (1 + 1e-12) +
                               4 * std::numeric_limits<double>::epsilon() * magnitude;
      EXPECT_NEAR(back, value, tolerance) << text << " trial " << trial;
      EXPECT_EQ(text.find('*'), std::string::npos);
    }
    const std::string e_text = format_e(value, 12, 4);
    EXPECT_NEAR(std::stod(e_text), value, 0.5e-4 * magnitude * 10 * (1 + 1e-9)) << e_text;
  }
}

}  // namespace
}  // namespace tmbs::menu
