# The Google Benchmark suite (Debian's libbenchmark-dev); `make bench` builds and runs it.
find_package(benchmark REQUIRED)

file(GLOB TMBS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(tmbs_bench ${TMBS_BENCH_SOURCES} allocation_counter.cpp)
target_link_libraries(tmbs_bench PRIVATE tmbs::core tmbs::sim tmbs::cli fmt::fmt benchmark::benchmark benchmark::benchmark_main
                                         tmbs_warnings)
target_include_directories(tmbs_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(tmbs_bench PRIVATE TMBS_EXECUTABLE="$<TARGET_FILE:tmbs>")
add_dependencies(tmbs_bench tmbs)
