# Writes the man page of tmbs with help2man: the main help, and a COMMANDS section with the
# help text of every command. Run as cmake -DTMBS=... -DHELP2MAN=... -DOUTPUT=... -P this.
# The commands' help goes into .nf blocks that man indents by 7 columns: wrapped to 72 they
# read at 80 (tmbs wraps its help to COLUMNS).
set(ENV{COLUMNS} 72)
execute_process(COMMAND ${TMBS} --help OUTPUT_VARIABLE main_help RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "tmbs --help failed: ${status}")
endif()
# The block of commands ends at the first blank line (the footer's examples follow it).
string(REGEX MATCH "Subcommands:\n[^\n]*(\n[^\n]+)*" subcommand_block "${main_help}")
string(REGEX MATCHALL "\n  [a-z]+ " command_lines "${subcommand_block}")
set(include_text "[COMMANDS]\n")
foreach(line IN LISTS command_lines)
  string(STRIP "${line}" command)
  execute_process(COMMAND ${TMBS} ${command} --help OUTPUT_VARIABLE command_help
                  RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "tmbs ${command} --help failed: ${status}")
  endif()
  string(REPLACE "${TMBS}" "tmbs" command_help "${command_help}")
  # roff: a leading dot or quote would be a request, a backslash an escape.
  string(REPLACE "\\" "\\e" command_help "${command_help}")
  string(REGEX REPLACE "\n([.'])" "\n\\\\&\\1" command_help "${command_help}")
  string(APPEND include_text ".SS tmbs ${command}\n.nf\n${command_help}\n.fi\n")
endforeach()
file(WRITE ${OUTPUT}.include "${include_text}")
execute_process(
  COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section=1
          "--name=kinematics and dynamics of the Turret Motion Base Simulator"
          --include=${OUTPUT}.include --output=${OUTPUT} ${TMBS}
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "help2man failed: ${status}")
endif()
