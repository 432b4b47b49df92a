# What the answers of the commands say they checked, and how they read what people give them:
# the limits a row was checked against (trajectory, lengths), angles in degrees and the units
# of a CSV header, the data sheet's force convention and payload, the mass of the D matrix,
# piped input, column names in any case and the completions. GoogleTest cases that run the
# built tmbs (tests/support/run_tmbs.hpp) and check the numbers it prints.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB TMBS_ANSWERS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
tmbs_add_test(answers_test SOURCES ${TMBS_ANSWERS_TESTS} LIBRARIES tmbs::io nlohmann_json::nlohmann_json)
