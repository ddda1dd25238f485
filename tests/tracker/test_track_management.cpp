#include <catch2/catch.hpp>

#include "tracker/track_management.hpp"

using namespace sidestep::tracker;

namespace {
Circle circle_at(double x, double y, double r = 0.1) {
  Circle c;
  c.center = Vec2(x, y);
  c.true_radius = r;
  return c;
}
}  // namespace

TEST_CASE("track_management: tentative -> confirmed after confirmation_count consecutive hits") {
  TrackerParams p;  // confirmation_count 3
  Track t = start_track(circle_at(1, 1), 7, 0.0, p);
  CHECK(t.id == 7);
  CHECK(t.hits == 1);
  CHECK_FALSE(t.confirmed);
  record_hit(t, circle_at(1, 1), 0.1, p);
  CHECK_FALSE(t.confirmed);
  record_hit(t, circle_at(1, 1), 0.2, p);
  CHECK(t.confirmed);
  CHECK(t.hits == 3);
}

TEST_CASE("track_management: tentative dies at its first miss, confirmed coasts until deletion_time") {
  TrackerParams p;  // deletion_time 1.0 s
  Track tentative = start_track(circle_at(0, 0), 1, 0.0, p);
  record_miss(tentative);
  CHECK(should_delete(tentative, 0.1, p.management));

  Track t = start_track(circle_at(0, 0), 2, 0.0, p);
  record_hit(t, circle_at(0, 0), 0.1, p);
  record_hit(t, circle_at(0, 0), 0.2, p);
  record_miss(t);
  CHECK_FALSE(should_delete(t, 1.1, p.management));  // 0.9 s since the last hit
  CHECK(should_delete(t, 1.3, p.management));        // 1.1 s
  CHECK(to_tracked_circle(t, 0.25).coasting);
}

TEST_CASE("track_management: speed gate with hysteresis") {
  TrackerParams::Management m;  // dynamic above 0.3 m/s, static below 0.15
  Track t;
  t.kf.x << 0, 0.2, 0, 0.2, 0.1, 0;  // 0.28 m/s
  update_motion_flag(t, m);
  CHECK_FALSE(t.dynamic);
  t.kf.x(1) = 0.3;  // 0.36 m/s
  update_motion_flag(t, m);
  CHECK(t.dynamic);
  t.kf.x(1) = 0.1;
  t.kf.x(3) = 0.1;  // 0.14 m/s... 0.1414 < 0.15
  update_motion_flag(t, m);
  CHECK_FALSE(t.dynamic);
}

TEST_CASE("track_management: fusion averages the old states, keeps the most-hit id") {
  TrackerParams p;
  Track a = start_track(circle_at(0, 0), 3, 0.0, p);
  Track b = start_track(circle_at(1, 0), 4, 0.0, p);
  b.hits = 5;
  b.confirmed = true;
  const Track f = fuse_tracks({&a, &b});
  CHECK(f.id == 4);
  CHECK(f.kf.x(0) == Approx(0.5));
  CHECK(f.confirmed);
  CHECK(f.kf.P(0, 0) == Approx(a.kf.P(0, 0)));
}

TEST_CASE("track_management: to_tracked_circle mirrors CircleObstacle") {
  TrackerParams p;
  Track t = start_track(circle_at(2, 3, 0.15), 9, 1.0, p);
  t.kf.x(1) = 0.5;
  t.stamp = 1.5;
  const TrackedCircle c = to_tracked_circle(t, 0.25);
  CHECK(c.id == 9);
  CHECK(c.center.isApprox(Vec2(2, 3)));
  CHECK(c.velocity.isApprox(Vec2(0.5, 0)));
  CHECK(c.true_radius == Approx(0.15));
  CHECK(c.radius == Approx(0.40));
  CHECK(c.track_time == Approx(0.5));
  CHECK_FALSE(c.coasting);
}
