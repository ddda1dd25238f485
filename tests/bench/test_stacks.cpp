// The built-in stacks: their registry, the tracker -> planner conversion, the baseline's
// scan end points, and closed-loop head-on trials.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "bench/trial/stack_baseline.hpp"
#include "bench/trial/stack_proposed.hpp"
#include "bench/trial/trial.hpp"
#include "sim/scenario.hpp"

using namespace sidestep;
using planner::Vec2;

TEST_CASE("stacks: the registry holds proposed, proposed-paper, baseline and direct") {
  const bench::StackRegistry r = bench::builtin_stacks();
  for (const char* name : {"proposed", "proposed-paper", "baseline", "direct"}) CHECK(r.contains(name));
  CHECK_FALSE(r.contains("teb"));
}

TEST_CASE("stacks: to_obstacle_set moves dynamic tracks by the latency and drops the detection they explain") {
  tracker::TrackerOutput out;
  out.latency_s = 0.1;
  out.segments.push_back({Vec2(0, 0), Vec2(1, 0)});
  tracker::TrackedCircle walker;
  walker.id = 7;
  walker.center = Vec2(2.0, 1.0);
  walker.velocity = Vec2(-1.0, 0.0);
  walker.radius = 0.4;
  walker.true_radius = 0.15;
  walker.confirmed = walker.dynamic = true;
  out.tracks.push_back(walker);
  tracker::TrackedCircle tentative = walker;  // not confirmed: not handed out as a track
  tentative.id = 8;
  tentative.confirmed = false;
  tentative.center = Vec2(5, 5);
  out.tracks.push_back(tentative);
  tracker::Circle on_walker;  // 0.1 m from the walker's centre < its 0.4 m radius: the walker
  on_walker.center = Vec2(2.1, 1.0);
  on_walker.radius = 0.4;
  tracker::Circle pillar;  // background (known map) circles stay solid: a static circle
  pillar.center = Vec2(4.0, -1.0);
  pillar.radius = 0.3;
  pillar.background = true;
  out.circles = {on_walker, pillar};

  const planner::ObstacleSet set = bench::to_obstacle_set(out);
  REQUIRE(set.segments.size() == 1);
  REQUIRE(set.circles.size() == 2);
  // The walker, reported for the scan 0.1 s ago, is now at 2.0 - 1.0 * 0.1 = 1.9.
  CHECK(set.circles[0].dynamic);
  CHECK(set.circles[0].id == 7);
  CHECK(set.circles[0].center.isApprox(Vec2(1.9, 1.0)));
  CHECK(set.circles[0].velocity.isApprox(Vec2(-1.0, 0.0)));
  CHECK(set.circles[1].center.isApprox(Vec2(4.0, -1.0)));
  CHECK_FALSE(set.circles[1].dynamic);
}

TEST_CASE("stacks: to_obstacle_set hands a static detection whose circle misfits over as its surface hull") {
  tracker::TrackerOutput out;
  tracker::Circle box_corner;  // an L of returns around a box corner at (1, 1), fitted circle r 0.55
  box_corner.center = Vec2(1.2, 1.2);
  box_corner.radius = 0.65;
  box_corner.true_radius = 0.55;
  const Vec2 returns[] = {Vec2(0.5, 1.0), Vec2(0.75, 1.0), Vec2(1.0, 1.0), Vec2(1.0, 1.25), Vec2(1.0, 1.5)};
  for (const Vec2& q : returns) box_corner.surface.p[box_corner.surface.n++] = q;
  tracker::Circle post;  // returns on its own circle (3, 0) r 0.2 at -135, 180 and 135 degrees
  post.center = Vec2(3.0, 0.0);
  post.radius = 0.3;
  post.true_radius = 0.2;
  const double d = 0.2 / std::sqrt(2.0);
  for (const Vec2& q : {Vec2(3.0 - d, -d), Vec2(2.8, 0.0), Vec2(3.0 - d, d)}) post.surface.p[post.surface.n++] = q;
  tracker::Circle unsampled;  // no surface sample: stays a circle
  unsampled.center = Vec2(5.0, 0.0);
  unsampled.radius = 0.2;
  out.circles = {box_corner, post, unsampled};

  const planner::ObstacleSet circles = bench::to_obstacle_set(out);  // the paper's shape
  CHECK(circles.circles.size() == 3);
  CHECK(circles.polygons.empty());

  tracker::TrackerParams::Classification shape;
  shape.static_shape = tracker::StaticShape::surface_hull;
  shape.circle_fit_tolerance = 0.05;
  const planner::ObstacleSet hulls = bench::to_obstacle_set(out, shape);
  // (0.5, 1) is |(-0.7, -0.2)| = 0.73 from the box's centre, 0.18 off its circle: misfit.
  // The post's returns are 0.2 from its centre (to rounding): it fits and stays a circle.
  REQUIRE(hulls.circles.size() == 2);
  CHECK(hulls.circles[0].center.isApprox(Vec2(3.0, 0.0)));
  CHECK(hulls.circles[1].center.isApprox(Vec2(5.0, 0.0)));
  REQUIRE(hulls.polygons.size() == 1);
  // The hull of the L is the CCW triangle (0.5, 1), (1, 1), (1, 1.5): the collinear (0.75, 1)
  // and (1, 1.25) drop out; every vertex is a return, none is the fitted circle's.
  const std::vector<Vec2>& v = hulls.polygons[0].vertices;
  REQUIRE(v.size() == 3);
  CHECK(v[0].isApprox(Vec2(0.5, 1.0)));
  CHECK(v[1].isApprox(Vec2(1.0, 1.0)));
  CHECK(v[2].isApprox(Vec2(1.0, 1.5)));

  shape.circle_fit_tolerance = 0.0;  // always the hull: the post becomes its arc's triangle
  CHECK(bench::to_obstacle_set(out, shape).polygons.size() == 2);
}

TEST_CASE("stacks: scan_end_points skips NaN and cuts no-return beams at the given length") {
  Scan scan;
  scan.angle_min = 0.0;
  scan.angle_increment = M_PI / 2;  // beams at 0, 90 and 180 degrees
  scan.range_min = 0.02;
  scan.range_max = 20.0;
  scan.sensor_pose = {1.0, 2.0, M_PI / 2};  // facing +y
  scan.ranges = {2.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
  std::vector<Vec2> hits, ends;
  bench::scan_end_points(scan, 3.0, hits, ends);
  // Beam 0 points along +y: hit at (1, 2 + 2). Beam 2 points along -y: no return, end 3 m away.
  REQUIRE(hits.size() == 1);
  REQUIRE(ends.size() == 1);
  CHECK(hits[0].isApprox(Vec2(1.0, 4.0)));
  CHECK(ends[0].x() == Approx(1.0).margin(1e-12));
  CHECK(ends[0].y() == Approx(-1.0));
}

namespace {
bench::TrialResult headon_trial(const std::string& method, double speed, std::uint64_t seed) {
  const sim::Scenario s = sim::load_scenario(std::string(SIDESTEP_SOURCE_DIR) + "/scenarios/headon.yaml",
                                             {"obstacles.0.speed=" + std::to_string(speed)});
  bench::TrialRequest req;
  req.scenario = &s;
  req.method = method;
  req.seed = seed;
  return bench::run_trial(req);
}
}  // namespace

TEST_CASE("stacks: proposed completes a head-on trial at 0.8 m/s (seed 1)") {
  // The obstacle (r 0.3 m) drives at the robot at 0.8 m/s; the tracker gives its velocity
  // and the TEB passes it. 10 m at 0.7 m/s take >= 14.3 s; the limit is 30 s.
  const bench::TrialResult r = headon_trial("proposed", 0.8, 1);
  CHECK(r.outcome == bench::Outcome::success);
  CHECK(r.time_to_goal_s > 14.0);
  CHECK(r.time_to_goal_s < 30.0);
  CHECK(r.min_clearance_m > 0.0);
  CHECK(r.mot.gt_objects > 0);  // the moving obstacle was scored
}

TEST_CASE("stacks: direct, which does not avoid, collides with the same head-on obstacle") {
  const bench::TrialResult r = headon_trial("direct", 0.8, 1);
  CHECK(r.outcome == bench::Outcome::collision);
  CHECK(r.collision_with == "obstacle 0");
}

TEST_CASE("stacks: baseline passes a standing obstacle on the line (speed 0)") {
  // Static polygons are all the baseline knows; with a still obstacle that is the truth.
  const bench::TrialResult r = headon_trial("baseline", 0.0, 1);
  CHECK(r.outcome == bench::Outcome::success);
  CHECK(r.mot.gt_objects == 0);  // no tracks: not scored
}
