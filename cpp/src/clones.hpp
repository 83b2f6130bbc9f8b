// RVC_CLONES: build a function for AVX2 + FMA (Haswell and later) and for baseline x86-64,
// the variant picked at load time. Off under the sanitizers and on other compilers.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(RVC_SANITIZED)
#define RVC_CLONES __attribute__((target_clones("arch=haswell", "default")))
#else
#define RVC_CLONES
#endif
