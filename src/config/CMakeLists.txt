# Configuration: the embedded TMBS and the TOML configuration file.
file(GLOB TMBS_CONFIG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tmbs_config STATIC ${TMBS_CONFIG_SOURCES})
add_library(tmbs::config ALIAS tmbs_config)
target_include_directories(tmbs_config PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tmbs_config PUBLIC tmbs::core PRIVATE tmbs_warnings)
