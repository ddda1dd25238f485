// Tests of the TEB's wall-crossing rejection: segment/polygon edge intersection, bands
// through a wall are dropped from the candidates and are infeasible.
#include <catch2/catch.hpp>

#include "planner/teb_planner.hpp"

using namespace sidestep::planner;

namespace {

Band straight_band(const std::vector<Vec2>& points) {
  Band band;
  for (const Vec2& p : points) band.poses.push_back({p.x(), p.y(), 0.0});
  band.dts.assign(points.size() - 1, 0.3);
  return band;
}

/// Any edge of any candidate band crosses one of the obstacles' segments or polygon edges.
bool any_candidate_crosses(const TebPlanner& planner, const ObstacleSet& obstacles) {
  for (const Band& band : planner.candidate_bands())
    if (band_crosses_obstacle(band, obstacles, band.size())) return true;
  return false;
}

}  // namespace

TEST_CASE("teb_crossing edge against segments and polygon edges") {
  ObstacleSet wall;
  wall.segments.push_back({Vec2(1.0, -1.0), Vec2(1.0, 1.0)});  // the line x = 1, |y| <= 1
  // (0,0)->(2,0) meets x = 1 at y = 0, inside |y| <= 1: crosses.
  CHECK(edge_crosses_obstacle(Vec2(0.0, 0.0), Vec2(2.0, 0.0), wall));
  // (0,0)->(0.9,0) stops 0.1 m short of the wall.
  CHECK_FALSE(edge_crosses_obstacle(Vec2(0.0, 0.0), Vec2(0.9, 0.0), wall));
  // (0,2)->(2,2) passes above the wall's end (y = 2 > 1).
  CHECK_FALSE(edge_crosses_obstacle(Vec2(0.0, 2.0), Vec2(2.0, 2.0), wall));
  // (0,1)->(2,1) touches the end point (1,1): counted as crossing (conservative).
  CHECK(edge_crosses_obstacle(Vec2(0.0, 1.0), Vec2(2.0, 1.0), wall));

  ObstacleSet box;  // CCW square [1,2] x [-1,1]
  box.polygons.push_back({{Vec2(1.0, -1.0), Vec2(2.0, -1.0), Vec2(2.0, 1.0), Vec2(1.0, 1.0)}});
  // (0,0)->(1.5,0) enters through the left edge x = 1.
  CHECK(edge_crosses_obstacle(Vec2(0.0, 0.0), Vec2(1.5, 0.0), box));
  // (1.5,1.5)->(1.5,0.5) enters through the top edge y = 1 (the closing edge (1,1)->(1,-1) is not it,
  // so this also checks the ring's edges other than the first).
  CHECK(edge_crosses_obstacle(Vec2(1.5, 1.5), Vec2(1.5, 0.5), box));
  // (0,-0.5)->(0.5,1.5) stays left of x = 1.
  CHECK_FALSE(edge_crosses_obstacle(Vec2(0.0, -0.5), Vec2(0.5, 1.5), box));
  ObstacleSet line;  // a two-vertex polygon is one line, no closing edge
  line.polygons.push_back({{Vec2(1.0, -1.0), Vec2(1.0, 1.0)}});
  CHECK(edge_crosses_obstacle(Vec2(0.0, 0.0), Vec2(2.0, 0.0), line));
  ObstacleSet point;  // one vertex: a point, no edge to cross
  point.polygons.push_back({{Vec2(1.0, 0.0)}});
  CHECK_FALSE(edge_crosses_obstacle(Vec2(0.0, 0.0), Vec2(2.0, 0.0), point));
}

TEST_CASE("teb_crossing band_crosses_obstacle counts only the first edges asked for") {
  ObstacleSet wall;
  wall.segments.push_back({Vec2(1.0, -1.0), Vec2(1.0, 1.0)});
  // Edges: (0,0)-(0.5,0) clear, (0.5,0)-(1.5,0) crosses x = 1, (1.5,0)-(2,0) clear.
  const Band band = straight_band({Vec2(0.0, 0.0), Vec2(0.5, 0.0), Vec2(1.5, 0.0), Vec2(2.0, 0.0)});
  CHECK_FALSE(band_crosses_obstacle(band, wall, 1));
  CHECK(band_crosses_obstacle(band, wall, 2));
  CHECK(band_crosses_obstacle(band, wall, 100));  // clamped to the 3 edges
}

TEST_CASE("teb_crossing a wall across the path leaves no feasible band: recovery") {
  // The global path runs straight through a wall the map did not know (x = 1, |y| <= 3):
  // every band from (0,0) to the local goal (3,0) must cross x = 1 within |y| <= 3 unless it
  // bends more than 3 m sideways, which a 3 m band seeded within ~1 m of the path does not.
  ObstacleSet obstacles;
  obstacles.segments.push_back({Vec2(1.0, -3.0), Vec2(1.0, 3.0)});
  const RobotState state{Vec2(0.0, 0.0), 0.0, 0.0, 0.0};
  const std::vector<Vec2> path{Vec2(0.0, 0.0), Vec2(3.0, 0.0)};
  PlannerParams params;
  TebPlanner planner(params);
  const LocalPlan plan = planner.plan(state, path, obstacles);
  CHECK(plan.status == PlanStatus::recovering);
  CHECK(plan.command.v == 0.0);
  CHECK(planner.candidate_bands().empty());  // recovery resets the bands
  // Upstream behaviour (rejection off): the band keeps poses on both sides of the wall and is
  // commanded, which is exactly the defect.
  params.teb.reject_obstacle_crossing_bands = false;
  TebPlanner upstream(params);
  const LocalPlan through = upstream.plan(state, path, obstacles);
  CHECK(through.status == PlanStatus::ok);
  CHECK(any_candidate_crosses(upstream, obstacles));
}

TEST_CASE("teb_crossing a candidate passing behind a wall is rejected") {
  // A small circle on the path at (1.5, 0) spawns a left and a right candidate, shifted by
  // 0.2 + 0.177 + 0.25 + 0.1 = 0.727 m. A wall at y = 0.5 from x = 0.3 to 2.7 (half length 1.2 m >
  // 1 m, so it spawns no class itself) lies between the path and the left detour (0.5 < 0.727): the left seed
  // crosses it. With rejection no kept candidate may cross the wall, nor the commanded band.
  ObstacleSet obstacles;
  CircleObstacle c;
  c.center = Vec2(1.5, 0.0);
  c.radius = 0.2;
  obstacles.circles.push_back(c);
  obstacles.segments.push_back({Vec2(0.3, 0.5), Vec2(2.7, 0.5)});
  const RobotState state{Vec2(0.0, 0.0), 0.0, 0.0, 0.0};
  const std::vector<Vec2> path{Vec2(0.0, 0.0), Vec2(3.0, 0.0)};
  TebPlanner planner;
  for (int cycle = 0; cycle < 3; ++cycle) {
    planner.plan(state, path, obstacles);
    INFO("cycle " << cycle);
    CHECK_FALSE(any_candidate_crosses(planner, obstacles));
  }
  const LocalPlan plan = planner.plan(state, path, obstacles);
  REQUIRE(plan.status == PlanStatus::ok);
  for (std::size_t k = 1; k < plan.trajectory.size(); ++k)  // the commanded band stays below the wall
    CHECK_FALSE(edge_crosses_obstacle(plan.trajectory[k - 1].position, plan.trajectory[k].position, obstacles));
  // Upstream behaviour (rejection off): the left detour through the wall is kept as a candidate.
  PlannerParams params;
  params.teb.reject_obstacle_crossing_bands = false;
  TebPlanner upstream(params);
  upstream.plan(state, path, obstacles);
  CHECK(any_candidate_crosses(upstream, obstacles));
}

namespace {
/// A static map (-1..4 x -3..3 m at 0.05 m) holding one wall: the cell row centred at
/// y = 0.525 for x in [0.3, 2.7].
OccupancyGrid static_wall_map() {
  OccupancyGrid g;
  g.origin = Vec2(-1.0, -3.0);
  g.resolution = 0.05;
  g.width = 100;
  g.height = 120;
  g.occupied.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  for (int ix = 26; ix < 74; ++ix) g.occupied[static_cast<std::size_t>(70) * g.width + ix] = 1;
  return g;
}
/// Some candidate has a pose beyond the wall (y > 0.55 within its x extent).
bool any_candidate_behind_static_wall(const TebPlanner& planner) {
  for (const Band& band : planner.candidate_bands())
    for (const BandPose& p : band.poses)
      if (p.y > 0.55 && p.x > 0.3 && p.x < 2.7) return true;
  return false;
}
}  // namespace

TEST_CASE("teb_crossing a candidate through a wall only the static map holds is rejected") {
  // As above, but the wall y = 0.5 is NOT in the obstacle set (the lidar has not seen it):
  // only the static map knows it. The left detour (shifted 0.727 m) passes behind it. Without
  // a static map that candidate is kept; with set_static_map no kept candidate gets there
  // and the plan stays ok (the right detour remains).
  ObstacleSet obstacles;
  CircleObstacle c;
  c.center = Vec2(1.5, 0.0);
  c.radius = 0.2;
  obstacles.circles.push_back(c);
  const RobotState state{Vec2(0.0, 0.0), 0.0, 0.0, 0.0};
  const std::vector<Vec2> path{Vec2(0.0, 0.0), Vec2(3.0, 0.0)};
  TebPlanner blind;
  blind.plan(state, path, obstacles);
  CHECK(any_candidate_behind_static_wall(blind));
  TebPlanner planner;
  planner.set_static_map(static_wall_map());
  for (int cycle = 0; cycle < 3; ++cycle) {
    const LocalPlan plan = planner.plan(state, path, obstacles);
    INFO("cycle " << cycle);
    CHECK(plan.status == PlanStatus::ok);
    CHECK_FALSE(any_candidate_behind_static_wall(planner));
  }
  // Switched off, the static map changes nothing.
  PlannerParams off;
  off.teb.reject_static_map_crossing_bands = false;
  TebPlanner ignoring(off);
  ignoring.set_static_map(static_wall_map());
  ignoring.plan(state, path, obstacles);
  CHECK(any_candidate_behind_static_wall(ignoring));
}

TEST_CASE("teb_crossing a static wall across every candidate drops none (no stall from the check)") {
  // A static-map wall x = 1.5 (cells ix = 50, all y) cuts every candidate from (0, 0) to
  // (3, 0). Since no candidate stays clear, the check keeps them all: the planner still
  // commands the band (status ok, v > 0), as without a static map.
  OccupancyGrid g = static_wall_map();
  std::fill(g.occupied.begin(), g.occupied.end(), 0);
  for (int iy = 0; iy < g.height; ++iy) g.occupied[static_cast<std::size_t>(iy) * g.width + 50] = 1;
  TebPlanner planner;
  planner.set_static_map(g);
  const LocalPlan plan = planner.plan({Vec2(0.0, 0.0), 0.0, 0.0, 0.0}, {Vec2(0.0, 0.0), Vec2(3.0, 0.0)}, {});
  CHECK(plan.status == PlanStatus::ok);
  CHECK(plan.command.v > 0.0);
  CHECK_FALSE(planner.candidate_bands().empty());
}
