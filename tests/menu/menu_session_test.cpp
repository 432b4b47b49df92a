// Whole menu sessions through run_menu on string streams: asking again at a terminal,
// stopping from a pipe, end of input, prompts flushed before every read, singular matrices
// reported in words, CONTRAVES (1) inverting CONTRAVES (2), and arbitrary bytes.

#include "tmbs/menu/menu.hpp"

#include <cerrno>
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
            "tmbs: expected an integer for the menu choice, got \"x\"\n"
            "tmbs: expected a number for EUy, got \"abc\"\n"
            "tmbs: expected a finite number for EUx, got \"NaN\"\n");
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
  EXPECT_EQ(count(terminal.out, "ITERATION =     4"), 1);  // a limit of 3: four updates
}

TEST(MenuSession, AnOutOfRangeChoiceRedrawsAtATerminalAndIsABadAnswerFromAPipe) {
  // The main menu (GOTO 2000), "Enter 1 or 2" (GOTO 3067): the original asks again.
  const Session terminal = run("7\n0\n-1\n5\n6*160\n3\n1\n0\n6\n", true);
  EXPECT_EQ(terminal.status, 0);
  EXPECT_EQ(terminal.err, "");
  EXPECT_EQ(count(terminal.out, "ENTER 1,2,3,4,5 or 6"), 5);
  EXPECT_EQ(count(terminal.out, "Enter 1 or 2"), 2);
  struct PipeCase {
    std::string input;
    std::string err;
  };
  for (const PipeCase& c : std::vector<PipeCase>{
           {"7\n6\n", "tmbs: line 1: expected 1, 2, 3, 4, 5 or 6 for the menu choice, got \"7\"\n"},
           {"-1\n6\n",
            "tmbs: line 1: expected 1, 2, 3, 4, 5 or 6 for the menu choice, got \"-1\"\n"},
           {"5\n6*160\n3\n1\n0\n6\n",
            "tmbs: line 3: expected 1 or 2 for how the iterations are governed, got \"3\"\n"},
           {"4\n0,0,0\n0,0,0\n0\n3\n6\n",
            "tmbs: line 4: expected 1, 2 or 3 for the CONTRAVES menu choice, got \"0\"\n"},
       }) {
    SCOPED_TRACE(c.input);
    const Session pipe = run(c.input, false);
    EXPECT_EQ(pipe.status, 2);
    EXPECT_EQ(pipe.err, c.err);
  }
}

TEST(MenuSession, AtATerminalAnotherContravesChoiceFallsIntoOption5) {
  // No GOTO follows CONTRAVES's two IF blocks: control runs on into label 3000, option 5,
  // and from there back to the main menu.
  const Session s = run("4\n0,0,0\n0,0,0\n7\n6*160\n1\n0\n6\n", true);
  EXPECT_EQ(s.status, 0);
  EXPECT_EQ(s.err, "");
  EXPECT_EQ(count(s.out, "** CONTRAVES MENU **"), 1);
  const std::size_t contraves = s.out.find("(3) Return to main menu");
  const std::size_t lengths = s.out.find("Enter the actuator lengths separated by commas");
  ASSERT_NE(lengths, std::string::npos);
  EXPECT_LT(contraves, lengths);
  EXPECT_EQ(count(s.out, "ITERATION =     1"), 1);
  EXPECT_EQ(count(s.out, "ENTER 1,2,3,4,5 or 6"), 2);
}

TEST(MenuSession, EndOfInputBeforeAnyTaskIsANormalEnd) {
  for (const std::string input : {"", "\n", "\n\n", "\n\n\n"}) {
    for (const bool interactive : {false, true}) {
      const Session s = run(input, interactive, /*pauses=*/true);
      EXPECT_EQ(s.status, 0) << input.size();
      EXPECT_EQ(s.err, "");
    }
  }
}

TEST(MenuSession, NullAnswersKeepWhatAnotherQuestionLeftInTheSharedVariable) {
  // Option 3 reads XVLb,YVLb,ZVLb, which CONTRAVES (2) reads too; CONTRAVES (2)'s angular
  // rates are ANGVLp(1,.), which option 3 fills from its own answer.
  const std::string input = "3\n0,0,0\n0,0,0\n0.1,0,0\n0,0,1\n4\n,,,\n,,,\n2\n,,,\n,,,\n3\n6\n";
  const Session shared = run(input, false);
  const Session explicit_answers =
      run("3\n0,0,0\n0,0,0\n0.1,0,0\n0,0,1\n4\n0,0,0\n0,0,0\n2\n0.1,0,0\n0,0,1\n3\n6\n", false);
  ASSERT_EQ(shared.status, 0) << shared.err;
  const std::string rates = shared.out.substr(shared.out.rfind("ACTUATOR RATES:"));
  EXPECT_EQ(rates.substr(0, 200),
            explicit_answers.out.substr(explicit_answers.out.rfind("ACTUATOR RATES:"), 200));
  // CONTRAVES (1) leaves its angular RATE in ANGVLp, and CONTRAVES (2) overwrites LD.
  const Session chained =
      run("4\n0,0,0\n0,0,0\n2\n0.01,0.02,0.03\n1,2,3\n1\n,,,,,,\n2\n,,,\n,,,\n3\n6\n", false);
  ASSERT_EQ(chained.status, 0) << chained.err;
  EXPECT_EQ(count(chained.out, " X     0.010 RAD/SEC"), 1) << "LD kept CONTRAVES (2)'s rates";
  EXPECT_EQ(count(chained.out, " L (1) ="), 2);
  const std::size_t first = chained.out.find(" L (1) =");
  const std::size_t second = chained.out.rfind(" L (1) =");
  EXPECT_EQ(chained.out.substr(first, 60), chained.out.substr(second, 60));
}

/// An output buffer that fails every write after the first `room` bytes, as a full disk does.
class FailingOut : public std::streambuf {
 public:
  explicit FailingOut(std::size_t room) : room_(room) {}

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) {
      return traits_type::not_eof(c);
    }
    if (written_ >= room_) {
      errno = ENOSPC;
      return traits_type::eof();
    }
    ++written_;
    return c;
  }

 private:
  std::size_t room_;
  std::size_t written_ = 0;
};

TEST(MenuSession, AFailedWriteStopsTheMenuWithStatus2AndTheReason) {
  for (const std::size_t room : {std::size_t{0}, std::size_t{100}, std::size_t{2000}}) {
    SCOPED_TRACE(room);
    FailingOut out_buffer(room);
    std::ostream out(&out_buffer);
    std::istringstream in("1\n0,0,0\n0,0,0\n6\n");
    std::ostringstream err;
    MenuOptions options{.config = default_platform(), .pauses = false, .interactive = false};
    EXPECT_EQ(run_menu(in, out, err, options), 2);
    EXPECT_EQ(err.str(), "tmbs menu: cannot write the output: No space left on device\n");
  }
}

TEST(MenuSession, CompactShowsEachRunOfBlankLinesAsOne) {
  const std::string input = "\n\n\n\n1\n0.349,0,0\n0,0,0\n\n4\n0,0,0\n0,0,0\n\n\n\n3\n6\n";
  const Session listing = run(input, false, /*pauses=*/true);
  std::istringstream in(input);
  std::ostringstream out;
  std::ostringstream err;
  MenuOptions options{.config = default_platform(), .pauses = true, .compact = true};
  ASSERT_EQ(run_menu(in, out, err, options), 0);
  const std::string compact = out.str();
  EXPECT_EQ(compact.find("\n\n\n"), std::string::npos);
  EXPECT_NE(compact.find("\n\n"), std::string::npos);
  EXPECT_GT(count(listing.out, "\n\n\n"), 10);
  // The same text, line for line, once the blank lines are dropped.
  auto without_blank_lines = [](const std::string& text) {
    std::string kept;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
      if (!line.empty()) {
        kept += line + '\n';
      }
    }
    return kept;
  };
  EXPECT_EQ(without_blank_lines(compact), without_blank_lines(listing.out));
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
  // The pause prompts as the listing spells them (FORMATs 669, 3004, 667, 663, ..., 3047).
  const std::vector<std::string> expected = {
      " Hit Return To Continue", " HIT RETURN TO CONTINUE",
      " Hit Return To Continue", " HIT RETURN TO CONTINUE",
      " ENTER 1,2,3,4,5 or 6",   " X, Y, Z rotations repectively",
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
    // The listing's update from it is made (LUDCMP's TINY for the zero pivots), then no other.
    EXPECT_NE(s.out.find("ITERATION =     1"), std::string::npos);
    EXPECT_NE(s.out.find("THE T MATRIX IS SINGULAR at iteration 1"), std::string::npos);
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
  // A pure heave, never met to 1e-300 in three updates: each moves all six elements by more
  // than 1e-300 but the first, whose X step is exactly zero (CONFIG's joints mirror exactly
  // about the X axis; the compiled listing prints the same 17 lines), six lines each; the first
  // two iterates are the trace, the third the result.
  EXPECT_EQ(count(out.str(), " Iteration "), 3 * 6 - 1);
  EXPECT_EQ(count(out.str(), "\n w="), 2 + 1);
  EXPECT_LT(out.str().find("ITERATION ="), out.str().find("NOT MET IN 3 ITERATIONS"))
      << "the message follows the original's output";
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
  EXPECT_EQ(count(plain, "HIT RETURN TO CONTINUE") + count(plain, "Hit Return To Continue"), 4);
  EXPECT_EQ(count(plain, "PLAY MENU"), 1);
  const auto [bad_status, bad] = shell("menu", "\n\n\n\nseven\n");
  EXPECT_EQ(bad_status, 2);
  EXPECT_NE(bad.find("tmbs: line 5: expected an integer for the menu choice, got \"seven\""),
            std::string::npos);
}

}  // namespace
}  // namespace tmbs::menu
