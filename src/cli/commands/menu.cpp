// tmbs menu (and tmbs alone): the ported TMBS_KINEMATICS menu on standard input and output.

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>

#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/io/messages.hpp"
#include "tmbs/menu/menu.hpp"

namespace tmbs::cli {
namespace {

int run_menu_with(const CommandContext& context, bool pauses, bool compact) {
  menu::MenuOptions options{
      .config = context.platform,
      .pauses = pauses,
      .interactive = ::isatty(STDIN_FILENO) == 1,
      .compact = compact,
  };
  const int status = menu::run_menu(std::cin, std::cout, std::cerr, options);
  // std::cin reads through stdio: a read error (standard input a directory, EIO) ends the
  // answers as the end of input does, so it is told apart here, with its reason (read
  // again: the error repeats, and nothing is left to read anyway).
  if (std::ferror(stdin) != 0) {
    char byte = 0;
    const int error = ::read(STDIN_FILENO, &byte, 1) < 0 ? errno : EIO;
    std::cout.flush();
    tmbs::io::message("tmbs menu: read error: {}", std::strerror(error));
    return kExitUsage;
  }
  return status;
}

}  // namespace

void add_menu_command(CLI::App& app, CommandContext& context) {
  auto* menu = app.add_subcommand("menu", "The TMBS_KINEMATICS menu (the default)");
  menu->footer(
      "Reads the answers from standard input (a terminal, a pipe or a file) and writes the "
      "screens to standard output. Exit status 0 at the menu's end (or at the end of input "
      "between tasks), 2 for a bad answer from a pipe or file or an output that cannot be "
      "written.\n\nExample (option 1 at EUx = 0.349 rad, then option 6 to stop):\n  printf "
      "'1\\n0.349,0,0\\n0,0,0\\n6\\n' | tmbs menu --no-pause");
  auto no_pause = std::make_shared<bool>(false);
  menu->add_flag("--no-pause", *no_pause, "Skip the HIT RETURN TO CONTINUE pauses");
  auto compact = std::make_shared<bool>(false);
  menu->add_flag("--compact", *compact,
                 "Show each run of blank lines as one (the listing clears the screen with up to "
                 "35)");
  // `tmbs menu --config F` as well as `tmbs --config F menu`
  menu->add_option("--config", context.config_path,
                   "TOML file with the platform's geometry and mass properties");
  menu->callback([&context, no_pause, compact] {
    const bool pauses = !*no_pause;
    const bool collapse = *compact;
    context.run = [pauses, collapse](const CommandContext& ctx) {
      return run_menu_with(ctx, pauses, collapse);
    };
  });
}

int run_default_menu(const CommandContext& context) { return run_menu_with(context, true, false); }

}  // namespace tmbs::cli
