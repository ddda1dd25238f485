#pragma once
/// The `direct` stack: no perception, no avoidance. It turns toward the end of the global
/// path (the current goal), then drives at it, slowing down on the last metre. A real lower
/// bound: it succeeds exactly when nothing stands on the straight line.
#include "bench/trial/stack.hpp"

namespace sidestep::bench {

struct DirectParams {
  double heading_gain = 2.0;           ///< [1/s] omega = gain * heading error (saturated); chosen
  double turn_in_place_error = 0.35;   ///< [rad] above this heading error: rotate with v = 0; chosen
  double approach_gain = 1.0;          ///< [1/s] v = min(max_v, gain * distance to goal); chosen
};

class DirectPlanner final : public LocalPlanner {
 public:
  DirectPlanner(const StackContext& ctx, const DirectParams& params = {});
  planner::LocalPlan plan(const planner::RobotState& state, const std::vector<planner::Vec2>& global_path,
                          const planner::ObstacleSet& obstacles) override;

 private:
  StackContext ctx_;
  DirectParams params_;
};

/// The factory registered as "direct".
Stack make_direct_stack(const StackContext& ctx);

}  // namespace sidestep::bench
