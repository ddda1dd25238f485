#include <catch2/catch.hpp>

#include "tracker/background.hpp"

using namespace sidestep::tracker;

namespace {
/// 10 x 10 cells of 0.1 m from (0, 0); column ix = 5 (x in [0.5, 0.6)) is a wall.
OccupancyGrid wall_map() {
  OccupancyGrid m;
  m.origin = Vec2(0, 0);
  m.resolution = 0.1;
  m.width = 10;
  m.height = 10;
  m.occupied.assign(100, 0);
  for (int iy = 0; iy < 10; ++iy) m.occupied[static_cast<std::size_t>(iy * 10 + 5)] = 1;
  return m;
}
}  // namespace

TEST_CASE("background: on_background within the tolerance of an occupied cell") {
  const OccupancyGrid m = wall_map();
  CHECK(on_background(m, Vec2(0.55, 0.5), 0.1));   // inside the wall cell
  CHECK(on_background(m, Vec2(0.42, 0.5), 0.1));   // 0.08 m from x = 0.5
  CHECK_FALSE(on_background(m, Vec2(0.35, 0.5), 0.1));  // 0.15 m away
  CHECK_FALSE(on_background(m, Vec2(5.0, 5.0), 0.1));   // outside the map: unknown, not background
}

TEST_CASE("background: is_background by the share of points on structure") {
  const OccupancyGrid m = wall_map();
  TrackerParams::Background p;  // tolerance 0.1, min_fraction 0.5
  // 2 of 3 points on the wall: 0.67 >= 0.5.
  CHECK(is_background(m, {Vec2(0.55, 0.2), Vec2(0.55, 0.3), Vec2(0.2, 0.3)}, p));
  // 1 of 3: 0.33 < 0.5 (a person standing next to the wall).
  CHECK_FALSE(is_background(m, {Vec2(0.55, 0.2), Vec2(0.2, 0.3), Vec2(0.1, 0.3)}, p));
  CHECK_FALSE(is_background(OccupancyGrid{}, {Vec2(0.55, 0.2)}, p));  // no map
}
