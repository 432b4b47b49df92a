// Command-line conventions through the executable: the nearest command suggested, help,
// --config given twice, empty option values, examples in every help, short options.

#include "shell_support.hpp"

namespace {

using namespace shell;

// ---------------------------------------------------------------------------------------------
// Command-line conventions

TEST(CommandConventions, UnknownCommandSuggestsTheNearestOne) {
  const RunResult run = run_tmbs("lenghts");
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(contains(run.err, "tmbs: unknown command \"lenghts\"; did you mean \"lengths\"?"))
      << run.err;
}

TEST(CommandConventions, HelpCommand) {
  const RunResult run = run_tmbs("help lengths");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, run_tmbs("lengths --help").out);
  EXPECT_EQ(run_tmbs("help").status, 0);
}

TEST(CommandConventions, ConfigTwiceIsRefused) {
  const std::string path = write_file("plain.toml", default_config());
  const RunResult run =
      run_tmbs("--config '" + path + "' lengths --pose 0,0,0,0,0,0 --config '" + path + "'");
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(contains(run.err, "--config")) << run.err;
}

TEST(CommandConventions, EmptyOptionValuesAreRefused) {
  for (const std::string& command :
       {std::string("pose --lengths 160,160,160,160,160,160 --tolerance ''"),
        std::string("lengths --pose ''"), std::string("simulate --forces ''"),
        std::string("hold --pose ''")}) {
    const RunResult run = run_tmbs(command);
    EXPECT_EQ(run.status, 2) << command;
  }
}

TEST(CommandConventions, EveryHelpEndsWithAnExample) {
  for (const char* command :
       {"lengths", "wrench", "rates", "jacobian", "pose", "simulate", "hold", "menu"}) {
    const RunResult run = run_tmbs(command + std::string(" --help"));
    EXPECT_EQ(run.status, 0);
    EXPECT_TRUE(contains(run.out, "Example")) << command;
  }
}

TEST(CommandConventions, ShortOptionsOnSimulateAndHold) {
  EXPECT_EQ(run_tmbs("hold -f csv -p 0,0,0,0,0,1").status, 0);
  EXPECT_EQ(run_tmbs("simulate -f csv --end-time 0.1 -p 0,0,0,0,0,1 -q 1,1,1,1,1,1").status, 0);
  const RunResult help = run_tmbs("lengths --help");
  EXPECT_TRUE(contains(help.out, "text,csv,json") || contains(help.out, "{auto,text,csv,json}"))
      << help.out;
  EXPECT_TRUE(contains(run_tmbs("simulate --help").out, "{auto,text,csv,json}"));
}

}  // namespace
