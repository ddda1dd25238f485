#include "bench/trial/latency_compensation.hpp"
#include "core/angle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sidestep::bench {

namespace {

double step_toward(double value, double target, double max_change) {
  return value + std::clamp(target - value, -max_change, max_change);
}

}  // namespace

planner::RobotState predict_state(const planner::RobotState& state, double horizon_s,
                                  const std::deque<std::pair<double, planner::VelocityCommand>>& schedule,
                                  double actuation_s, const StackContext& ctx) {
  planner::RobotState s = state;
  if (!(horizon_s > 0.0)) return s;
  const int steps = static_cast<int>(std::ceil(horizon_s / 0.01));
  const double dt = horizon_s / steps;
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    // The wheels follow the newest command that has reached them by t; before any, the current velocity.
    const planner::VelocityCommand* cmd = nullptr;
    for (const auto& [issued, c] : schedule)
      if (issued + actuation_s <= t + 1e-12) cmd = &c;
    if (cmd != nullptr) {
      s.v = step_toward(s.v, std::clamp(cmd->v, -ctx.robot.max_v_backwards, ctx.robot.max_v), ctx.robot.acc_v * dt);
      s.omega = step_toward(s.omega, std::clamp(cmd->omega, -ctx.robot.max_omega, ctx.robot.max_omega),
                            ctx.robot.acc_omega * dt);
    }
    s.position += dt * s.v * planner::Vec2(std::cos(s.theta), std::sin(s.theta));
    s.theta = wrap_angle(s.theta + dt * s.omega);
  }
  return s;
}

LatencyCompensatedPlanner::LatencyCompensatedPlanner(std::unique_ptr<LocalPlanner> inner, KnownDelays delays,
                                                     const StackContext& ctx)
    : inner_(std::move(inner)), delays_(delays), ctx_(ctx) {}

planner::LocalPlan LatencyCompensatedPlanner::plan(const planner::RobotState& state,
                                                   const std::vector<planner::Vec2>& global_path,
                                                   const planner::ObstacleSet& obstacles) {
  const planner::RobotState ahead = predict_state(state, delays_.actuation_s, in_flight_, delays_.actuation_s, ctx_);
  planner::ObstacleSet predicted = obstacles;
  const double lead = delays_.perception_s + delays_.actuation_s;
  for (auto& c : predicted.circles)
    if (c.dynamic) c.center += lead * c.velocity;
  planner::LocalPlan plan = inner_->plan(ahead, global_path, predicted);
  // Age the in-flight commands by one period; keep those the wheels have not reached yet.
  for (auto& entry : in_flight_) entry.first -= ctx_.control_period;
  in_flight_.emplace_back(-ctx_.control_period, plan.command);  // issued now = one period before the next call
  while (!in_flight_.empty() && in_flight_.front().first + delays_.actuation_s < -ctx_.control_period - 1e-9)
    in_flight_.pop_front();
  return plan;
}

}  // namespace sidestep::bench
