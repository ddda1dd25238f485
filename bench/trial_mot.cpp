// CLEAR MOT of dynamic tracks against ground truth inside a trial.
#include "bench/trial_mot.hpp"

#include <cmath>
#include <numbers>

namespace sidestep::bench {

namespace {

/// The angle wrapped to (-pi, pi].
double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

bool visible(const Scan& scan, const Vec2& p) {
  const Vec2 d = p - Vec2(scan.sensor_pose.x, scan.sensor_pose.y);
  if (d.norm() > scan.range_max) return false;
  const double bearing = wrap(std::atan2(d.y(), d.x()) - scan.sensor_pose.theta);
  const double lo = scan.angle_min;
  const double hi = scan.angle_min + scan.angle_increment * static_cast<double>(scan.size() > 0 ? scan.size() - 1 : 0);
  return bearing >= lo && bearing <= hi;
}

}  // namespace

void TrialMotScorer::add_frame(const Scan& scan, const std::vector<sim::AgentTruth>& agents,
                               const planner::ObstacleSet& perceived) {
  gt_.clear();
  hyp_.clear();
  for (const auto& a : agents) {
    if (a.velocity.norm() < moving_speed_ || !visible(scan, a.position)) continue;
    gt_.push_back({a.id, a.position.x(), a.position.y(), a.velocity.x(), a.velocity.y(), true});
  }
  for (const auto& c : perceived.circles) {
    if (!c.dynamic || c.id < 0) continue;
    hyp_.push_back({c.id, c.center.x(), c.center.y(), c.velocity.x(), c.velocity.y(), true});
  }
  mot_.add_frame(gt_, hyp_);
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
