# Text for a terminal: tmbs run at widths given by COLUMNS and at pseudo-terminals of several
# sizes (tables, help, the man page), and the menu at a terminal (a bad answer's message).
file(GLOB TMBS_TERMINAL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
tmbs_add_test(terminal_test SOURCES ${TMBS_TERMINAL_TESTS} LIBRARIES util)
# The man page built with tmbs (cmake/TmbsInstall.cmake), read through man at 80 columns.
target_compile_definitions(terminal_test PRIVATE TMBS_MAN_PAGE="${TMBS_MAN_PAGE}")
add_dependencies(terminal_test tmbs_man_page)
