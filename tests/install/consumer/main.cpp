// Tracks one post in a synthetic scan and plans past it: exits 0 when the tracker finds the
// post's circle and the TEB returns an ok plan that moves toward the goal.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "planner/teb_planner.hpp"
#include "tracker/tracker.hpp"

int main() {
  using namespace sidestep;
  // A 0.03 m post 2 m ahead of a sensor at the origin, 0.36 deg beams over 270 deg.
  Scan scan;
  scan.angle_increment = 0.36 * std::numbers::pi / 180.0;
  scan.angle_min = -0.75 * std::numbers::pi;
  scan.range_min = 0.02;
  scan.range_max = 20.0;
  for (int i = 0; i < 751; ++i) {
    const double a = scan.angle(static_cast<std::size_t>(i));
    const double disc = 4.0 * std::cos(a) * std::cos(a) - (4.0 - 0.03 * 0.03);  // |r u(a) - (2, 0)| = 0.03
    scan.ranges.push_back(std::cos(a) > 0.0 && disc >= 0.0 ? 2.0 * std::cos(a) - std::sqrt(disc) : INFINITY);
  }
  tracker::Tracker tracker;
  tracker::TrackerOutput out;
  for (int k = 0; k < 3; ++k) {
    scan.stamp = 0.1 * k;
    out = tracker.process(scan);
  }
  planner::TebPlanner teb;
  planner::RobotState state;
  const planner::LocalPlan plan = teb.plan(state, {planner::Vec2(0, 0), planner::Vec2(3, 0)}, {});
  std::printf("circles %zu, plan status %d, v %.3f\n", out.circles.size(), static_cast<int>(plan.status),
              plan.command.v);
  return out.circles.size() == 1 && plan.status == planner::PlanStatus::ok && plan.command.v > 0.0 ? 0 : 1;
}
