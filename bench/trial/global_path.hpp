#pragma once
/// The trial's global planner: A* replanned from the robot's estimated position at a fixed
/// rate and whenever the goal changes, as ROS's global_planner does (planner_frequency).
/// Counted in control ticks, never in wall time.
///
/// With planner::GlobalPlannerParams::plan_with_sensed_obstacles (default) it plans over a
/// global costmap like move_base's: the known map (static layer) plus an obstacle layer the
/// raw lidar scan marks and clears (planner/obstacle_layer.hpp). Every stack gets the same
/// scan and so the same global path: the comparison between stacks stays fair. When no path
/// exists through the sensed cells (a person stands in a doorway, the goal is hemmed in),
/// the known-map path is used instead, as move_base's recovery clears its costmap.
#include <cstdint>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "planner/global_planner.hpp"
#include "planner/obstacle_layer.hpp"
#include "planner/types.hpp"

namespace sidestep::bench {

struct GlobalPathParams {
  int replan_every_ticks = 10;  ///< [control ticks] 10 = 1 Hz at 10 Hz control (move_base planner_frequency 1.0)
  double path_step = 0.1;       ///< [m] spacing of the straight-line fallback
};

/// Known-map planners and their goal fields, shared by the trials of one experiment (the
/// runner owns one and hands it to each trial). Both are pure functions of the known map,
/// the planner parameters and the goal, so a trial that takes them from here plans exactly
/// as one that builds its own, in any order and with any number of threads. Thread-safe.
class KnownMapCache {
  struct Entry;

 public:
  /// Hands a lent planner back to the cache it came from (or deletes it).
  struct GiveBack {
    KnownMapCache* cache = nullptr;
    Entry* entry = nullptr;
    void operator()(planner::GlobalPlanner* p) const;
  };
  using LentPlanner = std::unique_ptr<planner::GlobalPlanner, GiveBack>;

  /// The planner over `map` with `params`, before any sensed cells; built on first use.
  const planner::GlobalPlanner& planner(const planner::OccupancyGrid& map, const planner::GlobalPlannerParams& params);
  /// That planner's compute_goal_field(goal), computed on first use.
  std::shared_ptr<const planner::GoalField> goal_field(const planner::OccupancyGrid& map,
                                                       const planner::GlobalPlannerParams& params,
                                                       const planner::Vec2& goal);
  /// A planner in the state of planner(map, params), for one trial to mark sensed cells on;
  /// it returns here when released. A returned planner is reused after set_sensed_cells({}),
  /// which restores every cell, so each trial plans as on a fresh copy (no copy per trial).
  LentPlanner lend_planner(const planner::OccupancyGrid& map, const planner::GlobalPlannerParams& params);

 private:
  struct Entry {
    planner::OccupancyGrid map;
    planner::GlobalPlannerParams params;
    std::unique_ptr<const planner::GlobalPlanner> planner;
    std::vector<std::pair<planner::Vec2, std::shared_ptr<const planner::GoalField>>> fields;
    std::vector<std::unique_ptr<planner::GlobalPlanner>> idle;  ///< returned lent planners
  };
  Entry& entry(const planner::OccupancyGrid& map, const planner::GlobalPlannerParams& params);  ///< under mutex_

  std::mutex mutex_;
  std::vector<std::unique_ptr<Entry>> entries_;  // never removed: planner() references stay valid
};

class GlobalPathProvider {
 public:
  /// The known map is inflated by `robot_radius` [m] (costmap_2d inscribed radius);
  /// `planner_params` supplies everything else (its inflation_radius is replaced). With a
  /// `cache`, the known-map planner and goal fields come from it (same paths, less work);
  /// without one, the provider builds its own.
  GlobalPathProvider(const planner::OccupancyGrid& known_map, double robot_radius,
                     const GlobalPathParams& params = {}, const planner::GlobalPlannerParams& planner_params = {},
                     KnownMapCache* cache = nullptr);

  /// One scan into the obstacle layer (world frame: sensor position, returned beams' end
  /// points). Ignored unless plan_with_sensed_obstacles.
  void observe(const planner::Vec2& sensor_origin, const std::vector<planner::Vec2>& hits);

  /// The path from `position` to `goal` for this control tick. When A* fails (the robot
  /// is pushed into the inflated zone, the goal is blocked), the last good path for the
  /// same goal is kept; with none, a straight segment (the local planner still avoids).
  const std::vector<planner::Vec2>& path(std::int64_t control_tick, const planner::Vec2& position,
                                         const planner::Vec2& goal);

  int failures() const { return failures_; }  ///< replans that returned no path at all
  /// Replans whose path had to ignore the sensed cells (none through them).
  int sensed_fallbacks() const { return sensed_fallbacks_; }
  bool uses_sensed_obstacles() const { return use_sensed_; }

 private:
  planner::GlobalPlannerParams planner_params_;  ///< with the robot's inflation
  std::unique_ptr<KnownMapCache> own_cache_;     ///< when no cache was given
  KnownMapCache* cache_;
  const planner::GlobalPlanner* known_;          ///< known map only (the cache's)
  std::shared_ptr<const planner::GoalField> field_;  ///< known-map cost-to-go toward goal_ (null: goal blocked)
  KnownMapCache::LentPlanner sensed_;            ///< known map + obstacle layer, A* per replan
  planner::ObstacleLayer layer_;
  bool use_sensed_;
  GlobalPathParams params_;
  std::vector<planner::Vec2> path_;
  planner::Vec2 goal_ = planner::Vec2::Constant(1e300);
  std::int64_t last_plan_tick_ = -1;
  bool have_path_ = false;
  int failures_ = 0;
  int sensed_fallbacks_ = 0;
};

/// A straight segment from `start` to `goal` sampled every `step` [m].
std::vector<planner::Vec2> straight_path(const planner::Vec2& start, const planner::Vec2& goal, double step);

}  // namespace sidestep::bench
