#include "sim/delay_line.hpp"

#include <algorithm>
#include <cmath>

namespace sidestep::sim {

std::int64_t delay_ticks(double seconds, double rate_hz) {
  return std::max<std::int64_t>(0, std::llround(seconds * rate_hz));
}

std::int64_t jittered_delay_ticks(double base_s, double jitter_s, double rate_hz, std::mt19937_64& rng) {
  if (!(jitter_s > 0.0)) return delay_ticks(base_s, rate_hz);
  return delay_ticks(base_s + std::uniform_real_distribution<double>(-jitter_s, jitter_s)(rng), rate_hz);
}

}  // namespace sidestep::sim
