# The tmbs executable: main(), one file per subcommand in commands/ (listed in registry.cpp),
# the row engine of the batch commands and what the commands share (command_support.cpp):
# CLI11 parsing into the application layer's options (tmbs::app), the formats and the plots.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/tmbs/cli/version.hpp @ONLY)
file(GLOB TMBS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
list(FILTER TMBS_CLI_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(tmbs_cli STATIC ${TMBS_CLI_SOURCES})
add_library(tmbs::cli ALIAS tmbs_cli)
target_include_directories(tmbs_cli PUBLIC ${PROJECT_SOURCE_DIR}/include
                                           ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(tmbs_cli PUBLIC tmbs::app tmbs::core tmbs::common tmbs::config tmbs::io
                                      tmbs::sim tmbs::menu CLI11::CLI11 fmt::fmt
                               PRIVATE tmbs_warnings)
tmbs_precompile_headers(tmbs_cli <fmt/format.h> <CLI/CLI.hpp>)
add_executable(tmbs main.cpp)
target_link_libraries(tmbs PRIVATE tmbs::cli tmbs_warnings)
set_target_properties(tmbs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
