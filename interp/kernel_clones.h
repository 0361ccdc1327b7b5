// Hot loops are written as plain 64-lane loops for the compiler to vectorize. On x86-64 GCC
// builds a second copy for AVX2 is chosen at load time where the CPU has it. Results are
// identical: -ffp-contract=off forbids FMA contraction, and the same IEEE operations run, only
// on wider registers.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define FRAGCHECK_KERNEL_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define FRAGCHECK_KERNEL_CLONES
#endif
