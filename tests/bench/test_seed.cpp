// Seed derivation is part of the record format: these golden values must never change.
// They were worked out independently with a 15-line Python transcription of the
// documented recipe (FNV-1a 64 + splitmix64, see bench/experiment/seed.hpp).
#include <catch2/catch.hpp>

#include "bench/experiment/seed.hpp"

using namespace sidestep::bench;

TEST_CASE("seed: FNV-1a 64 matches the published test vectors") {
  // FNV-1a 64 of "" is the offset basis; of "a" it is 0xaf63dc4c8601ec8c (FNV spec table).
  CHECK(fnv1a64("") == 0xcbf29ce484222325ULL);
  CHECK(fnv1a64("a") == 0xaf63dc4c8601ec8cULL);
  CHECK(fnv1a64("headon") == 0x3a6568b501886e9eULL);
}

TEST_CASE("seed: splitmix64 matches the reference generator's first outputs") {
  // Vigna's splitmix64 seeded with 0 first returns 0xe220a8397b1dcdaf; seeded with 1,
  // 0x910a2dec89025cc1.
  CHECK(splitmix64(0) == 0xe220a8397b1dcdafULL);
  CHECK(splitmix64(1) == 0x910a2dec89025cc1ULL);
}

TEST_CASE("seed: per-trial seeds are stable golden values") {
  CHECK(derive_trial_seed(1, "headon", "speed=0.4", 0) == 0xd762d44ddd82abdcULL);
  CHECK(derive_trial_seed(1, "headon", "speed=0.4", 1) == 0x8211b1cc56b96a2eULL);
  CHECK(derive_trial_seed(1, "headon", "speed=0.5", 0) == 0x11247ab6c90849ecULL);
  CHECK(derive_trial_seed(2, "headon", "speed=0.4", 0) == 0x515c5daac5b5460eULL);
  CHECK(derive_trial_seed(1, "forest", "", 0) == 0x1096fd8fb11a2165ULL);
  CHECK(derive_trial_seed(1, "forest", "", 49) == 0xb2b890e6dc4f23b3ULL);
}

TEST_CASE("seed: every input changes the seed") {
  const auto s = derive_trial_seed(7, "x", "c", 3);
  CHECK(derive_trial_seed(8, "x", "c", 3) != s);
  CHECK(derive_trial_seed(7, "y", "c", 3) != s);
  CHECK(derive_trial_seed(7, "x", "d", 3) != s);
  CHECK(derive_trial_seed(7, "x", "c", 4) != s);
}
