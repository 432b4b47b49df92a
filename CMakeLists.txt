cmake_minimum_required(VERSION 3.25)
project(tmbs VERSION 0.1.0 DESCRIPTION "Kinematics and dynamics of the Turret Motion Base Simulator"
        LANGUAGES CXX)

option(TMBS_BUILD_TESTS "Build the GoogleTest suite and the golden transcript tests" ON)
option(TMBS_BUILD_BENCHMARKS "Build the Google Benchmark suite" OFF)
option(TMBS_BUILD_PYTHON "Build the Python module (pybind11) and its pytest suite when pybind11 is found" ON)
option(TMBS_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(cmake/TmbsWarnings.cmake)
include(cmake/TmbsPrecompiled.cmake)

# The Python module links the static libraries into a shared object.
if(TMBS_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Libraries, each with its public headers in include/tmbs/<lib>/ (the core's in its areas,
# include/tmbs/<area>/) and an ALIAS tmbs::<lib>. Dependencies point down: cli -> app, menu;
# app -> config, io, sim; all -> core (and common, the Result<T> error type). The Python
# module binds app and the core.
add_subdirectory(src/core)
add_subdirectory(src/common)
add_subdirectory(src/io)
add_subdirectory(src/config)
add_subdirectory(src/sim)
add_subdirectory(src/app)
add_subdirectory(src/menu)
add_subdirectory(src/cli)
# cmake --install: tmbs, its man page, bash and zsh completions, data/*.toml.
include(cmake/TmbsInstall.cmake)
# Before the python directory: add_test is ignored there unless testing is enabled first.
if(TMBS_BUILD_TESTS)
  enable_testing()
endif()
if(TMBS_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(TMBS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(TMBS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(TMBS_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
