# The layout's rule: no source file of tmbs is over 450 lines (a file that grows past it is
# split along its seams): the C++ under src/, tests/, bench/, fuzz/ and python/src/.
# cmake -DSOURCE_DIR=<repository> -DLIMIT=450 [-DPENDING=a;b] -P source_size.cmake. PENDING
# names files (relative to the repository) whose split is under way: they are reported, not
# failed, and a PENDING file that is within the limit fails (the list must shrink as the
# splits land).
cmake_minimum_required(VERSION 3.25)
set(patterns)
foreach(folder IN ITEMS src tests bench fuzz python/src)
  list(APPEND patterns ${SOURCE_DIR}/${folder}/*.cpp ${SOURCE_DIR}/${folder}/*.hpp)
endforeach()
file(GLOB_RECURSE sources ${patterns})
set(too_long)
foreach(source IN LISTS sources)
  file(READ ${source} content)
  string(REGEX REPLACE "[^\n]" "" newlines "${content}")
  string(LENGTH "${newlines}" count)
  file(RELATIVE_PATH relative ${SOURCE_DIR} ${source})
  if(relative IN_LIST PENDING)
    if(count GREATER LIMIT)
      message(STATUS "pending split: ${relative} (${count} lines)")
    else()
      list(APPEND too_long "${relative} is within ${LIMIT} lines: take it off PENDING")
    endif()
  elseif(count GREATER LIMIT)
    list(APPEND too_long "${relative} (${count} lines)")
  endif()
endforeach()
if(too_long)
  list(JOIN too_long "; " listing)
  message(FATAL_ERROR "source file size: ${listing}")
endif()
list(LENGTH sources total)
message(STATUS "${total} source files under src/, tests/, bench/, fuzz/ and python/src/: none "
               "over ${LIMIT} lines but those pending")
