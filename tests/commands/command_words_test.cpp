// The command line's conventions, through the built tmbs: unknown commands and options named
// with the nearest known one, `tmbs help [command]`, an option given twice or with an empty
// value refused, and option values in the menu's number syntax (`6*1000`, `1.5D3`), with the
// menu's wording of what is wrong.

#include <gtest/gtest.h>

#include <string>

#include "cli_support.hpp"

namespace tmbs::cli::testing {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(CommandWords, UnknownCommandsNameTheNearestOne) {
  struct Case {
    const char* arguments;
    const char* message;
  };
  for (const Case& c : {
           Case{"lenghts", "tmbs: unknown command \"lenghts\"; did you mean \"lengths\"?"},
           Case{"simulat --end-time 1", "did you mean \"simulate\"?"},
           Case{"--config x.toml wrnch",
                "tmbs: unknown command \"wrnch\"; did you mean \"wrench\"?"},
           Case{"hepl", "did you mean \"help\"?"},
           Case{"xyzzy", "tmbs: unknown command \"xyzzy\"; \"tmbs help\" lists the commands"},
       }) {
    const RunResult run = run_tmbs(c.arguments);
    EXPECT_EQ(run.status, 2) << c.arguments;
    EXPECT_TRUE(contains(run.err, c.message)) << c.arguments << ": " << run.err;
    EXPECT_TRUE(run.out.empty()) << c.arguments;
  }
}

TEST(CommandWords, UnknownOptionsNameTheNearestOne) {
  const RunResult run = run_tmbs("lengths --pos 0,0,0,0,0,0");
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(contains(run.err, "tmbs lengths: unknown option \"--pos\"; did you mean \"--pose\"?"))
      << run.err;
  EXPECT_TRUE(contains(run.err, "Run \"tmbs help lengths\" for the options.")) << run.err;
}

TEST(HelpCommand, ShowsTheSameTextAsHelpOptions) {
  const RunResult top = run_tmbs("help");
  EXPECT_EQ(top.status, 0) << top.err;
  EXPECT_EQ(top.out, run_tmbs("--help").out);
  EXPECT_TRUE(contains(top.out, "Usage: tmbs")) << top.out;
  for (const char* command : {"lengths", "pose", "simulate", "hold", "menu"}) {
    const RunResult help = run_tmbs(std::string("help ") + command);
    EXPECT_EQ(help.status, 0) << command << ": " << help.err;
    EXPECT_EQ(help.out, run_tmbs(std::string(command) + " --help").out) << command;
    EXPECT_TRUE(contains(help.out, std::string("tmbs ") + command)) << help.out;
  }
  EXPECT_EQ(run_tmbs("help help").out, top.out);
}

TEST(HelpCommand, RefusesWhatItCannotShow) {
  const RunResult unknown = run_tmbs("help lenghts");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_TRUE(contains(unknown.err,
                       "tmbs help: unknown command \"lenghts\"; did you mean "
                       "\"lengths\"?"))
      << unknown.err;
  for (const char* arguments : {"help lengths pose", "help --pose"}) {
    const RunResult run = run_tmbs(arguments);
    EXPECT_EQ(run.status, 2) << arguments;
    EXPECT_TRUE(contains(run.err, "tmbs help: give one command")) << run.err;
  }
}

TEST(HelpTexts, EveryCommandEndsWithAnExampleAndListsTheFormats) {
  for (const char* command : {"lengths", "wrench", "rates", "jacobian", "pose", "simulate", "hold",
                              "menu", "workspace", "hydraulics"}) {
    const RunResult help = run_tmbs(std::string(command) + " --help");
    ASSERT_EQ(help.status, 0) << command;
    const std::size_t example = help.out.rfind("Example");
    ASSERT_NE(example, std::string::npos) << command;
    EXPECT_TRUE(contains(help.out.substr(example), "tmbs " + std::string(command)))
        << command << ": the example runs the command";
    if (std::string(command) != "menu") {
      EXPECT_TRUE(contains(help.out, "{auto,text,csv,json}")) << command;
      EXPECT_TRUE(contains(help.out, "--columns")) << command;
    }
  }
  const RunResult bad = run_tmbs("hold -f xml");
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(contains(bad.err, "tmbs hold: --format")) << bad.err;
}

// The examples of the help texts work as shown.
TEST(HelpTexts, TheMenusExampleRuns) {
  const RunResult run = run_tmbs("menu --no-pause", "1\n0.349,0,0\n0,0,0\n6\n");
  EXPECT_EQ(run.status, 0) << run.err;
  // Option 1 at the roll of Table 5-2: its lengths are the table's to its one decimal (0.05
  // in), and each leg command is the length less DNEUTRAL = 160.0033 in (both F12.4: 1e-4).
  const double table_5_2[6] = {136.6, 137.9, 157.9, 162.7, 186.1, 180.9};
  for (int i = 0; i < 6; ++i) {
    const std::string label = " ACTUATOR LEG COMMAND L" + std::to_string(i + 1) + " =";
    const std::size_t at = run.out.find(label);
    ASSERT_NE(at, std::string::npos) << label;
    const std::string line = run.out.substr(at, run.out.find('\n', at) - at);
    const double command = std::stod(line.substr(label.size()));
    const double length = std::stod(line.substr(line.find("LENGTH=") + 7));
    EXPECT_NEAR(length, table_5_2[i], 0.05) << line;
    EXPECT_NEAR(command, length - 160.0033, 1e-4 + 1e-9) << line;
  }
  const RunResult simulate =
      run_tmbs("simulate --end-time 1 --interval 0.1 -q 5*16735.55,14735.55 -f csv");
  EXPECT_EQ(simulate.status, 0) << simulate.err;
  const CsvTable table = parse_csv(simulate.out);
  ASSERT_EQ(table.rows.size(), 11U) << "t = 0, 0.1, ..., 1";
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    EXPECT_NEAR(table.number(row, "T"), 0.1 * static_cast<double>(row), 1e-12);
  }
  // It starts at rest at neutral; with more than the hold force (15735.37 lb) on five
  // actuators the platform rises.
  EXPECT_EQ(table.number(0, "Z"), 0.0);
  EXPECT_GT(table.number(1, "Z"), 0.0);
  const RunResult columns =
      run_tmbs("simulate --end-time 1 --columns T,Z,L1,L2,L3,L4,L5,L6 -f csv");
  EXPECT_EQ(columns.status, 0) << columns.err;
  EXPECT_EQ(parse_csv(columns.out).titles.size(), 8U) << columns.out;
}

// An end time of 0 is the one report instant 0 (it was reported twice, as 0 and as the end).
TEST(ReportInstants, AnEndTimeOfZeroIsReportedOnce) {
  for (const char* integrator : {"dopri5", "rk4"}) {
    const RunResult run =
        run_tmbs(std::string("simulate --end-time 0 --integrator ") + integrator + " -f csv");
    EXPECT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(parse_csv(run.out).rows.size(), 1U) << integrator << "\n" << run.out;
  }
  const RunResult servo = run_tmbs("servo --end-time 0 -f csv");
  EXPECT_EQ(servo.status, 0) << servo.err;
  EXPECT_EQ(parse_csv(servo.out).rows.size(), 1U) << servo.out;
}

TEST(OptionValues, ConfigGivenBeforeAndAfterTheCommandIsRefused) {
  const std::string config = std::string(TMBS_SOURCE_DIR) + "/data/tmbs.toml";
  const RunResult twice =
      run_tmbs("--config " + config + " lengths --pose 0,0,0,0,0,0 --config " + config);
  EXPECT_EQ(twice.status, 2);
  EXPECT_TRUE(contains(twice.err,
                       "tmbs: --config given both before and after \"lengths\": give "
                       "it once"))
      << twice.err;
  EXPECT_TRUE(twice.out.empty());
  EXPECT_EQ(run_tmbs("--config " + config + " lengths --pose 0,0,0,0,0,0").status, 0);
  EXPECT_EQ(run_tmbs("lengths --pose 0,0,0,0,0,0 --config " + config).status, 0);
}

TEST(OptionValues, AnEmptyValueIsRefusedNamingTheOption) {
  for (const char* arguments :
       {"lengths --pose ''", "pose --lengths 160,160,160,160,160,160 --tolerance ''",
        "simulate --end-time ''", "hold -p ''", "workspace --slices --levels ''",
        "simulate --forces=", "--config '' lengths --pose 0,0,0,0,0,0"}) {
    const RunResult run = run_tmbs(arguments);
    EXPECT_EQ(run.status, 2) << arguments;
    EXPECT_TRUE(contains(run.err, "empty value is not allowed")) << arguments << ": " << run.err;
    EXPECT_TRUE(run.out.empty()) << arguments;
  }
}

TEST(OptionValues, TakeTheMenusNumberSyntax) {
  const RunResult plain = run_tmbs("wrench -f csv -p 0,0,0,0,0,0 -q 1000,1000,1000,1000,1000,1000");
  ASSERT_EQ(plain.status, 0) << plain.err;
  for (const char* forces : {"'6*1000'", "'6*1D3'", "'1000 1000 1000 1000 1000 1000'",
                             "'2*1000,4*1.0+3'", "1E3,1e3,1D3,1d3,+1000.,1000.0"}) {
    const RunResult run = run_tmbs(std::string("wrench -f csv -p 6*0 -q ") + forces);
    EXPECT_EQ(run.status, 0) << forces << ": " << run.err;
    EXPECT_EQ(run.out, plain.out) << forces;
  }
  // A single real option (--end-time) and a one-or-six list (--tolerance) alike.
  const RunResult d_time = run_tmbs("simulate -f csv --end-time 1.5D-1 --interval 5d-2");
  const RunResult e_time = run_tmbs("simulate -f csv --end-time 0.15 --interval 0.05");
  ASSERT_EQ(d_time.status, 0) << d_time.err;
  EXPECT_EQ(d_time.out, e_time.out);
  const std::string lengths = "--lengths 160,160,160,160,160,160";
  const RunResult one = run_tmbs("pose -f csv --tolerance 1D-9 " + lengths);
  const RunResult six = run_tmbs("pose -f csv --tolerance '6*1e-9' " + lengths);
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.out, six.out);
  EXPECT_EQ(one.out, run_tmbs("pose -f csv --tolerance 1e-9 " + lengths).out);
}

TEST(OptionValues, NumberMessagesNameTheOptionAndUseTheMenusWording) {
  struct Case {
    const char* arguments;
    const char* message;
  };
  for (const Case& c : {
           Case{"lengths --pose 1e-400,0,0,0,0,0",
                "tmbs lengths: --pose: value 1 \"1e-400\" is not a number within double "
                "precision range"},
           Case{"lengths --pose 5*0,1D999",
                "value 6 \"1D999\" is not a number within double "
                "precision range"},
           Case{"wrench --pose 6*0 --forces 7*1000", "--forces: expected 6 numbers, found 7"},
           Case{"wrench --pose 6*0 --forces '0*1,6*1'",
                "--forces: value 1 \"0*1\" needs a positive integer repeat count before '*'"},
           Case{"wrench --pose 6*0 --forces '6*'",
                "--forces: value 1 \"6*\" has no number "
                "after '*'"},
           Case{"lengths --pose 1,,2,3,4,5", "--pose: value 2 is empty"},
           Case{"simulate --end-time 1e-400",
                "\"1e-400\" is not a number within double "
                "precision range"},
           Case{"simulate --end-time nan", "\"nan\" is not a finite number"},
           Case{"simulate --end-time 1x", "\"1x\" is not a number"},
           Case{"pose --lengths 6*160 --tolerance 1,2",
                "--tolerance: expected 1 or 6 numbers, "
                "found 2"},
           Case{"workspace --stroke 130,190 --slices --levels 51*1",
                "--levels: at most 50 heights"},
       }) {
    const RunResult run = run_tmbs(c.arguments);
    EXPECT_EQ(run.status, 2) << c.arguments;
    EXPECT_TRUE(contains(run.err, c.message)) << c.arguments << ": " << run.err;
  }
  // The menu says the same of the same number.
  const RunResult menu = run_tmbs("menu --no-pause", "1\n1e-400,0,0\n");
  EXPECT_EQ(menu.status, 2);
  EXPECT_TRUE(contains(menu.err,
                       "expected a number within double precision range for EUx, got "
                       "\"1e-400\""))
      << menu.err;
}

}  // namespace
}  // namespace tmbs::cli::testing
