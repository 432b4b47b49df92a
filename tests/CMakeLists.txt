find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: one GoogleTest executable per file of tests/unit.
file(GLOB TMBS_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
foreach(test_source IN LISTS TMBS_UNIT_TESTS)
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_include_directories(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${test_name} PRIVATE tmbs_cli GTest::gtest GTest::gtest_main tmbs_warnings)
  target_compile_definitions(${test_name} PRIVATE
    TMBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TMBS_EXECUTABLE="$<TARGET_FILE:tmbs>")
  add_dependencies(${test_name} tmbs)
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60)
endforeach()

# Further suites (golden transcripts, command-line tests, ...) each in a folder of their own.
file(GLOB TMBS_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(test_dir IN LISTS TMBS_TEST_DIRS)
  if(IS_DIRECTORY ${test_dir} AND EXISTS ${test_dir}/CMakeLists.txt)
    add_subdirectory(${test_dir})
  endif()
endforeach()
