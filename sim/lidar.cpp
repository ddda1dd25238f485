// The Hokuyo model: one b2World::RayCast per beam, closest hit, ROS LaserScan conventions.
#include <cmath>
#include <algorithm>
#include <limits>

#include "sim/motion.hpp"

#include "sim/world_internal.hpp"

namespace sidestep::sim {

namespace {

/// Keeps the closest fixture along the ray, skipping the robot's own body. Returning the
/// hit fraction clips the ray, so every later report is closer (Box2D manual, ray casts).
class ClosestHit final : public b2RayCastCallback {
 public:
  explicit ClosestHit(const b2Body* ignore) : ignore_(ignore) {}
  void reset() { fraction_ = -1.0f; }
  float fraction() const { return fraction_; }  ///< -1: no hit
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (fixture->GetBody() == ignore_) return -1.0f;  // filter: continue as if not there
    fraction_ = fraction;
    return fraction;
  }

 private:
  const b2Body* ignore_;
  float fraction_ = -1.0f;
};

/// Parameter interval [t0, t1] of p + t d inside the box [lo, hi] (slab method); false if
/// the ray misses it.
bool clip_to_box(const Vec2& p, const Vec2& d, const Vec2& lo, const Vec2& hi, double& t0, double& t1) {
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (p[k] < lo[k] || p[k] > hi[k]) return false;
      continue;
    }
    double a = (lo[k] - p[k]) / d[k], b = (hi[k] - p[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1;
}

}  // namespace

// Speed: the beam directions are a table rotated by the heading (no trig per beam), and
// each ray is cut where it leaves the box that holds every shape that can ever be hit
// (static fixtures, and every agent's route inflated by its size), so Box2D's broadphase
// visits fewer tree nodes. Both leave the result unchanged: a ray that leaves that box
// cannot hit anything and reads +inf either way.
void World::prepare_lidar() {
  const LidarSpec& l = scenario_.lidar;
  beam_directions_.clear();
  for (int i = 0; i < l.beam_count(); ++i) {
    const double a = l.angle_min() + static_cast<double>(i) * l.angle_increment();
    beam_directions_.emplace_back(std::cos(a), std::sin(a));
  }
  bool any = false;
  auto grow = [&](const Vec2& lo, const Vec2& hi) {
    reach_min_ = any ? reach_min_.cwiseMin(lo) : lo;
    reach_max_ = any ? reach_max_.cwiseMax(hi) : hi;
    any = true;
  };
  for (const b2Body* b = world_->GetBodyList(); b != nullptr; b = b->GetNext()) {
    if (b == robot_ || b->GetType() != b2_staticBody) continue;
    for (const b2Fixture* f = b->GetFixtureList(); f != nullptr; f = f->GetNext())
      for (int c = 0; c < f->GetShape()->GetChildCount(); ++c) {
        b2AABB box;
        f->GetShape()->ComputeAABB(&box, b->GetTransform(), c);
        grow(from_b2(box.lowerBound), from_b2(box.upperBound));
      }
  }
  for (const auto& a : agents_) {
    double extent = 0.0;
    if (a->person != nullptr) extent = person_extent(*a->person) + a->person->body_radius;
    if (a->obstacle != nullptr) extent = a->obstacle->radius + a->obstacle->size.norm();
    for (const Vec2& p : a->route.points) grow(p - Vec2(extent, extent), p + Vec2(extent, extent));
  }
  if (!any) reach_min_ = reach_max_ = Vec2(std::numeric_limits<double>::quiet_NaN(), 0.0);  // nothing to hit
  reach_min_ -= Vec2(0.1, 0.1);  // margin for float rounding and polygon skins
  reach_max_ += Vec2(0.1, 0.1);
}

Scan World::scan() {
  Scan s;
  scan_into(s);
  return s;
}

void World::scan_into(Scan& out) {
  const LidarSpec& l = scenario_.lidar;
  const int n = l.beam_count();
  const RobotTruth truth = robot();
  out.stamp = time_s();
  out.angle_min = l.angle_min();
  out.angle_increment = l.angle_increment();
  out.range_min = l.range_min;
  out.range_max = l.range_max;
  out.sensor_pose = truth.pose;
  out.ranges.resize(static_cast<std::size_t>(n));
  const b2Vec2 origin = robot_->GetPosition();
  ClosestHit hit(robot_);
  constexpr double inf = std::numeric_limits<double>::infinity();
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const double c = std::cos(truth.pose.theta), s = std::sin(truth.pose.theta);
  const Vec2 p(origin.x, origin.y);
  for (int i = 0; i < n; ++i) {
    const Vec2& b = beam_directions_[static_cast<std::size_t>(i)];
    const Vec2 d(c * b.x() - s * b.y(), s * b.x() + c * b.y());
    double t0 = 0.0, t1 = l.range_max;  // [m] along the beam
    double r = inf;
    if (clip_to_box(p, d, reach_min_, reach_max_, t0, t1)) {
      const b2Vec2 end(origin.x + static_cast<float>(t1 * d.x()), origin.y + static_cast<float>(t1 * d.y()));
      hit.reset();
      world_->RayCast(&hit, origin, end);
      if (hit.fraction() >= 0.0f) r = static_cast<double>(hit.fraction()) * t1;
    }
    if (l.dropout_prob > 0.0 && unit_uniform_(rng_) < l.dropout_prob) r = nan;
    if (std::isfinite(r) && l.noise_sigma > 0.0) r += l.noise_sigma * unit_normal_(rng_);
    if (r < l.range_min) r = nan;          // too close to measure: invalid
    else if (r > l.range_max) r = inf;     // noise pushed a far hit past the maximum
    out.ranges[static_cast<std::size_t>(i)] = r;
  }
}

}  // namespace sidestep::sim
