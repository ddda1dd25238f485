#pragma once
/// The instruction sets the tracker's vectorized per-beam loops are built for.

namespace sidestep::tracker {

/// baseline: the compiler's default (SSE2 on x86-64); avx2: 4 doubles per operation on CPUs that
/// have it, never FMA (-ffp-contract=off holds). Element-wise IEEE operations round the same in
/// either, so both give the same bits (the stages' tests compare them).
enum class Isa { baseline, avx2 };

/// Whether this CPU runs `isa` (avx2: x86-64 CPUs that report it).
bool cpu_supports(Isa isa);
/// The fastest Isa this CPU runs: the pipeline's (the CPU is asked on the first call only).
Isa fastest_isa();

}  // namespace sidestep::tracker

/// Put before a function to build it for AVX2 (x86-64 with GCC or Clang; elsewhere the
/// baseline, which cpu_supports then reports as the only Isa).
#if defined(__x86_64__) && defined(__GNUC__)
#define SIDESTEP_TARGET_AVX2 [[gnu::target("avx2")]]
#else
#define SIDESTEP_TARGET_AVX2
#endif
