// Known-map rasterization: the occupancy grid the global planner and tracker receive.
#include <catch2/catch.hpp>

#include <filesystem>
#include <random>

#include "scenario_text.hpp"
#include "sim/world.hpp"

using namespace sidestep;

TEST_CASE("grid marks the wall and leaves free space free") {
  const sim::Scenario s = testing::scenario_from(testing::base_scenario_lines());
  const OccupancyGrid g = sim::rasterize_known_map(s.map);
  // bounds 20 m x 20 m at 0.05 m -> 400 x 400 cells, origin at (-10, -10).
  REQUIRE(g.width == 400);
  REQUIRE(g.height == 400);
  auto at = [&](double x, double y) {
    const int ix = static_cast<int>(std::floor((x - g.origin.x()) / g.resolution));
    const int iy = static_cast<int>(std::floor((y - g.origin.y()) / g.resolution));
    return g.occupied[static_cast<std::size_t>(iy) * g.width + ix];
  };
  CHECK(at(3.01, 0.0) == 1);   // the cell holding x = 3 (centre 3.025, 0.025 from the wall)
  CHECK(at(2.99, 0.0) == 1);   // its neighbour, centre 2.975: 0.025 < half diagonal 0.035
  CHECK(at(2.9, 0.0) == 0);    // 0.075 from the wall
  CHECK(at(3.01, 5.5) == 0);   // past the wall's end (y = 5)
  CHECK(at(0.0, 0.0) == 0);
}

TEST_CASE("grid of the Z map keeps the three legs free and the route connected") {
  const sim::Scenario s = sim::load_scenario(std::filesystem::path(SIDESTEP_SOURCE_DIR) / "scenarios/zshape3.yaml");
  const OccupancyGrid g = sim::rasterize_known_map(s.map);
  auto free_at = [&](const sim::Vec2& p) {
    const int ix = static_cast<int>(std::floor((p.x() - g.origin.x()) / g.resolution));
    const int iy = static_cast<int>(std::floor((p.y() - g.origin.y()) / g.resolution));
    return g.occupied[static_cast<std::size_t>(iy) * g.width + ix] == 0;
  };
  // Every point of the 22 m centre line start -> goals is free (sampled every 5 cm).
  std::vector<sim::Vec2> route = {sim::Vec2(s.robot.start.x, s.robot.start.y)};
  for (const auto& p : s.goals.points) route.push_back(p);
  int checked = 0;
  for (std::size_t i = 0; i + 1 < route.size(); ++i)
    for (double t = 0; t <= 1.0; t += 0.005, ++checked) CHECK(free_at(route[i] + t * (route[i + 1] - route[i])));
  CHECK(checked > 400);
  CHECK_FALSE(free_at({3.0, 9.5}));  // the top leg's upper wall
}
