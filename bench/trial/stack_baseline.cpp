// The `baseline` stack: rolling costmap + CostmapToPolygonsDBSMCCH + TEB.
#include "bench/trial/stack_baseline.hpp"

#include <cmath>
#include <memory>

#include "bench/trial/stack_proposed.hpp"
#include "planner/costmap_to_polygons.hpp"

namespace sidestep::bench {

void scan_end_points(const Scan& scan, double no_return_length, std::vector<planner::Vec2>& hits,
                     std::vector<planner::Vec2>& no_return_ends) {
  hits.clear();
  no_return_ends.clear();
  const Pose2& s = scan.sensor_pose;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double r = scan.ranges[i];
    if (std::isnan(r)) continue;
    const double a = s.theta + scan.angle(i);
    const planner::Vec2 dir(std::cos(a), std::sin(a));
    if (std::isinf(r) || r > scan.range_max) {
      no_return_ends.push_back(planner::Vec2(s.x, s.y) + dir * no_return_length);
    } else if (r >= scan.range_min) {
      hits.push_back(planner::Vec2(s.x, s.y) + dir * r);
    }
  }
}

CostmapConverterPerception::CostmapConverterPerception(const planner::PlannerParams& params,
                                                       const planner::OccupancyGrid* known_map)
    : params_(params), costmap_(params.costmap, known_map) {}

planner::ObstacleSet CostmapConverterPerception::perceive(const Scan& scan) {
  scan_end_points(scan, params_.costmap.raytrace_range, hits_, no_return_ends_);
  costmap_.update(planner::Vec2(scan.sensor_pose.x, scan.sensor_pose.y), hits_, no_return_ends_);
  planner::ObstacleSet set;
  set.polygons = planner::costmap_to_polygons(costmap_, params_.converter);
  return set;
}

Stack make_baseline_stack(const StackContext& ctx) {
  Stack s;
  s.perception = std::make_unique<CostmapConverterPerception>(ctx.planner, ctx.known_map);
  s.local_planner = std::make_unique<TebLocalPlanner>(ctx.planner, ctx);
  return s;
}

}  // namespace sidestep::bench
