// The trial's global planner: A* replanned at a fixed tick rate.
#include "bench/global_path.hpp"

#include <algorithm>
#include <cmath>

namespace sidestep::bench {

std::vector<planner::Vec2> straight_path(const planner::Vec2& start, const planner::Vec2& goal, double step) {
  const double length = (goal - start).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
  std::vector<planner::Vec2> path;
  path.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) path.push_back(start + (static_cast<double>(i) / n) * (goal - start));
  return path;
}

namespace {
planner::GlobalPlannerParams inflated_by(double robot_radius) {
  planner::GlobalPlannerParams p;
  p.inflation_radius = robot_radius;
  return p;
}
}  // namespace

GlobalPathProvider::GlobalPathProvider(const planner::OccupancyGrid& known_map, double robot_radius,
                                       const GlobalPathParams& params)
    : planner_(known_map, inflated_by(robot_radius)), params_(params) {}

const std::vector<planner::Vec2>& GlobalPathProvider::path(std::int64_t control_tick, const planner::Vec2& position,
                                                           const planner::Vec2& goal) {
  const bool new_goal = goal != goal_;
  const bool due = last_plan_tick_ < 0 || control_tick - last_plan_tick_ >= params_.replan_every_ticks;
  if (!new_goal && !due) return path_;
  if (new_goal) have_path_ = false;
  goal_ = goal;
  last_plan_tick_ = control_tick;
  // The goal's cost-to-go field is computed once per goal; each replan walks it (same
  // costs and path quality as A*, planner/global_planner.hpp).
  planner::GlobalPlanResult r = planner_.plan_with_goal_field(position, goal);
  if (r.status == planner::GlobalPlanStatus::ok) {
    path_ = std::move(r.path);
    have_path_ = true;
  } else {
    ++failures_;
    if (!have_path_) path_ = straight_path(position, goal, params_.path_step);
  }
  return path_;
}

}  // namespace sidestep::bench
