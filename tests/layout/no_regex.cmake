# The layout's rule: no source includes <regex>. GCC 12's <regex> does not compile warning-free
# under the sanitizers (-Wmaybe-uninitialized inside std::function), and the suite builds
# with -Werror there; tests scan printed text with tests/support/text_scan.hpp instead.
# cmake -DSOURCE_DIR=<repository> -P no_regex.cmake
cmake_minimum_required(VERSION 3.25)
set(found)
foreach(tree src include tests bench fuzz python/src)
  file(GLOB_RECURSE sources ${SOURCE_DIR}/${tree}/*.cpp ${SOURCE_DIR}/${tree}/*.hpp)
  foreach(source IN LISTS sources)
    file(STRINGS ${source} includes REGEX "^[ \t]*#[ \t]*include[ \t]*<regex>")
    if(includes)
      file(RELATIVE_PATH relative ${SOURCE_DIR} ${source})
      list(APPEND found ${relative})
    endif()
  endforeach()
endforeach()
if(found)
  list(JOIN found "; " listing)
  message(FATAL_ERROR "<regex> is included by: ${listing} (use tests/support/text_scan.hpp)")
endif()
message(STATUS "no source includes <regex>")
