# The core: the report's equations in double precision, no I/O, Eigen only.
file(GLOB TMBS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tmbs_core STATIC ${TMBS_CORE_SOURCES})
add_library(tmbs::core ALIAS tmbs_core)
target_include_directories(tmbs_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(tmbs_core PUBLIC Eigen3::Eigen PRIVATE tmbs_warnings)
target_compile_features(tmbs_core PUBLIC cxx_std_20)
