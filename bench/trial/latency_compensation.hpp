#pragma once
/// Latency compensation (ours, issue 12): a LocalPlanner decorator for a robot whose delays
/// are known. A command issued now reaches the wheels `actuation_s` later, and the obstacles
/// describe the scan of `perception_s` ago; so the inner planner is asked to plan from the
/// state the robot will be in when this command takes effect (the stack's own in-flight
/// commands integrated forward on the unicycle with the acceleration limits), against the
/// dynamic obstacles predicted to that instant. Works for every stack.
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "bench/trial/stack.hpp"

namespace sidestep::bench {

struct KnownDelays {
  double perception_s = 0.0;  ///< [s] scan capture to the stack
  double actuation_s = 0.0;   ///< [s] command issue to the wheels
};

/// Commands with their issue times relative to now [s] (<= 0), oldest first.
using CommandSchedule = std::deque<std::pair<double, planner::VelocityCommand>>;

/// The state `horizon_s` after `state`, driving the commands of `schedule` (issue time
/// relative to now, command), each applied from its issue time + actuation_s, under the
/// acceleration limits of `ctx`; Euler steps of at most 0.01 s.
planner::RobotState predict_state(const planner::RobotState& state, double horizon_s, const CommandSchedule& schedule,
                                  double actuation_s, const StackContext& ctx);

/// Online estimate of the actuation delay (ours, issue 12) for a stack that is not told it.
/// Each control call compares the measured velocities with those every candidate delay
/// (0, step_s, ..., max_s) predicts (predict_state) from the previous call's measurement and
/// the commands issued so far; the squared errors, in units of one period's acceleration
/// limit, add up with exponential forgetting. The estimate is the smallest candidate whose
/// cost is within a tolerance of the least: 0 until a command change shows a delay.
class ActuationDelayEstimator {
 public:
  ActuationDelayEstimator(const planner::DelayEstimateParams& params, const StackContext& ctx);
  /// The velocities measured now, one control period after the previous call; `issued` holds
  /// every command of the last max_s + one period, the newest issued at the previous call.
  void measure(const planner::RobotState& measured, const CommandSchedule& issued);
  double estimate_s() const { return estimate_s_; }  ///< [s]
  double max_s() const { return params_.max_s; }      ///< [s] the longest candidate

 private:
  planner::DelayEstimateParams params_;
  StackContext ctx_;
  std::vector<double> cost_;  ///< per candidate delay k * step_s
  double estimate_s_ = 0.0;
  std::optional<planner::RobotState> previous_;  ///< the previous call's measurement
};

class LatencyCompensatedPlanner : public LocalPlanner {
 public:
  LatencyCompensatedPlanner(std::unique_ptr<LocalPlanner> inner, KnownDelays delays, const StackContext& ctx);
  /// Delays not told: the actuation delay is estimated online (ActuationDelayEstimator), the perception delay 0.
  LatencyCompensatedPlanner(std::unique_ptr<LocalPlanner> inner, const planner::DelayEstimateParams& estimate,
                            const StackContext& ctx);
  planner::LocalPlan plan(const planner::RobotState& state, const std::vector<planner::Vec2>& global_path,
                          const planner::ObstacleSet& obstacles) override;
  void clear() override { inner_->clear(); }

 private:
  std::unique_ptr<LocalPlanner> inner_;
  KnownDelays delays_;
  StackContext ctx_;
  std::optional<ActuationDelayEstimator> estimator_;  ///< set when the delays are not told
  /// Commands issued in the last actuation_s (estimating: max_s + one period), times relative to now.
  CommandSchedule in_flight_;
};

}  // namespace sidestep::bench
