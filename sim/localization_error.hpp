#pragma once
/// A slowly varying localization error like AMCL's: a first-order Gauss-Markov process
/// (Ornstein-Uhlenbeck), sampled exactly at any times: with phi = exp(-dt / tau),
///   e(t + dt) = phi e(t) + sigma sqrt(1 - phi^2) w,  w ~ N(0, 1),
/// and e(0) ~ N(0, sigma^2), so Var e = sigma^2 at every t and Corr(e(t), e(t + dt)) = phi.
#include <random>

namespace sidestep::sim {

class GaussMarkovError {
 public:
  GaussMarkovError(double sigma, double tau_s) : sigma_(sigma), tau_s_(tau_s) {}
  /// The error at time t [s] (t never decreasing between calls). One normal draw from `rng`
  /// per call that advances time (or starts the process); none when sigma is 0.
  double at(double t, std::mt19937_64& rng);

 private:
  double sigma_ = 0.0;
  double tau_s_ = 1.0;
  bool started_ = false;
  double t_ = 0.0;
  double e_ = 0.0;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace sidestep::sim
