// Whole menu sessions through run_menu on string streams: asking again at a terminal,
// stopping from a pipe, end of input, prompts flushed before every read, singular matrices
// reported in words, CONTRAVES (1) inverting CONTRAVES (2), and arbitrary bytes.

#include "tmbs/menu/menu.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tmbs/jacobian.hpp"
#include "tmbs/kinematics.hpp"
#include "tmbs/platform.hpp"

namespace tmbs::menu {
namespace {

struct Session {
  int status;
  std::string out;
  std::string err;
};

Session run(const std::string& input, bool interactive, bool pauses = false,
            const Platform& config = default_platform()) {
  std::istringstream in(input);
  std::ostringstream out;
  std::ostringstream err;
  MenuOptions options{.config = config, .pauses = pauses, .interactive = interactive};
  const int status = run_menu(in, out, err, options);
  return {status, out.str(), err.str()};
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

TEST(MenuSession, AtATerminalABadAnswerIsAskedAgain) {
  const Session s = run("x\n1\n0,abc,0\nNaN\n0,0,0\n0,0,0\n6\n", /*interactive=*/true);
  EXPECT_EQ(s.status, 0);
  EXPECT_EQ(s.err,
            "tmbs: line 1: expected an integer for the menu choice, got \"x\"\n"
            "tmbs: line 3: expected a number for EUy, got \"abc\"\n"
            "tmbs: line 4: expected a finite number for EUx, got \"NaN\"\n");
  EXPECT_EQ(count(s.out, "ENTER 1,2,3,4,5 or 6"), 3);  // x, then 1, then 6
  EXPECT_EQ(count(s.out, "Enter command EUx, EUy, EUz (In rads)?"), 3);
  EXPECT_EQ(count(s.out, "***** ACTUATOR LENGTHS *****"), 1);
}

TEST(MenuSession, FromAPipeABadAnswerStopsWithStatus2AndTheLine) {
  const Session s = run("1\n0,abc,0\n0,0,0\n6\n", /*interactive=*/false);
  EXPECT_EQ(s.status, 2);
  EXPECT_EQ(s.err, "tmbs: line 2: expected a number for EUy, got \"abc\"\n");
  EXPECT_EQ(count(s.out, "ACTUATOR LENGTHS"), 0) << "no number from input it did not accept";
}

TEST(MenuSession, OutOfRangeAnswersAreBadInput) {
  const Session pipe = run("5\n6*160\n1\n1001\n", false);
  EXPECT_EQ(pipe.status, 2);
  EXPECT_EQ(pipe.err,
            "tmbs: line 4: expected a limit on iterations from 0 to 1000, got \"1001\"\n");
  const Session terminal = run("5\n6*160\n1\n-1\n3\n6\n", true);
  EXPECT_EQ(terminal.status, 0);
  EXPECT_EQ(count(terminal.out, "Enter limit on iterations"), 2);
  EXPECT_EQ(count(terminal.out, "ITERATION =     3"), 1);
}

TEST(MenuSession, EndOfInputAtTheMenuIsANormalStop) {
  EXPECT_EQ(run("", false).status, 0);
  EXPECT_EQ(run("1\n0,0,0\n0,0,0\n", false).status, 0);  // no pause with pauses off
  EXPECT_EQ(run("", true).status, 0);
}

TEST(MenuSession, EndOfInputInATaskIsStatus2WithAMessage) {
  for (const bool interactive : {false, true}) {
    const Session s = run("1\n0,0,0\n", interactive);
    EXPECT_EQ(s.status, 2);
    EXPECT_EQ(s.err,
              "tmbs: input ended after line 2, in the middle of a task (waiting for the "
              "offsets)\n");
  }
  const Session pause = run("\n\n\n\n1\n0,0,0\n0,0,0\n", false, /*pauses=*/true);
  EXPECT_EQ(pause.status, 2);
  EXPECT_NE(pause.err.find("HIT RETURN TO CONTINUE"), std::string::npos);
}

/// An output buffer that remembers what was flushed, and an input buffer that, whenever the
/// menu asks for input, checks that everything written so far has been flushed.
class FlushTrackingOut : public std::stringbuf {
 public:
  std::size_t flushed = 0;
  std::size_t pending() const { return str().size() - flushed; }

 protected:
  int sync() override {
    flushed = str().size();
    return 0;
  }
};

class CheckingIn : public std::streambuf {
 public:
  CheckingIn(std::string text, const FlushTrackingOut& out) : text_(std::move(text)), out_(out) {}
  int unflushed_reads = 0;
  std::vector<std::string> prompts;  // the last line on the screen at each wait

 protected:
  int_type underflow() override {
    if (position_ >= text_.size()) {
      return traits_type::eof();
    }
    if (out_.pending() != 0) {
      ++unflushed_reads;
    }
    const std::string screen = out_.str();
    const std::size_t end = screen.find_last_not_of('\n');
    const std::size_t start = screen.rfind('\n', end);
    prompts.push_back(screen.substr(start + 1, end - start));
    // Hand out one line at a time, as a terminal does.
    const std::size_t newline = text_.find('\n', position_);
    const std::size_t stop = newline == std::string::npos ? text_.size() : newline + 1;
    line_ = text_.substr(position_, stop - position_);
    position_ = stop;
    setg(line_.data(), line_.data(), line_.data() + line_.size());
    return traits_type::to_int_type(line_[0]);
  }

 private:
  std::string text_;
  std::string line_;
  std::size_t position_ = 0;
  const FlushTrackingOut& out_;
};

TEST(MenuSession, PromptsAreFlushedBeforeEveryRead) {
  FlushTrackingOut out_buffer;
  CheckingIn in_buffer("\n\n\n\n1\n0,0,0\n0,0,0\n\n5\n6*160\n2\n6*1e-9\n\n6\n", out_buffer);
  std::istream in(&in_buffer);
  std::ostream out(&out_buffer);
  std::ostringstream err;
  MenuOptions options{.config = default_platform(), .pauses = true, .interactive = true};
  EXPECT_EQ(run_menu(in, out, err, options), 0);
  EXPECT_EQ(in_buffer.unflushed_reads, 0);
  const std::vector<std::string> expected = {
      " HIT RETURN TO CONTINUE", " HIT RETURN TO CONTINUE",
      " HIT RETURN TO CONTINUE", " HIT RETURN TO CONTINUE",
      " ENTER 1,2,3,4,5 or 6",   " X, Y, Z rotations respectively",
      " X, Y, Z respectively",   " HIT RETURN TO CONTINUE",
      " ENTER 1,2,3,4,5 or 6",   " ie 160.,160.,160.,160.,160.,160.",
      " Enter 1 or 2",           " (EUx,EUy,EUz,X,Y,Z)",
      " HIT RETURN TO CONTINUE", " ENTER 1,2,3,4,5 or 6"};
  EXPECT_EQ(in_buffer.prompts, expected);
}

/// A platform whose six platform joints are all at its origin: S has no angular part and T
/// no angular columns, so both are singular everywhere.
Platform collapsed_platform() {
  Platform config = default_platform();
  config.geometry.p_PoPi_P.setZero();
  return config;
}

TEST(MenuSession, ASingularSIsReportedInWordsAndTheMenuGoesOn) {
  const Session s = run("4\n0,0,0\n0,0,0\n6\n", false, false, collapsed_platform());
  EXPECT_EQ(s.status, 0);
  EXPECT_NE(s.out.find("THE S MATRIX IS SINGULAR AT THIS POSE"), std::string::npos);
  EXPECT_EQ(count(s.out, "S INVERSE MATRIX"), 0);
  EXPECT_EQ(count(s.out, "CONTRAVES MENU"), 0);
  EXPECT_EQ(count(s.out, "ENTER 1,2,3,4,5 or 6"), 2);
}

TEST(MenuSession, ASingularTIsReportedInWordsAndTheMenuGoesOn) {
  for (const std::string mode : {"1\n5\n", "2\n6*1e-9\n"}) {
    const Session s = run("5\n6*160\n" + mode + "6\n", false, false, collapsed_platform());
    EXPECT_EQ(s.status, 0);
    EXPECT_NE(s.out.find("THE T MATRIX IS SINGULAR after 0 iteration(s)"), std::string::npos);
    EXPECT_EQ(count(s.out, "ENTER 1,2,3,4,5 or 6"), 2);
  }
}

TEST(MenuSession, TheToleranceCapIsReported) {
  std::istringstream in("5\n6*170\n2\n6*1e-300\n6\n");
  std::ostringstream out;
  std::ostringstream err;
  MenuOptions options{.config = default_platform(), .pauses = false, .interactive = false};
  options.tolerance_iteration_cap = 3;
  EXPECT_EQ(run_menu(in, out, err, options), 0);
  EXPECT_NE(out.str().find("NOT MET IN 3 ITERATIONS"), std::string::npos);
  EXPECT_EQ(count(out.str(), " Iter "), 4 + 3);  // the guess and 3 iterates, 3 exceed lines
}

/// The first `count_wanted` numbers of lines starting with `line_prefix` after the last
/// `marker` (the number after "=" when there is one).
std::vector<double> printed_numbers_after(const std::string& text, const std::string& marker,
                                          const std::string& line_prefix, int count_wanted) {
  std::vector<double> numbers;
  std::istringstream lines(text.substr(text.rfind(marker)));
  for (std::string line;
       std::getline(lines, line) && static_cast<int>(numbers.size()) < count_wanted;) {
    if (line.rfind(line_prefix, 0) == 0) {
      const std::size_t equals = line.find('=');  // " L (1) = v" or " X v RAD/SEC"
      numbers.push_back(
          std::stod(line.substr(equals == std::string::npos ? line_prefix.size() : equals + 1)));
    }
  }
  return numbers;
}

TEST(MenuSession, ContravesOneInvertsContravesTwo) {
  const std::string pose = "4\n0.1,-0.05,0.2\n5,-3,10\n";
  const Session forward = run(pose + "2\n0.01,-0.02,0.03\n1.5,-2,2.5\n3\n6\n", false);
  ASSERT_EQ(forward.status, 0);
  const std::vector<double> length_rate =
      printed_numbers_after(forward.out, "ACTUATOR RATES:", " L (", 6);
  ASSERT_EQ(length_rate.size(), 6U);
  std::string answer;
  for (double rate : length_rate) {
    answer += std::to_string(rate) + ",";
  }
  const Session back = run(pose + "1\n" + answer + "\n3\n6\n", false);
  ASSERT_EQ(back.status, 0);
  std::vector<double> rates = printed_numbers_after(back.out, "\n  RATES:", " X ", 2);
  const std::vector<double> y = printed_numbers_after(back.out, "\n  RATES:", " Y ", 2);
  const std::vector<double> z = printed_numbers_after(back.out, "\n  RATES:", " Z ", 2);
  ASSERT_EQ(rates.size(), 2U);
  ASSERT_EQ(y.size(), 2U);
  ASSERT_EQ(z.size(), 2U);
  const double printed[6] = {rates[0], y[0], z[0], rates[1], y[1], z[1]};
  const double given[6] = {0.01, -0.02, 0.03, 1.5, -2, 2.5};
  // The actuator rates went through F9.2 (half a unit 0.005 each), so a degree rate may be
  // off by 0.005 times the absolute row sum of S^-1, plus half a unit of F9.3.
  const Platform config = default_platform();
  Vector6d dof;
  dof << 0.1, -0.05, 0.2, 5, -3, 10;
  const RateMatrices m =
      rate_matrices(config.geometry, actuator_state(config.geometry, Pose::from_vector(dof)),
                    config.mass.inertia_P, config.mass.mass_menu);
  ASSERT_EQ(m.status, Status::kOk);
  for (int k = 0; k < 6; ++k) {
    const double tolerance = 0.005 * m.S_inv.row(k).cwiseAbs().sum() + 0.0005 + 1e-9;
    EXPECT_NEAR(printed[k], given[k], tolerance) << "rate " << k;
  }
}

TEST(MenuSession, ArbitraryBytesAlwaysEndWithStatus0Or2) {
  // Random byte strings biased toward the menu's own vocabulary; a fixed seed, printed.
  constexpr unsigned kSeed = 4242;
  std::mt19937 random(kSeed);
  const std::string vocabulary = "0123456789012345,,, //**\n\n\n.eEdD+-x\t\r";
  std::uniform_int_distribution<int> length(0, 300);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> pick(0, vocabulary.size() - 1);
  std::bernoulli_distribution from_vocabulary(0.9);
  for (int trial = 0; trial < 300; ++trial) {
    std::string input;
    const int n = length(random);
    for (int k = 0; k < n; ++k) {
      input += from_vocabulary(random) ? vocabulary[pick(random)] : static_cast<char>(byte(random));
    }
    for (const bool interactive : {false, true}) {
      const Session s = run(input, interactive, trial % 2 == 0);
      EXPECT_TRUE(s.status == 0 || s.status == 2)
          << "seed " << kSeed << " trial " << trial << " status " << s.status;
      EXPECT_EQ(s.err.find("internal error"), std::string::npos) << s.err;
    }
  }
}

TEST(MenuCommandLine, HelpVersionAndTheDefaultMenu) {
  const std::string tmbs = TMBS_EXECUTABLE;
  const std::string dir = ::testing::TempDir();
  auto shell = [&](const std::string& arguments, const std::string& input) {
    const std::string in_path = dir + "/tmbs_cli_in.txt";
    const std::string out_path = dir + "/tmbs_cli_out.txt";
    std::ofstream(in_path) << input;
    const int status = std::system(
        ("'" + tmbs + "' " + arguments + " < '" + in_path + "' > '" + out_path + "' 2>&1").c_str());
    std::ifstream file(out_path);
    std::stringstream text;
    text << file.rdbuf();
    return std::make_pair(WEXITSTATUS(status), text.str());
  };
  const auto [version_status, version] = shell("--version", "");
  EXPECT_EQ(version_status, 0);
  EXPECT_EQ(version.rfind("tmbs ", 0), 0U) << version;
  const auto [help_status, help] = shell("--help", "");
  EXPECT_EQ(help_status, 0);
  EXPECT_NE(help.find("menu"), std::string::npos) << help;
  const auto [menu_help_status, menu_help] = shell("menu --help", "");
  EXPECT_EQ(menu_help_status, 0);
  EXPECT_NE(menu_help.find("--no-pause"), std::string::npos) << menu_help;
  // `tmbs` alone is the menu, with its pauses.
  const auto [plain_status, plain] = shell("", "\n\n\n\n6\n");
  EXPECT_EQ(plain_status, 0);
  EXPECT_EQ(count(plain, "HIT RETURN TO CONTINUE"), 4);
  EXPECT_EQ(count(plain, "PLAY MENU"), 1);
  const auto [bad_status, bad] = shell("menu", "\n\n\n\nseven\n");
  EXPECT_EQ(bad_status, 2);
  EXPECT_NE(bad.find("tmbs: line 5: expected an integer for the menu choice, got \"seven\""),
            std::string::npos);
}

}  // namespace
}  // namespace tmbs::menu
