# Command-level tests of the numerical edges and resource bounds: GoogleTest cases that run the
# built tmbs (menu and batch commands) on absurd, singular, unreachable and huge input and
# check its messages, exit statuses and peak memory.
find_package(nlohmann_json 3 REQUIRED)
tmbs_add_test(edges_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/edges_test.cpp
              LIBRARIES tmbs::io nlohmann_json::nlohmann_json LABELS edges)
