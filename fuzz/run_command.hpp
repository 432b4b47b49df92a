#pragma once
// Runs a tmbs command in-process for the fuzz targets, as main() does (the same CLI11 app, the
// embedded TMBS), with stdout and stderr on memfds so that the output can be checked, and
// optionally a stdout that refuses to grow past a byte limit.

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "tmbs/cli/command_line.hpp"
#include "tmbs/cli/command_support.hpp"
#include "tmbs/cli/commands.hpp"
#include "tmbs/io/output.hpp"
#include "tmbs/model/platform.hpp"

namespace fuzz {

inline void check(bool condition) {
  if (!condition) {
    std::abort();
  }
}

/// A memfd, closed at the end of its scope.
struct MemFile {
  int fd = -1;
  explicit MemFile(unsigned flags) : fd(::memfd_create("fuzz_batch", flags)) { check(fd >= 0); }
  ~MemFile() { ::close(fd); }
  MemFile(const MemFile&) = delete;
  MemFile& operator=(const MemFile&) = delete;
  std::string path() const { return "/proc/self/fd/" + std::to_string(fd); }
  /// Everything from the start to the current offset (what the writes put there).
  std::string written() const {
    const off_t end = ::lseek(fd, 0, SEEK_CUR);
    check(end >= 0);
    std::string text(static_cast<std::size_t>(end), '\0');
    check(::pread(fd, text.data(), text.size(), 0) == static_cast<ssize_t>(text.size()));
    return text;
  }
};

/// stdio stream on a memfd (its own descriptor, so that fclose leaves the memfd open).
inline std::FILE* stream_on(const MemFile& file) {
  const int fd = ::dup(file.fd);
  check(fd >= 0);
  std::FILE* stream = ::fdopen(fd, "w");
  check(stream != nullptr);
  return stream;
}

/// The bounds on a simulate or servo run in the fuzz targets, through the commands' own rules
/// (CommandContext): the estimate refuses a run beyond them up front, the cap stops one that
/// reaches them. An rk4 step takes about 90 us under the sanitizers (measured: 9,500 steps in
/// 0.9 s), so 10,000 steps stay near a second per run and two runs (fuzz_options' output
/// failure) well within run.sh's -timeout=5; 2 MB is about 2,000 rows of simulate's CSV.
inline constexpr long long kFuzzMaxSteps = 10'000;
inline constexpr double kFuzzMaxTableBytes = 2e6;

/// The status of a run that was parsed but not executed.
inline constexpr int kParsedOnly = -2;

struct Run {
  int status = -1;
  std::string out;
  std::string err;
};

/// Runs `tmbs <args>` as main() does, with stdout and stderr on memfds; `limit`: the most
/// bytes stdout may take (its writes beyond fail); `execute` false: parse the arguments only.
inline Run run_command(const std::vector<std::string>& arguments, std::optional<std::size_t> limit,
                       bool execute = true) {
  MemFile out(MFD_ALLOW_SEALING);
  MemFile err(0);
  if (limit) {
    check(::ftruncate(out.fd, static_cast<off_t>(*limit)) == 0);
    check(::fcntl(out.fd, F_ADD_SEALS, F_SEAL_GROW | F_SEAL_SHRINK) == 0);
  }
  std::FILE* const saved_out = stdout;
  std::FILE* const saved_err = stderr;
  stdout = stream_on(out);
  stderr = stream_on(err);
  Run run;
  {
    tmbs::cli::CommandContext context;
    context.max_simulate_steps = kFuzzMaxSteps;
    context.max_table_bytes = kFuzzMaxTableBytes;
    CLI::App app{"tmbs", "tmbs"};
    app.add_option("--config", context.config_path, "configuration");
    app.require_subcommand(0, 1);
    tmbs::cli::add_commands(app, context);
    tmbs::cli::apply_option_conventions(app);
    std::vector<std::string> args = arguments;
    if (const auto stop = tmbs::cli::prepare_arguments(app, args)) {
      run.status = *stop;
    } else {
      std::vector<const char*> pointers;
      for (const std::string& arg : args) {
        pointers.push_back(arg.c_str());
      }
      try {
        app.parse(static_cast<int>(pointers.size()), pointers.data());
        if (auto once = tmbs::cli::check_options_given_once(app); !once) {
          std::fprintf(stderr, "tmbs: %s\n", once.message().c_str());
          run.status = tmbs::cli::kExitUsage;
        } else {
          check(static_cast<bool>(context.run));  // every argument list names a command
          context.platform = tmbs::default_platform();
          run.status = execute ? context.run(context) : kParsedOnly;
        }
      } catch (const CLI::ParseError& error) {
        run.status = tmbs::cli::report_parse_error(app, error);
      }
    }
  }
  for (std::FILE* stream : {stdout, stderr}) {
    (void)std::fflush(stream);
    tmbs::io::forget_write_failure(stream);  // the next stream may open at this address
    (void)std::fclose(stream);
  }
  stdout = saved_out;
  stderr = saved_err;
  run.out = out.written();
  run.err = err.written();
  return run;
}

}  // namespace fuzz
