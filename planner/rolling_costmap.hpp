#pragma once
/// Baseline perception, stage 1: a rolling local costmap around the robot, like
/// costmap_2d's Costmap2DROS (rolling_window: true) with an ObstacleLayer fed by the raw
/// scan: every cycle the window is re-centred on the sensor, cells hit by a beam within
/// obstacle_range are marked lethal, cells on the ray before the hit (up to
/// raytrace_range) are cleared (Bresenham ray tracing). Window 6 m x 6 m at 0.05 m
/// (120 x 120 cells). With use_static_map the known map's occupied cells in the window are
/// lethal too (a StaticLayer), so the converter sees the walls as ROS's would.
/// Not modelled: footprint clearing, inflation (the converter reads lethal cells only).
#include <cstdint>
#include <vector>

#include "planner/params.hpp"
#include "planner/raytrace.hpp"
#include "planner/types.hpp"

namespace sidestep::planner {

/// Beam end points in world coordinates from a LaserScan-like range array (ROS layout:
/// beam i at heading + angle_min + i * angle_increment). Returns: hits for finite ranges
/// in [range_min, range_max]; no_return ends at range_max for +inf or > range_max;
/// NaN and < range_min are dropped (costmap_2d's laser projection).
void scan_end_points(const Vec2& origin, double heading, double angle_min, double angle_increment,
                     const std::vector<double>& ranges, double range_min, double range_max,
                     std::vector<Vec2>& hits, std::vector<Vec2>& no_return_ends);

class RollingCostmap {
 public:
  /// static_map may be null (no static layer); it must outlive the costmap.
  explicit RollingCostmap(const CostmapParams& params = {}, const OccupancyGrid* static_map = nullptr);

  /// One scan, in world coordinates: the sensor's position, the end points of beams that
  /// returned, and the end points of beams without a return (used only with inf_is_valid).
  void update(const Vec2& sensor_origin, const std::vector<Vec2>& hit_points,
              const std::vector<Vec2>& no_return_ray_ends = {});

  int size_x() const { return nx_; }
  int size_y() const { return ny_; }
  double resolution() const { return params_.resolution; }
  Vec2 origin() const { return origin_; }  ///< [m] world corner of cell (0, 0)
  /// Lethal in the obstacle layer or the static layer.
  bool lethal(int ix, int iy) const;
  Vec2 cell_center(int ix, int iy) const;
  /// Centres of the lethal cells, ix-major (for ix, for iy) like costmap_converter's scan.
  std::vector<Vec2> lethal_cell_centers() const;

 private:
  void recenter(const Vec2& center);
  /// static_ for the new origin; `shifted`: the window moved by (sx, sy) cells from a valid one.
  void refresh_static_layer(bool shifted, long sx, long sy);
  void raytrace_clear(const Vec2& from, const Vec2& to, double max_len);
  bool world_to_cell(const Vec2& p, int& ix, int& iy) const;

  CostmapParams params_;
  const OccupancyGrid* static_map_;
  int nx_ = 0, ny_ = 0;
  long origin_cx_ = 0, origin_cy_ = 0;  ///< window origin in global cell units
  bool initialised_ = false;
  Vec2 origin_ = Vec2::Zero();
  std::vector<std::uint8_t> obstacle_;  ///< ObstacleLayer: 1 = lethal
  std::vector<std::uint8_t> static_;    ///< StaticLayer for the current window
  std::vector<std::uint8_t> scratch_;   ///< recenter: the shifted obstacle layer
  std::vector<int> map_column_, map_row_;  ///< recenter: known-map cell of each window column / row, -1 off the map
  std::vector<int> old_column_, old_row_;  ///< the previous origin's
  CellCounts lethal_counts_;  ///< update: obstacle_ before this scan's clearing
};

}  // namespace sidestep::planner
