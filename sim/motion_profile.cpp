#include "sim/motion_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sidestep::sim {

ProfiledMotion::ProfiledMotion(const MotionSpec& spec, double speed, double horizon_s, std::mt19937_64& rng)
    : spec_(spec), speed_(speed) {
  if (spec_.profile != MotionProfile::random_turns) return;
  std::exponential_distribution<double> gap(1.0 / spec_.turn_interval_s);
  std::uniform_real_distribution<double> heading(-spec_.turn_max, spec_.turn_max);
  legs_.push_back({});  // starts along the route
  while (legs_.back().tau <= horizon_s) {
    const Leg& last = legs_.back();
    const double dt = gap(rng);
    Leg next;
    next.tau = last.tau + dt;
    next.along = last.along + speed_ * std::cos(last.delta) * dt;
    next.lateral = last.lateral + speed_ * std::sin(last.delta) * dt;
    next.delta = heading(rng);
    legs_.push_back(next);
  }
}

ProfilePoint ProfiledMotion::at(double tau) const {
  ProfilePoint p;
  tau = std::max(0.0, tau);
  switch (spec_.profile) {
    case MotionProfile::constant:
      p.along = speed_ * tau;
      p.along_rate = speed_;
      break;
    case MotionProfile::stop_and_go: {
      const double cycle = spec_.walk_s + spec_.stop_s;
      const double whole = std::floor(tau / cycle);
      const double into = tau - whole * cycle;
      p.along = speed_ * (whole * spec_.walk_s + std::min(into, spec_.walk_s));
      p.along_rate = into < spec_.walk_s ? speed_ : 0.0;
      break;
    }
    case MotionProfile::weave: {
      const double w = 2.0 * std::numbers::pi / spec_.period_s;
      p.along = speed_ * tau;
      p.along_rate = speed_;
      p.lateral = spec_.amplitude * std::sin(w * tau);
      p.lateral_rate = spec_.amplitude * w * std::cos(w * tau);
      break;
    }
    case MotionProfile::random_turns: {
      // The last leg starting at or before tau (legs_ covers the horizon; beyond it the last leg continues).
      const auto it = std::upper_bound(legs_.begin(), legs_.end(), tau, [](double t, const Leg& l) { return t < l.tau; });
      const Leg& leg = *std::prev(it);
      const double dt = tau - leg.tau;
      p.along_rate = speed_ * std::cos(leg.delta);
      p.lateral_rate = speed_ * std::sin(leg.delta);
      p.along = leg.along + p.along_rate * dt;
      p.lateral = leg.lateral + p.lateral_rate * dt;
      break;
    }
  }
  return p;
}

double ProfiledMotion::time_to_walk(double distance) const {
  if (distance <= 0.0) return 0.0;
  if (!(speed_ > 0.0)) return std::numeric_limits<double>::infinity();
  // along(tau) is non-decreasing (|delta| < pi/2); bisect between 0 and a tau known to reach it.
  double lo = 0.0, hi = distance / speed_;
  while (at(hi).along < distance) hi *= 2.0;
  for (int i = 0; i < 100 && hi - lo > 1e-12 * std::max(1.0, hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (at(mid).along >= distance ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace sidestep::sim
