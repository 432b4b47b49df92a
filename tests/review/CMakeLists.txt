# Regression tests of the review findings: GoogleTest cases that run the built tmbs as a user
# (and an attacker) would, on failing output, absurd configurations, chained pipelines and
# malformed files, and check its exit status, its messages and that every row marked ok holds
# only finite numbers. They depend on nothing but the executable. One executable per group of
# findings, so that each runs in a few seconds.
find_package(nlohmann_json 3 REQUIRED)
foreach(group crash output messages property readme write_failure)
  add_executable(review_${group}_test review_${group}_test.cpp)
  target_include_directories(review_${group}_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(review_${group}_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest
                                                     GTest::gtest_main tmbs_warnings)
  target_compile_definitions(review_${group}_test PRIVATE
    TMBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TMBS_EXECUTABLE="$<TARGET_FILE:tmbs>")
  add_dependencies(review_${group}_test tmbs)
  gtest_discover_tests(review_${group}_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS review)
endforeach()

# Finding 24: cmake --install into a scratch prefix puts tmbs, its man page, the completions
# and data/*.toml where Debian looks for them, and each works (install_test.cmake).
add_test(NAME review_install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_scratch -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(review_install PROPERTIES LABELS review)
