// Tests of the global costmap's obstacle layer and of planning over known map + sensed cells.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "planner/global_planner.hpp"
#include "planner/obstacle_layer.hpp"
#include "planner/raytrace.hpp"
#include "tests/planner/grid_fixtures.hpp"

using namespace sidestep::planner;

namespace {
OccupancyGrid open_map() { return sidestep::testing::bordered_box_map(); }
int cell(const OccupancyGrid& g, double x, double y) {
  return static_cast<int>(std::floor(y / g.resolution)) * g.width + static_cast<int>(std::floor(x / g.resolution));
}
/// Cells of a vertical sensed wall x = x0, y in [y0, y1).
std::vector<int> sensed_wall(const OccupancyGrid& g, double x0, double y0, double y1) {
  std::vector<int> cells;
  for (double y = y0 + 0.025; y < y1; y += g.resolution) cells.push_back(cell(g, x0, y));
  return cells;
}
double max_y(const std::vector<Vec2>& path) {
  double m = -1e9;
  for (const Vec2& q : path) m = std::max(m, q.y());
  return m;
}
}  // namespace

TEST_CASE("obstacle_layer marks hits within obstacle_range and clears them by ray tracing") {
  // Sensor at (1, 3). A hit at (3, 3) (2 m < obstacle_range 2.5) is marked in cell (60, 60);
  // a hit at (4.5, 3) (3.5 m) is beyond obstacle_range: not marked. A later scan whose beam
  // passes through (3, 3) and returns at (3.8, 3) (2.8 m: beyond obstacle_range, so not
  // marked itself, but within raytrace_range 3.0 of clearing) clears cell (60, 60).
  const OccupancyGrid g = open_map();
  GlobalPlannerParams p;
  ObstacleLayer layer(g, p);
  layer.update({1.0, 3.0}, {{3.0, 3.0}, {4.5, 3.0}});
  CHECK(layer.marked(60, 60));
  CHECK_FALSE(layer.marked(90, 60));
  REQUIRE(layer.marked_cells() == std::vector<int>{60 * 200 + 60});
  layer.update({1.0, 3.0}, {{3.8, 3.0}});
  CHECK_FALSE(layer.marked(60, 60));
  CHECK(layer.marked_cells().empty());
  // A beam ending beyond raytrace_range (clipped at 3 m, x = 4) does not clear a mark at 4.5 m:
  // mark (4.5, 3) from closer, then trace from (1, 3) to (5.5, 3).
  layer.update({2.5, 3.0}, {{4.5, 3.0}});
  REQUIRE(layer.marked(90, 60));
  layer.update({1.0, 3.0}, {{5.5, 3.0}});
  CHECK(layer.marked(90, 60));
  // Non-finite input is ignored, never a crash.
  layer.update({std::nan(""), 3.0}, {{3.0, 3.0}});
  layer.update({1.0, 3.0}, {{std::nan(""), 1.0}});
  CHECK(layer.marked(90, 60));
}

TEST_CASE("obstacle_layer sensed cells steer the global path and can be taken back") {
  // Sensed wall x = 5, y in [0, 4): the only way from (2, 1) to (8, 1) bends above y = 4
  // (as the known wall in test_global_planner.cpp: length 8.6 .. 9.4 m). Without it the
  // path is the straight 6 m line. Replacing the set with an empty one restores exactly the
  // known-map distances and the straight path; a full-height sensed wall gives no_path.
  const OccupancyGrid g = open_map();
  GlobalPlanner planner(g);
  const GlobalPlanResult straight = planner.plan({2.0, 1.0}, {8.0, 1.0});
  REQUIRE(straight.status == GlobalPlanStatus::ok);
  CHECK(straight.length == Approx(6.0).margin(1e-6));
  const double d_before = planner.obstacle_distance(95, 20);  // 0.25 m left of the wall line, y = 1
  planner.set_sensed_cells(sensed_wall(g, 5.0, 0.0, 4.0));
  CHECK(planner.sensed_cell_count() == 79);  // 80 cells iy 0..79, iy 0 is the known border wall
  CHECK(planner.obstacle_distance(95, 20) == Approx(0.25).margin(1e-6));  // 5 cells from the wall cell
  const GlobalPlanResult around = planner.plan({2.0, 1.0}, {8.0, 1.0});
  REQUIRE(around.status == GlobalPlanStatus::ok);
  CHECK(around.length > 8.6);
  CHECK(around.length < 9.4);
  CHECK(max_y(around.path) > 4.0);
  // The goal field is dropped with the change: it must route around too.
  const GlobalPlanResult field = planner.plan_with_goal_field({2.0, 1.0}, {8.0, 1.0});
  REQUIRE(field.status == GlobalPlanStatus::ok);
  CHECK(max_y(field.path) > 4.0);
  planner.set_sensed_cells({});
  CHECK(planner.sensed_cell_count() == 0);
  CHECK(planner.obstacle_distance(95, 20) == d_before);
  CHECK(planner.plan({2.0, 1.0}, {8.0, 1.0}).length == Approx(6.0).margin(1e-6));
  planner.set_sensed_cells(sensed_wall(g, 5.0, 0.0, 6.0));
  CHECK(planner.plan({2.0, 1.0}, {8.0, 1.0}).status == GlobalPlanStatus::no_path);
  // Known-map cells and out-of-range indices are not counted as sensed.
  planner.set_sensed_cells({0, -5, 200 * 120 + 7});
  CHECK(planner.sensed_cell_count() == 0);
}

TEST_CASE("obstacle_layer guided A* over sensed cells matches plain A* with fewer expansions") {
  // Known wall x = 5, y in [0, 4) (path bends above it); sensed wall x = 7, y in [2, 6)
  // (path must then come back below it). The known map's goal field is a lower bound of the
  // costs with the sensed wall, so A* guided by it finds a path of the same cost as octile
  // A* (lengths within 1 %, the same cells up to equal-cost ties) while expanding fewer cells
  // (octile A* floods the pocket left of the known wall). A field of the wrong size falls
  // back to octile A*: identical result.
  OccupancyGrid g = open_map();
  for (int iy = 0; iy < 80; ++iy) g.occupied[static_cast<std::size_t>(iy) * g.width + 100] = 1;
  GlobalPlanner known(g);
  GlobalPlanner sensed(g);
  REQUIRE(known.plan_with_goal_field({2.0, 1.0}, {9.0, 1.0}).status == GlobalPlanStatus::ok);
  sensed.set_sensed_cells(sensed_wall(g, 7.0, 2.0, 6.0));
  const GlobalPlanResult plain = sensed.plan({2.0, 1.0}, {9.0, 1.0});
  const GlobalPlanResult guided = sensed.plan_guided({2.0, 1.0}, {9.0, 1.0}, known.goal_field());
  REQUIRE(plain.status == GlobalPlanStatus::ok);
  REQUIRE(guided.status == GlobalPlanStatus::ok);
  CHECK(guided.length == Approx(plain.length).epsilon(0.01));
  CHECK(max_y(guided.path) > 4.0);
  double y_at_7 = 1e9;  // where the path crosses x = 7: below the sensed wall's end y = 2
  for (const Vec2& q : guided.path)
    if (std::abs(q.x() - 7.0) < 0.06) y_at_7 = std::min(y_at_7, q.y());
  CHECK(y_at_7 < 2.0);
  CHECK(guided.expanded < plain.expanded);
  const GlobalPlanResult fallback = sensed.plan_guided({2.0, 1.0}, {9.0, 1.0}, std::vector<double>(3, 0.0));
  CHECK(fallback.length == plain.length);
  CHECK(fallback.expanded == plain.expanded);
}

namespace {
/// Marked cells after each of 200 scans, against costmap_2d's order with every ray traced
/// (clear_ray), then every hit within obstacle_range marked. A sensor wanders the 10 m x 6 m
/// map casting `rays` rays a scan to a random scatter of hits: `near_share` of them within
/// obstacle_range (marked), the rest beyond it (clearing only; some off the map). Returns
/// the largest number of marks seen.
std::size_t check_against_every_ray(int rays, double near_share) {
  const OccupancyGrid g = open_map();
  GlobalPlannerParams p;
  ObstacleLayer layer(g, p);
  std::vector<std::uint8_t> reference(g.occupied.size(), 0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Vec2 sensor(5.0, 3.0);
  std::size_t most = 0;
  for (int scan = 0; scan < 200; ++scan) {
    sensor += Vec2(unit(rng) - 0.5, unit(rng) - 0.5) * 0.3;
    sensor = sensor.cwiseMax(Vec2(0.5, 0.5)).cwiseMin(Vec2(9.5, 5.5));
    std::vector<Vec2> hits;
    for (int i = 0; i < rays; ++i) {
      const double a = 2.0 * std::numbers::pi * i / rays;
      const double r = unit(rng) < near_share ? 0.3 + 2.2 * unit(rng) : 2.6 + 3.4 * unit(rng);
      hits.push_back(sensor + r * Vec2(std::cos(a), std::sin(a)));
    }
    layer.update(sensor, hits);
    for (const Vec2& h : hits) clear_ray(reference, g.width, g.height, g.origin, g.resolution, sensor, h, p.raytrace_range);
    std::vector<int> expected;
    for (const Vec2& h : hits) {
      if ((h - sensor).norm() > p.obstacle_range || h.x() < 0.0 || h.y() < 0.0 || h.x() >= 10.0 || h.y() >= 6.0) continue;
      reference[static_cast<std::size_t>(cell(g, h.x(), h.y()))] = 1;
    }
    for (std::size_t j = 0; j < reference.size(); ++j)
      if (reference[j]) expected.push_back(static_cast<int>(j));
    INFO("scan " << scan);
    REQUIRE(layer.marked_cells() == expected);
    most = std::max(most, expected.size());
  }
  return most;
}
}  // namespace

TEST_CASE("obstacle_layer skips only rays that cannot clear a mark: same cells as tracing every ray") {
  // One hit in ten marked: ~36 marks a scan at most a few hundred, so most rays pass no
  // mark's bearing cone and are skipped.
  CHECK(check_against_every_ray(360, 0.1) > 36);
}

TEST_CASE("obstacle_layer past kMaxCones marks traces every ray: same cells") {
  // 720 rays, six hits in ten marked (~430 a scan, up to ~520): past 400 marks (kMaxCones)
  // the bearing cones are not built and every ray is traced.
  CHECK(check_against_every_ray(720, 0.6) > 450);
}
