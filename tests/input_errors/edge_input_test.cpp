// Bad and absurd input to the menu and its reader, and the resource bounds of the readers:
// the menu at a singular S, an overflowing pose, the mirror solution below the base, extreme
// numbers, a line that never ends, and a configuration file of megabytes.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <streambuf>
#include <string>
#include <variant>

#include "singular_screen.hpp"
#include "tmbs/config/config.hpp"
#include "tmbs/menu/list_directed.hpp"
#include "tmbs/menu/menu.hpp"

namespace tmbs::menu {
namespace {

struct Session {
  int status;
  std::string out;
  std::string err;
};

Session run(std::istream& in, bool interactive) {
  std::ostringstream out;
  std::ostringstream err;
  MenuOptions options{.config = default_platform(), .pauses = false, .interactive = interactive};
  const int status = run_menu(in, out, err, options);
  return {status, out.str(), err.str()};
}

Session run(const std::string& input, bool interactive = false) {
  std::istringstream in(input);
  return run(in, interactive);
}

/// An input that never ends and never ends a line: `fill` forever. Counts the bytes taken.
class EndlessLine : public std::streambuf {
 public:
  explicit EndlessLine(char fill) { buffer_.fill(fill); }
  std::size_t bytes_taken() const { return taken_; }

 protected:
  int_type underflow() override {
    taken_ += buffer_.size();
    setg(buffer_.data(), buffer_.data(), buffer_.data() + buffer_.size());
    return traits_type::to_int_type(buffer_[0]);
  }

 private:
  std::array<char, 1 << 16> buffer_{};
  std::size_t taken_ = 0;
};

// --- the menu at numerical edges -------------------------------------------------------------

TEST(EdgeMenu, OptionFourAtTheSingularityShowsTheConditionNumberAndRefusesSInverseAndD) {
  // EUz = 90 deg is a singularity of the TMBS's rate matrix (det S changes sign there).
  const Session s = run("4\n0,0,1.5707963267948966\n0,0,0\n6\n");
  EXPECT_EQ(s.status, 0);
  testing::expect_singular_s_screen(s.out);
  EXPECT_EQ(s.out.find("S INVERSE MATRIX"), std::string::npos);
  EXPECT_EQ(s.out.find("D MATRIX"), std::string::npos);
  EXPECT_EQ(s.out.find("NaN"), std::string::npos);
  EXPECT_EQ(s.err, "");
}

TEST(EdgeMenu, OptionFourNearButOutsideTheThresholdShowsSInverse) {
  // 1e-4 rad from the singularity cond(S) is ~1e6: a valid, if large, inverse.
  const Session s = run("4\n0,0,1.5707\n0,0,0\n3\n6\n");
  EXPECT_EQ(s.status, 0);
  EXPECT_EQ(s.out.find("SINGULAR"), std::string::npos);
  EXPECT_NE(s.out.find("S INVERSE MATRIX"), std::string::npos);
}

TEST(EdgeMenu, APoseWhoseLengthsOverflowIsReportedInWordsNotAsInfinity) {
  // |L|^2 overflows beyond offsets of about 1e154 in.
  for (const std::string input : {"1\n0,0,0\n1e308,0,0\n6\n", "2\n0,0,0\n0,0,1e200\n6*1000\n6\n"}) {
    const Session s = run(input);
    EXPECT_EQ(s.status, 0) << input;
    EXPECT_EQ(s.err, "") << input;
    EXPECT_NE(s.out.find("THE NUMBERS OVERFLOW AT THIS INPUT"), std::string::npos) << input;
    EXPECT_EQ(s.out.find("Infinity"), std::string::npos) << input;
    EXPECT_EQ(s.out.find("ACTUATOR LEG COMMAND"), std::string::npos) << input;
  }
}

TEST(EdgeMenu, ExtremeButFiniteAnswersAreAccepted) {
  // -0, a denormal angle and 1e308 as an angle (sin and cos reduce it exactly) are numbers.
  const Session s = run("1\n-0.,4.9e-324,1e308\n-0,0,0\n6\n");
  EXPECT_EQ(s.status, 0);
  EXPECT_EQ(s.err, "");
  EXPECT_NE(s.out.find("ACTUATOR LEG COMMAND L6"), std::string::npos);
  EXPECT_EQ(s.out.find("Infinity"), std::string::npos);
  EXPECT_EQ(s.out.find("NaN"), std::string::npos);
}

TEST(EdgeMenu, UnreachableLengthsAreReportedNotPrintedAsAPose) {
  for (const std::string lengths : {"6*10", "100,300,100,300,100,300"}) {
    const Session s = run("5\n" + lengths + "\n2\n6*1e-9\n6\n");
    EXPECT_EQ(s.status, 0) << lengths;
    EXPECT_NE(s.out.find("THE EPSILON LIMIT WAS NOT MET IN 100 ITERATIONS"), std::string::npos)
        << lengths;
  }
}

TEST(EdgeMenu, ASolutionBelowTheBaseIsReportedNotPrintedAsAPose) {
  // From the original guess (VERT = the mean length) these lengths converge to a solution
  // with VERT < 0: the mirror image across the base plane of a pose with these lengths.
  const Session s = run("5\n171.829,160.583,42.464,217.467,218.341,31.745\n2\n6*1e-9\n6\n");
  EXPECT_EQ(s.status, 0);
  EXPECT_NE(s.out.find("THE SOLUTION HAS THE PLATFORM BELOW THE BASE (VERT = -"), std::string::npos)
      << s.out;
  EXPECT_EQ(s.out.find("NOT MET"), std::string::npos);
}

TEST(EdgeMenu, AnEndlessLineFromAPipeStopsAtTheCapWithStatus2) {
  EndlessLine endless('7');
  std::istream in(&endless);
  const Session s = run(in, /*interactive=*/false);
  EXPECT_EQ(s.status, 2);
  EXPECT_EQ(s.err, "tmbs: line 1: line longer than 1048576 characters\n");
  // The reader takes the cap and one more byte (plus the rest of the last 64 KiB buffer).
  EXPECT_LE(endless.bytes_taken(), kMaxLineLength + (1 << 16) + 1);
}

TEST(EdgeMenu, AnEndlessLineAtATerminalEndsAfterTheLimitOfBadAnswers) {
  EndlessLine endless('x');
  std::istream in(&endless);
  const Session s = run(in, /*interactive=*/true);
  EXPECT_EQ(s.status, 2);
  EXPECT_NE(s.err.find("tmbs: 100 bad answers in a row: giving up\n"), std::string::npos);
  EXPECT_EQ(static_cast<int>(std::count(s.err.begin(), s.err.end(), '\n')),
            kMaxBadAnswersInARow + 1);
  EXPECT_LE(endless.bytes_taken(),
            static_cast<std::size_t>(kMaxBadAnswersInARow) * (kMaxLineLength + 1) + (1 << 16));
}

// --- extreme numbers through the reader ------------------------------------------------------

TEST(EdgeReader, ExtremeNumbersAreReadExactlyOrRefusedByName) {
  std::istringstream in("1e308 -0 4.9e-324\n1e309\n1e-400\n-1.7976931348623157e308 0 0\n");
  ListDirectedReader reader(in);
  constexpr std::array<RealField, 3> kFields{{{"EUx"}, {"EUy"}, {"EUz"}}};
  std::array<double, 3> values{1.0, 1.0, 1.0};
  ASSERT_TRUE(reader.read_reals(values, kFields).ok());
  EXPECT_EQ(values[0], 1e308);
  EXPECT_EQ(values[1], 0.0);
  EXPECT_TRUE(std::signbit(values[1]));  // -0 keeps its sign
  EXPECT_EQ(values[2], std::numeric_limits<double>::denorm_min());
  ReadResult result = reader.read_reals(values, kFields);
  EXPECT_EQ(result.message,
            "expected a number within double precision range for EUx, got \"1e309\"");
  EXPECT_EQ(result.line, 2);
  // Below the smallest denormal: refused rather than silently read as zero.
  result = reader.read_reals(values, kFields);
  EXPECT_EQ(result.message,
            "expected a number within double precision range for EUx, got \"1e-400\"");
  ASSERT_TRUE(reader.read_reals(values, kFields).ok());
  EXPECT_EQ(values[0], -std::numeric_limits<double>::max());
}

// --- a configuration file of megabytes --------------------------------------------------------

TEST(EdgeConfig, ATenMegabyteConfigurationFileIsRefusedAfterItsFirstMegabyte) {
  const std::string path = ::testing::TempDir() + "tmbs-edge-big.toml";
  {
    std::ofstream file(path, std::ios::binary);
    const std::string comment = "# " + std::string(78, 'x') + "\n";
    for (int k = 0; k < 10 * 1024 * 1024 / 80; ++k) {
      file << comment;
    }
  }
  const auto result = config::load_config_file(path);
  std::remove(path.c_str());
  ASSERT_TRUE(!result.ok());
  EXPECT_EQ(result.message(), "configuration file \"" + path + "\" is larger than 1048576 bytes");
}

TEST(EdgeConfig, AnAbsurdValueInAConfigurationIsRefusedByKey) {
  std::string text;
  {
    std::ifstream file(std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml");
    std::ostringstream buffer;
    buffer << file.rdbuf();
    text = buffer.str();
  }
  const std::string key = "hgt = 125.72999999999999";
  ASSERT_NE(text.find(key), std::string::npos);
  // Beyond double's range the TOML parser refuses the token itself, naming its line.
  {
    std::string changed = text;
    const std::size_t at = changed.find(key);
    changed.replace(at, key.size(), "hgt = 1e309");
    const auto line =
        1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    const auto result = config::parse_config(changed, "edge.toml");
    ASSERT_TRUE(!result.ok());
    const std::string& message = result.message();
    EXPECT_EQ(message.rfind("edge.toml:" + std::to_string(line) + ": not valid TOML", 0), 0U)
        << message;
    EXPECT_NE(message.find("1e309"), std::string::npos) << message;
  }
  // Representable but not a height: refused by key.
  for (const std::string value : {"nan", "inf", "-0.0", "-1e308"}) {
    std::string changed = text;
    changed.replace(changed.find(key), key.size(), "hgt = " + value);
    const auto result = config::parse_config(changed, "edge.toml");
    ASSERT_TRUE(!result.ok()) << value;
    EXPECT_NE(result.message().find("hgt"), std::string::npos) << value << ": " << result.message();
  }
}

}  // namespace
}  // namespace tmbs::menu
