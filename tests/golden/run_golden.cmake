# Runs one golden case: `tmbs menu [args] < CASE.in`, then compares stdout, stderr and the exit
# status with CASE.out, CASE.err and CASE.status. With -DUPDATE=ON it writes them instead.
cmake_minimum_required(VERSION 3.25)
foreach(variable TMBS CASE_DIR CASE WORK_DIR)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "run_golden.cmake needs -D${variable}=...")
  endif()
endforeach()

set(args "")
if(EXISTS ${CASE_DIR}/${CASE}.args)
  file(STRINGS ${CASE_DIR}/${CASE}.args args)
  # @CASE_DIR@ names a file beside the case (e.g. a configuration for --config).
  string(REPLACE "@CASE_DIR@" "${CASE_DIR}" args "${args}")
  separate_arguments(args UNIX_COMMAND "${args}")
endif()
file(MAKE_DIRECTORY ${WORK_DIR})
set(actual_out ${WORK_DIR}/${CASE}.out)
set(actual_err ${WORK_DIR}/${CASE}.err)
execute_process(COMMAND ${TMBS} menu ${args}
                INPUT_FILE ${CASE_DIR}/${CASE}.in
                OUTPUT_FILE ${actual_out}
                ERROR_FILE ${actual_err}
                RESULT_VARIABLE status
                TIMEOUT 20)

if(UPDATE)
  file(COPY_FILE ${actual_out} ${CASE_DIR}/${CASE}.out)
  file(READ ${actual_err} err_text)
  if(err_text STREQUAL "")
    file(REMOVE ${CASE_DIR}/${CASE}.err)
  else()
    file(COPY_FILE ${actual_err} ${CASE_DIR}/${CASE}.err)
  endif()
  if(status STREQUAL "0")
    file(REMOVE ${CASE_DIR}/${CASE}.status)
  else()
    file(WRITE ${CASE_DIR}/${CASE}.status "${status}\n")
  endif()
  message(STATUS "${CASE}: transcript written (exit status ${status})")
  return()
endif()

set(failed FALSE)
set(expected_status 0)
if(EXISTS ${CASE_DIR}/${CASE}.status)
  file(STRINGS ${CASE_DIR}/${CASE}.status expected_status LIMIT_COUNT 1)
endif()
if(NOT status STREQUAL expected_status)
  message(SEND_ERROR "${CASE}: exit status ${status}, expected ${expected_status}")
  set(failed TRUE)
endif()

set(expected_err ${WORK_DIR}/${CASE}.expected.err)
if(EXISTS ${CASE_DIR}/${CASE}.err)
  set(expected_err ${CASE_DIR}/${CASE}.err)
else()
  file(WRITE ${expected_err} "")
endif()

foreach(stream out err)
  if(stream STREQUAL "out")
    set(expected ${CASE_DIR}/${CASE}.out)
  else()
    set(expected ${expected_err})
  endif()
  file(READ ${expected} expected_text)
  file(READ ${actual_${stream}} actual_text)
  if(NOT expected_text STREQUAL actual_text)
    # diffutils is Essential on Debian, so diff is always there; its output goes straight to
    # the test's log, unwrapped.
    message(SEND_ERROR "${CASE}: std${stream} differs from ${expected} (diff -u below)")
    execute_process(COMMAND diff -u --label expected/${CASE}.${stream} --label
                            actual/${CASE}.${stream} ${expected} ${actual_${stream}})
    set(failed TRUE)
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "${CASE}: golden transcript mismatch")
endif()
