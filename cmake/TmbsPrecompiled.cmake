# Precompiled headers for the libraries: the large headers they use (Eigen, fmt, CLI11) and
# the standard library's, parsed once a library instead of once a source file: a quarter of a
# library file's compile time (1.1 s of 4.6 s on average; CLI11 alone takes 3 s to parse).
# Only headers that never change with tmbs's own sources are precompiled, so a change to tmbs
# rebuilds no precompiled header. TMBS_PRECOMPILE_HEADERS=OFF builds without them. The headers
# are forced in before a file's own includes, so a file that forgets an include still compiles
# with them: the fuzz preset builds the libraries without them, which checks that each source
# includes what it uses. The tests are built without: through a precompiled header GCC 12
# shows its false -Wstringop-overflow, -Wstringop-overread and -Warray-bounds warnings inside
# std::string (as system-header warnings they are hidden otherwise), and with GoogleTest, fmt
# and Eigen precompiled a test compiles at most a quarter faster.
option(TMBS_PRECOMPILE_HEADERS "Precompile the headers of Eigen, fmt and CLI11 for the libraries" ON)

set(TMBS_PCH_STANDARD <algorithm> <array> <cmath> <cstddef> <cstdint> <cstdio> <cstdlib>
                      <cstring> <functional> <limits> <memory> <numbers> <optional> <span>
                      <string> <string_view> <utility> <variant> <vector>)
set(TMBS_PCH_EIGEN <Eigen/Core> <Eigen/LU> <Eigen/Geometry> <Eigen/Eigenvalues>)

# tmbs_precompile_headers(<target> <header>...): the target's sources compiled with the
# standard headers, Eigen's and the given ones precompiled; sources with compile options of
# their own (a precompiled header holds only for the options it was made with) parse them.
function(tmbs_precompile_headers target)
  if(NOT TMBS_PRECOMPILE_HEADERS)
    return()
  endif()
  get_target_property(sources ${target} SOURCES)
  foreach(source IN LISTS sources)
    get_source_file_property(own_options ${source} COMPILE_OPTIONS)
    if(own_options)
      set_source_files_properties(${source} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
    endif()
  endforeach()
  target_precompile_headers(${target} PRIVATE ${TMBS_PCH_STANDARD} ${TMBS_PCH_EIGEN} ${ARGN})
endfunction()
