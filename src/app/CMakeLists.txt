# The application layer: what a command does, in typed options and results, between the
# libraries below (core, io, config, sim) and the front ends (cli, python): the options'
# validation with the messages both front ends show, the rows of pose and assemblies, the
# trajectory engine and its summary, the workspace report, the simulate and servo set-up and
# the column sets of their tables. No CLI11 (tests/layout/front_end_includes.cmake checks).
# Public headers under include/tmbs/app/.
file(GLOB TMBS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tmbs_app STATIC ${TMBS_APP_SOURCES})
add_library(tmbs::app ALIAS tmbs_app)
target_include_directories(tmbs_app PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(tmbs_app PUBLIC tmbs::core tmbs::common tmbs::config tmbs::io tmbs::sim
                                      fmt::fmt Threads::Threads
                               PRIVATE tmbs_warnings)

tmbs_precompile_headers(tmbs_app <fmt/format.h>)
