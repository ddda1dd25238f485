#include "sim/localization_error.hpp"

#include <cmath>

namespace sidestep::sim {

double GaussMarkovError::at(double t, std::mt19937_64& rng) {
  if (!(sigma_ > 0.0)) return 0.0;
  if (!started_) {
    started_ = true;
    t_ = t;
    e_ = sigma_ * normal_(rng);
    return e_;
  }
  if (t > t_) {
    const double phi = std::exp(-(t - t_) / tau_s_);
    e_ = phi * e_ + sigma_ * std::sqrt(1.0 - phi * phi) * normal_(rng);
    t_ = t;
  }
  return e_;
}

}  // namespace sidestep::sim
