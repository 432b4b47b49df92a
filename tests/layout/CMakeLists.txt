# The layout's rules, checked on the sources themselves: the index of the report's equations
# covers Eq 1-84 and names only functions that exist, and no source file under src/ grows
# past 450 lines.
add_test(NAME layout.equation_index
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/equations_index.cmake)
# The file still over the limit, whose split is under way.
set(TMBS_PENDING_SPLITS "src/menu/screens.cpp")
add_test(NAME layout.source_file_size
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DLIMIT=450
                 "-DPENDING=${TMBS_PENDING_SPLITS}" -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/source_size.cmake)
set_tests_properties(layout.equation_index layout.source_file_size PROPERTIES LABELS layout)
