# Command-line tests: GoogleTest cases that run the built tmbs with arguments and input files
# and check its output (parsed back with the CSV reader and nlohmann-json), its messages and
# its exit status.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB TMBS_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(cli_test ${TMBS_CLI_TESTS})
target_include_directories(cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(cli_test PRIVATE tmbs_cli nlohmann_json::nlohmann_json GTest::gtest
                                       GTest::gtest_main tmbs_warnings)
target_compile_definitions(cli_test PRIVATE
  TMBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TMBS_EXECUTABLE="$<TARGET_FILE:tmbs>")
add_dependencies(cli_test tmbs)
gtest_discover_tests(cli_test DISCOVERY_TIMEOUT 60)
