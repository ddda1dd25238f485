#pragma once
/// The feasibility check teb_local_planner_ros runs for every obstacle source (issue 12): a
/// rolling local costmap (planner.costmap, as the baseline's) fed by every scan, and the
/// plan's first poses checked against it. An infeasible plan stops the robot (decelerating
/// at the limits, as move_base's zero command through the velocity smoother) and clears the
/// local planner, as upstream's clearPlanner(). On with planner.teb.costmap_feasibility_check.
#include <vector>

#include "bench/trial/stack.hpp"
#include "core/scan.hpp"
#include "planner/rolling_costmap.hpp"

namespace sidestep::bench {

class CostmapFeasibilityGuard {
 public:
  /// The known map (ctx.known_map) is the costmap's static layer when planner.costmap says so.
  explicit CostmapFeasibilityGuard(const StackContext& ctx);
  /// One scan into the costmap.
  void observe(const Scan& scan);
  /// Applies the check to `plan`: true when it passed; else its command becomes the stop.
  bool check(const planner::RobotState& state, planner::LocalPlan& plan) const;
  int infeasible_cycles() const { return infeasible_cycles_; }

 private:
  const StackContext& ctx_;
  planner::RollingCostmap costmap_;
  std::vector<planner::Vec2> hits_, no_return_ends_;
  mutable int infeasible_cycles_ = 0;
};

}  // namespace sidestep::bench
