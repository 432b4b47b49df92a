// `tmbs pose` beside a plain Newton port (tmbs_plain_pose, plain_pose_port.cpp: the same
// fields without row policy or certificate), both one CSV in and one CSV out over 200,000
// rows: random poses (each row far from the last) and a 1 kHz trajectory. child_cpu_s is the
// CPU time of the process; compare each pair's.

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

constexpr std::size_t kRows = 200000;

/// The two length files (removed at exit).
class PipelineFiles {
 public:
  PipelineFiles() {
    directory_ = std::filesystem::temp_directory_path() /
                 fmt::format("tmbs-pipeline-{}", static_cast<long>(::getpid()));
    std::filesystem::create_directories(directory_);
    const Geometry geometry = tmbs_geometry();
    const std::vector<Pose> poses = random_poses(kRows);
    std::vector<Vector6d> scattered(poses.size());
    actuator_lengths_batch(geometry, poses, scattered);
    std::vector<Vector6d> trajectory(kRows);
    for (std::size_t n = 0; n < kRows; ++n) {
      // The trajectory of cli_bench.cpp: each axis a sinusoid of 0.3 rad or 25 in at 0.1 to
      // 0.6 Hz, sampled at 1 kHz.
      const double t_s = 1e-3 * static_cast<double>(n);
      Vector6d dof;
      for (int k = 0; k < 6; ++k) {
        const double amplitude = k < 3 ? 0.3 : 25.0;
        dof(k) = amplitude * std::sin(2.0 * 3.141592653589793 * (0.1 + 0.1 * k) * t_s + k);
      }
      trajectory[n] = actuator_lengths(geometry, Pose::from_vector(dof));
    }
    write(scattered_path(), scattered);
    write(trajectory_path(), trajectory);
  }
  PipelineFiles(const PipelineFiles&) = delete;
  PipelineFiles& operator=(const PipelineFiles&) = delete;
  ~PipelineFiles() {
    std::error_code ignored;
    std::filesystem::remove_all(directory_, ignored);
  }

  std::filesystem::path scattered_path() const { return directory_ / "scattered.csv"; }
  std::filesystem::path trajectory_path() const { return directory_ / "trajectory.csv"; }
  std::filesystem::path output_path() const { return directory_ / "output.csv"; }

 private:
  static void write(const std::filesystem::path& path, const std::vector<Vector6d>& lengths) {
    fmt::memory_buffer text;
    fmt::format_to(std::back_inserter(text), "L1,L2,L3,L4,L5,L6\n");
    for (const Vector6d& l : lengths) {
      fmt::format_to(std::back_inserter(text), "{},{},{},{},{},{}\n", l(0), l(1), l(2), l(3), l(4),
                     l(5));
    }
    write_input_file(path, std::string_view(text.data(), text.size()));
  }

  std::filesystem::path directory_;
};

const PipelineFiles& pipeline_files() {
  static const PipelineFiles files;
  return files;
}

/// `tmbs pose` on the rows of `input`, with --threads `threads` (0: one per core).
void run_pose(benchmark::State& state, const std::filesystem::path& input, int threads = 0) {
  const PipelineFiles& files = pipeline_files();
  time_command(state,
               fmt::format("'{}' pose --threads {} --input '{}' --format csv > '{}'",
                           TMBS_EXECUTABLE, threads, input.string(), files.output_path().string()),
               files.output_path(), kRows);
}

void run_plain_port(benchmark::State& state, const std::filesystem::path& input) {
  const PipelineFiles& files = pipeline_files();
  time_command(state,
               fmt::format("'{}' '{}' > '{}'", TMBS_PLAIN_POSE, input.string(),
                           files.output_path().string()),
               files.output_path(), kRows);
}

void BM_Pipeline_Pose_Scattered_200k(benchmark::State& state) {
  run_pose(state, pipeline_files().scattered_path());
}
void BM_Pipeline_PlainPort_Scattered_200k(benchmark::State& state) {
  run_plain_port(state, pipeline_files().scattered_path());
}
void BM_Pipeline_Pose_Trajectory_200k(benchmark::State& state) {
  run_pose(state, pipeline_files().trajectory_path());
}
void BM_Pipeline_PlainPort_Trajectory_200k(benchmark::State& state) {
  run_plain_port(state, pipeline_files().trajectory_path());
}
/// The same rows on one thread (--threads 1): the work a row costs.
void BM_Pipeline_PoseOneThread_Scattered_200k(benchmark::State& state) {
  run_pose(state, pipeline_files().scattered_path(), 1);
}
void BM_Pipeline_PoseOneThread_Trajectory_200k(benchmark::State& state) {
  run_pose(state, pipeline_files().trajectory_path(), 1);
}
BENCHMARK(BM_Pipeline_PoseOneThread_Scattered_200k)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK(BM_Pipeline_PoseOneThread_Trajectory_200k)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK(BM_Pipeline_Pose_Scattered_200k)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK(BM_Pipeline_PlainPort_Scattered_200k)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK(BM_Pipeline_Pose_Trajectory_200k)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK(BM_Pipeline_PlainPort_Trajectory_200k)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
}  // namespace tmbs::bench
