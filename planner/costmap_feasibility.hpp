#pragma once
/// teb_local_planner_ros's isTrajectoryFeasible on the rolling local costmap: the first poses
/// of a plan must not put the circular footprint on a lethal cell. Eigen and value types only.
#include <vector>

#include "planner/rolling_costmap.hpp"
#include "planner/types.hpp"

namespace sidestep::planner {

/// True when some lethal cell of `costmap` has its centre within `radius` of `p` (the
/// footprint disc; upstream's footprintCost == -1 for a circular footprint without inflation).
bool footprint_on_lethal(const RollingCostmap& costmap, const Vec2& p, double radius);

/// Poses 1..no_poses of `trajectory` (pose 0 is the robot now: costmap_2d's footprint clearing
/// keeps it free) are off lethal cells. A plan with one pose is feasible.
bool trajectory_feasible_on_costmap(const RollingCostmap& costmap, const std::vector<TimedPose>& trajectory,
                                    double radius, int no_poses);

}  // namespace sidestep::planner
