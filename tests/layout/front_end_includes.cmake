# The layout's rule for the front ends: the Python module binds the application layer and the
# core, never the command line's code, so no file under python/ includes a tmbs/cli/ header;
# and the application layer (src/app) is the command line's options without the command line,
# so it includes neither CLI11 nor a tmbs/cli/ header.
# cmake -DSOURCE_DIR=<repository> -P front_end_includes.cmake
cmake_minimum_required(VERSION 3.25)
set(found)
file(GLOB_RECURSE python_files ${SOURCE_DIR}/python/*)
foreach(source IN LISTS python_files)
  file(STRINGS ${source} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]tmbs/cli/")
  if(includes)
    file(RELATIVE_PATH relative ${SOURCE_DIR} ${source})
    list(APPEND found "${relative} includes a tmbs/cli/ header")
  endif()
endforeach()
file(GLOB_RECURSE app_files ${SOURCE_DIR}/src/app/*)
foreach(source IN LISTS app_files)
  file(STRINGS ${source} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](CLI/|tmbs/cli/)")
  if(includes)
    file(RELATIVE_PATH relative ${SOURCE_DIR} ${source})
    list(APPEND found "${relative} includes CLI11 or a tmbs/cli/ header")
  endif()
endforeach()
if(found)
  list(JOIN found "; " listing)
  message(FATAL_ERROR "front ends out of place: ${listing} (python/ binds tmbs/app/ and the "
                      "core; src/app/ knows no command line)")
endif()
message(STATUS "python/ includes no tmbs/cli/ header; src/app/ includes neither CLI11 nor tmbs/cli/")
