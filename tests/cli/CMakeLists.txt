# Command-line tests: GoogleTest cases that run the built tmbs with arguments and input files
# and check its output (parsed back with the CSV reader and nlohmann-json), its messages and
# its exit status.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB TMBS_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
tmbs_add_test(cli_test SOURCES ${TMBS_CLI_TESTS} LIBRARIES tmbs::io nlohmann_json::nlohmann_json)
