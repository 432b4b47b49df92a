// The hot paths allocate nothing: this executable replaces the global operator new (and, where
// no sanitizer owns the allocator, malloc itself, which Eigen's dynamic matrices use) with
// counting versions, and runs each hot path between two readings of the count.

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include "tmbs/fast/batch.hpp"
#include "tmbs/fast/fast_forward_kinematics.hpp"
#include "tmbs/kinematics/euler.hpp"
#include "tmbs/kinematics/forward_kinematics.hpp"
#include "tmbs/kinematics/jacobian.hpp"
#include "tmbs/kinematics/kinematics.hpp"
#include "tmbs/kinematics/statics.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define TMBS_SANITIZED_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define TMBS_SANITIZED_ALLOCATOR 1
#endif
#endif

namespace {

std::atomic<long> g_allocations{0};

void* counted_new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* memory = std::malloc(size == 0 ? 1 : size)) {
    return memory;
  }
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) { return counted_new(size); }
void* operator new[](std::size_t size) { return counted_new(size); }
void operator delete(void* memory) noexcept { std::free(memory); }
void operator delete[](void* memory) noexcept { std::free(memory); }
void operator delete(void* memory, std::size_t) noexcept { std::free(memory); }
void operator delete[](void* memory, std::size_t) noexcept { std::free(memory); }

#ifndef TMBS_SANITIZED_ALLOCATOR
// glibc's own entry points, to which the counting malloc family forwards.
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* __libc_calloc(std::size_t count, std::size_t size);
extern "C" void* __libc_realloc(void* memory, std::size_t size);
extern "C" void* __libc_memalign(std::size_t alignment, std::size_t size);
extern "C" void __libc_free(void* memory);

extern "C" void* malloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t count, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
extern "C" void* realloc(void* memory, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(memory, size);
}
extern "C" void* aligned_alloc(std::size_t alignment, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, size);
}
extern "C" int posix_memalign(void** memory, std::size_t alignment, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  *memory = __libc_memalign(alignment, size);
  return *memory == nullptr ? 12 /* ENOMEM */ : 0;
}
extern "C" void free(void* memory) { __libc_free(memory); }
#endif

namespace tmbs {
namespace {

long allocations() { return g_allocations.load(std::memory_order_relaxed); }

/// Runs `work` and returns how many allocations it made.
template <typename Work>
long allocations_of(Work&& work) {
  const long before = allocations();
  work();
  return allocations() - before;
}

TEST(Allocation, TheCounterSeesAllocations) {
  // The test would be empty if the counter missed them: a vector and an Eigen dynamic matrix.
  EXPECT_GE(allocations_of([] {
              std::vector<double> values(100, 1.0);
              volatile double sink = values[50];
              (void)sink;
            }),
            1);
#ifndef TMBS_SANITIZED_ALLOCATOR
  EXPECT_GE(allocations_of([] {
              Eigen::MatrixXd matrix = Eigen::MatrixXd::Identity(20, 20);
              volatile double sink = matrix(3, 3);
              (void)sink;
            }),
            1);
#endif
}

TEST(Allocation, HotPathsAllocateNothing) {
  const Geometry geometry = tmbs_geometry();
  const MassProperties mass = tmbs_mass_properties();
  Pose pose;
  pose.euler = Eigen::Vector3d(0.1, -0.2, 0.3);
  pose.offset = Eigen::Vector3d(10.0, -20.0, 15.0);
  const ActuatorState state = actuator_state(geometry, pose);
  const Vector6d length = state.length;
  std::vector<Pose> poses(100, pose);
  std::vector<Vector6d> lengths(poses.size());
  std::vector<double> angles(100, 0.3);
  std::vector<double> sines(angles.size());
  std::vector<double> cosines(angles.size());
  ForwardKinematicsOptions fixed_count;
  fixed_count.mode = IterationMode::kFixedCount;
  const Vector6d force_lb = Vector6d::Constant(1000.0);
  const Matrix6d S = rate_matrix(geometry, state);
  volatile double sink = 0.0;

  EXPECT_EQ(allocations_of([&] { sink = actuator_lengths(geometry, pose)(0); }), 0);
  EXPECT_EQ(allocations_of([&] { sink = actuator_state(geometry, pose).length(0); }), 0);
  EXPECT_EQ(allocations_of([&] {
              sink = actuator_rates(geometry, state, Eigen::Vector3d(0.1, 0.2, 0.3),
                                    Eigen::Vector3d(1.0, 2.0, 3.0))
                         .length_rate(0);
            }),
            0);
  EXPECT_EQ(allocations_of([&] { sink = rate_matrix(geometry, state)(0, 0); }), 0);
  EXPECT_EQ(allocations_of([&] {
              sink = rate_matrices(geometry, state, mass.inertia_P, mass.mass_menu).D(0, 0);
            }),
            0);
  EXPECT_EQ(
      allocations_of([&] { sink = platform_wrench(geometry, state, force_lb).net_force_B(0); }), 0);
  EXPECT_EQ(allocations_of([&] { sink = wrench_matrix(geometry, state)(0, 0); }), 0);
  EXPECT_EQ(allocations_of([&] { sink = euler_parameters(state.R_BP)(0); }), 0);
  EXPECT_EQ(
      allocations_of([&] { sink = euler_rates(pose.euler, Eigen::Vector3d(0.1, 0.2, 0.3))(0); }),
      0);
  EXPECT_EQ(allocations_of([&] {
              sink = length_residuals(geometry, unknowns_from_pose(geometry, pose), length)(0);
            }),
            0);
  EXPECT_EQ(allocations_of([&] {
              sink = residual_jacobian(geometry, unknowns_from_pose(geometry, pose))(0, 0);
            }),
            0);
  EXPECT_EQ(allocations_of([&] {
              sink = solve_forward_kinematics(geometry, length, ForwardKinematicsOptions{}).w(0);
            }),
            0);
  EXPECT_EQ(
      allocations_of([&] { sink = solve_forward_kinematics(geometry, length, fixed_count).w(0); }),
      0);
  EXPECT_EQ(allocations_of([&] {
              sink =
                  solve_forward_kinematics_fast(geometry, length, ForwardKinematicsOptions{}).w(0);
            }),
            0);
  EXPECT_EQ(allocations_of(
                [&] { sink = solve_forward_kinematics_fast(geometry, length, fixed_count).w(0); }),
            0);
  EXPECT_EQ(allocations_of([&] {
              sink = static_cast<double>(actuator_lengths_batch(geometry, poses, lengths));
            }),
            0);
  EXPECT_EQ(
      allocations_of([&] { sink = static_cast<double>(sin_cos_batch(angles, sines, cosines)); }),
      0);
  EXPECT_EQ(allocations_of([&] { sink = condition_number(S); }), 0);
  EXPECT_EQ(allocations_of([&] { sink = condition_number_by_rotations(S); }), 0);
}

TEST(Allocation, RecordingIteratesIsTheOnlyAllocatingOption) {
  const Geometry geometry = tmbs_geometry();
  const Vector6d length = actuator_lengths(geometry, Pose::neutral());
  ForwardKinematicsOptions options;
  options.record_iterates = true;
  EXPECT_GE(allocations_of([&] {
              const ForwardKinematicsResult result =
                  solve_forward_kinematics(geometry, length, options);
              EXPECT_FALSE(result.iterates.empty());
            }),
            1);
}

}  // namespace
}  // namespace tmbs
