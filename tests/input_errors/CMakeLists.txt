# Input-error tests: GoogleTest cases that run the built tmbs on bad, huge, non-finite and odd
# input (headers, numbers, configuration files, options, long runs) and check what it writes,
# its messages and its exit status.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB TMBS_INPUT_ERROR_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
tmbs_add_test(input_errors_test SOURCES ${TMBS_INPUT_ERROR_TESTS} LIBRARIES tmbs::io
              nlohmann_json::nlohmann_json)
