# What the commands share for their input and output: the CSV reader, the batch input rows,
# the table writers (text, CSV, JSON), number parsing and formatting, output-failure checks.
# Public headers under include/tmbs/io/.
file(GLOB TMBS_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tmbs_io STATIC ${TMBS_IO_SOURCES})
add_library(tmbs::io ALIAS tmbs_io)
target_include_directories(tmbs_io PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(tmbs_io PUBLIC tmbs::core tmbs::common fmt::fmt PRIVATE tmbs_warnings)

tmbs_precompile_headers(tmbs_io <fmt/format.h>)
