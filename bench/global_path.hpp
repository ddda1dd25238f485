#pragma once
/// The trial's global planner: A* on the known map (planner::GlobalPlanner), replanned
/// from the robot's estimated position at a fixed rate and whenever the goal changes, as
/// ROS's global_planner does on a static map (planner_frequency). Counted in control
/// ticks, never in wall time.
#include <cstdint>
#include <vector>

#include "planner/global_planner.hpp"
#include "planner/types.hpp"

namespace sidestep::bench {

struct GlobalPathParams {
  int replan_every_ticks = 10;  ///< [control ticks] 10 = 1 Hz at 10 Hz control (move_base planner_frequency 1.0)
  double path_step = 0.1;       ///< [m] spacing of the straight-line fallback
};

class GlobalPathProvider {
 public:
  /// The known map is inflated by `robot_radius` [m] (costmap_2d inscribed radius).
  GlobalPathProvider(const planner::OccupancyGrid& known_map, double robot_radius,
                     const GlobalPathParams& params = {});

  /// The path from `position` to `goal` for this control tick. When A* fails (the robot
  /// is pushed into the inflated zone, the goal is blocked), the last good path for the
  /// same goal is kept; with none, a straight segment (the local planner still avoids).
  const std::vector<planner::Vec2>& path(std::int64_t control_tick, const planner::Vec2& position,
                                         const planner::Vec2& goal);

  int failures() const { return failures_; }  ///< A* calls that returned no path

 private:
  planner::GlobalPlanner planner_;
  GlobalPathParams params_;
  std::vector<planner::Vec2> path_;
  planner::Vec2 goal_ = planner::Vec2::Constant(1e300);
  std::int64_t last_plan_tick_ = -1;
  bool have_path_ = false;
  int failures_ = 0;
};

/// A straight segment from `start` to `goal` sampled every `step` [m].
std::vector<planner::Vec2> straight_path(const planner::Vec2& start, const planner::Vec2& goal, double step);

}  // namespace sidestep::bench
