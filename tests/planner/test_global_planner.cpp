// Tests of the A* global planner on small synthetic maps.
#include <catch2/catch.hpp>

#include <cmath>
#include <utility>

#include "planner/global_planner.hpp"
#include "tests/planner/grid_fixtures.hpp"

using namespace sidestep::planner;

namespace {
OccupancyGrid box_map() { return sidestep::testing::bordered_box_map(); }
void wall_x(OccupancyGrid& g, double x, double y0, double y1) {  // vertical wall one cell wide
  const int ix = static_cast<int>(x / g.resolution);
  for (int iy = static_cast<int>(y0 / g.resolution); iy < static_cast<int>(y1 / g.resolution); ++iy)
    g.occupied[static_cast<std::size_t>(iy) * g.width + ix] = 1;
}
double min_wall_distance(const GlobalPlanner& planner, const std::vector<Vec2>& path) {
  double best = 1e9;
  for (const Vec2& p : path) {
    const int ix = static_cast<int>(std::floor(p.x() / 0.05)), iy = static_cast<int>(std::floor(p.y() / 0.05));
    best = std::min(best, planner.obstacle_distance(ix, iy));
  }
  return best;
}
}  // namespace

TEST_CASE("global_planner finds the shortest way around a wall") {
  // Wall x = 5, y in [0, 4): the only gap is y in [4, 6). From (2, 1) to (8, 1) the
  // shortest collision-free path bends around the wall's top end at (5, 4) plus the
  // inflation 0.177 m: length ~ 2 * hypot(3, 3.18) = 8.74 m (vs 6 m straight). With the
  // clearance cost and 0.05 m cells the path is a little longer; it must stay within
  // 8.6 .. 9.4 m, pass above y = 4, and keep >= the 0.177 m inflation everywhere.
  OccupancyGrid g = box_map();
  wall_x(g, 5.0, 0.0, 4.0);
  GlobalPlannerParams p;
  GlobalPlanner planner(g, p);
  const GlobalPlanResult r = planner.plan({2.0, 1.0}, {8.0, 1.0});
  REQUIRE(r.status == GlobalPlanStatus::ok);
  CHECK(r.path.front().isApprox(Vec2(2.0, 1.0)));
  CHECK(r.path.back().isApprox(Vec2(8.0, 1.0)));
  CHECK(r.length > 8.6);
  CHECK(r.length < 9.4);
  double max_y = 0.0;
  for (const Vec2& q : r.path) max_y = std::max(max_y, q.y());
  CHECK(max_y > 4.0);
  CHECK(min_wall_distance(planner, r.path) >= p.inflation_radius);
  // Spacing: resampled at <= 0.1 m.
  for (std::size_t i = 1; i < r.path.size(); ++i) CHECK((r.path[i] - r.path[i - 1]).norm() <= 0.1 + 1e-9);
}

TEST_CASE("global_planner goes straight on an open map") {
  // No obstacle between (1, 3) and (9, 3): after pruning and smoothing the path is the
  // straight 8 m line (every point within 1 mm of y = 3).
  OccupancyGrid g = box_map();
  GlobalPlanner planner(g);
  const GlobalPlanResult r = planner.plan({1.0, 3.0}, {9.0, 3.0});
  REQUIRE(r.status == GlobalPlanStatus::ok);
  CHECK(r.length == Approx(8.0).margin(1e-6));
  for (const Vec2& q : r.path) CHECK(std::abs(q.y() - 3.0) < 1e-3);
}

TEST_CASE("global_planner reports no path when the goal is walled off") {
  // A full-height wall at x = 5 separates start and goal: no_path, and an empty path.
  OccupancyGrid g = box_map();
  wall_x(g, 5.0, 0.0, 6.0);
  GlobalPlanner planner(g);
  const GlobalPlanResult r = planner.plan({2.0, 1.0}, {8.0, 1.0});
  CHECK(r.status == GlobalPlanStatus::no_path);
  CHECK(r.path.empty());
  // A gap narrower than the robot (0.3 m < 2 * 0.177 m) is closed by the inflation too.
  OccupancyGrid h = box_map();
  wall_x(h, 5.0, 0.0, 3.0);
  wall_x(h, 5.0, 3.3, 6.0);
  GlobalPlanner narrow(h);
  CHECK(narrow.plan({2.0, 1.0}, {8.0, 1.0}).status == GlobalPlanStatus::no_path);
}

TEST_CASE("global_planner rejects blocked start and goal") {
  OccupancyGrid g = box_map();
  wall_x(g, 5.0, 0.0, 4.0);
  GlobalPlanner planner(g);
  CHECK(planner.plan({5.01, 1.0}, {8.0, 1.0}).status == GlobalPlanStatus::start_blocked);
  CHECK(planner.plan({2.0, 1.0}, {5.1, 1.0}).status == GlobalPlanStatus::goal_blocked);   // within inflation
  CHECK(planner.plan({2.0, 1.0}, {50.0, 1.0}).status == GlobalPlanStatus::goal_blocked);  // off the map
  // A start inside the inflation (0.1 m from the wall) is allowed: the robot may be there.
  CHECK(planner.plan({4.85, 1.0}, {8.0, 1.0}).status == GlobalPlanStatus::ok);
}

TEST_CASE("global_planner goal field replans like A*") {
  // Same map as the wall test: the cached Dijkstra field from the goal gives a path of
  // the same cost class (length within 2 % of A*'s, same side of the wall); a second
  // start reuses the field; a walled-off goal gives no_path.
  OccupancyGrid g = box_map();
  wall_x(g, 5.0, 0.0, 4.0);
  GlobalPlanner planner(g);
  const GlobalPlanResult a = planner.plan({2.0, 1.0}, {8.0, 1.0});
  const GlobalPlanResult f = planner.plan_with_goal_field({2.0, 1.0}, {8.0, 1.0});
  REQUIRE(f.status == GlobalPlanStatus::ok);
  CHECK(f.length == Approx(a.length).epsilon(0.02));
  double max_y = 0.0;
  for (const Vec2& q : f.path) max_y = std::max(max_y, q.y());
  CHECK(max_y > 4.0);
  const GlobalPlanResult f2 = planner.plan_with_goal_field({3.0, 2.0}, {8.0, 1.0});
  REQUIRE(f2.status == GlobalPlanStatus::ok);
  CHECK(f2.path.front().isApprox(Vec2(3.0, 2.0)));
  OccupancyGrid h = box_map();
  wall_x(h, 5.0, 0.0, 6.0);
  GlobalPlanner closed(h);
  CHECK(closed.plan_with_goal_field({2.0, 1.0}, {8.0, 1.0}).status == GlobalPlanStatus::no_path);
}

TEST_CASE("global_planner walks a given goal field as it walks its own") {
  // The const walk over compute_goal_field()'s field returns the cached walk's path bit for
  // bit; a field for another goal cell is replaced by this goal's (same path again).
  OccupancyGrid g = box_map();
  wall_x(g, 5.0, 0.0, 4.0);
  GlobalPlanner planner(g);
  const Vec2 start(2.0, 1.0), goal(8.0, 1.0);
  const GlobalPlanResult own = planner.plan_with_goal_field(start, goal);
  const auto field = planner.compute_goal_field(goal);
  REQUIRE(field != nullptr);
  const GlobalPlanResult given = std::as_const(planner).plan_with_goal_field(*field, start, goal);
  REQUIRE(given.status == GlobalPlanStatus::ok);
  CHECK(given.path == own.path);
  CHECK(given.expanded == own.expanded);
  const auto other = planner.compute_goal_field({8.0, 5.0});
  REQUIRE(other != nullptr);
  CHECK(std::as_const(planner).plan_with_goal_field(*other, start, goal).path == own.path);
  // A blocked goal stops at the end-cell test, whatever the field.
  CHECK(std::as_const(planner).plan_with_goal_field(GoalField{}, start, {5.0, 2.0}).status ==
        GlobalPlanStatus::goal_blocked);
}
