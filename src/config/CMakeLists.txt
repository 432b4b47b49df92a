# The configuration file: TOML text to a tmbs::Platform (toml++, Debian's libtomlplusplus-dev:
# a compiled library with a CMake package, target tomlplusplus::tomlplusplus). The only
# library that links toml++.
find_package(tomlplusplus 3 REQUIRED)
file(GLOB TMBS_CONFIG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tmbs_config STATIC ${TMBS_CONFIG_SOURCES})
add_library(tmbs::config ALIAS tmbs_config)
target_include_directories(tmbs_config PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(tmbs_config PUBLIC tmbs::core tmbs::common
                                  PRIVATE tomlplusplus::tomlplusplus fmt::fmt tmbs_warnings)

tmbs_precompile_headers(tmbs_config <fmt/format.h>)
