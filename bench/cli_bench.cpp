// The batch commands end to end: `tmbs lengths` and `tmbs pose` over CSV files of 1,000,000
// rows that the benchmark writes to a temporary directory, timed by the wall clock around the
// whole process (start, parse, solve, format, output written to a file).

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "command_timing.hpp"
#include "fixtures.hpp"
#include "tmbs/fast/batch.hpp"
#include "tmbs/kinematics/kinematics.hpp"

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

    // A trajectory sampled at 1 kHz: each axis a sinusoid of 0.3 rad or 25 in at 0.1 to 0.6 Hz,
    // the case `tmbs pose` starts each row from the previous row's pose for.
    const Geometry geometry = tmbs_geometry();
    fmt::memory_buffer trajectory_csv;
    fmt::memory_buffer motion_csv;  // the same motion as T and the pose, for tmbs trajectory
    fmt::format_to(std::back_inserter(trajectory_csv), "L1,L2,L3,L4,L5,L6\n");
    fmt::format_to(std::back_inserter(motion_csv), "T,EUx,EUy,EUz,X,Y,Z\n");
    for (std::size_t n = 0; n < kCsvRows; ++n) {
      const double t_s = 1e-3 * static_cast<double>(n);
      Vector6d dof;
      for (int k = 0; k < 6; ++k) {
        const double amplitude = k < 3 ? 0.3 : 25.0;
        dof(k) = amplitude * std::sin(2.0 * 3.141592653589793 * (0.1 + 0.1 * k) * t_s + k);
      }
      const Vector6d length = actuator_lengths(geometry, Pose::from_vector(dof));
      fmt::format_to(std::back_inserter(motion_csv), "{},{},{},{},{},{},{}\n", t_s, dof(0), dof(1),
                     dof(2), dof(3), dof(4), dof(5));
      fmt::format_to(std::back_inserter(trajectory_csv), "{},{},{},{},{},{}\n", length(0),
                     length(1), length(2), length(3), length(4), length(5));
    }
    write(trajectory_path(), trajectory_csv);
    write(motion_path(), motion_csv);
  }
  CsvFiles(const CsvFiles&) = delete;
  CsvFiles& operator=(const CsvFiles&) = delete;
  ~CsvFiles() {
    std::error_code ignored;
    std::filesystem::remove_all(directory_, ignored);
  }

  std::filesystem::path poses_path() const { return directory_ / "poses.csv"; }
  std::filesystem::path lengths_path() const { return directory_ / "lengths.csv"; }
  std::filesystem::path trajectory_path() const { return directory_ / "trajectory.csv"; }
  std::filesystem::path motion_path() const { return directory_ / "motion.csv"; }
  std::filesystem::path output_path() const { return directory_ / "output.csv"; }

 private:
  static void write(const std::filesystem::path& path, const fmt::memory_buffer& text) {
    write_input_file(path, std::string_view(text.data(), text.size()));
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
  time_command(state, command, files.output_path(), kCsvRows);
}

void BM_Cli_Lengths_1M(benchmark::State& state) {
  run_command(state, "lengths", csv_files().poses_path());
}
BENCHMARK(BM_Cli_Lengths_1M)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Cli_Pose_1M(benchmark::State& state) {
  run_command(state, "pose", csv_files().lengths_path());
}
BENCHMARK(BM_Cli_Pose_1M)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Cli_PoseTrajectory_1M(benchmark::State& state) {
  run_command(state, "pose", csv_files().trajectory_path());
}
BENCHMARK(BM_Cli_PoseTrajectory_1M)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Cli_Trajectory_1M(benchmark::State& state) {
  run_command(state, "trajectory", csv_files().motion_path());
}
BENCHMARK(BM_Cli_Trajectory_1M)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Cli_TrajectorySummary_1M(benchmark::State& state) {
  run_command(state, "trajectory --summary --stroke 130,190 --force 0,40000",
              csv_files().motion_path());
}
BENCHMARK(BM_Cli_TrajectorySummary_1M)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_Cli_PoseCold_1M(benchmark::State& state) {
  run_command(state, "pose --cold", csv_files().lengths_path());
}
BENCHMARK(BM_Cli_PoseCold_1M)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace tmbs::bench
