#pragma once
/// Global planner: A* (8-connected) on the known occupancy grid inflated by the robot
/// radius, with a clearance cost near walls, line-of-sight pruning, resampling and
/// Laplacian smoothing. Mirrors ROS global_planner (use_dijkstra=false) on a static map.
#include <cstdint>
#include <memory>
#include <vector>

#include "planner/min_heap.hpp"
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

/// A navfn-style cost-to-go field toward one goal cell over a planner's costs.
struct GoalField {
  int goal = -1;              ///< goal cell index (iy * width + ix), -1: none
  std::vector<double> cost;   ///< [m-equivalent] cost to the goal, +inf unreachable
  std::vector<int> next;      ///< next cell toward the goal
  int expanded = 0;           ///< Dijkstra nodes expanded
};

/// Holds the inflated map; plan() may be called at ~1 Hz. Not thread-safe per instance
/// (scratch buffers are reused between calls).
class GlobalPlanner {
 public:
  explicit GlobalPlanner(const OccupancyGrid& map, const GlobalPlannerParams& params = {});
  /// A* from start to goal (8-connected, octile heuristic), then prune, resample, smooth.
  GlobalPlanResult plan(const Vec2& start, const Vec2& goal);
  /// The same A* guided by `lower_bound`: per cell a cost-to-go that never exceeds this
  /// planner's (the goal field of a planner on the same map WITHOUT sensed cells: adding
  /// obstacles only removes edges and raises step costs, so it is admissible). Cells where
  /// it is +inf cannot reach the goal. Far fewer expansions than octile distance on a
  /// winding map; same path cost. `lower_bound` must have one entry per map cell.
  GlobalPlanResult plan_guided(const Vec2& start, const Vec2& goal, const std::vector<double>& lower_bound);
  /// Same costs and result quality for 1 Hz replanning toward one goal: the first call for
  /// a goal cell runs Dijkstra from the goal over the map (a navfn-style cost-to-go field,
  /// cached); later calls only walk the field from the start (microseconds).
  GlobalPlanResult plan_with_goal_field(const Vec2& start, const Vec2& goal);
  /// The same plan walking `field` (from compute_goal_field() of a planner with the same map,
  /// sensed cells and parameters); a field for another goal cell is computed here, not kept.
  GlobalPlanResult plan_with_goal_field(const GoalField& field, const Vec2& start, const Vec2& goal) const;
  /// The cached cost-to-go field of the last plan_with_goal_field() goal (empty before).
  const std::vector<double>& goal_field() const { return field_->cost; }
  /// The field plan_with_goal_field() computes toward `goal`'s cell on the current costs;
  /// null when the goal is off the map or blocked. Does not change the planner.
  std::shared_ptr<const GoalField> compute_goal_field(const Vec2& goal) const;

  /// Extra occupied cells on top of the known map (a global costmap's obstacle layer,
  /// planner/obstacle_layer.hpp), replacing the previous set: distances around the old and
  /// new cells are recomputed (only within the cost cap), the cached goal field is dropped.
  /// `cells` are indices iy * width + ix of map(); out-of-range indices are ignored.
  void set_sensed_cells(const std::vector<int>& cells);
  /// Number of sensed cells in effect (known-map cells among them do not count).
  int sensed_cell_count() const { return static_cast<int>(sensed_.size()); }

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
  /// flags_ of cell j from map_.occupied and dist_ (after either changes there).
  void refresh_flags(std::size_t j);
  double step_cost(int to_idx, int k) const;
  GlobalPlanResult astar(const Vec2& start, const Vec2& goal, const std::vector<double>* lower_bound);
  GlobalPlanResult finish(const std::vector<Vec2>& raw_cells, const Vec2& start, const Vec2& goal, int expanded) const;

  void stamp_distances(int ix, int iy);
  std::shared_ptr<const GoalField> dijkstra_from(int goal_cell) const;

  OccupancyGrid map_;
  GlobalPlannerParams params_;
  std::vector<std::uint8_t> known_occupied_;  ///< map_.occupied before any sensed cells
  std::vector<float> known_dist_;             ///< dist_ before any sensed cells
  std::vector<int> sensed_;                   ///< sensed cells now marked in map_.occupied
  std::vector<int> touched_;                  ///< cells whose dist_ differs from known_dist_
  std::vector<unsigned char> is_touched_;
  std::vector<float> dist_;  ///< [m] to nearest occupied cell, capped at cap_
  static constexpr std::uint8_t kOccupiedFlag = 1, kInflatedFlag = 2;
  /// Per cell, with a border of one off-map cell around the map ((width + 2) x (height + 2)):
  /// kOccupiedFlag as map_.is_occupied, kInflatedFlag as inflated(); edge_allowed reads these.
  std::vector<std::uint8_t> flags_;
  double cap_ = 0.0;
  std::vector<double> g_;
  std::vector<int> parent_;
  std::vector<unsigned> stamp_;  ///< A* generation per cell, avoids clearing g_ each call
  std::vector<unsigned char> closed_;
  unsigned generation_ = 0;
  struct AStarEntry {
    double f, h;  ///< g + h, and h to break ties
    int idx;
  };
  struct AStarLess {  // (f, h, idx): a total order, so the pops do not depend on the heap
    bool operator()(const AStarEntry& a, const AStarEntry& b) const {
      return a.f < b.f || (a.f == b.f && (a.h < b.h || (a.h == b.h && a.idx < b.idx)));
    }
  };
  using AStarHeap = MinHeap<AStarEntry, AStarLess>;
  AStarHeap open_;  ///< A*'s open list, storage kept between calls
  std::shared_ptr<const GoalField> field_;  ///< the cached cost-to-go field, never null
};

}  // namespace sidestep::planner
