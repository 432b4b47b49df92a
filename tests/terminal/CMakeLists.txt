# Text for a terminal: tmbs run at widths given by COLUMNS and at pseudo-terminals of several
# sizes (tables, help, the man page), and the menu at a terminal (a bad answer's message).
tmbs_add_subject_tests(LIBRARIES util SLOW servo_progress_test terminal_text_test TARGETS targets)
# The man page built with tmbs (cmake/TmbsInstall.cmake), read through man at 80 columns.
foreach(target IN LISTS targets)
  target_compile_definitions(${target} PRIVATE TMBS_MAN_PAGE="${TMBS_MAN_PAGE}")
  add_dependencies(${target} tmbs_man_page)
endforeach()
