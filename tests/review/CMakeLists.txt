# Regression tests of the review findings: GoogleTest cases that run the built tmbs as a user
# (and an attacker) would, on failing output, absurd configurations, chained pipelines and
# malformed files, and check its exit status, its messages and that every row marked ok holds
# only finite numbers. They depend on nothing but the executable.
find_package(nlohmann_json 3 REQUIRED)
add_executable(review_test review_test.cpp)
target_link_libraries(review_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest
                                          GTest::gtest_main tmbs_warnings)
target_compile_definitions(review_test PRIVATE
  TMBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TMBS_EXECUTABLE="$<TARGET_FILE:tmbs>")
add_dependencies(review_test tmbs)
gtest_discover_tests(review_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS review)
