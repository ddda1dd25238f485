#pragma once
/// Latency compensation (ours, issue 12): a LocalPlanner decorator for a robot whose delays
/// are known. A command issued now reaches the wheels `actuation_s` later, and the obstacles
/// describe the scan of `perception_s` ago; so the inner planner is asked to plan from the
/// state the robot will be in when this command takes effect (the stack's own in-flight
/// commands integrated forward on the unicycle with the acceleration limits), against the
/// dynamic obstacles predicted to that instant. Works for every stack.
#include <deque>
#include <memory>

#include "bench/trial/stack.hpp"

namespace sidestep::bench {

struct KnownDelays {
  double perception_s = 0.0;  ///< [s] scan capture to the stack
  double actuation_s = 0.0;   ///< [s] command issue to the wheels
};

/// The state `horizon_s` after `state`, driving the commands of `schedule` (issue time
/// relative to now, command), each applied from its issue time + actuation_s, under the
/// acceleration limits of `ctx`; Euler steps of at most 0.01 s.
planner::RobotState predict_state(const planner::RobotState& state, double horizon_s,
                                  const std::deque<std::pair<double, planner::VelocityCommand>>& schedule,
                                  double actuation_s, const StackContext& ctx);

class LatencyCompensatedPlanner : public LocalPlanner {
 public:
  LatencyCompensatedPlanner(std::unique_ptr<LocalPlanner> inner, KnownDelays delays, const StackContext& ctx);
  planner::LocalPlan plan(const planner::RobotState& state, const std::vector<planner::Vec2>& global_path,
                          const planner::ObstacleSet& obstacles) override;
  void clear() override { inner_->clear(); }

 private:
  std::unique_ptr<LocalPlanner> inner_;
  KnownDelays delays_;
  StackContext ctx_;
  /// Commands issued in the last actuation_s, with their issue times relative to now (<= 0).
  std::deque<std::pair<double, planner::VelocityCommand>> in_flight_;
};

}  // namespace sidestep::bench
