// MOCAP_TARGET_CLONES before a hot function compiles it three times, for AVX-512F, for AVX2 and
// for the x86-64 baseline (SSE2), and the loader picks one by CPU (GCC's and clang's
// target_clones). For loops the compiler puts on vector registers: AVX2 has twice the baseline's
// width, AVX-512 four times. Only for code whose results do not depend on the copy: integer
// arithmetic, exact floating-point operations, or floating-point compiled with
// -ffp-contract=off (as the forward kinematics kernel is): AVX-512F implies FMA, and a
// contracted a * b + c rounds once instead of twice. Empty in sanitizer builds: the loader runs
// the CPU check (an ifunc resolver) before the sanitizer's runtime is set up. Callees are only
// compiled for the copy's CPU when inlined (MOCAP_INLINE_INTO_CLONES).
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
#define MOCAP_TARGET_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define MOCAP_TARGET_CLONES
#endif

// A helper of a MOCAP_TARGET_CLONES function, inlined into each copy so that it is compiled for
// that copy's CPU too.
#define MOCAP_INLINE_INTO_CLONES inline __attribute__((always_inline))

#endif
