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

TEST_CASE("raytrace clear_ray with cell counts clears the same cells as without") {
  // Every end cell within 60 cells of the start, clipped or not, on three grids: all set
  // (every stretch is walked: checks the stretch's start cell and error term), a sparse
  // random one (most stretches skipped) and all clear. Counts are built once per grid, then
  // the rays run in turn, as in RollingCostmap::update: the grids must match cell for cell.
  const int n = 121, c = 60;
  const double res = 0.05;
  const Vec2 origin(-2.0, 1.0);
  const Vec2 from = origin + Vec2((c + 0.3) * res, (c + 0.6) * res);
  std::vector<std::vector<std::uint8_t>> grids(3, std::vector<std::uint8_t>(static_cast<std::size_t>(n) * n, 0));
  grids[0].assign(grids[0].size(), 1);
  std::srand(7);
  for (auto& v : grids[1]) v = std::rand() % 50 == 0 ? 1 : 0;
  int mismatches = 0, rays = 0;
  for (const double max_len : {1e9, 1.7}) {
    for (const auto& grid : grids) {
      std::vector<std::uint8_t> got = grid, want = grid;
      CellCounts counts;
      counts.build(got, n, n);
      for (int ey = 0; ey < n; ++ey) {
        for (int ex = 0; ex < n; ++ex) {
          const Vec2 to = origin + Vec2((ex + 0.5) * res, (ey + 0.5) * res);
          clear_ray(got, n, n, origin, res, from, to, max_len, counts);
          clear_ray(want, n, n, origin, res, from, to, max_len);
          ++rays;
          // Per ray on the all-set grid (each ray starts from a fresh copy there).
          if (&grid == &grids[0]) {
            if (got != want) ++mismatches;
            got = grid;
            want = grid;
            counts.build(got, n, n);
          }
        }
      }
      if (got != want) ++mismatches;
    }
  }
  CHECK(rays == 2 * 3 * n * n);
  CHECK(mismatches == 0);
}

TEST_CASE("raytrace CellCounts counts the nonzero cells of a box") {
  // 4 x 3 grid, set cells (1, 0), (3, 1), (2, 2): the box x 1..3, y 0..1 holds two of them.
  std::vector<std::uint8_t> g(12, 0);
  g[1] = g[4 + 3] = g[8 + 2] = 1;
  CellCounts counts;
  counts.build(g, 4, 3);
  CHECK(counts.in_box(1, 0, 3, 1) == 2);
  CHECK(counts.in_box(0, 0, 3, 2) == 3);
  CHECK(counts.in_box(0, 1, 1, 2) == 0);
  CHECK(counts.in_box(2, 2, 2, 2) == 1);
  // A random 37 x 23 grid: every box with corners on a 3-cell lattice against a brute count.
  const int w = 37, h = 23;
  std::vector<std::uint8_t> r(static_cast<std::size_t>(w) * h);
  std::srand(3);
  for (auto& v : r) v = std::rand() % 4 == 0 ? 1 : 0;
  counts.build(r, w, h);
  int wrong = 0;
  for (int x0 = 0; x0 < w; x0 += 3)
    for (int y0 = 0; y0 < h; y0 += 3)
      for (int x1 = x0; x1 < w; x1 += 3)
        for (int y1 = y0; y1 < h; y1 += 3) {
          int brute = 0;
          for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) brute += r[static_cast<std::size_t>(y) * w + x];
          if (counts.in_box(x0, y0, x1, y1) != brute) ++wrong;
        }
  CHECK(wrong == 0);
}
