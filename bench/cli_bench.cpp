// The batch commands end to end: `tmbs lengths` and `tmbs pose` over CSV files of 1,000,000
// rows that the benchmark writes to a temporary directory, timed by the wall clock around the
// whole process (start, parse, solve, format, output written to a file).

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "fixtures.hpp"
#include "tmbs/batch.hpp"

namespace tmbs::bench {
namespace {

constexpr std::size_t kCsvRows = 1000000;

/// The directory of the generated files (removed at exit).
class CsvFiles {
 public:
  CsvFiles() {
    directory_ = std::filesystem::temp_directory_path() /
                 fmt::format("tmbs-bench-{}", static_cast<long>(::getpid()));
    std::filesystem::create_directories(directory_);
    const std::vector<Pose> poses = random_poses(kCsvRows);
    std::vector<Vector6d> lengths(poses.size());
    actuator_lengths_batch(tmbs_geometry(), poses, lengths);
    fmt::memory_buffer pose_csv;
    fmt::memory_buffer length_csv;
    fmt::format_to(std::back_inserter(pose_csv), "EUx,EUy,EUz,X,Y,Z\n");
    fmt::format_to(std::back_inserter(length_csv), "L1,L2,L3,L4,L5,L6\n");
    for (std::size_t n = 0; n < poses.size(); ++n) {
      const Vector6d dof = poses[n].to_vector();
      fmt::format_to(std::back_inserter(pose_csv), "{},{},{},{},{},{}\n", dof(0), dof(1), dof(2),
                     dof(3), dof(4), dof(5));
      fmt::format_to(std::back_inserter(length_csv), "{},{},{},{},{},{}\n", lengths[n](0),
                     lengths[n](1), lengths[n](2), lengths[n](3), lengths[n](4), lengths[n](5));
    }
    write(poses_path(), pose_csv);
    write(lengths_path(), length_csv);
  }
  CsvFiles(const CsvFiles&) = delete;
  CsvFiles& operator=(const CsvFiles&) = delete;
  ~CsvFiles() {
    std::error_code ignored;
    std::filesystem::remove_all(directory_, ignored);
  }

  std::filesystem::path poses_path() const { return directory_ / "poses.csv"; }
  std::filesystem::path lengths_path() const { return directory_ / "lengths.csv"; }
  std::filesystem::path output_path() const { return directory_ / "output.csv"; }

 private:
  static void write(const std::filesystem::path& path, const fmt::memory_buffer& text) {
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (file == nullptr || std::fwrite(text.data(), 1, text.size(), file) != text.size()) {
      std::fprintf(stderr, "cannot write %s\n", path.c_str());
      std::exit(2);
    }
    std::fclose(file);
  }

  std::filesystem::path directory_;
};

const CsvFiles& csv_files() {
  static const CsvFiles files;
  return files;
}

/// Runs `tmbs <arguments> --input <input> --format csv > output` per iteration, timing the
/// wall clock; reports the rows per second and the output size.
void run_command(benchmark::State& state, const std::string& arguments,
                 const std::filesystem::path& input) {
  const CsvFiles& files = csv_files();
  const std::string command =
      fmt::format("'{}' {} --input '{}' --format csv > '{}'", TMBS_EXECUTABLE, arguments,
                  input.string(), files.output_path().string());
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const int status = std::system(command.c_str());
    const auto stop = std::chrono::steady_clock::now();
    if (status != 0) {
      state.SkipWithError(("command failed: " + command).c_str());
      break;
    }
    state.SetIterationTime(std::chrono::duration<double>(stop - start).count());
  }
  state.counters["rows"] = static_cast<double>(kCsvRows);
  std::error_code error;
  const auto size = std::filesystem::file_size(files.output_path(), error);
  state.counters["output_MB"] = error ? 0.0 : static_cast<double>(size) / 1e6;
  state.counters["per_row"] = benchmark::Counter(
      static_cast<double>(kCsvRows),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Cli_Lengths_1M(benchmark::State& state) {
  run_command(state, "lengths", csv_files().poses_path());
}
BENCHMARK(BM_Cli_Lengths_1M)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Cli_Pose_1M(benchmark::State& state) {
  run_command(state, "pose", csv_files().lengths_path());
}
BENCHMARK(BM_Cli_Pose_1M)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Cli_PoseCold_1M(benchmark::State& state) {
  run_command(state, "pose --cold", csv_files().lengths_path());
}
BENCHMARK(BM_Cli_PoseCold_1M)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace tmbs::bench
