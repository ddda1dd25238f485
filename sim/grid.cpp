// Rasterizing the known map into the occupancy grid the global planner and the tracker use.
#include <cmath>

#include "sim/geometry.hpp"
#include "sim/world.hpp"

namespace sidestep::sim {

OccupancyGrid rasterize_known_map(const MapSpec& map) {
  OccupancyGrid g;
  g.origin = map.bounds_min;
  g.resolution = map.grid_resolution;
  g.width = static_cast<int>(std::ceil((map.bounds_max.x() - map.bounds_min.x()) / g.resolution - 1e-9));
  g.height = static_cast<int>(std::ceil((map.bounds_max.y() - map.bounds_min.y()) / g.resolution - 1e-9));
  g.occupied.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), 0);
  // A cell is occupied when its centre is within half a cell diagonal of a shape: thin
  // walls then stay 4-connected at any angle, so no path slips diagonally through them.
  const double reach = g.resolution * std::sqrt(0.5);
  auto mark = [&](Vec2 lo, Vec2 hi, auto&& distance) {
    const int x0 = std::max(0, static_cast<int>(std::floor((lo.x() - reach - g.origin.x()) / g.resolution)));
    const int y0 = std::max(0, static_cast<int>(std::floor((lo.y() - reach - g.origin.y()) / g.resolution)));
    const int x1 = std::min(g.width - 1, static_cast<int>(std::floor((hi.x() + reach - g.origin.x()) / g.resolution)));
    const int y1 = std::min(g.height - 1, static_cast<int>(std::floor((hi.y() + reach - g.origin.y()) / g.resolution)));
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix) {
        const Vec2 c = g.origin + g.resolution * Vec2(ix + 0.5, iy + 0.5);
        if (distance(c) <= reach) g.occupied[static_cast<std::size_t>(iy) * g.width + ix] = 1;
      }
  };
  for (const auto& wall : map.walls)
    for (std::size_t i = 0; i + 1 < wall.size(); ++i) {
      const Vec2 a = wall[i], b = wall[i + 1];
      mark(a.cwiseMin(b), a.cwiseMax(b), [&](const Vec2& c) { return distance_to_segment(c, a, b); });
    }
  for (const auto& box : map.boxes) {
    const auto corners = box.corners();
    Vec2 lo = corners[0], hi = corners[0];
    for (const auto& q : corners) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    mark(lo, hi, [&](const Vec2& c) { return distance_to_convex_polygon(c, corners); });
  }
  for (const auto& circle : map.circles) {
    const Vec2 r(circle.radius, circle.radius);
    mark(circle.center - r, circle.center + r, [&](const Vec2& c) { return distance_to_disc(c, circle.center, circle.radius); });
  }
  return g;
}

}  // namespace sidestep::sim
