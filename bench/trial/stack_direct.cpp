#include "bench/trial/stack_direct.hpp"
#include "core/angle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sidestep::bench {

DirectPlanner::DirectPlanner(const StackContext& ctx, const DirectParams& params) : ctx_(ctx), params_(params) {}

planner::LocalPlan DirectPlanner::plan(const planner::RobotState& state, const std::vector<planner::Vec2>& global_path,
                                       const planner::ObstacleSet&) {
  planner::LocalPlan out;
  if (global_path.empty()) {
    out.status = planner::PlanStatus::no_global_path;
    return out;
  }
  const planner::Vec2 to_goal = global_path.back() - state.position;
  const double distance = to_goal.norm();
  const double error = wrap_angle(std::atan2(to_goal.y(), to_goal.x()) - state.theta);
  out.command.omega = std::clamp(params_.heading_gain * error, -ctx_.robot.max_omega, ctx_.robot.max_omega);
  out.command.v = std::abs(error) > params_.turn_in_place_error
                      ? 0.0
                      : std::min(ctx_.robot.max_v, params_.approach_gain * distance);
  // The straight line it will drive, for drawing.
  const double period = ctx_.control_period;
  const planner::Vec2 direction = distance > 0.0 ? planner::Vec2(to_goal / distance) : planner::Vec2::Zero();
  for (int k = 0; k <= 10; ++k) {
    const double t = k * period;
    out.trajectory.push_back({state.position + std::min(t * out.command.v, distance) * direction, state.theta, t});
  }
  return out;
}

Stack make_direct_stack(const StackContext& ctx) {
  Stack s;
  s.local_planner = std::make_unique<DirectPlanner>(ctx);
  return s;
}

}  // namespace sidestep::bench
