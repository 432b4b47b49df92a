# The layout's rule for the core (src/core and its areas' headers under include/tmbs/): the
# report's mathematics on Eigen alone, failures as status values, no I/O and no strings built
# with fmt; so no core file includes a header of the libraries above it (common, io, config,
# sim, app, menu, cli), fmt, <iostream> or <cstdio>.
# cmake -DSOURCE_DIR=<repository> -P core_includes.cmake
cmake_minimum_required(VERSION 3.25)
set(areas model kinematics fast certify assembly workspace motion control)
set(core_files)
file(GLOB_RECURSE sources ${SOURCE_DIR}/src/core/*)
list(APPEND core_files ${sources})
foreach(area IN LISTS areas)
  file(GLOB_RECURSE headers ${SOURCE_DIR}/include/tmbs/${area}/*)
  list(APPEND core_files ${headers})
endforeach()
set(found)
foreach(source IN LISTS core_files)
  file(STRINGS ${source} includes REGEX
       "^[ \t]*#[ \t]*include[ \t]*[<\"](fmt/|iostream|cstdio|tmbs/(common|io|config|sim|app|menu|cli)/)")
  if(includes)
    file(RELATIVE_PATH relative ${SOURCE_DIR} ${source})
    list(APPEND found "${relative}: ${includes}")
  endif()
endforeach()
if(found)
  list(JOIN found "; " listing)
  message(FATAL_ERROR "the core includes what is above it: ${listing}")
endif()
list(LENGTH core_files count)
message(STATUS "${count} core files include nothing above the core")
