find_package(GTest REQUIRED)
include(GoogleTest)

# tmbs_test_links(<source> <out-var>): the narrowest libraries a test source needs, read from
# its includes: "tmbs/<lib>/..." links tmbs::<lib> (cli, config, io, menu, sim), anything else
# the core alone; <fmt/...> links fmt. A source that runs the executable (it names TMBS_EXECUTABLE or includes
# run_tmbs.hpp / cli_support.hpp) gets TMBS_EXECUTABLE defined and depends on the tmbs target.
function(tmbs_test_links source out_libraries out_runs_tmbs)
  file(READ ${source} text)
  set(libraries tmbs::core)
  foreach(lib IN ITEMS common io config sim menu cli)
    if(text MATCHES "#include \"tmbs/${lib}/")
      list(APPEND libraries tmbs::${lib})
    endif()
  endforeach()
  if(text MATCHES "#include <fmt/")
    list(APPEND libraries fmt::fmt)
  endif()
  set(runs OFF)
  if(text MATCHES "TMBS_EXECUTABLE|run_tmbs\\.hpp|cli_support\\.hpp")
    set(runs ON)
  endif()
  set(${out_libraries} ${libraries} PARENT_SCOPE)
  set(${out_runs_tmbs} ${runs} PARENT_SCOPE)
endfunction()

# tmbs_add_test(<name> <sources>... [LIBRARIES <extra>...]): a GoogleTest executable linking
# what its sources include (see tmbs_test_links), with tests/support on the include path.
function(tmbs_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;LIBRARIES;LABELS")
  set(all_libraries)
  set(runs_any OFF)
  foreach(source IN LISTS ARG_SOURCES)
    tmbs_test_links(${source} libraries runs)
    list(APPEND all_libraries ${libraries})
    if(runs)
      set(runs_any ON)
    endif()
  endforeach()
  list(REMOVE_DUPLICATES all_libraries)
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(${name} PRIVATE ${all_libraries} ${ARG_LIBRARIES} GTest::gtest
                                        GTest::gtest_main tmbs_warnings)
  target_compile_definitions(${name} PRIVATE TMBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(runs_any)
    target_compile_definitions(${name} PRIVATE TMBS_EXECUTABLE="$<TARGET_FILE:tmbs>")
    add_dependencies(${name} tmbs)
  endif()
  if(ARG_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${ARG_LABELS})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# Unit tests: one GoogleTest executable per file of tests/unit (new files are picked up).
file(GLOB TMBS_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
foreach(test_source IN LISTS TMBS_UNIT_TESTS)
  get_filename_component(test_name ${test_source} NAME_WE)
  tmbs_add_test(${test_name} SOURCES ${test_source})
endforeach()

# Further suites (golden transcripts, command-line tests, ...) each in a folder of their own
# with a CMakeLists.txt (new folders are picked up; they may call tmbs_add_test).
file(GLOB TMBS_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(test_dir IN LISTS TMBS_TEST_DIRS)
  if(IS_DIRECTORY ${test_dir} AND EXISTS ${test_dir}/CMakeLists.txt)
    add_subdirectory(${test_dir})
  endif()
endforeach()

# The certification test also checks the core's private enclosure of Krawczyk's operator.
target_include_directories(certification_test PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
# The stored start roots' test reads the core's private header of the assembly homotopy.
target_include_directories(stored_start_roots_test PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
