#include "planner/raytrace.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace sidestep::planner {

void clear_ray(std::vector<std::uint8_t>& cells, int width, int height, const Vec2& origin, double resolution,
               const Vec2& from, const Vec2& to, double max_len) {
  Vec2 end = to;
  const double len = (to - from).norm();
  const bool clip = len > max_len;
  if (clip && len > 0.0) end = from + (to - from) * (max_len / len);
  int x0 = static_cast<int>(std::floor((from.x() - origin.x()) / resolution));
  int y0 = static_cast<int>(std::floor((from.y() - origin.y()) / resolution));
  const int x1 = static_cast<int>(std::floor((end.x() - origin.x()) / resolution));
  const int y1 = static_cast<int>(std::floor((end.y() - origin.y()) / resolution));
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int step_x = x0 < x1 ? 1 : -1, step_y = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  const bool inside = x0 >= 0 && y0 >= 0 && x0 < width && y0 < height && x1 >= 0 && y1 >= 0 && x1 < width &&
                      y1 < height;
  if (inside) {
    // Every cell of the line lies in the box of its end cells: the same walk without the
    // per-cell bounds test. The walk steps along the major axis every time, so it reaches
    // the end cell after exactly max(|x1 - x0|, |y1 - y0|) steps (no end test needed).
    std::uint8_t* cell = cells.data() + static_cast<std::ptrdiff_t>(y0) * width + x0;
    const std::ptrdiff_t row_step = static_cast<std::ptrdiff_t>(step_y) * width;
    for (int steps = std::max(dx, -dy); steps > 0; --steps) {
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
    if (clip) *cell = 0;  // the clipped end cell is free space too
    return;
  }
  while (true) {
    const bool last = (x0 == x1 && y0 == y1);
    if (last && !clip) break;
    if (x0 < 0 || y0 < 0 || x0 >= width || y0 >= height) break;
    cells[static_cast<std::size_t>(y0) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x0)] = 0;
    if (last) break;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += step_x;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += step_y;
    }
  }
}

}  // namespace sidestep::planner
