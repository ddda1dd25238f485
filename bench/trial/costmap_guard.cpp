#include "bench/trial/costmap_guard.hpp"

#include "bench/trial/stack_baseline.hpp"
#include "planner/costmap_feasibility.hpp"
#include "planner/teb_planner.hpp"

namespace sidestep::bench {

CostmapFeasibilityGuard::CostmapFeasibilityGuard(const StackContext& ctx)
    : ctx_(ctx), costmap_(ctx.planner.costmap, ctx.known_map) {}

void CostmapFeasibilityGuard::observe(const Scan& scan) {
  scan_end_points(scan, ctx_.planner.costmap.raytrace_range, hits_, no_return_ends_);
  costmap_.update(planner::Vec2(scan.sensor_pose.x, scan.sensor_pose.y), hits_, no_return_ends_);
}

bool CostmapFeasibilityGuard::check(const planner::RobotState& state, planner::LocalPlan& plan) const {
  if (planner::trajectory_feasible_on_costmap(costmap_, plan.trajectory, ctx_.robot.radius,
                                              ctx_.planner.teb.feasibility_check_no_poses))
    return true;
  ++infeasible_cycles_;
  plan.command = planner::braking_command(state, ctx_.robot, ctx_.control_period);
  plan.status = planner::PlanStatus::recovering;
  return false;
}

}  // namespace sidestep::bench
