#pragma once
/// Motion profiles: how far along its route, and how far across it, a mover is after walking
/// for a time tau. Every profile is a pure function of tau once made (random_turns draws its
/// turn times and headings up front), so the world can put kinematic bodies exactly on it.
#include <random>
#include <vector>

#include "sim/scenario.hpp"

namespace sidestep::sim {

/// A mover's place in its route's frame after walking for tau.
struct ProfilePoint {
  double along = 0.0;         ///< [m] arc length along the route
  double lateral = 0.0;       ///< [m] offset to the left of the route
  double along_rate = 0.0;    ///< [m/s] d along / d tau
  double lateral_rate = 0.0;  ///< [m/s] d lateral / d tau
};

class ProfiledMotion {
 public:
  /// constant: along = v tau. stop_and_go: walks walk_s, stands stop_s, repeats.
  /// weave: along = v tau, lateral = amplitude sin(2 pi tau / period_s).
  /// random_turns: heading delta off the route, piecewise constant; it changes at Poisson
  /// times (mean turn_interval_s) to a value uniform in +-turn_max; along and lateral rates
  /// are v cos delta and v sin delta. Turns are drawn from `rng` for tau in [0, horizon_s].
  ProfiledMotion(const MotionSpec& spec, double speed, double horizon_s, std::mt19937_64& rng);

  ProfilePoint at(double tau) const;
  /// [s] the first tau with along >= distance (+inf if never, e.g. zero speed).
  double time_to_walk(double distance) const;

 private:
  struct Leg {  // random_turns: a straight piece starting at tau
    double tau = 0.0, along = 0.0, lateral = 0.0, delta = 0.0;
  };
  MotionSpec spec_;
  double speed_ = 0.0;
  std::vector<Leg> legs_;
};

}  // namespace sidestep::sim
