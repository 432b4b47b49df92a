# libFuzzer targets (TMBS_BUILD_FUZZERS, the `fuzz` preset: clang with
# -fsanitize=fuzzer-no-link,address,undefined on every library). Each target is linked with
# -fsanitize=fuzzer; fuzz/run.sh runs each for a bounded time on a copy of its seed corpus
# fuzz/corpus/<target>/ (`make fuzz`).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TMBS_BUILD_FUZZERS needs clang (libFuzzer); use the `fuzz` preset")
endif()
foreach(target IN ITEMS fuzz_list_directed fuzz_menu fuzz_csv_reader fuzz_config)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE tmbs_cli tmbs_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
