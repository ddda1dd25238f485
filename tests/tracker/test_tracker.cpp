#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <tuple>

#include "bench/fixtures/synthetic_scan.hpp"
#include "tracker/tracker.hpp"

using namespace sidestep;
using sidestep::testing::cast_scan;
using sidestep::testing::Disc;
using sidestep::testing::Wall;

namespace {
/// A 0.15 m disc walking along +y at 1 m/s from (3, -1.5), sensor static at the origin.
Scan walker_scan(int k) { return cast_scan(Pose2{}, {Disc{3.0, -1.5 + 0.1 * k, 0.15}}, {}, 0.1 * k); }

/// The paper's defaults, except that short-chord blocks are circles: a 0.3 m disc at 3 m
/// spans 0.3 / 3 rad = 5.7 deg = 16 beams >= T_N, which Algorithm 1 as printed makes a line.
tracker::TrackerParams short_chord_circles() {
  tracker::TrackerParams p;
  p.classification.circle_rule = tracker::CircleRule::point_count_or_chord;
  return p;
}
}  // namespace

TEST_CASE("Tracker: with the paper's defaults a person-sized disc at 3 m is never one circle") {
  // The disc gives ~15 returns >= T_N = 10, so Algorithm 1 as printed sends it to the split
  // test: its arc's sagitta against 0.2 |S| (0.2 * ~0.28 m = 0.056 m) makes it one line or
  // two half-arc circles, depending on how many edge returns the median keeps; here (scan 2,
  // centred median) it is one line. The short-chord rule (chord < 0.7 m) makes it one circle.
  tracker::Tracker paper;
  tracker::Tracker ours(short_chord_circles());
  tracker::TrackerOutput a, b;
  for (int k = 0; k <= 3; ++k) {
    a = paper.process(walker_scan(k));
    b = ours.process(walker_scan(k));
  }
  REQUIRE(a.status == tracker::ScanStatus::processed);
  CHECK(b.circles.size() == 1);
  CHECK(b.segments.empty());
  INFO("paper: " << a.circles.size() << " circles, " << a.segments.size() << " segments");
  CHECK(a.circles.size() != 1);
}

TEST_CASE("Tracker: a walking disc becomes one confirmed dynamic track with its velocity") {
  tracker::Tracker trk(short_chord_circles());
  tracker::TrackerOutput out;
  for (int k = 0; k <= 30; ++k) out = trk.process(walker_scan(k));
  REQUIRE(out.status == tracker::ScanStatus::processed);
  // Centred median: the output describes scan 29 (stamp 2.9), one scan period late.
  CHECK(out.stamp == Approx(2.9));
  CHECK(out.latency_s == Approx(0.1));
  REQUIRE(out.circles.size() == 1);
  REQUIRE(out.tracks.size() == 1);
  const auto& t = out.tracks[0];
  CHECK(t.confirmed);
  CHECK(t.dynamic);
  CHECK(t.id == 0);
  // The disc centre at 2.9 s is (3, 1.4); the chord-midpoint circle sits on the near side,
  // less than one radius toward the lidar.
  CHECK(t.center.y() == Approx(1.4).margin(0.1));
  CHECK(t.center.x() == Approx(3.0).margin(0.16));
  CHECK(t.velocity.x() == Approx(0.0).margin(0.15));
  CHECK(t.velocity.y() == Approx(1.0).margin(0.15));
  CHECK(t.hits == 30);
}

TEST_CASE("Tracker: a static disc and a wall, the wall is a line, the disc a static track") {
  tracker::Tracker trk(short_chord_circles());
  tracker::TrackerOutput out;
  for (int k = 0; k <= 10; ++k)
    out = trk.process(cast_scan(Pose2{}, {Disc{2.0, 0.5, 0.1}}, {Wall{4, -3, 4, 3}}, 0.1 * k));
  REQUIRE(out.tracks.size() == 1);
  CHECK(out.tracks[0].confirmed);
  CHECK_FALSE(out.tracks[0].dynamic);
  CHECK(out.segments.size() >= 1);
  CHECK(out.tracks[0].center.isApprox(tracker::Vec2(2.0, 0.5), 0.1));
}

TEST_CASE("Tracker: sensor pose puts detections in the world frame") {
  // Sensor at (10, 5) facing +y (theta = pi/2); a disc at world (10, 7): 2 m straight ahead.
  tracker::Tracker trk(short_chord_circles());
  const Pose2 pose{10.0, 5.0, M_PI / 2};
  tracker::TrackerOutput out;
  for (int k = 0; k < 3; ++k) out = trk.process(cast_scan(pose, {Disc{10.0, 7.0, 0.1}}, {}, 0.1 * k));
  REQUIRE(out.circles.size() == 1);
  CHECK(out.circles[0].center.x() == Approx(10.0).margin(0.02));
  CHECK(out.circles[0].center.y() == Approx(7.0).margin(0.12));
}

TEST_CASE("Tracker: detections on the known background map are not tracked") {
  OccupancyGrid map;
  map.origin = tracker::Vec2(1.5, 0.0);
  map.resolution = 0.05;
  map.width = 20;
  map.height = 20;  // covers [1.5, 2.5] x [0, 1]
  map.occupied.assign(400, 1);
  tracker::Tracker trk(short_chord_circles(), map);
  tracker::TrackerOutput out;
  for (int k = 0; k <= 5; ++k)
    out = trk.process(cast_scan(Pose2{}, {Disc{2.0, 0.5, 0.1}, Disc{2.0, -1.0, 0.1}}, {}, 0.1 * k));
  REQUIRE(out.circles.size() == 2);
  int background = 0;
  for (const auto& c : out.circles) background += c.background ? 1 : 0;
  CHECK(background == 1);
  REQUIRE(out.tracks.size() == 1);  // only the disc off the map
  CHECK(out.tracks[0].center.y() == Approx(-1.0).margin(0.1));
}

TEST_CASE("Tracker: every range invalid gives an empty processed output") {
  tracker::Tracker trk(short_chord_circles());
  Scan s = walker_scan(0);
  std::fill(s.ranges.begin(), s.ranges.end(), std::numeric_limits<double>::quiet_NaN());
  trk.process(s);
  s.stamp = 0.1;
  const auto out = trk.process(s);
  CHECK(out.status == tracker::ScanStatus::processed);
  CHECK(out.circles.empty());
  CHECK(out.segments.empty());
  CHECK(out.tracks.empty());
}

TEST_CASE("Tracker: a single-beam scan is processed without output") {
  tracker::Tracker trk(short_chord_circles());
  Scan s;
  s.range_max = 10.0;
  s.ranges = {2.0};
  tracker::TrackerOutput out;
  for (int k = 0; k < 3; ++k) {
    s.stamp = 0.1 * k;
    out = trk.process(s);
  }
  CHECK(out.status == tracker::ScanStatus::processed);
  CHECK(out.circles.empty());  // one return is below min_block_points (3)
  CHECK(out.tracks.empty());
}

TEST_CASE("Tracker: a beam count change restarts the median history, tracks survive") {
  tracker::Tracker trk(short_chord_circles());
  for (int k = 0; k <= 5; ++k) trk.process(walker_scan(k));
  REQUIRE(trk.tracks().size() == 1);
  // Same scene with half the beams at twice the increment.
  Scan half = cast_scan(Pose2{}, {Disc{3.0, -1.5 + 0.6, 0.15}}, {}, 0.6, 376, -2.0943951, 2 * 0.0062831853);
  const auto out = trk.process(half);
  CHECK(out.status == tracker::ScanStatus::warming_up);  // the pending 751-beam scan was dropped
  REQUIRE(trk.tracks().size() == 1);
  half = cast_scan(Pose2{}, {Disc{3.0, -1.5 + 0.7, 0.15}}, {}, 0.7, 376, -2.0943951, 2 * 0.0062831853);
  const auto next = trk.process(half);
  CHECK(next.status == tracker::ScanStatus::processed);
  CHECK(next.stamp == Approx(0.6));
  REQUIRE(next.tracks.size() == 1);
  CHECK(next.tracks[0].id == 0);  // same id: the track was kept and matched
}

TEST_CASE("Tracker: non-increasing stamps are rejected and change nothing") {
  tracker::Tracker trk(short_chord_circles());
  for (int k = 0; k <= 5; ++k) trk.process(walker_scan(k));
  const auto tracks_before = trk.tracks();
  Scan same = walker_scan(5);  // stamp 0.5 again
  CHECK(trk.process(same).status == tracker::ScanStatus::rejected_stamp);
  Scan older = walker_scan(3);
  const auto out = trk.process(older);
  CHECK(out.status == tracker::ScanStatus::rejected_stamp);
  CHECK(out.tracks.empty());
  REQUIRE(trk.tracks().size() == tracks_before.size());
  CHECK(trk.tracks()[0].kf.x == tracks_before[0].kf.x);
  // The next increasing stamp is processed normally.
  CHECK(trk.process(walker_scan(6)).status == tracker::ScanStatus::processed);
}

TEST_CASE("Tracker: a NaN pose gives an empty output, never a crash") {
  tracker::Tracker trk(short_chord_circles());
  for (int k = 0; k <= 3; ++k) trk.process(walker_scan(k));
  Scan s = walker_scan(4);
  s.sensor_pose.theta = std::numeric_limits<double>::quiet_NaN();
  const auto out = trk.process(s);
  CHECK(out.status == tracker::ScanStatus::rejected_pose);
  CHECK(out.tracks.empty());
  CHECK(out.circles.empty());
  s = walker_scan(4);
  s.angle_increment = std::numeric_limits<double>::infinity();
  CHECK(trk.process(s).status == tracker::ScanStatus::rejected_geometry);
  CHECK(trk.process(walker_scan(4)).status == tracker::ScanStatus::processed);
}

TEST_CASE("Tracker: causal and off median modes report without latency") {
  for (auto mode : {tracker::MedianMode::causal, tracker::MedianMode::off, tracker::MedianMode::spatial}) {
    tracker::TrackerParams p = short_chord_circles();
    p.preprocess.median_mode = mode;
    tracker::Tracker trk(p);
    const auto first = trk.process(walker_scan(0));
    CHECK(first.status == tracker::ScanStatus::processed);
    CHECK(first.latency_s == 0.0);
    CHECK(first.circles.size() == 1);
  }
}

namespace {
/// [m] y of the turn-back tests' walker at x = 3: 1.2 m/s along +y from -1.5, back at t = 2 s.
double turn_back_walker_y(double t) { return t < 2.0 ? -1.5 + 1.2 * t : 0.9 - 1.2 * (t - 2.0); }
}  // namespace

TEST_CASE("Tracker: maneuver_recovery keeps a walker's id when it turns back") {
  // Sensor still at the origin; a 0.15 m disc walks +y at 1.2 m/s along x = 3 from y = -1.5
  // and at t = 2 s (y = 0.9) turns back at the same speed. The constant-velocity prediction
  // runs on at +1.2 m/s while the disc goes -y; the track follows it for three scans, then
  // (stamp 2.4 s) the prediction (y 0.98) and the disc (0.42) fail the Mahalanobis gate and
  // without recovery the disc gets a new id. The track stood at y 0.90 at its last hit, within
  // the motion gate (2.5 m/s x 0.1 s + 0.3 m = 0.55 m) of the disc: it takes the disc back, and
  // its velocity (variance reset) turns to -y within a second.
  auto run = [](bool recovery) {
    tracker::TrackerParams p = short_chord_circles();
    p.association.gate = tracker::GateVariant::mahalanobis;
    p.kalman.accel_std = 0.5;
    p.association.maneuver_recovery = recovery;
    tracker::Tracker trk(p);
    std::int64_t id_before = -1, id_after = -1;
    double vy_after = 0.0;
    for (int k = 0; k <= 35; ++k) {
      const double t = 0.1 * k;
      const tracker::TrackerOutput out = trk.process(cast_scan(Pose2{}, {Disc{3.0, turn_back_walker_y(t), 0.15}}, {}, t));
      for (const auto& c : out.tracks) {
        if (!c.confirmed || std::hypot(c.center.x() - 3.0, c.center.y() - turn_back_walker_y(out.stamp)) > 0.5) continue;
        if (out.stamp < 1.95) id_before = c.id;
        if (out.stamp > 3.35) id_after = c.id, vy_after = c.velocity.y();
      }
    }
    return std::tuple(id_before, id_after, vy_after);
  };
  const auto [before_on, after_on, vy_on] = run(true);
  const auto [before_off, after_off, vy_off] = run(false);
  REQUIRE(before_on >= 0);
  CHECK(after_on == before_on);
  CHECK(vy_on < -0.8);
  CHECK(after_off != before_off);  // the case recovery is for
}

TEST_CASE("Tracker: maneuver_nis follows a walker that turns back, same id, dynamic again within a few scans") {
  // The turn-back of the maneuver_recovery test (1.2 m/s along +y at x = 3, back at t = 2 s),
  // with the experiments' speed gate (dynamic above 0.2 m/s) and recovery on. With one fixed Q
  // (accel_std 0.5, velocity variance +0.0025 per scan) the filter trusts the +1.2 m/s
  // prediction and turns its velocity slowly. With maneuver_nis 5.99 (chi-square 2 dof, 95 %)
  // each large innovation redoes the prediction with 3 m/s^2 (velocity variance +8.75 x 0.01
  // per scan), so the update moves the velocity toward the innovation at once: the track is
  // dynamic toward -y in fewer scans (5 against 7 here, printed), with the same id.
  auto run = [](double maneuver_nis) {
    tracker::TrackerParams p = short_chord_circles();
    p.association.gate = tracker::GateVariant::mahalanobis;
    p.association.maneuver_recovery = true;
    p.kalman.accel_std = 0.5;
    p.kalman.maneuver_nis = maneuver_nis;
    p.management.dynamic_speed = 0.2;
    p.management.static_speed = 0.1;
    tracker::Tracker trk(p);
    std::int64_t id_before = -1, id_after = -1;
    int scans_to_follow = -1;  // scans after the turn until the track is dynamic toward -y
    for (int k = 0; k <= 35; ++k) {
      const double t = 0.1 * k;
      const tracker::TrackerOutput out = trk.process(cast_scan(Pose2{}, {Disc{3.0, turn_back_walker_y(t), 0.15}}, {}, t));
      for (const auto& c : out.tracks) {
        if (!c.confirmed || std::hypot(c.center.x() - 3.0, c.center.y() - turn_back_walker_y(out.stamp)) > 0.5) continue;
        if (out.stamp < 1.95) id_before = c.id;
        if (out.stamp > 3.35) id_after = c.id;
        if (out.stamp > 2.05 && scans_to_follow < 0 && c.dynamic && c.velocity.y() < -0.2)
          scans_to_follow = static_cast<int>(std::lround((out.stamp - 2.0) / 0.1));
      }
    }
    return std::tuple(id_before, id_after, scans_to_follow);
  };
  const auto [before_on, after_on, follow_on] = run(5.99);
  const auto [before_off, after_off, follow_off] = run(0.0);
  WARN("scans to follow: maneuver_nis on " << follow_on << ", off " << follow_off);
  REQUIRE(before_on >= 0);
  CHECK(after_on == before_on);
  REQUIRE(follow_on > 0);
  CHECK(follow_on < follow_off);
}
