// RVC_CLONES: build a function for x86-64-v4 (AVX-512: 32 vector registers), x86-64-v3
// (AVX2, FMA, BMI2: Haswell, Zen and later) and baseline x86-64, the variant picked at load
// time from the CPU's features. (Not
// "arch=haswell": GCC dispatches that clone on the CPU model being exactly Haswell, so
// every later CPU would run the baseline variant.) Off under the sanitizers and on other
// compilers.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(RVC_SANITIZED)
#define RVC_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define RVC_CLONES
#endif
