// Free-space violation (tracker/motion_evidence.hpp): motion from evidence, not from a
// fitted centre that slides with the viewpoint.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "core/angle.hpp"

#include "bench/fixtures/synthetic_scan.hpp"
#include "tracker/motion_evidence.hpp"
#include "tracker/tracker.hpp"

using namespace sidestep;
using sidestep::testing::cast_scan;
using sidestep::testing::Disc;
using sidestep::testing::Wall;

namespace {

tracker::FreeSpaceScan free_space_scan(const Scan& s) {
  return {s.stamp, s.sensor_pose, s.angle_min, s.angle_increment, s.range_max, s.ranges};
}

/// The experiments' detection and association forms (short-chord circles, merged legs,
/// Mahalanobis gate) with the paper's chord-midpoint centre, whose slide along a static arc is
/// what the speed gate mistakes for motion; `variant` decides what turns a track dynamic.
tracker::TrackerParams evidence_params(tracker::MotionEvidenceVariant variant) {
  tracker::TrackerParams p;
  p.segmentation.variant = tracker::SegmentationVariant::growing;
  p.classification.circle_rule = tracker::CircleRule::point_count_or_chord;
  p.classification.split_criterion = tracker::SplitCriterion::absolute;
  p.classification.circle_merge_distance = 0.45;
  p.association.gate = tracker::GateVariant::mahalanobis;
  p.kalman.accel_std = 0.5;
  p.motion_evidence.variant = variant;
  return p;
}

/// The confirmed track nearest to (x, y) within 0.5 m, or null.
const tracker::TrackedCircle* track_near(const tracker::TrackerOutput& out, double x, double y) {
  const tracker::TrackedCircle* best = nullptr;
  double best_d = 0.5;
  for (const auto& t : out.tracks) {
    const double d = std::hypot(t.center.x() - x, t.center.y() - y);
    if (t.confirmed && d < best_d) best = &t, best_d = d;
  }
  return best;
}

}  // namespace

TEST_CASE("motion_evidence seen_free: free before the return, not on or behind it, outside the view or on a bad beam") {
  // Sensor at the origin facing +x, a wall along x = 5: the beam at bearing 0 reads 5 m.
  const Scan s = cast_scan(Pose2{}, {}, {Wall{5.0, -10.0, 5.0, 10.0}}, 0.0);
  tracker::FreeSpaceScan f = free_space_scan(s);
  const double margin = 0.1;
  const double lateral = 0.1;  // at 3 m the beams 0.0063 rad apart pass 0.019 m apart: 6 each side
  CHECK(tracker::seen_free({3.0, 0.0}, f, margin, lateral));        // 5 > 3 + 0.1
  CHECK_FALSE(tracker::seen_free({4.95, 0.0}, f, margin, lateral));  // 5 < 4.95 + 0.1: on the surface
  CHECK_FALSE(tracker::seen_free({6.0, 0.0}, f, margin, lateral));   // behind the wall: never seen
  CHECK_FALSE(tracker::seen_free({-3.0, 0.1}, f, margin, lateral));  // bearing 178 deg, outside +-120 deg
  // An invalid reading on a beam passing 0.1 m beside the point (5 beams off at 3 m: 0.094 m)
  // gives no evidence; 8 beams off (0.15 m) it is outside the clearance and does not matter.
  const long nearest = std::lround((0.0 - s.angle_min) / s.angle_increment);
  tracker::FreeSpaceScan g = f;
  f.ranges[static_cast<std::size_t>(nearest + 5)] = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(tracker::seen_free({3.0, 0.0}, f, margin, lateral));
  g.ranges[static_cast<std::size_t>(nearest + 8)] = std::numeric_limits<double>::quiet_NaN();
  CHECK(tracker::seen_free({3.0, 0.0}, g, margin, lateral));
  // A leg (r 0.06 m) at (3.02, 0.09), beside the point: the ray at bearing 0 and its neighbours
  // miss it (its edge is 0.03 m off the ray) and read the wall, but rays 0.03..0.1 m beside the
  // point end on the leg, within the margin of it.
  const tracker::FreeSpaceScan leg = free_space_scan(cast_scan(Pose2{}, {Disc{3.02, 0.09, 0.06}}, {Wall{5.0, -10.0, 5.0, 10.0}}, 0.0));
  CHECK_FALSE(tracker::seen_free({3.0, 0.0}, leg, margin, lateral));
  CHECK(tracker::seen_free({3.0, 0.0}, leg, margin, 0.0));  // the nearest beam and its neighbours miss it
  // With nothing in range every beam is a no-return: free out to range_max (20 m).
  const tracker::FreeSpaceScan open = free_space_scan(cast_scan(Pose2{}, {}, {}, 0.0));
  CHECK(tracker::seen_free({19.0, 1.0}, open, margin, lateral));
  CHECK_FALSE(tracker::seen_free({21.0, 0.0}, open, margin, lateral));
}

TEST_CASE("motion_evidence static structure seen from a driving, turning robot stays static, a walker turns dynamic") {
  // The robot drives +x at 0.6 m/s from (0, 0) while its heading swings +-0.3 rad; a 0.2 m
  // post stands at (4, 1.2), walls make an inner corner at (10, 4), and a 0.15 m disc walks
  // from (9, -1) toward -x at 0.8 m/s. With the speed gate alone the corner's fitted circle
  // slides as the view turns and becomes a dynamic track; with the evidence nothing but the
  // walker ever does.
  auto scene = [](int k) {
    const double t = 0.1 * k;
    const Pose2 robot{0.6 * t, 0.0, 0.3 * std::sin(1.5 * t)};
    return cast_scan(robot, {Disc{4.0, 1.2, 0.2}, Disc{9.0 - 0.8 * t, -1.0, 0.15}},
                     {Wall{10.0, -6.0, 10.0, 4.0}, Wall{10.0, 4.0, -2.0, 4.0}}, t);
  };
  tracker::Tracker with_evidence(evidence_params(tracker::MotionEvidenceVariant::free_space));
  tracker::Tracker speed_only(evidence_params(tracker::MotionEvidenceVariant::speed_gate));
  auto phantoms = [](const tracker::TrackerOutput& out) {
    const double walker_x = 9.0 - 0.8 * out.stamp;
    int n = 0;
    for (const auto& t : out.tracks)
      n += t.confirmed && t.dynamic && std::hypot(t.center.x() - walker_x, t.center.y() + 1.0) > 0.5;
    return n;
  };
  int phantoms_evidence = 0, phantoms_speed = 0, walker_dynamic_scans = 0;
  for (int k = 0; k <= 40; ++k) {
    const Scan s = scene(k);
    const tracker::TrackerOutput a = with_evidence.process(s);
    phantoms_evidence += phantoms(a);
    phantoms_speed += phantoms(speed_only.process(s));
    if (const auto* w = track_near(a, 9.0 - 0.8 * a.stamp, -1.0); w && w->dynamic) ++walker_dynamic_scans;
  }
  CHECK(phantoms_evidence == 0);
  CHECK(phantoms_speed > 0);  // the phantom the evidence removes
  // The walker's front was free 0.25 s earlier (it moved 0.2 m > margin 0.1 m): dynamic from
  // scan 10 (confirmation, the Kalman speed passing 0.3 m/s, min_age) to the end, 31 scans.
  CHECK(walker_dynamic_scans >= 25);
}

TEST_CASE("motion_evidence a walker keeps its track id through a 1 s occlusion") {
  // Sensor still at the origin; a 0.15 m disc walks +y at 0.6 m/s along x = 2.4 from y = -1.8;
  // a wall from (2, -0.1) to (2, 0.7) (a line: its chord is over 0.7 m) shadows y in
  // [-0.12, 0.84] at x = 2.4, so the disc is wholly hidden while its centre is in
  // [0.03, 0.69]: 0.66 m / 0.6 m/s = 1.1 s without a return.
  // The shadowed track is not seen free, so ending coasting tracks seen free keeps it too.
  tracker::TrackerParams p = evidence_params(tracker::MotionEvidenceVariant::free_space);
  p.management.deletion_time = 1.5;  // [s] longer than the occlusion
  p.motion_evidence.end_coasting_seen_free = GENERATE(false, true);
  tracker::Tracker trk(p);
  auto walker_y = [](double t) { return -1.8 + 0.6 * t; };
  auto scan_at = [&](int k) {
    const double t = 0.1 * k;
    return cast_scan(Pose2{}, {Disc{2.4, walker_y(t), 0.15}}, {Wall{2.0, -0.1, 2.0, 0.7}}, t);
  };
  std::int64_t id_before = -1, id_after = -1;
  for (int k = 0; k <= 60; ++k) {
    const tracker::TrackerOutput out = trk.process(scan_at(k));
    const auto* t = track_near(out, 2.4, walker_y(out.stamp));
    if (out.stamp < 2.5 && t && t->dynamic) id_before = t->id;  // centre y < -0.3: wholly in view
    if (out.stamp > 4.7 && t) id_after = t->id;                 // centre y > 1.0: wholly in view again
  }
  REQUIRE(id_before >= 0);
  CHECK(id_after == id_before);
}

TEST_CASE("motion_evidence end_coasting_seen_free: a track coasting into space seen free ends, one behind an occluder keeps coasting") {
  // Sensor still at the origin; a 0.15 m disc walks +y at 0.6 m/s along x = 3 from y = -1.5
  // and vanishes at t = 2 s (y = -0.3). The track coasts on at 0.6 m/s through space the
  // lidar sees free (nothing else is in range): with the option it ends on its first coasting
  // scan; without it lives deletion_time = 1.5 s. (The occlusion test above runs with it too.)
  auto run = [](bool end_seen_free) {
    tracker::TrackerParams p = evidence_params(tracker::MotionEvidenceVariant::free_space);
    p.management.deletion_time = 1.5;
    p.motion_evidence.end_coasting_seen_free = end_seen_free;
    tracker::Tracker trk(p);
    double last_coasting_stamp = -1.0;
    for (int k = 0; k <= 40; ++k) {
      const double t = 0.1 * k;
      std::vector<sidestep::testing::Disc> discs;
      if (t < 2.0 - 1e-9) discs.push_back(Disc{3.0, -1.5 + 0.6 * t, 0.15});
      const tracker::TrackerOutput out = trk.process(cast_scan(Pose2{}, discs, {}, t));
      for (const auto& c : out.tracks)
        if (c.confirmed && c.coasting) last_coasting_stamp = out.stamp;
    }
    return last_coasting_stamp;
  };
  // The centred median needs the disc in two of three scans, so the last hit is the scan at
  // 1.8 s; without the option the track coasts while stamp - 1.8 <= 1.5 s, to 3.3 s.
  CHECK(run(true) < 0.0);     // never reported coasting: ended on the first unmatched scan
  CHECK(run(false) == Approx(3.3));
}

TEST_CASE("motion_evidence static_shape surface_hull samples each detection's surface without the free-space test") {
  // A 0.2 m post at (3, 0) seen from the origin: its returns lie on the visible arc, within
  // 0.2 m + the scan noise of the centre. The circle shape never samples with the speed gate.
  const Scan s = cast_scan(Pose2{0.0, 0.0, 0.0}, {Disc{3.0, 0.0, 0.2}}, {}, 0.0);
  tracker::TrackerParams p = evidence_params(tracker::MotionEvidenceVariant::speed_gate);
  p.preprocess.median_mode = tracker::MedianMode::spatial;  // output for this very scan
  p.classification.static_shape = tracker::StaticShape::surface_hull;
  const tracker::TrackerOutput hull = tracker::Tracker(p).process(s);
  REQUIRE(hull.circles.size() == 1);
  const tracker::SurfacePoints& surface = hull.circles[0].surface;
  REQUIRE(surface.n == tracker::SurfacePoints::kCapacity);
  for (int k = 0; k < surface.n; ++k) {
    CHECK(std::hypot(surface.p[k].x() - 3.0, surface.p[k].y()) == Approx(0.2).margin(0.03));
    CHECK(surface.p[k].x() < 3.0);  // the side facing the lidar
  }
  p.classification.static_shape = tracker::StaticShape::circle;
  const tracker::TrackerOutput circle = tracker::Tracker(p).process(s);
  REQUIRE(circle.circles.size() == 1);
  CHECK(circle.circles[0].surface.n == 0);
}

TEST_CASE("motion_evidence sample_surface: measured returns evenly spread with both ends, on short and long blocks") {
  // Beams every 0.01 rad from -1 at range 2 + i / 1000; every third point compensated (not a
  // measured return). n measured points give samples k (n - 1) / 5, k = 0..5: the ends and
  // four between. 300 points (200 measured) also go past the points the first pass keeps.
  for (const std::size_t count : {std::size_t{20}, std::size_t{300}}) {
    Scan scan{0.0, -1.0, 0.01, 0.1, 30.0, {}, Pose2{1.0, -2.0, 0.5}};
    const tracker::BeamTable beams = tracker::make_beam_table(scan.angle_min, scan.angle_increment, count);
    std::vector<double> unfiltered(count);
    std::vector<tracker::ScanPoint> points;
    std::vector<std::size_t> measured;  // beam of each measured point
    for (std::size_t i = 0; i < count; ++i) {
      unfiltered[i] = 2.0 + static_cast<double>(i) / 1000.0;
      const bool compensated = i % 3 == 1;
      points.push_back({Vec2(unfiltered[i] * beams.cos[i], unfiltered[i] * beams.sin[i]), unfiltered[i], beams.angle[i], compensated});
      if (!compensated) measured.push_back(i);
    }
    const tracker::SurfacePoints s = tracker::sample_surface(points, scan, beams, unfiltered, 0.1);
    REQUIRE(s.n == 6);
    const std::size_t n = measured.size();
    for (std::size_t k = 0; k < 6; ++k) {
      const std::size_t i = measured[k * (n - 1) / 5];
      const double x = unfiltered[i] * beams.cos[i], y = unfiltered[i] * beams.sin[i];
      const double c = std::cos(0.5), sn = std::sin(0.5);
      CHECK(s.p[k].x() == Approx(c * x - sn * y + 1.0).margin(1e-12));
      CHECK(s.p[k].y() == Approx(sn * x + c * y - 2.0).margin(1e-12));
    }
  }
}

TEST_CASE("motion_evidence approx_atan2: within 2e-5 rad of std::atan2 in every octant") {
  // Angles on a 1e-4 rad grid round the circle at three magnitudes, and the axes with signed zeros.
  double worst = 0.0;
  for (const double r : {1e-9, 1.0, 1e9})
    for (double a = -std::numbers::pi; a <= std::numbers::pi; a += 1e-4) {
      const double x = r * std::cos(a), y = r * std::sin(a);
      worst = std::max(worst, std::abs(tracker::approx_atan2(y, x) - std::atan2(y, x)));
    }
  for (const auto& [y, x] : {std::pair{0.0, 1.0}, {0.0, -1.0}, {1.0, 0.0}, {-1.0, 0.0}, {1.0, 1.0}, {-1.0, -1.0}})
    worst = std::max(worst, std::abs(tracker::approx_atan2(y, x) - std::atan2(y, x)));
  CHECK(worst < 2e-5);
}

namespace {

/// seen_free as specified, with std::atan2 for every point (the reference for its shortcut).
bool seen_free_reference(const Vec2& p, const tracker::FreeSpaceScan& scan, double margin, double lateral) {
  const double dx = p.x() - scan.sensor_pose.x, dy = p.y() - scan.sensor_pose.y;
  const double distance = std::hypot(dx, dy);
  if (scan.ranges.empty() || !(scan.angle_increment > 0.0)) return false;
  const double bearing = wrap_angle(std::atan2(dy, dx) - scan.sensor_pose.theta - scan.angle_min);
  const long nearest = std::lround((bearing < 0.0 ? bearing + 2.0 * std::numbers::pi : bearing) / scan.angle_increment);
  const long window = std::max(1L, std::lround(std::ceil(lateral / (distance * scan.angle_increment))));
  const long n = static_cast<long>(scan.ranges.size());
  if (nearest - window < 0 || nearest + window >= n) return false;
  for (long i = nearest - window; i <= nearest + window; ++i) {
    double r = scan.ranges[static_cast<std::size_t>(i)];
    if (r == std::numeric_limits<double>::infinity()) r = scan.range_max;
    if (!std::isfinite(r) || r <= 0.0 || !(r > distance + margin)) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("motion_evidence seen_free: the same answer as with atan2 for every point, wrap and full turn included") {
  // Random scans (270 deg at 0.36 deg, a full turn at 0.36 deg, 0.06 deg beams; any heading and
  // start angle) with short, long, no-return and invalid readings, and random points round the
  // sensor; both answers occur often, so a wrong shortcut would show.
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::pair<int, double> geometries[] = {{751, 4.71238898 / 750}, {1000, 2.0 * std::numbers::pi / 1000}, {1500, 0.001}};
  int free = 0, not_free = 0;
  for (int s = 0; s < 60; ++s) {
    const auto [n, inc] = geometries[s % 3];
    tracker::FreeSpaceScan f{0.0, Pose2{20 * unit(rng) - 10, 20 * unit(rng) - 10, 20 * unit(rng) - 10},
                             2 * std::numbers::pi * unit(rng) - std::numbers::pi, inc, 20.0, std::vector<double>(static_cast<std::size_t>(n))};
    for (double& r : f.ranges) {
      const double u = unit(rng);
      r = u < 0.1 ? std::numeric_limits<double>::quiet_NaN() : u < 0.2 ? std::numeric_limits<double>::infinity()
                                                                      : u < 0.5 ? 0.5 + 5 * unit(rng) : 15 + 5 * unit(rng);
    }
    for (int k = 0; k < 3000; ++k) {
      const double a = 2 * std::numbers::pi * unit(rng), d = 0.05 + 16 * unit(rng);
      const Vec2 p(f.sensor_pose.x + d * std::cos(a), f.sensor_pose.y + d * std::sin(a));
      const bool expected = seen_free_reference(p, f, 0.1, 0.02);
      REQUIRE(tracker::seen_free(p, f, 0.1, 0.02) == expected);
      (expected ? free : not_free)++;
    }
  }
  CHECK(free > 1000);
  CHECK(not_free > 1000);
}
