// MOCAP_TARGET_CLONES before a hot function compiles it twice, for AVX2 and for the x86-64
// baseline (SSE2), and the loader picks one by CPU (GCC's and clang's target_clones). For
// loops the compiler puts on vector registers: AVX2 has twice their width. Only for code whose
// results do not depend on the copy: integer arithmetic, or floating-point compiled without
// contraction into fused multiply-adds (AVX2 does not imply FMA), so that every machine gets
// the same bits. Empty in sanitizer builds: the loader runs the CPU check (an ifunc resolver)
// before the sanitizer's runtime is set up. Callees are only compiled for AVX2 when inlined.
#ifndef MocapTargetClones_h
#define MocapTargetClones_h

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define MOCAP_TARGET_CLONES_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define MOCAP_TARGET_CLONES_SANITIZED 1
#endif

#if defined(__x86_64__) && defined(__GNUC__) && !defined(MOCAP_TARGET_CLONES_SANITIZED)
#define MOCAP_TARGET_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define MOCAP_TARGET_CLONES
#endif

#endif
