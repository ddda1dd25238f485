#pragma once
/// World internals shared by world.cpp, lidar.cpp and spawn.cpp (not part of the API).
#include <box2d/box2d.h>

#include <limits>
#include <optional>

#include "sim/far_discs.hpp"
#include "sim/motion.hpp"
#include "sim/motion_profile.hpp"
#include "sim/world.hpp"

namespace sidestep::sim {

/// A social_force person's state, advanced one physics tick at a time.
struct SocialState {
  Vec2 position = Vec2::Zero();   ///< [m] body centre
  Vec2 velocity = Vec2::Zero();   ///< [m/s]
  Vec2 heading = Vec2(1, 0);      ///< unit facing direction (kept while standing)
  double walked = 0.0;            ///< [m] distance walked (drives the gait)
  std::size_t target = 0;         ///< index of the route point it heads for
};

/// One agent: its route (after randomization) and its kinematic bodies.
struct World::Agent {
  AgentKind kind = AgentKind::person;
  std::int64_t id = 0;
  RouteSpec route;                                       ///< after lateral / timing offsets
  RouteTable route_table;                                ///< route.points measured (prepare_agent_motion)
  const PersonSpec* person = nullptr;                    ///< people only
  const MovingObstacleSpec* obstacle = nullptr;          ///< obstacles only
  std::vector<b2Body*> bodies;                           ///< person legs: 2; otherwise 1
  std::vector<int> discs;                                ///< per body: its FarDiscs index, -1: Box2D steps it
  double start_time = std::numeric_limits<double>::infinity();  ///< [s] +inf while waiting for the trigger
  bool waiting_for_trigger = false;
  double box_angle = 0.0;                                ///< [rad] box obstacles keep their initial heading
  double extent = 0.0;                                   ///< [m] bounding radius (people: with the trial's speed)
  std::optional<ProfiledMotion> profile;                 ///< non-constant motion profiles only
  double finish_tau = std::numeric_limits<double>::infinity();  ///< [s] walk time to a `stop` route's end (profiles)
  std::optional<SocialState> social;                     ///< social_force people only
};

/// One scan's culling (sim/lidar.cpp): for each beam, the circle and edge fixture children
/// whose bearing cone, seen from the sensor, holds the beam; `box2d` marks beams that a shape
/// of another kind may hit (those beams go through b2World::RayCast).
struct World::BeamCandidates {
  struct Shape {
    const b2Shape* shape;
    const b2Transform* transform;
    int child;
    bool far;  ///< a far disc (sim/far_discs.hpp): b2World::RayCast does not see it where it is
  };
  struct Cone {
    int shape;   ///< index into shapes, -1: another kind (box2d)
    int lo, hi;  ///< beam indices, inclusive
  };
  std::vector<Shape> shapes;
  std::vector<Cone> cones;
  std::vector<int> offsets;  ///< beam i's candidates: items[offsets[i] .. offsets[i + 1])
  std::vector<int> items;    ///< indices into shapes
  std::vector<unsigned char> box2d;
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
