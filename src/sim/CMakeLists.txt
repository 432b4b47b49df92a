# The dynamics simulation: integration of the core's equations of motion with error control
# (Boost.Odeint, header-only), the stop checks and the reports at communication instants.
# Depends on the core only; public headers under include/tmbs/sim/.
find_package(Boost 1.74 REQUIRED)
file(GLOB TMBS_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tmbs_sim STATIC ${TMBS_SIM_SOURCES})
add_library(tmbs::sim ALIAS tmbs_sim)
target_include_directories(tmbs_sim PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(tmbs_sim PUBLIC tmbs::core tmbs::common
                               PRIVATE Boost::headers fmt::fmt tmbs_warnings)
target_compile_features(tmbs_sim PUBLIC cxx_std_20)

tmbs_precompile_headers(tmbs_sim <fmt/format.h>)
