// Wilson score interval, z = 1.959963984540054 (two-sided 95 %):
//   d = 1 + z^2/n, centre = (p + z^2/2n) / d, half = z sqrt(p(1-p)/n + z^2/4n^2) / d.
#include <catch2/catch.hpp>

#include "core/statistics.hpp"

using sidestep::wilson_interval;

TEST_CASE("wilson_interval: 8 of 10") {
  // p = 0.8, z^2 = 3.841459, d = 1.3841459, centre = 0.9920730 / 1.3841459 = 0.716741,
  // half = 1.959964 * sqrt(0.016 + 0.0096036) / d = 1.959964 * 0.160011 / 1.3841459 = 0.226579
  // -> [0.490162, 0.943318]
  const auto w = wilson_interval(8, 10);
  CHECK(w.low == Approx(0.490162).margin(2e-6));
  CHECK(w.high == Approx(0.943318).margin(2e-6));
}

TEST_CASE("wilson_interval: 0 of 50 starts at zero") {
  // p = 0: centre = half = (z^2/100) / (1 + z^2/50) = 0.0384146 / 1.0768292 = 0.0356738
  // -> [0, 0.0713476]
  const auto w = wilson_interval(0, 50);
  CHECK(w.low == Approx(0.0).margin(1e-12));
  CHECK(w.high == Approx(0.0713476).margin(2e-6));
}

TEST_CASE("wilson_interval: 47 of 50, the paper's person study") {
  // p = 0.94, d = 1.0768292, centre = 0.9784146 / d = 0.908608,
  // half = z sqrt(0.001128 + 0.000384146) / d = 1.959964 * 0.0388863 / d = 0.0707779
  // -> [0.837829, 0.979385]
  const auto w = wilson_interval(47, 50);
  CHECK(w.low == Approx(0.837829).margin(2e-6));
  CHECK(w.high == Approx(0.979385).margin(2e-6));
}

TEST_CASE("wilson_interval: all successes end at one, no trials is [0, 1]") {
  // 50 of 50: low = 1 / (1 + z^2/50) = 1 / 1.0768292 = 0.928652, high = 1.
  const auto w = wilson_interval(50, 50);
  CHECK(w.low == Approx(0.928652).margin(2e-6));
  CHECK(w.high == Approx(1.0));
  const auto none = wilson_interval(0, 0);
  CHECK(none.low == 0.0);
  CHECK(none.high == 1.0);
}
