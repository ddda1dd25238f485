#pragma once
/// The project's one Wilson score interval, used by the summaries and the figures.

namespace sidestep {

/// z of a two-sided 95 % normal interval.
inline constexpr double kZ95 = 1.959963984540054;

struct WilsonInterval {
  double low = 0.0;   ///< fraction
  double high = 1.0;  ///< fraction
};

/// Wilson score interval of `successes` out of `trials` (Wilson 1927):
/// centre (p + z^2/2n) / (1 + z^2/n), half-width z sqrt(p(1-p)/n + z^2/4n^2) / (1 + z^2/n).
/// trials <= 0 gives [0, 1].
WilsonInterval wilson_interval(long successes, long trials, double z = kZ95);

}  // namespace sidestep
