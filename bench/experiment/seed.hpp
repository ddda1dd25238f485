#pragma once
/// Per-trial seeds: a stable, documented hash of (base seed, experiment, condition, trial).
/// Never std::hash (it differs between standard libraries). The same four inputs give the
/// same seed on every machine, for any --jobs and any --shard, so any trial can be re-run
/// alone. Methods share seeds on purpose: trial i of `proposed` and of `baseline` meet the
/// same randomization (a paired comparison).
#include <cstdint>
#include <string_view>

namespace sidestep::bench {

/// 64-bit FNV-1a of the bytes (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
std::uint64_t fnv1a64(std::string_view bytes);

/// One step of Vigna's splitmix64 finalizer: x += 0x9e3779b97f4a7c15, then two
/// xor-shift-multiply rounds (0xbf58476d1ce4e5b9, 0x94d049bb133111eb) and a final x ^ x>>31.
std::uint64_t splitmix64(std::uint64_t x);

/// h = splitmix64(base); h = splitmix64(h ^ fnv1a64(experiment));
/// h = splitmix64(h ^ fnv1a64(condition)); return splitmix64(h ^ trial).
/// `condition` is the record's condition label ("speed=0.4"; "" without a sweep), so a
/// trial's seed does not depend on which other speeds were swept.
std::uint64_t derive_trial_seed(std::uint64_t base_seed, std::string_view experiment,
                                std::string_view condition, std::uint64_t trial);

}  // namespace sidestep::bench
