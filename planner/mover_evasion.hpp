#pragma once
/// Evasion from an approaching mover (ours, issue 12): a safety filter on the TEB's command.
/// When a dynamic circle is coming at the robot, or the TEB's own trajectory runs into a
/// mover's constant-velocity prediction, the command is replaced by the best of a fan of
/// acceleration-limited (v, omega) rollouts: the one that collides latest, then keeps the most
/// clearance, then is closest to the TEB's command. Eigen and value types only.
#include <optional>
#include <vector>

#include "planner/params.hpp"
#include "planner/types.hpp"

namespace sidestep::planner {

/// The mover the robot must step away from now.
struct MoverThreat {
  Vec2 away = Vec2::Zero();   ///< unit vector, perpendicular to the mover's velocity, out of its corridor
  double time_to_reach = 0.0;  ///< [s] until the mover's centre passes closest to the robot's centre
};

/// The most urgent dynamic circle that, on its constant-velocity prediction, passes the robot
/// (standing still) within c.radius + robot.radius + teb.min_obstacle_dist, at a closest
/// approach between 0 and teb.mover_evasion_horizon from now; none when no mover does.
std::optional<MoverThreat> approaching_mover(const RobotState& state, const ObstacleSet& obstacles,
                                             const RobotLimits& robot, const TebParams& teb);

/// True when a pose of `trajectory` up to teb.mover_evasion_horizon overlaps a dynamic
/// circle predicted to that pose's time (footprint clearance < 0).
bool trajectory_meets_mover(const std::vector<TimedPose>& trajectory, const ObstacleSet& obstacles,
                            const RobotLimits& robot, const TebParams& teb);

/// How one held command fares over the horizon.
struct RolloutScore {
  double first_contact_s = 0.0;  ///< [s] first step whose footprint clearance is < 0; the horizon if none
  double capped_clearance = 0.0;  ///< [m s] sum over steps of min(clearance, min_obstacle_dist) x step
};

/// Rolls out `target` from `state` for teb.mover_evasion_horizon in control_period steps (at
/// least 0.1 s): each step moves (v, omega) toward target by at most acc x step, then
/// integrates the unicycle; clearance to every obstacle, dynamic circles predicted.
RolloutScore score_rollout(const RobotState& state, const VelocityCommand& target, const ObstacleSet& obstacles,
                           const RobotLimits& robot, const TebParams& teb);

/// The best held command of a fan: v in {0, 1/4, ..., 1} x max_v (and -max_v_backwards when
/// the rear faces threat.away within 60 deg), omega in 9 steps over [-max_omega, max_omega],
/// plus `preferred`. Best: the latest first contact, then the larger capped clearance, then the
/// nearest to `preferred` (|dv| / max_v + |domega| / max_omega).
VelocityCommand escape_command(const RobotState& state, const std::optional<MoverThreat>& threat,
                               const VelocityCommand& preferred, const ObstacleSet& obstacles,
                               const RobotLimits& robot, const TebParams& teb);

}  // namespace sidestep::planner
