#pragma once
/// Kinematic discs (person legs, cylinders) that b2World::Step leaves alone while they are
/// far from the robot (issue 14). Box2D spends about 1,000 instructions per awake body and
/// step, mostly bookkeeping. A kinematic disc cannot touch anything but the robot (the one
/// dynamic body), so while it is farther than the robot can come in a step its body sleeps
/// and it is stepped here with Box2D 2.4's arithmetic: b2Island::Solve's integration and
/// the fat AABB that b2Fixture::Synchronize and b2DynamicTree::MoveProxy would give its
/// proxy. When the robot comes near, the body is woken exactly there with exactly that fat
/// AABB, so contacts begin as they would (tests/sim/test_far_discs.cpp compares every bit
/// with Box2D stepping them). While far, its Box2D body and proxy stay where it fell asleep:
/// readers take position() and transform(), and the lidar casts far discs itself.
/// Internal to sim/ (docs/speed.md, "Physics in a crowd").
#include <box2d/box2d.h>

#include <vector>

namespace sidestep::sim {

class FarDiscs {
 public:
  /// A proxy's fat AABB and the MoveProxy arguments (union AABB, displacement) that made it.
  struct FatBox {
    b2AABB fat{};
    b2AABB aabb{};
    b2Vec2 displacement{0.0f, 0.0f};
  };

  /// `enabled` false: discs are registered (positions, fat AABBs) but Box2D steps them all.
  FarDiscs(b2World& world, bool enabled);

  /// Registers `body`: kinematic, angle 0, no angular velocity, one circle fixture centred
  /// on it. Returns its index, or -1 when it is none of these (Box2D always steps it).
  int add(b2Body* body);

  /// Disc i's position: its body's, or while far the one Box2D would have given it.
  b2Vec2 position(int i) const;
  /// Disc i's velocity for the coming step (what b2Body::SetLinearVelocity would take).
  void set_velocity(int i, const b2Vec2& v);

  /// True for the body of a far disc: it is asleep and not where the disc is.
  static bool is_far(const b2Body& body) { return !body.IsAwake() && body.GetType() == b2_kinematicBody; }
  /// Where `body` is: a far disc's transform, otherwise the body's (the reference lives as
  /// long as this object).
  const b2Transform& transform(const b2Body& body) const;
  /// Every far disc's shape and transform, for ray casts that cannot cull (f(shape, xf)).
  template <class F>
  void for_each_far(F&& f) const {
    for (const Disc& d : discs_)
      if (d.far) f(*d.shape, d.xf);
  }

  /// Before b2World::Step(dt): wakes every far disc the robot could reach within this step
  /// and puts to sleep the near ones it cannot (with a margin).
  void before_step(const b2Body& robot, float robot_radius, float dt);
  /// After b2World::Step(dt): the far discs take the step b2World::Step gave the others.
  void after_step(float dt);

  int far_count() const;  ///< discs stepped here now (tests, benchmarks)
  /// Disc i's broadphase fat AABB as Box2D would have it (far: the one kept here; tests).
  b2AABB fat_aabb(int i) const;

 private:
  struct Disc {
    b2Body* body = nullptr;
    const b2CircleShape* shape = nullptr;
    int proxy = -1;          ///< its fixture's broadphase proxy
    bool far = false;        ///< asleep in Box2D, stepped here
    b2Vec2 position{0, 0};   ///< [m] far: where Box2D would have it; near: at the step's start
    b2Transform xf;          ///< far: b2Body::SynchronizeTransform's transform at `position`
    b2Vec2 placed{0, 0};     ///< [m] far: where its Box2D body is (where it fell asleep)
    b2Vec2 velocity{0, 0};   ///< [m/s] this step's
    FatBox box;              ///< the proxy's fat AABB as Box2D would have it (near: the tree's)
    bool pinned = false;     ///< Box2D moved it otherwise (a time of impact): it stays near
  };

  void wake(Disc& d);
  void sleep(Disc& d);
  void step_far(Disc& d, float dt);

  b2BroadPhase& broad_phase_;
  bool enabled_;
  std::vector<Disc> discs_;
};

}  // namespace sidestep::sim
