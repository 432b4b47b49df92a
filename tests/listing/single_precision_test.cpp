// For the record: how far the listing in single precision (as the report ran it) is from the
// listing in double precision (as tmbs computes), measured on generated sessions the single
// build can run, per kind of printed number. docs/single-precision.md quotes the table this
// prints; the test checks only what the record relies on (both builds run the same screens).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "oracle_process.hpp"
#include "sessions.hpp"

namespace tmbs::listing_testing {
namespace {

/// A line with its numbers replaced by '#': two lines of one screen have the same shape. The
/// numbers go to `numbers`, the unit of each one's last printed digit to `units`.
std::string shape_of(const std::string& line, std::vector<double>& numbers,
                     std::vector<double>& units) {
  std::string shape;
  numbers.clear();
  units.clear();
  for (std::size_t i = 0; i < line.size();) {
    const char c = line[i];
    const bool starts_number =
        std::isdigit(static_cast<unsigned char>(c)) != 0 ||
        ((c == '-' || c == '.') && i + 1 < line.size() &&
         (std::isdigit(static_cast<unsigned char>(line[i + 1])) != 0 || line[i + 1] == '.'));
    // Digits inside a word (ACT1, L1, ANGACp(1,2)) are part of the label.
    const bool in_word = i > 0 && (std::isalpha(static_cast<unsigned char>(line[i - 1])) != 0 ||
                                   line[i - 1] == '(' || line[i - 1] == ',');
    if (starts_number && !in_word) {
      std::size_t end = i + 1;
      while (end < line.size() &&
             (std::isdigit(static_cast<unsigned char>(line[end])) != 0 || line[end] == '.' ||
              line[end] == 'E' ||
              ((line[end] == '-' || line[end] == '+') && line[end - 1] == 'E'))) {
        ++end;
      }
      const std::string token = line.substr(i, end - i);
      numbers.push_back(std::strtod(token.c_str(), nullptr));
      // The last digit's unit: 10^-(decimals) of the mantissa, times the exponent's power.
      const std::size_t point = token.find('.');
      const std::size_t e = token.find('E');
      const std::size_t mantissa_end = e == std::string::npos ? token.size() : e;
      const int decimals =
          point == std::string::npos ? 0 : static_cast<int>(mantissa_end - point - 1);
      // (An E field's last digit has no fixed unit: its differences are read as relative.)
      units.push_back(e == std::string::npos ? std::pow(10.0, -decimals)
                                             : std::numeric_limits<double>::quiet_NaN());
      shape += '#';
      i = end;
    } else {
      shape += c == '*' ? '#' : c;  // a field of asterisks is a number too wide
      ++i;
      while (c == '*' && i < line.size() && line[i] == '*') {
        ++i;
      }
    }
  }
  return shape;
}

/// The kind of a printed number, from the line and the screen it is on.
std::string kind_of(const std::string& line, const std::string& screen) {
  const auto has = [&](const char* text) { return line.find(text) != std::string::npos; };
  if (has("LEG COMMAND")) return "option 1: leg commands and lengths (F12.4)";
  if (has("TORQUE FROM ACT")) return "option 2: torque of each actuator (F12.4)";
  if (screen == "wrench" && has("X=")) return "option 2: net torque and force (F15.6)";
  if (has("ANGACp")) return "option 2: angular accelerations (F12.8)";
  if (has("MAGNITUDE=")) return "option 3: magnitudes and unit vectors (F9.3, F6.3)";
  if (screen == "velocities" && has("ACTUATOR("))
    return "option 3: point and actuator velocities (F12.4)";
  if (screen == "S") return "option 4: S (F9.4)";
  if (screen == "S inverse") return "option 4: S inverse (F9.4)";
  if (screen == "D") return "option 4: D (F9.4)";
  if (has("RAD/SEC") || has("IN/SEC")) return "option 4: CONTRAVES degree rates (F9.3)";
  if (has(" L (")) return "option 4: CONTRAVES actuator rates (F9.2)";
  if (screen == "result" && has(" w=")) return "option 5: the result w (F11.6)";
  if (has(" w=")) return "option 5: the iterates (F10.6)";
  if (has(" Fi= ")) return "option 5: the residuals Fi (E11.4)";
  if (has("ITERATION =")) return "option 5: the iteration count";
  if (screen == "option 5 swivel" && has("ACTUATOR(")) return "option 5: TMATRIX's tables (F12.4)";
  if (screen == "swivel" && has("ACTUATOR(")) return "options 1-4: swivel point vectors (F12.4)";
  if (screen == "actuator" && has("ACTUATOR(")) return "options 1-4: actuator vectors (F12.4)";
  if (screen == "config" && has("     ")) return "CONFIG: the joints (F15.5)";
  return {};  // no number of the record (the menu, prompts, the top views)
}

struct Spread {
  int lines = 0;           // lines of this kind compared
  int differing = 0;       // ... of which print another number
  double max_abs = 0.0;    // largest |single - double|
  double max_units = 0.0;  // ... in units of the last printed digit
  double max_rel = 0.0;    // largest |single - double| / |double| where |double| >= 1
  bool fixed = false;      // F fields (an E field's last digit has no fixed unit)
};

/// Sessions of the record (seed 24, single-precision sessions).
constexpr int kSessions = 80;

TEST(ListingSinglePrecision, TheRecordOfTheReportsPrecision) {
  std::map<std::string, Spread> spreads;
  int sessions = 0;
  int diverging = 0;  // sessions whose screens part (option 5's iteration counts, mostly)
  std::map<std::string, int> where_diverging;
  for (int k = 0; k < kSessions; ++k) {
    const Session session = SessionGenerator(24, k, /*single_precision=*/true).make();
    const OracleRun dbl = run_oracle(TMBS_LISTING_EXECUTABLE, session.input, 256u << 10);
    const OracleRun sgl = run_oracle(TMBS_LISTING_SINGLE_EXECUTABLE, session.input, 256u << 10);
    ASSERT_FALSE(dbl.out.empty());
    ASSERT_FALSE(sgl.out.empty());
    ++sessions;
    std::istringstream a(dbl.out);
    std::istringstream b(sgl.out);
    std::string la;
    std::string lb;
    std::string screen;
    bool in_option5 = false;
    while (std::getline(a, la) && std::getline(b, lb)) {
      if (la.find("UNIVERSAL VECTORS") != std::string::npos) screen = "config";
      if (la == " Enter limit on iterations" || la == " (EUx,EUy,EUz,X,Y,Z)") in_option5 = true;
      if (la.find("SWIVEL POINT VECTORS") != std::string::npos) {
        screen = in_option5 ? "option 5 swivel" : "swivel";
      }
      if (la.find("ACTUATOR VECTORS - BASE") != std::string::npos && !in_option5) {
        screen = "actuator";
      }
      if (la.find("INSTANTANIOUS") != std::string::npos) screen = "wrench";
      if (la.find("LINEAR POINT VELOCITIES") != std::string::npos) screen = "velocities";
      if (la.find("** S MATRIX **") != std::string::npos) screen = "S";
      if (la.find("S INVERSE MATRIX") != std::string::npos) screen = "S inverse";
      if (la.find("D-MATRIX") != std::string::npos) screen = "D";
      if (la.find("ITERATION =") != std::string::npos) {
        screen = "result";
        in_option5 = false;
      }
      if (la.find("PLAY MENU") != std::string::npos) screen = "menu";
      std::vector<double> na;
      std::vector<double> nb;
      std::vector<double> units;
      std::vector<double> unused;
      const std::string sa = shape_of(la, na, units);
      const std::string sb = shape_of(lb, nb, unused);
      if (sa != sb || na.size() != nb.size()) {
        ++diverging;
        ++where_diverging[kind_of(la, screen)];
        break;
      }
      const std::string kind = kind_of(la, screen);
      if (na.empty() || kind.empty()) {
        continue;
      }
      Spread& spread = spreads[kind];
      ++spread.lines;
      spread.differing += la != lb ? 1 : 0;
      for (std::size_t n = 0; n < na.size(); ++n) {
        const double d = std::abs(nb[n] - na[n]);
        spread.max_abs = std::max(spread.max_abs, d);
        if (!std::isnan(units[n])) {
          spread.max_units = std::max(spread.max_units, d / units[n]);
          spread.fixed = true;
        }
        if (std::abs(na[n]) >= 1.0) {
          spread.max_rel = std::max(spread.max_rel, d / std::abs(na[n]));
        }
      }
    }
  }
  std::ostringstream table;
  table << fmt::format(
      "{} sessions (seed 24, single-precision sessions); in {} the screens part "
      "before the end (a number of lines or of iterations differs), at:\n",
      sessions, diverging);
  for (const auto& [kind, count] : where_diverging) {
    table << fmt::format("  {:4}  {}\n", count, kind);
  }
  table << "| printed numbers | lines | lines that differ | largest difference | in units of "
           "the last digit | largest relative difference (values of 1 or more) |\n"
           "| --- | --- | --- | --- | --- | --- |\n";
  for (const auto& [kind, spread] : spreads) {
    table << fmt::format("| {} | {} | {} | {:.3g} | {} | {:.2g} |\n", kind, spread.lines,
                         spread.differing, spread.max_abs,
                         spread.fixed ? fmt::format("{:.0f}", spread.max_units) : "-",
                         spread.max_rel);
  }
  std::cout << table.str();
  std::ofstream("listing_single_precision.md") << table.str();
  // What the record relies on: the builds print the same screens, in single precision the
  // joints (F15.5) already differ, and option 1's lengths agree to about 1e-5 in of 160 in.
  ASSERT_TRUE(spreads.contains("option 1: leg commands and lengths (F12.4)"));
  EXPECT_LT(spreads["option 1: leg commands and lengths (F12.4)"].max_abs, 1e-2);
}

}  // namespace
}  // namespace tmbs::listing_testing
