# Warnings for the project's own targets, on a private interface target.
add_library(tmbs_warnings INTERFACE)
target_compile_options(tmbs_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wold-style-cast
  -Wnon-virtual-dtor -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
  -Wformat=2 -Wimplicit-fallthrough -Wcast-align -Wunused)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(tmbs_warnings INTERFACE -Wduplicated-cond -Wlogical-op -Wuseless-cast)
endif()
option(TMBS_WERROR "Treat warnings as errors" ON)
if(TMBS_WERROR)
  target_compile_options(tmbs_warnings INTERFACE -Werror)
endif()
