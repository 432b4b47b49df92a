# `cmake --install`: the executable, its man page (help2man, from the help texts of tmbs and
# of each command), bash and zsh completions and the configuration files of data/, each in
# the usual place under the prefix.
include(GNUInstallDirs)
find_program(TMBS_HELP2MAN help2man REQUIRED)

set(TMBS_MAN_PAGE ${PROJECT_BINARY_DIR}/tmbs.1)
add_custom_command(
  OUTPUT ${TMBS_MAN_PAGE}
  COMMAND ${CMAKE_COMMAND} -DTMBS=$<TARGET_FILE:tmbs> -DHELP2MAN=${TMBS_HELP2MAN}
          -DOUTPUT=${TMBS_MAN_PAGE} -P ${PROJECT_SOURCE_DIR}/cmake/TmbsManPage.cmake
  DEPENDS tmbs ${PROJECT_SOURCE_DIR}/cmake/TmbsManPage.cmake
  COMMENT "Man page tmbs.1 from the help texts")
add_custom_target(tmbs_man_page ALL DEPENDS ${TMBS_MAN_PAGE})

install(TARGETS tmbs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${TMBS_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${PROJECT_SOURCE_DIR}/completions/tmbs.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME tmbs)
install(FILES ${PROJECT_SOURCE_DIR}/completions/_tmbs
        DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions)
file(GLOB TMBS_DATA_FILES ${PROJECT_SOURCE_DIR}/data/*.toml)
install(FILES ${TMBS_DATA_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/tmbs)
