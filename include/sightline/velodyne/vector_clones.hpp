#pragma once
// The hot vectorised loops of the core (the decoder's, perception's) get AVX-512 and AVX2 clones
// on x86-64 as well as the SSE2 baseline; the loader picks one by CPUID (GCC function
// multiversioning). Here, in the core's lowest room, so that every room above can use it. The
// core is compiled without contraction into fused multiply-adds (-std=c++20 is ISO mode, and
// perception says -ffp-contract=off besides), so no clone fuses a multiply and an add (AVX-512
// has FMA): every clone computes the same bits. Elsewhere (aarch64: NEON is the baseline), with
// clang, under sanitizers (ThreadSanitizer's runtime is not up yet when the ifunc resolvers run
// at load) and with -DSIGHTLINE_VECTOR_CLONES=OFF: nothing, the portable loops only.

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__) && \
    !defined(SIGHTLINE_NO_VECTOR_CLONES)
#define SIGHTLINE_VECTOR_CLONES [[gnu::target_clones("arch=x86-64-v4", "avx2", "default")]]
#define SIGHTLINE_X86_CLONES 1  // (for kernels that pick their variant by hand)
#else
#define SIGHTLINE_VECTOR_CLONES
#define SIGHTLINE_X86_CLONES 0
#endif
