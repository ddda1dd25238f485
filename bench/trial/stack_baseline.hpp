#pragma once
/// The `baseline` stack: the paper's "TEB local planner + cost-map converter". The raw scan
/// marks and clears a rolling local costmap (costmap_2d obstacle layer, plus the static
/// layer of the known map, as a ROS local costmap commonly has), costmap_converter's
/// CostmapToPolygonsDBSMCCH turns its lethal cells into static polygons, and the same TEB
/// as `proposed` avoids them. Upstream defaults throughout (planner/params.hpp); no
/// velocities, as in the paper.
#include <vector>

#include "bench/trial/stack.hpp"
#include "planner/params.hpp"
#include "planner/rolling_costmap.hpp"

namespace sidestep::bench {

/// World-frame end points of a scan's beams: those that returned, and (for clearing with
/// inf_is_valid) those without a return, cut at `no_return_length` [m]. NaN beams are skipped.
void scan_end_points(const Scan& scan, double no_return_length, std::vector<planner::Vec2>& hits,
                     std::vector<planner::Vec2>& no_return_ends);

class CostmapConverterPerception final : public Perception {
 public:
  CostmapConverterPerception(const planner::PlannerParams& params, const planner::OccupancyGrid* known_map);
  planner::ObstacleSet perceive(const Scan& scan) override;

 private:
  planner::PlannerParams params_;
  planner::RollingCostmap costmap_;
  std::vector<planner::Vec2> hits_, no_return_ends_;  ///< reused buffers
};

/// The factory registered as "baseline".
Stack make_baseline_stack(const StackContext& ctx);

}  // namespace sidestep::bench
