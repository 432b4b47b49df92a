// The bounds a harness may set on a simulate run (CommandContext::max_simulate_steps and
// max_table_bytes, as the fuzz targets do): the same rules as the commands' own, with smaller
// limits. Run in-process, as main() runs a command.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "tmbs/cli/command_line.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/cli/run_limits.hpp"
#include "tmbs/model/platform.hpp"

namespace tmbs::cli {
namespace {

/// Runs `tmbs <arguments>` in-process with `context`'s bounds; its exit status.
int run_with(CommandContext& context, std::vector<std::string> arguments) {
  CLI::App app{"tmbs", "tmbs"};
  app.add_option("--config", context.config_path, "configuration");
  app.require_subcommand(0, 1);
  add_commands(app, context);
  apply_option_conventions(app);
  arguments.insert(arguments.begin(), "tmbs");
  std::vector<const char*> pointers;
  for (const std::string& argument : arguments) {
    pointers.push_back(argument.c_str());
  }
  app.parse(static_cast<int>(pointers.size()), pointers.data());
  context.platform = default_platform();
  return context.run(context);
}

// 1,000 rk4 steps (1 s at 1e-3 s): within a bound of 1,000, refused up front (status 2) by
// one of 999, as the command's own cap of 1e7 refuses 1e7 + 1.
TEST(RunBounds, TheStepBoundIsTheHarnesssOwn) {
  const std::vector<std::string> run = {"simulate", "-f",         "csv", "--end-time",
                                        "1",        "--interval", "2",   "--integrator",
                                        "rk4",      "--step",     "1e-3"};
  CommandContext allowed;
  allowed.max_simulate_steps = 1000;
  EXPECT_EQ(run_with(allowed, run), kExitOk);
  CommandContext refused;
  refused.max_simulate_steps = 999;
  EXPECT_EQ(run_with(refused, run), kExitUsage);
}

// The table estimate against the harness's bound: 2,002 rows of simulate's 54 CSV columns
// (19 bytes a cell) are about 2.05 MB, refused by a bound of 2 MB and allowed by 3 MB.
TEST(RunBounds, TheTableBoundIsTheHarnesssOwn) {
  const std::vector<std::string> run = {"simulate", "-f",         "csv", "--end-time",
                                        "0.2",      "--interval", "1e-4"};
  CommandContext refused;
  refused.max_table_bytes = 2e6;
  EXPECT_EQ(run_with(refused, run), kExitUsage);
  const Result<void> said =
      check_table_size(2002, 54, io::OutputFormat::kCsv, false, "--force", 2e6);
  ASSERT_FALSE(said);
  EXPECT_NE(said.message().find("more than 2 MB needs --force"), std::string::npos)
      << said.message();
  EXPECT_TRUE(check_table_size(2002, 54, io::OutputFormat::kCsv, false, "--force", 3e6));
  EXPECT_TRUE(check_table_size(2002, 54, io::OutputFormat::kCsv, false, "--force"));  // 100 MB
}

}  // namespace
}  // namespace tmbs::cli
