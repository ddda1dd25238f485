#pragma once
/// Evasion from an approaching mover (ours, issue 12): when a dynamic circle is coming at the
/// robot and the robot stands in the corridor it sweeps, backing off (slower than any mover:
/// max_v_backwards) along its line or stopping only shortens the time left to step aside. The
/// TEB's command is then replaced by an arc out of that corridor, toward the side of the
/// mover's line the robot is already on; where that arc is blocked, the robot stops and turns.
/// Eigen and value types only.
#include <optional>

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

/// The arc out of the threat's corridor: forward while the heading is within ~100 deg of
/// threat.away (cos > -0.2), backwards once the rear is within 60 deg of it (cos < -0.5), else
/// on the spot; the driving direction turns toward away at up to max_omega (proportional, gain
/// 2 /s), at max_v (max_v_backwards) x cos(its error / 2). Never toward the mover's line.
/// v = 0 (blocked) when an obstacle, movers predicted, would be within the footprint
/// teb.mover_evasion_lookahead seconds ahead.
VelocityCommand evasive_command(const RobotState& state, const MoverThreat& threat, const ObstacleSet& obstacles,
                                const RobotLimits& robot, const TebParams& teb);

}  // namespace sidestep::planner
