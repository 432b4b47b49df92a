#pragma once
/// \file
/// Timing a command line of the benchmarks (cli_bench.cpp, pipeline_bench.cpp): the wall clock
/// around the whole process and the CPU time of the process, with the output's size and the
/// rows whose status is not ok.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include <sys/resource.h>
#include <sys/wait.h>

namespace tmbs::bench {

/// User and system CPU time of the terminated children so far [s].
inline double children_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  const auto seconds = [](const timeval& time) {
    return static_cast<double>(time.tv_sec) + 1e-6 * static_cast<double>(time.tv_usec);
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

/// Rows of a CSV output whose last field (the status) is not "ok".
inline long count_failed_rows(const std::filesystem::path& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    return -1;
  }
  long failed = 0;
  bool header = true;
  char line[1 << 16];
  while (std::fgets(line, sizeof line, file) != nullptr) {
    const std::string_view text(line);
    if (header) {
      header = false;
      continue;
    }
    const std::size_t comma = text.rfind(',');
    const std::string_view status = text.substr(comma == std::string_view::npos ? 0 : comma + 1);
    failed += status.starts_with("ok") ? 0 : 1;
  }
  std::fclose(file);
  return failed;
}

/// Runs `command` (a shell line writing `output`) once per iteration, timing the wall clock;
/// reports the command's CPU time (child_cpu_s), the rows per second and the output size.
inline void time_command(benchmark::State& state, const std::string& command,
                         const std::filesystem::path& output, std::size_t rows) {
  double child_cpu_s = 0.0;
  for (auto _ : state) {
    const double cpu_before = children_cpu_seconds();
    const auto start = std::chrono::steady_clock::now();
    const int status = std::system(command.c_str());
    const auto stop = std::chrono::steady_clock::now();
    // Exit status 1: some rows failed, each marked in its status column; the run is complete.
    if (!WIFEXITED(status) || (WEXITSTATUS(status) != 0 && WEXITSTATUS(status) != 1)) {
      state.SkipWithError(("command failed: " + command).c_str());
      break;
    }
    child_cpu_s += children_cpu_seconds() - cpu_before;
    state.SetIterationTime(std::chrono::duration<double>(stop - start).count());
  }
  // The command's own CPU time (user + system): on a shared machine, what one core costs.
  state.counters["child_cpu_s"] =
      benchmark::Counter(child_cpu_s, benchmark::Counter::kAvgIterations);
  state.counters["failed_rows"] = static_cast<double>(count_failed_rows(output));
  state.counters["rows"] = static_cast<double>(rows);
  std::error_code error;
  const auto size = std::filesystem::file_size(output, error);
  state.counters["output_MB"] = error ? 0.0 : static_cast<double>(size) / 1e6;
  state.counters["per_row"] =
      benchmark::Counter(static_cast<double>(rows), benchmark::Counter::kIsIterationInvariantRate |
                                                        benchmark::Counter::kInvert);
}

/// Writes `text` to `path` whole, or stops the benchmark process saying which file failed.
inline void write_input_file(const std::filesystem::path& path, std::string_view text) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr || std::fwrite(text.data(), 1, text.size(), file) != text.size()) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    std::exit(2);
  }
  std::fclose(file);
}

}  // namespace tmbs::bench
