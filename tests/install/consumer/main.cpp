// Tracks one post in a synthetic scan, plans past it and reads a scenario: exits 0 when the
// tracker finds the post's circle, the TEB returns an ok plan that moves toward the goal and
// the scenario's --set lands.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "planner/teb_planner.hpp"
#include "sim/scenario.hpp"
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
  const sim::Scenario s = sim::parse_scenario(
      "map: {bounds: {min: [-5, -5], max: [5, 5]}}\nrobot: {start: [0, 0, 0]}\ngoals: {points: [[3, 0]]}\n",
      "consumer.yaml", {"robot.max_v=0.5"});
  std::printf("circles %zu, plan status %d, v %.3f, robot.max_v %.1f\n", out.circles.size(),
              static_cast<int>(plan.status), plan.command.v, s.robot.max_v);
  const bool ok = out.circles.size() == 1 && plan.status == planner::PlanStatus::ok && plan.command.v > 0.0;
  return ok && s.robot.max_v == 0.5 ? 0 : 1;
}
