# tmbs trajectory through the executable: round trips with tmbs simulate and tmbs hold, the
# power balance, the limits, the summary, the plot and the input errors (an executable of its
# own, so that the command-line suites each stay well under 10 s).
find_package(nlohmann_json 3 REQUIRED)
tmbs_add_test(trajectory_cli_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/trajectory_test.cpp
              LIBRARIES tmbs::io nlohmann_json::nlohmann_json fmt::fmt)
