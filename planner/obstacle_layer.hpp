#pragma once
/// The global costmap's obstacle layer (costmap_2d ObstacleLayer in move_base's
/// global_costmap, static window = the known map's grid): cells hit by a beam within
/// obstacle_range are marked, cells on the ray before the hit (up to raytrace_range) are
/// cleared. It only records what the lidar sees; the known map itself is not copied in.
/// The global planner plans over known map + these cells (GlobalPlanner::set_sensed_cells),
/// as move_base's global planner does over its global costmap.
#include <cstdint>
#include <vector>

#include "planner/params.hpp"
#include "planner/types.hpp"

namespace sidestep::planner {

class ObstacleLayer {
 public:
  /// Same cells as `frame` (the known map); its contents are not read.
  ObstacleLayer(const OccupancyGrid& frame, const GlobalPlannerParams& params);

  /// One scan in world coordinates: the sensor position and the end points of the beams
  /// that returned. Clears first, then marks (costmap_2d ObstacleLayer order).
  void update(const Vec2& sensor_origin, const std::vector<Vec2>& hit_points);

  /// Indices (iy * width + ix) of the marked cells, ascending.
  std::vector<int> marked_cells() const;
  bool marked(int ix, int iy) const;

 private:
  bool cell_of(const Vec2& p, int& ix, int& iy) const;
  void raytrace_clear(const Vec2& from, const Vec2& to);
  /// Marks the bearing bins from `sensor` outside which no clearing ray can pass a marked
  /// cell; false: any ray may (a mark is next to the sensor).
  bool clearing_bearings(const Vec2& sensor);
  bool may_clear(const Vec2& direction) const;  ///< direction: hit - sensor

  Vec2 origin_;
  double resolution_;
  int width_, height_;
  double obstacle_range_, raytrace_range_;
  std::vector<std::uint8_t> marks_;
  std::vector<int> marked_;                          ///< the cells with marks_ set, unordered
  std::vector<std::uint8_t> bearings_;  ///< bearing bins a clearing ray may change a mark in
  std::vector<int> bin_starts_;         ///< scratch of clearing_bearings()
};

}  // namespace sidestep::planner
