# The layout's rules, checked on the sources themselves: the index of the report's equations
# covers Eq 1-84 and names only functions that exist, no C++ source file under src/, tests/,
# bench/, fuzz/ or python/src/ grows past 450 lines, no source includes <regex>, every path the
# documents name exists, the front ends include what is theirs, and every mutant of `make
# mutate` still applies and names test executables that exist.
add_test(NAME layout.equation_index
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/equations_index.cmake)
# No file is pending a split (source_size.cmake's PENDING): every one is within the limit.
add_test(NAME layout.source_file_size
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DLIMIT=450 -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/source_size.cmake)
# No source includes <regex> (no_regex.cmake says why).
add_test(NAME layout.no_regex COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P
                                      ${CMAKE_CURRENT_SOURCE_DIR}/no_regex.cmake)
# Every path the documents name exists (doc_paths.cmake).
add_test(NAME layout.doc_paths COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P
                                       ${CMAKE_CURRENT_SOURCE_DIR}/doc_paths.cmake)
# The Python module includes no tmbs/cli/ header; src/app includes neither CLI11 nor tmbs/cli/
# (front_end_includes.cmake).
add_test(NAME layout.front_end_includes
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/front_end_includes.cmake)
# The core includes nothing above it: no common, io, ..., fmt or stdio (core_includes.cmake).
add_test(NAME layout.core_includes
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/core_includes.cmake)
# Every mutant of `make mutate` still applies: its snippet is in the sources exactly once.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME layout.mutants_apply
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/mutate/mutate.py --check)
set_tests_properties(layout.equation_index layout.source_file_size layout.no_regex
                     layout.doc_paths layout.front_end_includes layout.core_includes
                     layout.mutants_apply
                     PROPERTIES LABELS layout)
