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

# GCC 12's middle-end warnings fire on library code inlined into ours when it is built for an
# AVX-512 machine (-march=native): its own intrinsics' _mm512_undefined_*() idiom `__m512d __Y =
# __Y;` is reported as (maybe) uninitialized wherever Eigen's AVX-512 packets inline it, and a
# std::function moved inside CLI11's validators as a null dereference, so such a build stopped
# at -Werror. Probed with the build's own flags: only a compiler that warns on the intrinsics
# gets those three warnings off (GCC 13, and builds without AVX-512, keep them as errors).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS "${CMAKE_CXX_FLAGS} -O2 -Wall -Werror")
  check_cxx_source_compiles([[
    #include <immintrin.h>
    #if defined(__AVX512DQ__)
    __m512d broadcast(__m128d x) { return _mm512_broadcast_f64x2(x); }
    __m512 insert(__m512 a, __m256 b) { return _mm512_insertf32x8(a, b, 1); }
    #endif
    int main() { return 0; }
  ]] TMBS_INTRINSICS_WARNING_FREE)
  unset(CMAKE_REQUIRED_FLAGS)
  if(NOT TMBS_INTRINSICS_WARNING_FREE)
    message(STATUS "GCC warns inside its AVX-512 intrinsics: -Wno-uninitialized "
                   "-Wno-maybe-uninitialized -Wno-null-dereference for this build")
    target_compile_options(tmbs_warnings INTERFACE -Wno-uninitialized -Wno-maybe-uninitialized
                                                   -Wno-null-dereference)
  endif()
endif()
