#include "tracker/background.hpp"

#include <algorithm>
#include <cmath>

namespace sidestep::tracker {

bool on_background(const OccupancyGrid& map, const Vec2& q, double tolerance) {
  if (map.width <= 0 || map.height <= 0 || !(map.resolution > 0.0) || !q.allFinite()) return false;
  if (map.occupied.size() < static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height)) return false;
  const double res = map.resolution;
  const double fx = (q.x() - map.origin.x()) / res;
  const double fy = (q.y() - map.origin.y()) / res;
  const double reach = tolerance / res;
  const int x0 = std::max(0, static_cast<int>(std::floor(fx - reach)));
  const int x1 = std::min(map.width - 1, static_cast<int>(std::floor(fx + reach)));
  const int y0 = std::max(0, static_cast<int>(std::floor(fy - reach)));
  const int y1 = std::min(map.height - 1, static_cast<int>(std::floor(fy + reach)));
  const double tol2 = tolerance * tolerance;
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      if (map.occupied[static_cast<std::size_t>(iy) * static_cast<std::size_t>(map.width) + static_cast<std::size_t>(ix)] == 0) continue;
      // Distance from q to the cell square [ix, ix+1) x [iy, iy+1) in metres.
      const double dx = std::max({0.0, ix - fx, fx - (ix + 1)}) * res;
      const double dy = std::max({0.0, iy - fy, fy - (iy + 1)}) * res;
      if (dx * dx + dy * dy <= tol2) return true;
    }
  }
  return false;
}

bool is_background(const OccupancyGrid& map, const std::vector<Vec2>& world_points,
                   const TrackerParams::Background& p) {
  if (world_points.empty() || map.width <= 0 || map.height <= 0) return false;
  int on = 0;
  for (const Vec2& q : world_points) on += on_background(map, q, p.tolerance) ? 1 : 0;
  return static_cast<double>(on) >= p.min_fraction * static_cast<double>(world_points.size());
}

}  // namespace sidestep::tracker
