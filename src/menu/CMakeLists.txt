# The ported TMBS_KINEMATICS menu: screens, the list-directed reader, FORTRAN formats.
# Depends on the core and, for the number syntax it shares with the options, tmbs::io;
# public headers under include/tmbs/menu/.
file(GLOB TMBS_MENU_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tmbs_menu STATIC ${TMBS_MENU_SOURCES})
add_library(tmbs::menu ALIAS tmbs_menu)
target_include_directories(tmbs_menu PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(tmbs_menu PUBLIC tmbs::core fmt::fmt PRIVATE tmbs::io tmbs_warnings)

tmbs_precompile_headers(tmbs_menu <fmt/format.h>)
