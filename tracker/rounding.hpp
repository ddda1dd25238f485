#pragma once
/// Rounding used inside the tracker's per-beam loops.
#include <cmath>

namespace sidestep::tracker {

/// std::lround (nearest, halves away from zero) inline: the same value for every double; NaN
/// and magnitudes from 2^52 on (where every double is an integer) go to std::lround itself.
inline long round_to_long(double x) {
  if (!(std::abs(x) < 0x1p52)) return std::lround(x);
  const long t = static_cast<long>(x);          // toward zero
  const double f = x - static_cast<double>(t);  // exact: the fraction of x
  return t + (f >= 0.5 ? 1 : 0) - (f <= -0.5 ? 1 : 0);
}

}  // namespace sidestep::tracker
