# Command-level tests of the numerical edges and resource bounds: GoogleTest cases that run the
# built tmbs (menu and batch commands) on absurd, singular, unreachable and huge input and
# check its messages, exit statuses and peak memory.
find_package(nlohmann_json 3 REQUIRED)
add_executable(edges_test edges_test.cpp)
target_include_directories(edges_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support
                                              ${PROJECT_SOURCE_DIR}/tests/cli)
target_link_libraries(edges_test PRIVATE tmbs_cli nlohmann_json::nlohmann_json GTest::gtest
                                         GTest::gtest_main tmbs_warnings)
target_compile_definitions(edges_test PRIVATE
  TMBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TMBS_EXECUTABLE="$<TARGET_FILE:tmbs>")
add_dependencies(edges_test tmbs)
gtest_discover_tests(edges_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS edges)
