// The Hokuyo model: b2World::RayCast's closest hit per beam, ROS LaserScan conventions.
//
// Speed with the same bits: b2World::RayCast visits the broadphase leaves along the ray and
// calls each shape's RayCast with the ray clipped to the closest hit so far (maxFraction).
// For circles and edges a hit's fraction does not depend on maxFraction, and maxFraction
// only rejects (circle: a <= maxFraction * rr, edge: t <= maxFraction), so every hit Box2D
// accepts is also a hit of the unclipped ray. When the unclipped ray's nearest hit is
// unique and clear of the next one (relative gap > 1e-5, far above float rounding), Box2D
// accepts it whenever it reaches it (its leaf's fat AABB holds the hit point with 0.1 m to
// spare) and rejects every later farther one: the result is that fraction, whatever the
// visiting order. So each beam casts only the circles and edges whose bearing cone holds it
// and takes the nearest; beams that may hit another kind of shape, or whose two nearest
// hits are that close, are cast by b2World::RayCast itself.
#include <cmath>
#include <algorithm>
#include <limits>
#include <numbers>

#include "core/geometry.hpp"
#include "sim/motion.hpp"

#include "sim/world_internal.hpp"

namespace sidestep::sim {

namespace {

/// Keeps the closest fixture along the ray, skipping the robot's own body and far discs'
/// bodies (not where their discs are: those are cast apart). Returning the hit fraction
/// clips the ray, so every later report is closer (Box2D manual, ray casts).
class ClosestHit final : public b2RayCastCallback {
 public:
  explicit ClosestHit(const b2Body* ignore) : ignore_(ignore) {}
  void reset() { fraction_ = -1.0f; }
  float fraction() const { return fraction_; }  ///< -1: no hit
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (fixture->GetBody() == ignore_ || FarDiscs::is_far(*fixture->GetBody())) return -1.0f;  // as if not there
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

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kSlack = 1e-3;  ///< [m] and [rad] added to every cone (float positions, rounding)

/// Calls add(lo, hi) with the beam index range(s) of the directions bearing +- half, where
/// bearing is measured from beam 0 (any angle); one beam of margin on each side.
template <class Add>
void cone_beams(double bearing, double half, double increment, int n, Add&& add) {
  const double b0 = std::remainder(bearing, kTwoPi);  // [-pi, pi]; beams run over [0, 2 pi]
  for (const double b : {b0, b0 + kTwoPi}) {
    const int lo = std::max(0, static_cast<int>(std::ceil((b - half) / increment)) - 1);
    const int hi = std::min(n - 1, static_cast<int>(std::floor((b + half) / increment)) + 1);
    if (lo <= hi) add(lo, hi);
  }
}

/// b2World::RayCast's fraction for a beam from its candidates, when it is sure (see the top
/// of the file); false: cast it with b2World::RayCast.
bool nearest_candidate(const World::BeamCandidates& c, int beam, const b2RayCastInput& in, float& fraction) {
  if (c.box2d[static_cast<std::size_t>(beam)]) return false;
  float best = -1.0f, second = -1.0f;
  for (int k = c.offsets[static_cast<std::size_t>(beam)]; k < c.offsets[static_cast<std::size_t>(beam) + 1]; ++k) {
    const World::BeamCandidates::Shape& s = c.shapes[static_cast<std::size_t>(c.items[static_cast<std::size_t>(k)])];
    b2RayCastOutput out;
    if (!s.shape->RayCast(&out, in, *s.transform, s.child)) continue;
    if (best < 0.0f || out.fraction < best) {
      second = best;
      best = out.fraction;
    } else if (second < 0.0f || out.fraction < second) {
      second = out.fraction;
    }
  }
  if (second >= 0.0f && !(best > 1e-20f && static_cast<double>(second) > static_cast<double>(best) * (1.0 + 1e-5)))
    return false;
  fraction = best;
  return true;
}

/// The nearer of two fractions (-1: no hit).
float nearer(float a, float b) { return a < 0.0f ? b : (b < 0.0f ? a : std::min(a, b)); }

}  // namespace

float World::far_disc_fraction(int beam, const b2RayCastInput& in, bool cull) const {
  // b2World::RayCast returns the least fraction of the shapes it visits (see the top), so
  // adding the far discs it skips gives the least over all of them.
  float fraction = -1.0f;
  auto cast = [&](const b2Shape& shape, const b2Transform& xf, int child) {
    b2RayCastOutput out;
    if (shape.RayCast(&out, in, xf, child)) fraction = nearer(fraction, out.fraction);
  };
  if (!cull) {
    far_discs_->for_each_far([&](const b2Shape& shape, const b2Transform& xf) { cast(shape, xf, 0); });
    return fraction;
  }
  const BeamCandidates& c = *beams_;
  for (int k = c.offsets[static_cast<std::size_t>(beam)]; k < c.offsets[static_cast<std::size_t>(beam) + 1]; ++k) {
    const BeamCandidates::Shape& s = c.shapes[static_cast<std::size_t>(c.items[static_cast<std::size_t>(k)])];
    if (s.far) cast(*s.shape, *s.transform, s.child);
  }
  return fraction;
}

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

void World::scan_into(Scan& out) { fill_scan(out, true); }
void World::scan_brute_force_into(Scan& out) { fill_scan(out, false); }

void World::collect_beam_candidates() {
  if (!beams_) beams_ = std::make_unique<BeamCandidates>();
  BeamCandidates& c = *beams_;
  const LidarSpec& l = scenario_.lidar;
  const int n = l.beam_count();
  const double inc = l.angle_increment();
  const Vec2 p = from_b2(robot_->GetPosition());
  const double beam0 = static_cast<double>(robot_->GetAngle()) + l.angle_min();
  c.shapes.clear();
  c.cones.clear();
  auto add_cone = [&](int shape, double bearing, double half) {
    cone_beams(bearing - beam0, half, inc, n, [&](int lo, int hi) { c.cones.push_back({shape, lo, hi}); });
  };
  auto add_disc = [&](int shape, const Vec2& centre, double radius) {  // every beam from inside
    const Vec2 v = centre - p;
    const double d = v.norm(), r = radius + kSlack;
    if (d <= r) c.cones.push_back({shape, 0, n - 1});
    else add_cone(shape, std::atan2(v.y(), v.x()), std::asin(r / d) + kSlack);
  };
  for (const b2Body* b = world_->GetBodyList(); b != nullptr; b = b->GetNext()) {
    if (b == robot_) continue;
    const b2Transform& xf = far_discs_->transform(*b);
    const bool far = FarDiscs::is_far(*b);
    for (const b2Fixture* f = b->GetFixtureList(); f != nullptr; f = f->GetNext()) {
      const b2Shape* shape = f->GetShape();
      for (int child = 0; child < shape->GetChildCount(); ++child) {
        const int index = static_cast<int>(c.shapes.size());
        if (shape->GetType() == b2Shape::e_circle) {
          const auto* circle = static_cast<const b2CircleShape*>(shape);
          c.shapes.push_back({shape, &xf, child, far});
          add_disc(index, from_b2(b2Mul(xf, circle->m_p)), circle->m_radius);
        } else if (shape->GetType() == b2Shape::e_edge) {
          const auto* edge = static_cast<const b2EdgeShape*>(shape);
          const Vec2 a = from_b2(b2Mul(xf, edge->m_vertex1)) - p, e = from_b2(b2Mul(xf, edge->m_vertex2)) - p;
          c.shapes.push_back({shape, &xf, child, far});
          // The directions to a segment not through the sensor: the arc between its ends.
          if (distance_to_segment(Vec2::Zero(), a, e) <= kSlack) {
            c.cones.push_back({index, 0, n - 1});
          } else {
            const double a0 = std::atan2(a.y(), a.x());
            const double sweep = std::remainder(std::atan2(e.y(), e.x()) - a0, kTwoPi);
            add_cone(index, a0 + 0.5 * sweep, 0.5 * std::abs(sweep) + kSlack);
          }
        } else {  // polygons, chains: their box's disc, cast by Box2D
          b2AABB box;
          shape->ComputeAABB(&box, xf, child);
          add_disc(-1, from_b2(box.GetCenter()), static_cast<double>(box.GetExtents().Length()));
        }
      }
    }
  }
  c.offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  c.box2d.assign(static_cast<std::size_t>(n), 0);
  for (const auto& cone : c.cones)
    for (int i = cone.lo; i <= cone.hi; ++i) {
      if (cone.shape < 0) c.box2d[static_cast<std::size_t>(i)] = 1;
      else ++c.offsets[static_cast<std::size_t>(i)];
    }
  for (int i = 1; i < n; ++i) c.offsets[static_cast<std::size_t>(i)] += c.offsets[static_cast<std::size_t>(i) - 1];
  c.offsets[static_cast<std::size_t>(n)] = n > 0 ? c.offsets[static_cast<std::size_t>(n) - 1] : 0;
  c.items.resize(static_cast<std::size_t>(c.offsets[static_cast<std::size_t>(n)]));
  for (const auto& cone : c.cones)  // counts down: offsets[i] ends at beam i's first item
    if (cone.shape >= 0)
      for (int i = cone.lo; i <= cone.hi; ++i) c.items[static_cast<std::size_t>(--c.offsets[static_cast<std::size_t>(i)])] = cone.shape;
}

void World::fill_scan(Scan& out, bool cull) {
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
  if (cull) collect_beam_candidates();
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
      b2RayCastInput in;
      in.p1 = origin;
      in.p2 = end;
      in.maxFraction = 1.0f;  // as b2World::RayCast
      float fraction = -1.0f;
      if (!cull || !nearest_candidate(*beams_, i, in, fraction)) {
        hit.reset();
        world_->RayCast(&hit, origin, end);
        fraction = nearer(hit.fraction(), far_disc_fraction(i, in, cull));
      }
      if (fraction >= 0.0f) r = static_cast<double>(fraction) * t1;
    }
    if (l.dropout_prob > 0.0 && unit_uniform_(rng_) < l.dropout_prob) r = nan;
    if (std::isfinite(r) && l.noise_sigma > 0.0) r += l.noise_sigma * unit_normal_(rng_);
    if (r < l.range_min) r = nan;          // too close to measure: invalid
    else if (r > l.range_max) r = inf;     // noise pushed a far hit past the maximum
    out.ranges[static_cast<std::size_t>(i)] = r;
  }
}

}  // namespace sidestep::sim
