# The Python package `tmbs` (python/tmbs: the functions, their arguments' checks and their
# result types, in Python) over its compiled core `tmbs._core` (pybind11, NumPy arrays in and
# out), placed in <build>/python/tmbs so that `PYTHONPATH=build/default/python python3 -c
# "import tmbs"` works after the build, and its pytest suite, run by ctest. Built when pybind11 and Python's development files are there
# (Debian: pybind11-dev, python3-dev, python3-numpy, python3-pytest).

# Debian's interpreter (it has numpy and pytest from Debian's packages), unless one is given.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
# Python first, so that missing development files are a message, not pybind11's fatal error.
find_package(Python 3.6 COMPONENTS Interpreter Development QUIET)
if(NOT Python_FOUND)
  message(STATUS "tmbs: the Python module is not built: Python's development files were not "
                 "found (Debian: apt-get install python3-dev pybind11-dev python3-numpy)")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "tmbs: the Python module is not built: pybind11 was not found "
                 "(Debian: apt-get install pybind11-dev python3-dev python3-numpy)")
  return()
endif()
message(STATUS "tmbs: the Python module is built for ${Python_EXECUTABLE}")

# NO_EXTRAS: no link-time optimisation (the libraries it links are not LTO objects, so it would
# only re-optimise the bindings, and GCC warns that it runs its LTRANS jobs serially); the
# module is stripped as pybind11 otherwise does.
pybind11_add_module(tmbs_python MODULE NO_EXTRAS src/module.cpp src/arrays.cpp src/tables.cpp
                    src/kinematics.cpp src/statics.cpp src/dynamics.cpp src/motion.cpp
                    src/servo.cpp src/hydraulics.cpp)
if(CMAKE_BUILD_TYPE MATCHES "^(Release|MinSizeRel)$")
  pybind11_strip(tmbs_python)
endif()
set_target_properties(tmbs_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/tmbs)
# tmbs.__version__, the version `tmbs --version` prints.
target_compile_definitions(tmbs_python PRIVATE TMBS_VERSION="${PROJECT_VERSION}")
target_link_libraries(tmbs_python PRIVATE tmbs::app tmbs::core tmbs::config tmbs::sim
                                          tmbs_warnings)
# pybind11's headers are third-party: no project warnings from them.
target_include_directories(tmbs_python SYSTEM PRIVATE ${pybind11_INCLUDE_DIRS} ${Python_INCLUDE_DIRS})
# The package's Python files (and the core's type stubs) beside the core.
file(GLOB tmbs_python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tmbs/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/tmbs/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/tmbs/py.typed)
add_custom_target(tmbs_python_package ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/python/tmbs
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${tmbs_python_files}
          ${PROJECT_BINARY_DIR}/python/tmbs
  COMMENT "The tmbs Python package's files")
add_dependencies(tmbs_python tmbs)

# cmake --install: into the interpreter's site-packages under the install prefix (Debian's
# dist-packages, e.g. lib/python3.11/dist-packages for /usr/local), else its posix_prefix
# scheme's platlib there, or TMBS_PYTHON_INSTALL_DIR (relative to the prefix).
execute_process(
  COMMAND ${Python_EXECUTABLE} -c [=[
import os, site, sys, sysconfig
prefix = os.path.abspath(sys.argv[1])
for path in site.getsitepackages():
    relative = os.path.relpath(path, prefix)
    if relative != os.pardir and not relative.startswith(os.pardir + os.sep):
        break
else:
    relative = os.path.relpath(sysconfig.get_path(
        "platlib", "posix_prefix", vars={"platbase": prefix, "base": prefix}), prefix)
print(relative)
]=] ${CMAKE_INSTALL_PREFIX}
  OUTPUT_VARIABLE tmbs_python_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
set(TMBS_PYTHON_INSTALL_DIR "${tmbs_python_platlib}" CACHE STRING
    "Where cmake --install puts the Python module (relative to the prefix)")
install(TARGETS tmbs_python LIBRARY DESTINATION ${TMBS_PYTHON_INSTALL_DIR}/tmbs)
install(FILES ${tmbs_python_files} DESTINATION ${TMBS_PYTHON_INSTALL_DIR}/tmbs)

if(TMBS_BUILD_TESTS)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy"
                  RESULT_VARIABLE tmbs_pytest_missing OUTPUT_QUIET ERROR_QUIET)
  if(tmbs_pytest_missing)
    message(WARNING "tmbs: pytest or numpy missing for ${Python_EXECUTABLE}: the Python tests "
                    "are not run (Debian: apt-get install python3-pytest python3-numpy)")
  else()
    add_test(NAME python_tests
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python_tests PROPERTIES ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TMBS_EXECUTABLE=$<TARGET_FILE:tmbs>;TMBS_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      LABELS python)
  endif()
endif()
