#pragma once
/// Global planner: A* (8-connected) on the known occupancy grid inflated by the robot
/// radius, with a clearance cost near walls, line-of-sight pruning, resampling and
/// Laplacian smoothing. Mirrors ROS global_planner (use_dijkstra=false) on a static map.
#include <vector>

#include "planner/params.hpp"
#include "planner/types.hpp"

namespace sidestep::planner {

enum class GlobalPlanStatus {
  ok,
  start_blocked,  ///< start cell is occupied (not merely inflated) or off the map
  goal_blocked,   ///< goal cell is occupied or within the inflation radius
  no_path,        ///< the goal is walled off
};
const char* to_string(GlobalPlanStatus s);

struct GlobalPlanResult {
  GlobalPlanStatus status = GlobalPlanStatus::no_path;
  std::vector<Vec2> path;  ///< [m] start .. goal (exact end points), empty unless ok
  double length = 0.0;     ///< [m] of `path`
  int expanded = 0;        ///< A* nodes expanded
};

/// Holds the inflated map; plan() may be called at ~1 Hz. Not thread-safe per instance
/// (scratch buffers are reused between calls).
class GlobalPlanner {
 public:
  explicit GlobalPlanner(const OccupancyGrid& map, const GlobalPlannerParams& params = {});
  /// A* from start to goal (8-connected, octile heuristic), then prune, resample, smooth.
  GlobalPlanResult plan(const Vec2& start, const Vec2& goal);
  /// Same costs and result quality for 1 Hz replanning toward one goal: the first call for
  /// a goal cell runs Dijkstra from the goal over the map (a navfn-style cost-to-go field,
  /// cached); later calls only walk the field from the start (microseconds).
  GlobalPlanResult plan_with_goal_field(const Vec2& start, const Vec2& goal);

  /// [m] distance from cell (ix, iy) to the nearest occupied cell (capped).
  double obstacle_distance(int ix, int iy) const;
  bool inflated(int ix, int iy) const;
  const OccupancyGrid& map() const { return map_; }

 private:
  bool cell_of(const Vec2& p, int& ix, int& iy) const;
  /// The start and goal cells, or why a plan cannot start (start_blocked, goal_blocked).
  GlobalPlanStatus end_cells(const Vec2& start, const Vec2& goal, int& sx, int& sy, int& gx, int& gy) const;
  Vec2 center_of(int idx) const;
  bool segment_clear(const Vec2& a, const Vec2& b, double min_dist) const;
  std::vector<Vec2> prune(const std::vector<Vec2>& raw) const;
  std::vector<Vec2> resample_and_smooth(const std::vector<Vec2>& pruned) const;
  bool edge_allowed(int from_ix, int from_iy, int k) const;
  double step_cost(int to_idx, int k) const;
  GlobalPlanResult finish(const std::vector<Vec2>& raw_cells, const Vec2& start, const Vec2& goal, int expanded) const;

  OccupancyGrid map_;
  GlobalPlannerParams params_;
  std::vector<float> dist_;  ///< [m] to nearest occupied cell, capped at cap_
  double cap_ = 0.0;
  std::vector<double> g_;
  std::vector<int> parent_;
  std::vector<unsigned> stamp_;  ///< A* generation per cell, avoids clearing g_ each call
  std::vector<unsigned char> closed_;
  unsigned generation_ = 0;
  int field_goal_ = -1;                ///< goal cell of the cached cost-to-go field
  std::vector<double> field_cost_;     ///< [m-equivalent] cost to the goal, +inf unreachable
  std::vector<int> field_next_;        ///< next cell toward the goal
  int field_expanded_ = 0;
};

}  // namespace sidestep::planner
