#include "tracker/track_management.hpp"

#include <algorithm>
#include <cmath>

#include "tracker/association.hpp"
#include "tracker/kalman.hpp"

namespace sidestep::tracker {

Track start_track(const Circle& c, std::int64_t id, double stamp, const TrackerParams& p) {
  Track t;
  t.id = id;
  t.kf = kalman_init(Eigen::Vector3d(c.center.x(), c.center.y(), c.true_radius), p.kalman);
  t.stamp = stamp;
  t.first_stamp = stamp;
  t.last_hit_stamp = stamp;
  t.age = 1;
  t.hits = 1;
  t.consecutive_hits = 1;
  t.confirmed = p.management.confirmation_count <= 1;
  t.matched = true;
  return t;
}

Track fuse_tracks(const std::vector<const Track*>& olds) {
  const Track* lead = olds.front();
  for (const Track* t : olds)
    if (t->hits > lead->hits || (t->hits == lead->hits && t->id < lead->id)) lead = t;
  Track out = *lead;
  out.kf.x.setZero();
  out.kf.P.setZero();
  for (const Track* t : olds) {
    out.kf.x += t->kf.x;
    out.kf.P += t->kf.P;
    out.confirmed = out.confirmed || t->confirmed;
    out.dynamic = out.dynamic || t->dynamic;
    out.last_hit_stamp = std::max(out.last_hit_stamp, t->last_hit_stamp);
    out.first_stamp = std::min(out.first_stamp, t->first_stamp);
    out.last_motion_evidence = std::max(out.last_motion_evidence, t->last_motion_evidence);
  }
  out.kf.x /= static_cast<double>(olds.size());
  out.kf.P /= static_cast<double>(olds.size());
  return out;
}

void record_hit(Track& t, const Circle& c, double stamp, const TrackerParams& p) {
  if (p.kalman.maneuver_nis > 0.0 && squared_mahalanobis(t, c.center, p.kalman) > p.kalman.maneuver_nis)
    kalman_add_maneuver_noise(t.kf, t.period, p.kalman);  // a maneuver: the fixed-Q prediction was too sure
  kalman_update(t.kf, Eigen::Vector3d(c.center.x(), c.center.y(), c.true_radius), p.kalman);
  t.kf.x(4) = std::max(0.0, t.kf.x(4));  // a radius is never negative
  t.last_hit_stamp = stamp;
  t.hits += 1;
  t.consecutive_hits += 1;
  t.matched = true;
  if (t.consecutive_hits >= p.management.confirmation_count) t.confirmed = true;
  update_motion_flag(t, p.management);
}

void record_miss(Track& t) {
  t.consecutive_hits = 0;
  t.matched = false;
}

bool should_delete(const Track& t, double stamp, const TrackerParams::Management& p) {
  if (!t.confirmed) return !t.matched;
  return stamp - t.last_hit_stamp > p.deletion_time;
}

void update_motion_flag(Track& t, const TrackerParams::Management& p) {
  const double speed = std::hypot(t.kf.x(1), t.kf.x(3));
  if (!t.dynamic && speed > p.dynamic_speed) t.dynamic = true;
  else if (t.dynamic && speed < p.static_speed) t.dynamic = false;
}

TrackedCircle to_tracked_circle(const Track& t, double safety_margin) {
  TrackedCircle c;
  c.id = t.id;
  c.center = Vec2(t.kf.x(0), t.kf.x(2));
  c.velocity = Vec2(t.kf.x(1), t.kf.x(3));
  c.true_radius = std::max(0.0, t.kf.x(4));
  c.radius = c.true_radius + safety_margin;
  c.covariance = t.kf.P;
  c.confirmed = t.confirmed;
  c.dynamic = t.dynamic;
  c.coasting = !t.matched;
  c.age = t.age;
  c.hits = t.hits;
  c.track_time = t.stamp - t.first_stamp;
  return c;
}

}  // namespace sidestep::tracker
