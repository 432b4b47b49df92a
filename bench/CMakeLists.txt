# The Google Benchmark suite (Debian's libbenchmark-dev); `make bench` builds and runs it.
find_package(benchmark REQUIRED)

file(GLOB TMBS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(tmbs_bench ${TMBS_BENCH_SOURCES} allocation_counter.cpp)
target_link_libraries(tmbs_bench PRIVATE tmbs::core tmbs::sim tmbs::cli fmt::fmt benchmark::benchmark benchmark::benchmark_main
                                         tmbs_warnings)
target_include_directories(tmbs_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# The plain Newton port that pipeline_bench.cpp times `tmbs pose` against (Eigen, from_chars,
# fmt; the core only for the TMBS's joints).
add_executable(tmbs_plain_pose plain_pose_port.cpp)
target_link_libraries(tmbs_plain_pose PRIVATE tmbs::core fmt::fmt tmbs_warnings)
target_compile_definitions(tmbs_bench PRIVATE TMBS_EXECUTABLE="$<TARGET_FILE:tmbs>"
                                              TMBS_PLAIN_POSE="$<TARGET_FILE:tmbs_plain_pose>")
add_dependencies(tmbs_bench tmbs tmbs_plain_pose)
