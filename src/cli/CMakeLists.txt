# main() and the CLI11 subcommands.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/cli/version.hpp @ONLY)
file(GLOB TMBS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER TMBS_CLI_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(tmbs_cli STATIC ${TMBS_CLI_SOURCES})
target_include_directories(tmbs_cli PUBLIC ${PROJECT_SOURCE_DIR}/src
                                           ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(tmbs_cli PUBLIC tmbs::core tmbs::config tmbs::sim tmbs::menu CLI11::CLI11 fmt::fmt
                               PRIVATE tmbs_warnings)
add_executable(tmbs main.cpp)
target_link_libraries(tmbs PRIVATE tmbs_cli tmbs_warnings)
set_target_properties(tmbs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
