#include "planner/mover_evasion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "planner/distance.hpp"
#include "core/angle.hpp"

namespace sidestep::planner {

std::optional<MoverThreat> approaching_mover(const RobotState& state, const ObstacleSet& obstacles,
                                             const RobotLimits& robot, const TebParams& teb) {
  std::optional<MoverThreat> best;
  for (const CircleObstacle& c : obstacles.circles) {
    const double speed2 = c.velocity.squaredNorm();
    if (!c.dynamic || speed2 < 1e-4) continue;  // slower than 1 cm/s: not a mover
    const Vec2 rel = state.position - c.center;
    const double t_closest = rel.dot(c.velocity) / speed2;  // along its line, the robot standing still
    if (!(t_closest > 0.0 && t_closest <= teb.mover_evasion_horizon)) continue;
    const Vec2 dir = c.velocity / std::sqrt(speed2);
    const double lateral = dir.x() * rel.y() - dir.y() * rel.x();  // + : robot left of the mover's line
    if (std::abs(lateral) >= c.radius + robot.radius + teb.min_obstacle_dist) continue;
    if (best && best->time_to_reach <= t_closest) continue;
    const Vec2 left(-dir.y(), dir.x());
    best = MoverThreat{lateral >= 0.0 ? left : Vec2(-left), t_closest};
  }
  return best;
}

VelocityCommand evasive_command(const RobotState& state, const MoverThreat& threat, const ObstacleSet& obstacles,
                                const RobotLimits& robot, const TebParams& teb) {
  const double away = std::atan2(threat.away.y(), threat.away.x());
  // Forward while the heading is within ~100 deg of away (cos > -0.2); backwards once the rear
  // is within 60 deg of away (cos < -0.5: backing off then leaves the corridor mostly sideways);
  // in between, turn on the spot toward away.
  const double c = std::cos(wrap_angle(away - state.theta));
  const bool backwards = c < -0.5;
  const double error = wrap_angle(away - state.theta - (backwards ? std::numbers::pi : 0.0));
  VelocityCommand cmd;
  cmd.omega = std::clamp(2.0 * error, -robot.max_omega, robot.max_omega);
  const double speed = backwards ? -robot.max_v_backwards : (c > -0.2 ? robot.max_v : 0.0);
  cmd.v = speed * std::cos(0.5 * error);
  const double t = teb.mover_evasion_lookahead;
  const double mid_heading = state.theta + 0.5 * error;
  const Vec2 ahead = state.position + t * cmd.v * Vec2(std::cos(mid_heading), std::sin(mid_heading));
  if (min_clearance(ahead, robot.radius, obstacles, t, true) < 0.0) cmd.v = 0.0;
  return cmd;
}

}  // namespace sidestep::planner
