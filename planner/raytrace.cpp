#include "planner/raytrace.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace sidestep::planner {

void CellCounts::build(const std::vector<std::uint8_t>& cells, int width, int height) {
  stride_ = width + 1;
  sums_.resize(static_cast<std::size_t>(stride_) * static_cast<std::size_t>(height + 1));
  std::fill(sums_.begin(), sums_.begin() + stride_, 0);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = cells.data() + static_cast<std::ptrdiff_t>(y) * width;
    const int* above = sums_.data() + static_cast<std::ptrdiff_t>(y) * stride_;
    int* out = sums_.data() + static_cast<std::ptrdiff_t>(y + 1) * stride_;
    out[0] = 0;
    // Most rows are empty: test eight cells at a time, copy the row above when all are 0.
    int x = 0;
    for (; x + 8 <= width; x += 8) {
      std::uint64_t word;
      std::memcpy(&word, row + x, sizeof word);
      if (word != 0) break;
    }
    if (x + 8 > width) x = std::find_if(row + x, row + width, [](std::uint8_t v) { return v != 0; }) - row;
    if (x == width) {
      std::copy(above + 1, above + stride_, out + 1);
      continue;
    }
    int run = 0;
    for (int i = 0; i < width; ++i) {
      run += row[i] != 0 ? 1 : 0;
      out[i + 1] = above[i + 1] + run;
    }
  }
}

int CellCounts::in_box(int x0, int y0, int x1, int y1) const {
  const int* lo = sums_.data() + static_cast<std::ptrdiff_t>(y0) * stride_;
  const int* hi = sums_.data() + static_cast<std::ptrdiff_t>(y1 + 1) * stride_;
  return hi[x1 + 1] - hi[x0] - lo[x1 + 1] + lo[x0];
}

namespace {

/// A ray's end cells (the end clipped at max_len) and its Bresenham set-up.
struct RayCells {
  int x0, y0, x1, y1;
  int dx, dy;          ///< |x1 - x0|, -|y1 - y0|
  int step_x, step_y;
  bool clip;           ///< the ray was clipped: its end cell is free space
  bool inside;         ///< both end cells in the grid (so every cell of the line is)
};

RayCells ray_cells(int width, int height, const Vec2& origin, double resolution, const Vec2& from, const Vec2& to,
                   double max_len) {
  RayCells r{};
  Vec2 end = to;
  const double len = (to - from).norm();
  r.clip = len > max_len;
  if (r.clip && len > 0.0) end = from + (to - from) * (max_len / len);
  r.x0 = static_cast<int>(std::floor((from.x() - origin.x()) / resolution));
  r.y0 = static_cast<int>(std::floor((from.y() - origin.y()) / resolution));
  r.x1 = static_cast<int>(std::floor((end.x() - origin.x()) / resolution));
  r.y1 = static_cast<int>(std::floor((end.y() - origin.y()) / resolution));
  r.dx = std::abs(r.x1 - r.x0);
  r.dy = -std::abs(r.y1 - r.y0);
  r.step_x = r.x0 < r.x1 ? 1 : -1;
  r.step_y = r.y0 < r.y1 ? 1 : -1;
  r.inside = r.x0 >= 0 && r.y0 >= 0 && r.x0 < width && r.y0 < height && r.x1 >= 0 && r.y1 >= 0 && r.x1 < width &&
             r.y1 < height;
  return r;
}

/// Walks `steps` Bresenham steps from `cell` with error term `err`, zeroing each cell left.
std::uint8_t* walk(std::uint8_t* cell, int& err, int steps, int dx, int dy, int step_x, std::ptrdiff_t row_step) {
  for (; steps > 0; --steps) {
    *cell = 0;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      cell += step_x;
    }
    if (e2 <= dx) {
      err += dx;
      cell += row_step;
    }
  }
  return cell;
}

/// The walk outside the fast path: bounds test per cell, stops where the line leaves the grid.
void walk_clipped_to_grid(std::vector<std::uint8_t>& cells, int width, int height, RayCells r) {
  int err = r.dx + r.dy;
  while (true) {
    const bool last = (r.x0 == r.x1 && r.y0 == r.y1);
    if (last && !r.clip) break;
    if (r.x0 < 0 || r.y0 < 0 || r.x0 >= width || r.y0 >= height) break;
    cells[static_cast<std::size_t>(r.y0) * static_cast<std::size_t>(width) + static_cast<std::size_t>(r.x0)] = 0;
    if (last) break;
    const int e2 = 2 * err;
    if (e2 >= r.dy) {
      err += r.dy;
      r.x0 += r.step_x;
    }
    if (e2 <= r.dx) {
      err += r.dx;
      r.y0 += r.step_y;
    }
  }
}

}  // namespace

void clear_ray(std::vector<std::uint8_t>& cells, int width, int height, const Vec2& origin, double resolution,
               const Vec2& from, const Vec2& to, double max_len) {
  const RayCells r = ray_cells(width, height, origin, resolution, from, to, max_len);
  if (!r.inside) return walk_clipped_to_grid(cells, width, height, r);
  // Every cell of the line lies in the box of its end cells: the same walk without the
  // per-cell bounds test. The walk steps along the major axis every time, so it reaches
  // the end cell after exactly max(|x1 - x0|, |y1 - y0|) steps (no end test needed).
  std::uint8_t* cell = cells.data() + static_cast<std::ptrdiff_t>(r.y0) * width + r.x0;
  int err = r.dx + r.dy;
  cell = walk(cell, err, std::max(r.dx, -r.dy), r.dx, r.dy, r.step_x, static_cast<std::ptrdiff_t>(r.step_y) * width);
  if (r.clip) *cell = 0;  // the clipped end cell is free space too
}

void clear_ray(std::vector<std::uint8_t>& cells, int width, int height, const Vec2& origin, double resolution,
               const Vec2& from, const Vec2& to, double max_len, const CellCounts& counts) {
  const RayCells r = ray_cells(width, height, origin, resolution, from, to, max_len);
  if (!r.inside) return walk_clipped_to_grid(cells, width, height, r);
  // The walk in stretches of kStretch steps. After k steps the major coordinate has moved k
  // cells and the minor one m(k) = floor((2 minor k + major) / (2 major)) cells (the walk's
  // error term is then dx + dy + (x moves) dy + (y moves) dx; tests/planner/test_raytrace.cpp
  // checks both against the walk for every line within 60 cells). Both coordinates are
  // monotone, so a stretch's cells lie in the box of its first and last cell: a box the
  // counts show empty is skipped, the others are walked from their first cell.
  constexpr int kStretch = 32;
  const int major = std::max(r.dx, -r.dy), minor = std::min(r.dx, -r.dy);
  const bool x_major = r.dx >= -r.dy;
  const std::ptrdiff_t row_step = static_cast<std::ptrdiff_t>(r.step_y) * width;
  auto minor_moves = [&](int k) { return (2 * minor * k + major) / (2 * major); };  // major > 0 inside the loop
  auto corner = [&](int k, int m, int& x, int& y) {
    x = r.x0 + r.step_x * (x_major ? k : m);
    y = r.y0 + r.step_y * (x_major ? m : k);
  };
  int m_before = 0;  // minor moves before the stretch's first step: m(k0) is this or one more
  for (int k0 = 0; k0 < major; k0 += kStretch) {
    const int k1 = std::min(major, k0 + kStretch) - 1;  // the stretch's last step
    const int m1 = minor_moves(k1);
    int ax, ay, bx, by;
    corner(k0, m_before, ax, ay);  // a box that may hold one more minor row: still a bound
    corner(k1, m1, bx, by);
    const int previous = m_before;
    m_before = m1;
    if (counts.in_box(std::min(ax, bx), std::min(ay, by), std::max(ax, bx), std::max(ay, by)) == 0) continue;
    const int m0 = k0 == 0 ? 0 : (previous == m1 ? m1 : minor_moves(k0));
    corner(k0, m0, ax, ay);
    const int moves_x = x_major ? k0 : m0, moves_y = x_major ? m0 : k0;
    int err = r.dx + r.dy + moves_x * r.dy + moves_y * r.dx;
    walk(cells.data() + static_cast<std::ptrdiff_t>(ay) * width + ax, err, k1 - k0 + 1, r.dx, r.dy, r.step_x, row_step);
  }
  if (r.clip) cells[static_cast<std::size_t>(r.y1) * width + r.x1] = 0;  // the clipped end cell is free space too
}

}  // namespace sidestep::planner
