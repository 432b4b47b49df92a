#pragma once
/// \file
/// TMBS_VECTOR_CLONES: compile a function for several x86-64 vector units and let the loader
/// pick the widest the CPU has (GCC's target_clones, an ifunc). Every clone gives the same
/// bits, since the core is built without floating-point contraction (src/core/CMakeLists.txt)
/// and the cloned loops are lane-wise. Elsewhere the macro is empty, and under
/// ThreadSanitizer, whose instrumented ifunc resolvers would run before its runtime starts.

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__has_attribute) && \
    !defined(__SANITIZE_THREAD__)
#if __has_attribute(target_clones)
#define TMBS_VECTOR_CLONES __attribute__((target_clones("default", "avx2", "avx512f")))
#endif
#endif
#ifndef TMBS_VECTOR_CLONES
#define TMBS_VECTOR_CLONES
#endif
