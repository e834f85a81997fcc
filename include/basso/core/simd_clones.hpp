#pragma once
/// BASSO_SIMD_CLONES before a hot function's definition: GCC builds it for
/// AVX-512, AVX2 and the baseline and picks the best the processor has when
/// the program loads (target_clones). x86-64 only; elsewhere (ARM) the
/// function is built once, for the compiler's own target.
#if defined(__x86_64__) && defined(__GNUC__)
#define BASSO_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define BASSO_SIMD_CLONES
#endif
