// Far kinematic discs stepped outside b2World::Step with Box2D 2.4.1's arithmetic, restated
// here: b2Island::Solve integrates a kinematic body (translation capped at b2_maxTranslation,
// c += h v) and b2Body::SynchronizeTransform places it; b2Fixture::Synchronize moves its proxy
// over the union of the two positions' AABBs (b2CircleShape::ComputeAABB) with their centres'
// displacement, and b2DynamicTree::MoveProxy keeps or remakes the fat AABB.
// tests/sim/test_far_discs.cpp checks each against the library.
#include "sim/far_discs.hpp"

#include <cmath>
#include <stdexcept>

namespace sidestep::sim {

namespace {

constexpr double kSlack = 0.1;       ///< [m] on top of the reach: float rounding, with room to spare
constexpr double kHysteresis = 0.5;  ///< [m] a near disc goes far only this much beyond the reach
constexpr float kAway = 1.0e6f;      ///< [m] where a proxy is parked for a moment (nothing is there)

bool same(const b2AABB& a, const b2AABB& b) { return a.lowerBound == b.lowerBound && a.upperBound == b.upperBound; }

double distance(const b2Vec2& a, const b2Vec2& b) {
  const double dx = static_cast<double>(a.x) - b.x, dy = static_cast<double>(a.y) - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

/// b2Body::SynchronizeTransform's transform at sweep centre `c`, angle 0.
b2Transform transform_at(const b2Body& body, const b2Vec2& c) {
  b2Transform xf;
  xf.q.Set(0.0f);
  xf.p = c - b2Mul(xf.q, body.GetLocalCenter());
  return xf;
}

/// b2CircleShape::ComputeAABB.
b2AABB circle_aabb(const b2CircleShape& circle, const b2Transform& xf) {
  const b2Vec2 p = xf.p + b2Mul(xf.q, circle.m_p);
  b2AABB aabb;
  aabb.lowerBound.Set(p.x - circle.m_radius, p.y - circle.m_radius);
  aabb.upperBound.Set(p.x + circle.m_radius, p.y + circle.m_radius);
  return aabb;
}

/// The fat AABB arithmetic of b2DynamicTree::MoveProxy (the tree update aside).
void move_box(FarDiscs::FatBox& box, const b2AABB& aabb, const b2Vec2& displacement) {
  const b2Vec2 r(b2_aabbExtension, b2_aabbExtension);
  b2AABB fat;
  fat.lowerBound = aabb.lowerBound - r;
  fat.upperBound = aabb.upperBound + r;
  const b2Vec2 d = b2_aabbMultiplier * displacement;
  if (d.x < 0.0f) fat.lowerBound.x += d.x;
  else fat.upperBound.x += d.x;
  if (d.y < 0.0f) fat.lowerBound.y += d.y;
  else fat.upperBound.y += d.y;
  if (box.fat.Contains(aabb)) {
    b2AABB huge;
    huge.lowerBound = fat.lowerBound - 4.0f * r;
    huge.upperBound = fat.upperBound + 4.0f * r;
    if (huge.Contains(box.fat)) return;
  }
  box = {fat, aabb, displacement};
}

/// b2Fixture::Synchronize's arguments for a move from transform `from` to `to`.
void synchronize_arguments(const b2CircleShape& circle, const b2Transform& from, const b2Transform& to, b2AABB& aabb,
                           b2Vec2& displacement) {
  const b2AABB aabb1 = circle_aabb(circle, from), aabb2 = circle_aabb(circle, to);
  aabb.Combine(aabb1, aabb2);
  displacement = aabb2.GetCenter() - aabb1.GetCenter();
}

/// The fixture proxy of `fixture` (child 0), found through the broadphase.
int find_proxy(const b2BroadPhase& bp, const b2Fixture& fixture) {
  struct Finder {
    const b2BroadPhase* bp;
    const b2Fixture* fixture;
    int found = -1;
    bool QueryCallback(int32 id) {
      if (static_cast<const b2FixtureProxy*>(bp->GetUserData(id))->fixture == fixture) found = id;
      return found < 0;
    }
  } finder{&bp, &fixture};
  bp.Query(&finder, fixture.GetAABB(0));
  return finder.found;
}

}  // namespace

// b2World gives only const access to its contact manager; the world itself is not const.
FarDiscs::FarDiscs(b2World& world, bool enabled)
    : broad_phase_(const_cast<b2ContactManager&>(world.GetContactManager()).m_broadPhase), enabled_(enabled) {}

int FarDiscs::add(b2Body* body) {
  const b2Fixture* f = body->GetFixtureList();
  if (body->GetType() != b2_kinematicBody || body->GetAngle() != 0.0f || body->GetAngularVelocity() != 0.0f ||
      body->GetUserData().pointer != 0 || f == nullptr || f->GetNext() != nullptr ||
      f->GetType() != b2Shape::e_circle || !(static_cast<const b2CircleShape*>(f->GetShape())->m_p == b2Vec2(0.0f, 0.0f)))
    return -1;
  Disc d;
  d.body = body;
  d.shape = static_cast<const b2CircleShape*>(f->GetShape());
  d.proxy = find_proxy(broad_phase_, *f);
  if (d.proxy < 0) return -1;
  d.position = body->GetPosition();
  d.xf = body->GetTransform();
  d.placed = d.position;
  // b2DynamicTree::CreateProxy's fat AABB is MoveProxy's with no displacement.
  d.box = {broad_phase_.GetFatAABB(d.proxy), f->GetAABB(0), b2Vec2(0.0f, 0.0f)};
  discs_.push_back(d);
  body->GetUserData().pointer = discs_.size();  // transform(): index + 1
  return static_cast<int>(discs_.size()) - 1;
}

b2Vec2 FarDiscs::position(int i) const {
  const Disc& d = discs_[static_cast<std::size_t>(i)];
  return d.far ? d.position : d.body->GetPosition();
}

void FarDiscs::set_velocity(int i, const b2Vec2& v) {
  Disc& d = discs_[static_cast<std::size_t>(i)];
  d.velocity = v;
  if (!d.far) d.body->SetLinearVelocity(v);
}

const b2Transform& FarDiscs::transform(const b2Body& body) const {
  const std::uintptr_t tag = const_cast<b2Body&>(body).GetUserData().pointer;  // b2Body has no const getter
  if (tag != 0 && tag <= discs_.size() && discs_[tag - 1].body == &body && discs_[tag - 1].far) return discs_[tag - 1].xf;
  return body.GetTransform();
}

b2AABB FarDiscs::fat_aabb(int i) const {
  const Disc& d = discs_[static_cast<std::size_t>(i)];
  return d.far ? d.box.fat : broad_phase_.GetFatAABB(d.proxy);
}

int FarDiscs::far_count() const {
  int n = 0;
  for (const Disc& d : discs_) n += d.far ? 1 : 0;
  return n;
}

void FarDiscs::before_step(const b2Body& robot, float robot_radius, float dt) {
  // Within one step the robot moves at most b2_maxTranslation and the disc |v| dt: a disc
  // farther than that (and whose Box2D body is) can neither touch the robot nor take part in
  // its time of impact, so Box2D's step would not involve it but to move it.
  const b2Vec2 robot_at = robot.GetPosition();
  for (Disc& d : discs_) {
    const double reach = static_cast<double>(robot_radius) + d.shape->m_radius + b2_maxTranslation + kSlack;
    const double bound = reach + static_cast<double>(dt) * d.velocity.Length();
    const double gap = distance(d.far ? d.position : d.body->GetPosition(), robot_at);
    if (d.far && (gap <= bound || distance(d.placed, robot_at) <= reach)) wake(d);
    else if (enabled_ && !d.far && !d.pinned && gap > bound + kHysteresis) sleep(d);
    if (!d.far) d.position = d.body->GetPosition();
  }
}

void FarDiscs::after_step(float dt) {
  for (Disc& d : discs_) {
    if (d.far) {
      step_far(d, dt);
      continue;
    }
    const b2AABB& fat = broad_phase_.GetFatAABB(d.proxy);
    if (same(fat, d.box.fat)) continue;
    // Box2D remade the fat AABB this step: keep it with b2Fixture::Synchronize's arguments,
    // once they are shown to remake it (not so after a time of impact moved the disc).
    FatBox remade = d.box;
    b2AABB aabb;
    b2Vec2 displacement;
    synchronize_arguments(*d.shape, transform_at(*d.body, d.position), d.body->GetTransform(), aabb, displacement);
    move_box(remade, aabb, displacement);
    d.pinned = d.pinned || !same(remade.fat, fat);
    d.box = {fat, remade.aabb, remade.displacement};
  }
}

void FarDiscs::step_far(Disc& d, float dt) {
  // b2Island::Solve for a kinematic body with no angular velocity, then its proxy's move.
  const float h = dt;
  b2Vec2 v = d.velocity;
  const b2Vec2 translation = h * v;
  if (b2Dot(translation, translation) > b2_maxTranslationSquared) v *= b2_maxTranslation / translation.Length();
  b2Vec2 c = d.position;
  c += h * v;
  const b2Transform to = transform_at(*d.body, c);
  b2AABB aabb;
  b2Vec2 displacement;
  synchronize_arguments(*d.shape, d.xf, to, aabb, displacement);
  move_box(d.box, aabb, displacement);
  d.position = c;
  d.xf = to;
}

void FarDiscs::wake(Disc& d) {
  d.body->SetTransform(d.position, 0.0f);  // its proxy moves with no displacement
  if (!same(broad_phase_.GetFatAABB(d.proxy), d.box.fat)) {
    // Remake the fat AABB Box2D would have: park the proxy away, then move it with the
    // arguments that made that AABB.
    b2AABB away = d.box.fat;
    away.lowerBound += b2Vec2(kAway, kAway);
    away.upperBound += b2Vec2(kAway, kAway);
    broad_phase_.MoveProxy(d.proxy, away, b2Vec2(0.0f, 0.0f));
    broad_phase_.MoveProxy(d.proxy, d.box.aabb, d.box.displacement);
    if (!same(broad_phase_.GetFatAABB(d.proxy), d.box.fat))
      throw std::logic_error("sim::FarDiscs: a far disc's fat AABB could not be remade");
  }
  d.far = false;
  d.body->SetAwake(true);
  d.body->SetLinearVelocity(d.velocity);
}

void FarDiscs::sleep(Disc& d) {
  d.position = d.body->GetPosition();
  d.xf = d.body->GetTransform();
  d.placed = d.position;
  d.far = true;
  d.body->SetAwake(false);  // also zeroes its velocity; step_far uses d.velocity
}

}  // namespace sidestep::sim
