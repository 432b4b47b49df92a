find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)

# tmbs_test_text(<source> <out-var>): the text of a test source and of the test headers it
# includes, recursively ("name.hpp" beside the including file or in tests/support).
function(tmbs_test_text source out_text)
  set(pending ${source})
  set(seen)
  set(text "")
  while(pending)
    list(POP_FRONT pending file)
    if(file IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${file})
    file(READ ${file} content)
    string(APPEND text "${content}")
    get_filename_component(folder ${file} DIRECTORY)
    string(REGEX MATCHALL "#include \"[A-Za-z0-9_]+\\.hpp\"" includes "${content}")
    foreach(include IN LISTS includes)
      string(REGEX REPLACE "#include \"(.*)\"" "\\1" header "${include}")
      foreach(candidate ${folder}/${header} ${PROJECT_SOURCE_DIR}/tests/support/${header})
        if(EXISTS ${candidate})
          list(APPEND pending ${candidate})
          break()
        endif()
      endforeach()
    endforeach()
  endwhile()
  set(${out_text} "${text}" PARENT_SCOPE)
endfunction()

# tmbs_test_links(<source> <out-var>): the narrowest libraries a test source needs, read from
# its includes and those of the test headers it includes (tmbs_test_text): "tmbs/<lib>/..."
# links tmbs::<lib> (app, cli, config, io, menu, sim), anything else the core alone; <fmt/...>
# links fmt, <nlohmann/...> nlohmann_json. A source that runs the executable (it names
# TMBS_EXECUTABLE or includes run_tmbs.hpp) gets TMBS_EXECUTABLE defined and depends on the
# tmbs target.
function(tmbs_test_links source out_libraries out_runs_tmbs)
  tmbs_test_text(${source} text)
  set(libraries tmbs::core)
  foreach(lib IN ITEMS common io config sim app menu cli)
    if(text MATCHES "#include \"tmbs/${lib}/")
      list(APPEND libraries tmbs::${lib})
    endif()
  endforeach()
  if(text MATCHES "#include <fmt/")
    list(APPEND libraries fmt::fmt)
  endif()
  if(text MATCHES "#include <nlohmann/")
    list(APPEND libraries nlohmann_json::nlohmann_json)
  endif()
  set(runs OFF)
  if(text MATCHES "TMBS_EXECUTABLE|run_tmbs\\.hpp")
    set(runs ON)
  endif()
  set(${out_libraries} ${libraries} PARENT_SCOPE)
  set(${out_runs_tmbs} ${runs} PARENT_SCOPE)
endfunction()

# tmbs_add_test(<name> SOURCES <sources>... [LIBRARIES <extra>...] [LABELS <label>...]): a
# GoogleTest executable linking what its sources include (see tmbs_test_links), with
# tests/support on the include path; each of its tests carries the labels.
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
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  if(ARG_LABELS)
    # The labels, set by a script ctest reads after the discovered tests (gtest_discover_tests's
    # PROPERTIES would split a list of labels into properties of their own).
    set(script ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    file(WRITE ${script} "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} "
                         "PROPERTIES LABELS \"${ARG_LABELS}\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
  endif()
endfunction()

# tmbs_add_subject_tests([LIBRARIES <extra>...] [SLOW <name>...] [TARGETS <out-var>]): one
# GoogleTest executable per *_test.cpp of the calling folder (new files are picked up), named
# after the file (tmbs_add_test). Every test carries the folder's name as a label, and those of
# the executables named after SLOW the label `slow` too (`ctest -LE slow` leaves them out).
# TARGETS receives the executables' names, for a folder's own settings.
function(tmbs_add_subject_tests)
  cmake_parse_arguments(PARSE_ARGV 0 ARG "" "TARGETS" "LIBRARIES;SLOW")
  get_filename_component(subject ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  set(targets)
  foreach(source IN LISTS sources)
    get_filename_component(name ${source} NAME_WE)
    set(labels ${subject})
    if(name IN_LIST ARG_SLOW)
      list(APPEND labels slow)
    endif()
    tmbs_add_test(${name} SOURCES ${source} LIBRARIES ${ARG_LIBRARIES} LABELS ${labels})
    list(APPEND targets ${name})
  endforeach()
  foreach(name IN LISTS ARG_SLOW)
    if(NOT name IN_LIST targets)
      message(FATAL_ERROR "tmbs_add_subject_tests: SLOW names ${name}, not a test of ${subject}")
    endif()
  endforeach()
  if(ARG_TARGETS)
    set(${ARG_TARGETS} ${targets} PARENT_SCOPE)
  endif()
endfunction()

# The tests, in folders named by the behaviour they check, each with a CMakeLists.txt (new
# folders are picked up); tests/support holds the helpers they share.
file(GLOB TMBS_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(test_dir IN LISTS TMBS_TEST_DIRS)
  if(IS_DIRECTORY ${test_dir} AND EXISTS ${test_dir}/CMakeLists.txt)
    add_subdirectory(${test_dir})
  endif()
endforeach()
