# libFuzzer targets (TMBS_BUILD_FUZZERS, the `fuzz` preset: clang with
# -fsanitize=fuzzer-no-link,address,undefined on every library). Each target is linked with
# -fsanitize=fuzzer; fuzz/run.sh runs each for a bounded time on a copy of its seed corpus
# fuzz/corpus/<target>/ (`make fuzz`).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TMBS_BUILD_FUZZERS needs clang (libFuzzer); use the `fuzz` preset")
endif()
# Each target links the one library it exercises.
set(fuzz_list_directed_library tmbs::menu)
set(fuzz_menu_library tmbs::menu)
set(fuzz_csv_reader_library tmbs::io)
set(fuzz_config_library tmbs::config)
set(fuzz_batch_library tmbs::cli)
set(fuzz_options_library tmbs::cli)
foreach(target IN ITEMS fuzz_list_directed fuzz_menu fuzz_csv_reader fuzz_config fuzz_batch
                      fuzz_options)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ${${target}_library} tmbs_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
