// Whole menu sessions through run_menu on string streams: asking again at a terminal,
// stopping from a pipe, end of input, null answers, failed writes, prompts flushed before
// every read.

#include "menu_session_support.hpp"

namespace tmbs::menu {
namespace {

using namespace session_testing;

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

}  // namespace
}  // namespace tmbs::menu
