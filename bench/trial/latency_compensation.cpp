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

/// predict_state; without kPose only the velocities (the delay estimate needs no pose).
template <bool kPose>
planner::RobotState roll_forward(const planner::RobotState& state, double horizon_s, const CommandSchedule& schedule,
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
    if constexpr (kPose) {
      s.position += dt * s.v * planner::Vec2(std::cos(s.theta), std::sin(s.theta));
      s.theta = wrap_angle(s.theta + dt * s.omega);
    }
  }
  return s;
}

}  // namespace

planner::RobotState predict_state(const planner::RobotState& state, double horizon_s, const CommandSchedule& schedule,
                                  double actuation_s, const StackContext& ctx) {
  return roll_forward<true>(state, horizon_s, schedule, actuation_s, ctx);
}

ActuationDelayEstimator::ActuationDelayEstimator(const planner::DelayEstimateParams& params, const StackContext& ctx)
    : params_(params),
      ctx_(ctx),
      cost_(static_cast<std::size_t>(std::floor(params.max_s / params.step_s + 1e-9)) + 1, 0.0) {}

void ActuationDelayEstimator::measure(const planner::RobotState& measured, const CommandSchedule& issued) {
  if (previous_) {
    const double period = ctx_.control_period;
    const double keep = std::exp(-period / params_.memory_s);
    const double unit_v = ctx_.robot.acc_v * period, unit_omega = ctx_.robot.acc_omega * period;
    for (std::size_t k = 0; k < cost_.size(); ++k) {
      // From the previous call (one period ago) a command issued at t reaches the wheels at t + d + period.
      const planner::RobotState p = roll_forward<false>(*previous_, period, issued, k * params_.step_s + period, ctx_);
      const double ev = (p.v - measured.v) / unit_v, eo = (p.omega - measured.omega) / unit_omega;
      cost_[k] = keep * cost_[k] + ev * ev + eo * eo;
    }
    // Float odometry and rounding leave about 1e-12 per call; the floor counts that as no evidence.
    const double least = *std::min_element(cost_.begin(), cost_.end());
    std::size_t k = 0;
    while (cost_[k] > (1.0 + params_.tolerance) * least + 1e-6) ++k;
    estimate_s_ = k * params_.step_s;
  }
  previous_ = measured;
}

LatencyCompensatedPlanner::LatencyCompensatedPlanner(std::unique_ptr<LocalPlanner> inner, KnownDelays delays,
                                                     const StackContext& ctx)
    : inner_(std::move(inner)), delays_(delays), ctx_(ctx) {}

LatencyCompensatedPlanner::LatencyCompensatedPlanner(std::unique_ptr<LocalPlanner> inner,
                                                     const planner::DelayEstimateParams& estimate,
                                                     const StackContext& ctx)
    : inner_(std::move(inner)), ctx_(ctx), estimator_(std::in_place, estimate, ctx) {}

planner::LocalPlan LatencyCompensatedPlanner::plan(const planner::RobotState& state,
                                                   const std::vector<planner::Vec2>& global_path,
                                                   const planner::ObstacleSet& obstacles) {
  if (estimator_) {
    estimator_->measure(state, in_flight_);
    delays_.actuation_s = estimator_->estimate_s();
  }
  const planner::RobotState ahead = predict_state(state, delays_.actuation_s, in_flight_, delays_.actuation_s, ctx_);
  const double lead = delays_.perception_s + delays_.actuation_s;
  planner::LocalPlan plan;
  if (lead > 0.0) {
    planner::ObstacleSet predicted = obstacles;
    for (auto& c : predicted.circles)
      if (c.dynamic) c.center += lead * c.velocity;
    plan = inner_->plan(ahead, global_path, predicted);
  } else {
    plan = inner_->plan(ahead, global_path, obstacles);  // no delay known or found: the stack as it is
  }
  // Age the in-flight commands by one period; keep those the wheels have not reached yet.
  const double period = ctx_.control_period;
  for (auto& entry : in_flight_) entry.first -= period;
  in_flight_.emplace_back(-period, plan.command);  // issued now = one period before the next call
  const double longest = estimator_ ? estimator_->max_s() + period : delays_.actuation_s;
  while (!in_flight_.empty() && in_flight_.front().first + longest < -period - 1e-9) in_flight_.pop_front();
  return plan;
}

}  // namespace sidestep::bench
