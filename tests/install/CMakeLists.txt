# cmake --install into a scratch prefix puts tmbs, its man page, the completions and
# data/*.toml where Debian looks for them, and each works (install_test.cmake).
add_test(NAME install.scratch_prefix
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_scratch -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install.scratch_prefix PROPERTIES LABELS install)
