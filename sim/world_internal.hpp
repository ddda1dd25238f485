#pragma once
/// World internals shared by world.cpp, lidar.cpp and spawn.cpp (not part of the API).
#include <box2d/box2d.h>

#include <limits>

#include "sim/world.hpp"

namespace sidestep::sim {

/// One scripted agent: its route (after randomization) and its kinematic bodies.
struct World::Agent {
  AgentKind kind = AgentKind::person;
  std::int64_t id = 0;
  RouteSpec route;                                       ///< after lateral / timing offsets
  const PersonSpec* person = nullptr;                    ///< people only
  const MovingObstacleSpec* obstacle = nullptr;          ///< obstacles only
  std::vector<b2Body*> bodies;                           ///< person legs: 2; otherwise 1
  double start_time = std::numeric_limits<double>::infinity();  ///< [s] +inf while waiting for the trigger
  bool waiting_for_trigger = false;
  double box_angle = 0.0;                                ///< [rad] box obstacles keep their initial heading
};

/// An agent's analytic state at time t.
struct AgentPose {
  Vec2 center = Vec2::Zero();
  Vec2 direction = Vec2(1, 0);
  Vec2 velocity = Vec2::Zero();
  Vec2 legs[2] = {Vec2::Zero(), Vec2::Zero()};
};
AgentPose evaluate_agent(const World::Agent& a, double t);

/// Box2D's float vector from ours.
inline b2Vec2 to_b2(const Vec2& p) { return b2Vec2(static_cast<float>(p.x()), static_cast<float>(p.y())); }
inline Vec2 from_b2(const b2Vec2& p) { return Vec2(p.x, p.y); }

}  // namespace sidestep::sim
