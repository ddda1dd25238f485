#pragma once
/// The social force model (Helbing & Molnar 1995, Phys. Rev. E 51, 4282) as pedsim computes
/// it: a pedestrian accelerates toward its goal (desired force, relaxation time tau), is
/// pushed off the nearest static obstacle (exponential in the gap, pedsim's obstacle force)
/// and off other pedestrians and the robot (pedsim's social force, the velocity-dependent
/// interaction of Moussaid et al. 2009 with lambda, gamma, n, n'). Deterministic: no noise.
#include <optional>
#include <vector>

#include "sim/scenario.hpp"

namespace sidestep::sim {

/// A body another pedestrian reacts to.
struct SocialBody {
  Vec2 position = Vec2::Zero();  ///< [m]
  Vec2 velocity = Vec2::Zero();  ///< [m/s]
  double radius = 0.0;           ///< [m] body radius (pedsim's agentRadius)
};

/// The static shapes pedestrians keep off: segments (walls, box edges) and discs.
struct StaticGeometry {
  std::vector<std::pair<Vec2, Vec2>> segments;
  std::vector<CircleShape> discs;
  void add_polygon(const std::vector<Vec2>& corners);  ///< its edges
};
/// The point of `geometry` nearest to p; none when it is empty.
std::optional<Vec2> closest_obstacle_point(const StaticGeometry& geometry, const Vec2& p);

/// [m/s^2] (e * v0 - v) / tau: toward unit direction e at the desired speed v0 (e = 0: stop).
Vec2 desired_force(const SocialForceSpec& p, const Vec2& velocity, const Vec2& direction, double desired_speed);
/// [m/s^2] exp(-(|p - q| - radius) / sigma) along (p - q) / |p - q|, q the nearest obstacle point.
Vec2 obstacle_force(const SocialForceSpec& p, const Vec2& position, const Vec2& nearest, double radius);
/// [m/s^2] pedsim's social force on `self` from `other`: with D = lambda (v_self - v_other) + e
/// (e the unit vector to the other), B = gamma |D|, theta the angle from D to e and d the gap
/// between the two bodies (centre distance minus both radii, 0.01 m when they overlap), it is
/// -exp(-d/B - (n' B theta)^2) D/|D| - sign(theta) exp(-d/B - (n B theta)^2) left(D/|D|).
/// An exact head-on (theta = 0) steps to the right (ours: pedsim would only brake).
Vec2 interaction_force(const SocialForceSpec& p, const SocialBody& self, const SocialBody& other);

/// One pedestrian's inputs for a step.
struct SocialAgentInput {
  SocialBody self;                     ///< its radius also sets the obstacle gap
  Vec2 goal_direction = Vec2::Zero();  ///< unit, or zero to stand
  double desired_speed = 0.0;          ///< [m/s]
  double robot_awareness = 1.0;        ///< [-] scales force_factor_robot
};
/// [m/s^2] the weighted sum of the forces on one pedestrian; the robot acts through the same
/// interaction as a pedestrian, weighted force_factor_robot * robot_awareness.
Vec2 social_acceleration(const SocialForceSpec& p, const SocialAgentInput& agent, const std::vector<SocialBody>& others,
                         const std::optional<SocialBody>& robot, const StaticGeometry& geometry);
/// The velocity after dt: v + a dt, capped at max_speed.
Vec2 integrate_velocity(const Vec2& velocity, const Vec2& acceleration, double dt, double max_speed);

}  // namespace sidestep::sim
