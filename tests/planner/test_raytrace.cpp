// Tests of the clearing ray shared by the rolling costmap and the global obstacle layer.
#include <catch2/catch.hpp>

#include <cstdlib>

#include "planner/raytrace.hpp"

using namespace sidestep::planner;

namespace {
/// The textbook all-octant Bresenham walk from (x0, y0) to (x1, y1), stopping at the end
/// cell, which it leaves set (what clear_ray does for an unclipped ray).
void reference_clear(std::vector<std::uint8_t>& cells, int width, int x0, int y0, int x1, int y1) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  while (!(x0 == x1 && y0 == y1)) {
    cells[static_cast<std::size_t>(y0) * width + x0] = 0;
    const int e2 = 2 * err;
    if (e2 >= dy) { err += dy; x0 += sx; }
    if (e2 <= dx) { err += dx; y0 += sy; }
  }
}
}  // namespace

TEST_CASE("raytrace clear_ray inside the grid clears exactly the Bresenham cells before the end cell") {
  // Every end cell within 40 cells of the start, in all octants: each line's cleared cells
  // must equal the reference walk's, cell for cell (the end cell stays set).
  const int n = 81, c = 40;
  const double res = 0.05;
  const Vec2 origin(-1.0, 2.0);
  std::vector<std::uint8_t> got, want;
  int mismatches = 0;
  for (int ey = 0; ey < n; ++ey) {
    for (int ex = 0; ex < n; ++ex) {
      got.assign(static_cast<std::size_t>(n) * n, 1);
      want = got;
      const Vec2 from = origin + Vec2((c + 0.5) * res, (c + 0.5) * res);
      const Vec2 to = origin + Vec2((ex + 0.5) * res, (ey + 0.5) * res);
      clear_ray(got, n, n, origin, res, from, to, 1e9);
      reference_clear(want, n, c, c, ex, ey);
      if (got != want) ++mismatches;
    }
  }
  CHECK(mismatches == 0);
}
