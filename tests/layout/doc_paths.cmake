# The layout's rules for the documents: README.md is at most 250 lines, and every path that README.md, docs/*.md, bench/README.md
# and tests/listing/README.md name in the repository exists, so that no document sends a reader
# to a file that has moved. A path is a word that starts with one of the repository's top-level
# folders (src/, include/, tests/, ...) or a Markdown link target; `<name>` and `*` in it stand
# for any part of a name, so that `src/cli/commands/<name>.cpp` names a pattern that must match
# at least one file. A link target is read against the document's own folder, any other path
# against the repository. cmake -DSOURCE_DIR=<repository> -P doc_paths.cmake
cmake_minimum_required(VERSION 3.25)
file(GLOB documents ${SOURCE_DIR}/README.md ${SOURCE_DIR}/docs/*.md)
list(APPEND documents ${SOURCE_DIR}/bench/README.md ${SOURCE_DIR}/tests/listing/README.md)
set(folders "src|include|tests|python|bench|fuzz|data|docs|scripts|cmake|completions")
set(missing)
set(checked 0)

# Whether `path` (relative to `base`) names an existing file or folder, or a pattern that
# matches one; the answer in the variable named by `out`.
function(path_exists base path out)
  string(REGEX REPLACE "<[^>]*>" "*" pattern "${path}")
  string(REGEX REPLACE "/$" "" pattern "${pattern}")
  if(pattern MATCHES "\\*")
    file(GLOB matches LIST_DIRECTORIES true ${base}/${pattern})
    if(matches)
      set(${out} ON PARENT_SCOPE)
      return()
    endif()
  elseif(EXISTS ${base}/${pattern})
    set(${out} ON PARENT_SCOPE)
    return()
  endif()
  set(${out} OFF PARENT_SCOPE)
endfunction()

foreach(document IN LISTS documents)
  get_filename_component(document_dir ${document} DIRECTORY)
  file(RELATIVE_PATH document_name ${SOURCE_DIR} ${document})
  file(READ ${document} text)
  # CMake lists split at semicolons except inside square brackets: neither may stay in the
  # text. A Markdown link's "](" becomes the marker "@link(" first.
  string(REPLACE "](" "@link(" text "${text}")
  string(REGEX REPLACE "[][;]" " " text "${text}")
  # Markdown link targets within the repository: ](path) with no scheme and no anchor only.
  string(REGEX MATCHALL "@link\\([^)#: ]+\\)" links "${text}")
  foreach(link IN LISTS links)
    string(REGEX REPLACE "^@link\\((.*)\\)$" "\\1" target "${link}")
    math(EXPR checked "${checked} + 1")
    path_exists(${document_dir} "${target}" found)
    if(NOT found)
      list(APPEND missing "${document_name} links ${target}, which does not exist")
    endif()
  endforeach()
  # Paths in the text: a top-level folder, a slash, then name characters.
  string(REGEX MATCHALL "(^|[^A-Za-z0-9_./-])(${folders})/[A-Za-z0-9_.*<>/-]*" words "${text}")
  foreach(word IN LISTS words)
    string(REGEX REPLACE "^[^A-Za-z0-9_./-]" "" path "${word}")
    string(REGEX REPLACE "[.]+$" "" path "${path}")
    math(EXPR checked "${checked} + 1")
    path_exists(${SOURCE_DIR} "${path}" found)
    if(NOT found)
      path_exists(${document_dir} "${path}" found)
    endif()
    if(NOT found)
      list(APPEND missing "${document_name} names ${path}, which does not exist")
    endif()
  endforeach()
endforeach()
# The README is what a newcomer reads first: at most 250 lines, the rest in docs/.
file(READ ${SOURCE_DIR}/README.md readme)
string(REGEX REPLACE "[^\n]" "" readme_newlines "${readme}")
string(LENGTH "${readme_newlines}" readme_count)
if(readme_count GREATER 250)
  list(APPEND missing "README.md has ${readme_count} lines, more than 250: move detail to docs/")
endif()
if(missing)
  list(REMOVE_DUPLICATES missing)
  list(JOIN missing "; " listing)
  message(FATAL_ERROR "the documents: ${listing}")
endif()
message(STATUS "README.md: ${readme_count} lines; ${checked} paths named in the documents, each of which exists")
