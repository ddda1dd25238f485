// The Hokuyo model: one b2World::RayCast per beam, closest hit, ROS LaserScan conventions.
#include <cmath>
#include <limits>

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

}  // namespace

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
  for (int i = 0; i < n; ++i) {
    const double a = truth.pose.theta + out.angle_min + static_cast<double>(i) * out.angle_increment;
    const b2Vec2 end(origin.x + static_cast<float>(l.range_max * std::cos(a)),
                     origin.y + static_cast<float>(l.range_max * std::sin(a)));
    hit.reset();
    world_->RayCast(&hit, origin, end);
    double r = hit.fraction() >= 0.0f ? static_cast<double>(hit.fraction()) * l.range_max : inf;
    if (l.dropout_prob > 0.0 && unit_uniform_(rng_) < l.dropout_prob) r = nan;
    if (std::isfinite(r) && l.noise_sigma > 0.0) r += l.noise_sigma * unit_normal_(rng_);
    if (r < l.range_min) r = nan;          // too close to measure: invalid
    else if (r > l.range_max) r = inf;     // noise pushed a far hit past the maximum
    out.ranges[static_cast<std::size_t>(i)] = r;
  }
}

}  // namespace sidestep::sim
