#include "planner/mover_evasion.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry.hpp"
#include "planner/distance.hpp"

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

namespace {

/// Footprint clearance of `p` to the dynamic circles only, predicted to time t. [m]
double mover_clearance(const Vec2& p, double robot_radius, const ObstacleSet& obstacles, double t) {
  double best = std::numeric_limits<double>::infinity();
  for (const CircleObstacle& c : obstacles.circles)
    if (c.dynamic) best = std::min(best, (p - (c.center + c.velocity * t)).norm() - c.radius - robot_radius);
  return best;
}

double rollout_step(const TebParams& teb) { return std::max(teb.control_period, 0.1); }

/// a better than b: later contact (by more than half a step), then more capped clearance.
bool better(const RolloutScore& a, const RolloutScore& b, double step) {
  if (std::abs(a.first_contact_s - b.first_contact_s) > 0.5 * step) return a.first_contact_s > b.first_contact_s;
  return a.capped_clearance > b.capped_clearance + 1e-9;
}

bool same(const RolloutScore& a, const RolloutScore& b, double step) { return !better(a, b, step) && !better(b, a, step); }

/// The obstacles a rollout can come within min_obstacle_dist of: the others stay farther than
/// the cap at every step (the robot moves at most v_max x horizon, a circle |v| x horizon, and
/// a distance changes no faster than the point moves), so dropping them leaves every score as is.
ObstacleSet within_reach(const RobotState& state, const ObstacleSet& obstacles, const RobotLimits& robot,
                         const TebParams& teb) {
  const double horizon = std::ceil(teb.mover_evasion_horizon / rollout_step(teb)) * rollout_step(teb);
  const double v_max = std::max({robot.max_v, robot.max_v_backwards, std::abs(state.v)});
  const double reach = v_max * horizon + robot.radius + teb.min_obstacle_dist + 1e-6;
  const Vec2& p = state.position;
  ObstacleSet near;
  for (const CircleObstacle& c : obstacles.circles)
    if ((p - c.center).norm() - c.radius <= reach + c.velocity.norm() * horizon) near.circles.push_back(c);
  for (const SegmentObstacle& g : obstacles.segments)
    if ((p - closest_point_on_segment(p, g.first_point, g.last_point)).norm() <= reach) near.segments.push_back(g);
  for (const PolygonObstacle& poly : obstacles.polygons)
    if (polygon_offset(p, poly.vertices).distance() <= reach) near.polygons.push_back(poly);
  return near;
}

}  // namespace

bool trajectory_meets_mover(const std::vector<TimedPose>& trajectory, const ObstacleSet& obstacles,
                            const RobotLimits& robot, const TebParams& teb) {
  for (const TimedPose& pose : trajectory) {
    if (pose.t > teb.mover_evasion_horizon) break;
    if (mover_clearance(pose.position, robot.radius, obstacles, pose.t) < 0.0) return true;
  }
  return false;
}

RolloutScore score_rollout(const RobotState& state, const VelocityCommand& target, const ObstacleSet& obstacles,
                           const RobotLimits& robot, const TebParams& teb) {
  const double step = rollout_step(teb);
  const double dv = robot.acc_v * step, dw = robot.acc_omega * step;
  const int steps = std::max(1, static_cast<int>(std::ceil(teb.mover_evasion_horizon / step - 1e-9)));
  Vec2 p = state.position;
  double theta = state.theta, v = state.v, omega = state.omega;
  RolloutScore score{steps * step, 0.0};
  for (int k = 1; k <= steps; ++k) {
    v = std::clamp(target.v, v - dv, v + dv);
    omega = std::clamp(target.omega, omega - dw, omega + dw);
    const double mid = theta + 0.5 * omega * step;  // midpoint heading of the arc
    p += v * step * Vec2(std::cos(mid), std::sin(mid));
    theta += omega * step;
    const double clearance = min_clearance(p, robot.radius, obstacles, k * step, true);
    if (clearance < 0.0 && score.first_contact_s == steps * step) score.first_contact_s = (k - 1) * step;
    score.capped_clearance += std::min(clearance, teb.min_obstacle_dist) * step;
  }
  return score;
}

VelocityCommand escape_command(const RobotState& state, const std::optional<MoverThreat>& threat,
                               const VelocityCommand& preferred, const ObstacleSet& obstacles,
                               const RobotLimits& robot, const TebParams& teb) {
  std::vector<VelocityCommand> fan{preferred};
  for (int i = 0; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) fan.push_back({0.25 * i * robot.max_v, 0.25 * j * robot.max_omega});
  const bool rear_away =
      threat && Vec2(std::cos(state.theta), std::sin(state.theta)).dot(threat->away) < -0.5;
  if (rear_away)
    for (int j = -4; j <= 4; ++j) fan.push_back({-robot.max_v_backwards, 0.25 * j * robot.max_omega});
  const double step = rollout_step(teb);
  const ObstacleSet near = within_reach(state, obstacles, robot, teb);
  const auto distance = [&](const VelocityCommand& c) {
    return std::abs(c.v - preferred.v) / robot.max_v + std::abs(c.omega - preferred.omega) / robot.max_omega;
  };
  VelocityCommand best = fan.front();
  RolloutScore best_score = score_rollout(state, best, near, robot, teb);
  for (std::size_t i = 1; i < fan.size(); ++i) {
    const RolloutScore s = score_rollout(state, fan[i], near, robot, teb);
    if (better(s, best_score, step) || (same(s, best_score, step) && distance(fan[i]) < distance(best))) {
      best = fan[i];
      best_score = s;
    }
  }
  return best;
}

}  // namespace sidestep::planner
