# Golden transcripts: each cases/<case>.in is a scripted stdin for `tmbs menu`; ctest compares
# what tmbs writes with cases/<case>.out (stdout), cases/<case>.err (stderr, empty when the file
# is absent) and cases/<case>.status (exit status, 0 when absent), showing a diff on failure.
# Extra arguments (e.g. --no-pause) come from cases/<case>.args. See regenerate.sh.
file(GLOB TMBS_GOLDEN_INPUTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.in)
foreach(input IN LISTS TMBS_GOLDEN_INPUTS)
  get_filename_component(case_name ${input} NAME_WE)
  add_test(NAME golden.${case_name}
           COMMAND ${CMAKE_COMMAND} -DTMBS=$<TARGET_FILE:tmbs>
                   -DCASE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/cases -DCASE=${case_name}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/actual
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.cmake)
  set_tests_properties(golden.${case_name} PROPERTIES TIMEOUT 30 LABELS golden)
endforeach()
