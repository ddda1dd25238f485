// CLEAR MOT of dynamic tracks against ground truth inside a trial.
#include "bench/trial/trial_mot.hpp"
#include "core/angle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sidestep::bench {

namespace {

/// [m] a return this close to an agent's disc lies on it (lidar noise and the 1 cm skin).
constexpr double kOnSurfaceTolerance = 0.05;

/// The discs the lidar sees of an agent: a person's legs, otherwise its bounding disc.
bool on_agent(const sim::AgentTruth& a, const Vec2& q) {
  if (!a.legs.empty())
    return std::any_of(a.legs.begin(), a.legs.end(), [&](const sim::CircleShape& leg) {
      return (q - leg.center).norm() <= leg.radius + kOnSurfaceTolerance;
    });
  return (q - a.position).norm() <= a.radius + kOnSurfaceTolerance;
}

/// The beams [first, last] whose bearing can meet a disc the sensor is outside of; empty
/// (first > last) when none of the scan's beams points at it.
struct BeamSpan {
  long first = 0, last = -1;
};
BeamSpan beams_toward_disc(const Scan& scan, const Vec2& center, double radius) {
  const Vec2 d = center - Vec2(scan.sensor_pose.x, scan.sensor_pose.y);
  const double distance = d.norm();
  const double half_width = distance > radius ? std::asin(radius / distance) : std::numbers::pi;
  const double bearing = wrap_angle(std::atan2(d.y(), d.x()) - scan.sensor_pose.theta);
  const long n = static_cast<long>(scan.size());
  return {std::max(0L, static_cast<long>(std::floor((bearing - half_width - scan.angle_min) / scan.angle_increment))),
          std::min(n - 1, static_cast<long>(std::ceil((bearing + half_width - scan.angle_min) / scan.angle_increment)))};
}

/// [m] the farthest point of on_agent()'s discs from the agent's position.
double reach_of(const sim::AgentTruth& a) {
  double reach = a.legs.empty() ? a.radius : 0.0;
  for (const sim::CircleShape& leg : a.legs) reach = std::max(reach, (leg.center - a.position).norm() + leg.radius);
  return reach + kOnSurfaceTolerance;
}

/// True when some return of the scan lies on the agent: seen, not occluded, in range and view.
bool seen_by_scan(const Scan& scan, const sim::AgentTruth& a) {
  const Vec2 sensor(scan.sensor_pose.x, scan.sensor_pose.y);
  const double distance = (a.position - sensor).norm();
  if (scan.size() == 0 || !(scan.angle_increment > 0.0) || distance - a.radius > scan.range_max) return false;
  // A return point at range r is at least |r - distance| from the agent's position (triangle
  // inequality; 1 um covers rounding): ranges outside this window cannot lie on it, so their
  // end points are not computed. The result is the same.
  const double window = reach_of(a) + 1e-6;
  const BeamSpan span = beams_toward_disc(scan, a.position, a.radius);
  for (long i = span.first; i <= span.last; ++i) {
    const double r = scan.ranges[static_cast<std::size_t>(i)];
    if (!std::isfinite(r) || std::abs(r - distance) > window) continue;
    const double angle = scan.sensor_pose.theta + scan.angle(static_cast<std::size_t>(i));
    if (on_agent(a, sensor + r * Vec2(std::cos(angle), std::sin(angle)))) return true;
  }
  return false;
}

/// True when the scan observed the disc's place: some beam across its bearing reached it (a
/// return no nearer than its near side, or no return with it inside range_max). A hypothesis
/// out of view, beyond range or behind an occluder can be neither confirmed nor refuted.
bool observed_by_scan(const Scan& scan, const Vec2& center, double radius) {
  const double distance = (center - Vec2(scan.sensor_pose.x, scan.sensor_pose.y)).norm();
  const double near_side = distance - radius - kOnSurfaceTolerance;
  if (scan.size() == 0 || !(scan.angle_increment > 0.0) || near_side > scan.range_max) return false;
  if (distance <= radius) return true;  // the sensor is inside it
  const BeamSpan span = beams_toward_disc(scan, center, radius);
  for (long i = span.first; i <= span.last; ++i) {
    const double r = scan.ranges[static_cast<std::size_t>(i)];
    if (std::isnan(r)) continue;
    if (!std::isfinite(r) || r >= near_side) return true;  // +inf: no return within range_max
  }
  return false;
}

}  // namespace

void TrialMotScorer::add_frame(const Scan& scan, const std::vector<sim::AgentTruth>& agents,
                               const planner::ObstacleSet& perceived) {
  gt_.clear();
  hyp_.clear();
  unseen_movers_.clear();
  for (const auto& a : agents) {
    if (a.velocity.norm() >= moving_speed_) last_moving_[a.id] = scan.stamp;
    const auto moved = last_moving_.find(a.id);
    if (moved == last_moving_.end() || scan.stamp - moved->second > pause_s_) continue;  // not a mover
    if (seen_by_scan(scan, a))
      gt_.push_back({a.id, a.position.x(), a.position.y(), a.velocity.x(), a.velocity.y(), true});
    else
      unseen_movers_.push_back(a.position);
  }
  const double gate = tracker::ClearMot::kDefaultGate;
  auto near_any = [&](const Vec2& c, auto&& positions) {
    return std::any_of(positions.begin(), positions.end(), [&](const Vec2& p) { return (p - c).norm() <= gate; });
  };
  for (const auto& c : perceived.circles) {
    if (!c.dynamic || c.id < 0) continue;
    bool near_seen = false;
    for (const auto& g : gt_) near_seen = near_seen || (Vec2(g.x, g.y) - c.center).norm() <= gate;
    const bool near_unseen = near_any(c.center, unseen_movers_);
    if (!near_seen && !near_unseen) ++phantom_tracks_;
    if (near_unseen && !near_seen) continue;  // follows a mover the lidar cannot see now: not scored
    if (!near_seen && !observed_by_scan(scan, c.center, c.true_radius)) continue;  // unobservable: not scored
    hyp_.push_back({c.id, c.center.x(), c.center.y(), c.velocity.x(), c.velocity.y(), true});
  }
  mot_.add_frame(gt_, hyp_);
  ++frames_;
}

double TrialMotScorer::phantom_dynamic_per_scan() const {
  return frames_ == 0 ? 0.0 : static_cast<double>(phantom_tracks_) / static_cast<double>(frames_);
}

TrialMot TrialMotScorer::result() const {
  const tracker::MotSummary s = mot_.summary();
  TrialMot m;
  m.gt_objects = s.gt_objects;
  m.misses = s.misses;
  m.false_positives = s.false_positives;
  m.id_switches = s.id_switches;
  m.matches = s.matches;
  m.mota = s.mota;
  m.motp = s.motp;
  m.velocity_rmse = s.velocity_rmse;
  return m;
}

}  // namespace sidestep::bench
