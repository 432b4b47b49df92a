# cmake --install into a fresh temporary prefix, then checks that every installed piece is
# where a Debian system looks for it and works: the executable runs, the man page has a
# section per command, the bash completion completes a command, data/*.toml are there.
# Run as cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -P this.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/usr
                RESULT_VARIABLE status OUTPUT_QUIET)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${status}")
endif()
set(prefix ${WORK_DIR}/usr)
foreach(path bin/tmbs share/man/man1/tmbs.1 share/bash-completion/completions/tmbs
             share/zsh/vendor-completions/_tmbs)
  if(NOT EXISTS ${prefix}/${path})
    message(FATAL_ERROR "not installed: ${path}")
  endif()
endforeach()
file(GLOB data_files RELATIVE ${SOURCE_DIR}/data ${SOURCE_DIR}/data/*.toml)
foreach(name IN LISTS data_files)
  if(NOT EXISTS ${prefix}/share/tmbs/${name})
    message(FATAL_ERROR "not installed: share/tmbs/${name}")
  endif()
endforeach()
execute_process(COMMAND ${prefix}/bin/tmbs --config ${prefix}/share/tmbs/tmbs.toml lengths
                        --pose 0,0,0,0,0,0 -f csv
                OUTPUT_VARIABLE lengths RESULT_VARIABLE status)
if(NOT status EQUAL 0 OR NOT lengths MATCHES "L1 \\[in\\]")
  message(FATAL_ERROR "the installed tmbs does not run: ${status} ${lengths}")
endif()
file(READ ${prefix}/share/man/man1/tmbs.1 man_page)
foreach(command menu lengths wrench rates jacobian pose assemblies simulate hold trajectory servo hydraulics
                workspace draw)
  if(NOT man_page MATCHES "\\.SS tmbs ${command}\n")
    message(FATAL_ERROR "the man page has no section for tmbs ${command}")
  endif()
endforeach()
execute_process(
  COMMAND bash -c "PATH='${prefix}/bin':\$PATH; source '${prefix}/share/bash-completion/completions/tmbs'; COMP_WORDS=(tmbs simul); COMP_CWORD=1; _tmbs; echo \"\${COMPREPLY[*]}\""
  OUTPUT_VARIABLE completed RESULT_VARIABLE status)
if(NOT status EQUAL 0 OR NOT completed STREQUAL "simulate\n")
  message(FATAL_ERROR "the bash completion of 'tmbs simul' gave '${completed}'")
endif()
# The commands are read from the help's list of commands only, not from its examples (which
# start with "tmbs" and "printf").
execute_process(
  COMMAND bash -c "PATH='${prefix}/bin':\$PATH; source '${prefix}/share/bash-completion/completions/tmbs'; COMP_WORDS=(tmbs p); COMP_CWORD=1; _tmbs; echo \"\${COMPREPLY[*]}\"; COMP_WORDS=(tmbs t); _tmbs; echo \"\${COMPREPLY[*]}\""
  OUTPUT_VARIABLE completed RESULT_VARIABLE status)
if(NOT status EQUAL 0 OR NOT completed STREQUAL "pose\ntrajectory\n")
  message(FATAL_ERROR "the bash completion of 'tmbs p' and 'tmbs t' gave '${completed}'")
endif()
if(man_page MATCHES "\\.SS tmbs (tmbs|printf)")
  message(FATAL_ERROR "the man page has a section for an example's first word")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
