// Delay lines: delays in whole physics ticks, jitter from the trial's generator, FIFO order.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <random>

#include "sim/delay_line.hpp"

using namespace sidestep;

TEST_CASE("delay_line ticks round to the nearest physics tick, halves away from zero") {
  // 100 Hz physics: one tick is 0.01 s.
  CHECK(sim::delay_ticks(0.0, 100.0) == 0);
  CHECK(sim::delay_ticks(0.2, 100.0) == 20);   // 0.2 * 100 = 20.000000000000004 -> 20
  CHECK(sim::delay_ticks(0.1, 100.0) == 10);   // one control period
  CHECK(sim::delay_ticks(0.3, 100.0) == 30);   // 0.3 * 100 = 30.000000000000004 -> 30
  CHECK(sim::delay_ticks(0.004, 100.0) == 0);  // 0.4 tick -> 0
  CHECK(sim::delay_ticks(0.006, 100.0) == 1);  // 0.6 tick -> 1
  CHECK(sim::delay_ticks(0.005, 100.0) == 1);  // 0.005 * 100 is the double 0.5: half away from zero -> 1
  CHECK(sim::delay_ticks(0.025, 100.0) == 3);  // 2.5 ticks -> 3
  CHECK(sim::delay_ticks(0.123, 100.0) == 12); // 12.3 -> 12
  CHECK(sim::delay_ticks(0.05, 1000.0) == 50); // a faster physics rate: 50 ticks of 1 ms
  CHECK(sim::delay_ticks(-0.03, 100.0) == 0);  // a jitter below zero is no delay, never negative
}

TEST_CASE("delay_line without jitter draws nothing from the generator") {
  std::mt19937_64 rng(7), untouched(7);
  for (int i = 0; i < 100; ++i) CHECK(sim::jittered_delay_ticks(0.2, 0.0, 100.0, rng) == 20);
  CHECK(rng == untouched);
}

TEST_CASE("delay_line jitter varies each delay uniformly within +- jitter_s") {
  // 0.1 s +- 0.05 s at 100 Hz: base + u in [0.05, 0.15] s -> 5..15 ticks. Inner tick counts
  // 6..14 each cover 0.01 s of the 0.1 s range (p = 0.1); the ends 5 and 15 half of that (p = 0.05).
  // With n = 20000 draws the expected count of 10 is 2000, sd sqrt(2000 * 0.9) = 42: within +-200 (4.7 sd).
  std::mt19937_64 rng(11);
  std::map<std::int64_t, int> counts;
  const int n = 20000;
  for (int i = 0; i < n; ++i) ++counts[sim::jittered_delay_ticks(0.1, 0.05, 100.0, rng)];
  CHECK(counts.begin()->first == 5);
  CHECK(counts.rbegin()->first == 15);
  CHECK(counts[10] == Approx(2000).margin(200));
  CHECK(counts[5] == Approx(1000).margin(150));  // sd sqrt(1000 * 0.95) = 31
  CHECK(counts[15] == Approx(1000).margin(150));
  CHECK(rng != std::mt19937_64(11));
}

TEST_CASE("delay_line delivers in order at the due tick, nothing overtakes") {
  sim::DelayLine<int> line;
  line.push(0, 3, 1);  // due at 3
  line.push(1, 0, 2);  // would be due at 1, but waits behind item 1: due at 3
  line.push(4, 2, 3);  // due at 6
  CHECK_FALSE(line.ready(2));
  CHECK(line.ready(3));
  CHECK(line.pop() == 1);
  CHECK(line.ready(3));
  CHECK(line.pop() == 2);
  CHECK_FALSE(line.ready(5));
  CHECK(line.ready(6));
  CHECK(line.pop() == 3);
  CHECK(line.size() == 0);
  CHECK_FALSE(line.ready(100));
}
