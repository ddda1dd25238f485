#include "planner/distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry.hpp"

namespace sidestep::planner {

namespace {
PointDistance from_offset(const Vec2& offset, double shift) {
  const OffsetDistance o = offset_distance(offset, shift);
  return {o.distance(), o.gradient()};
}
}  // namespace

PointDistance distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  return from_offset(p - closest_point_on_segment(p, a, b), 0.0);
}

PointDistance distance_to_circle(const Vec2& p, const Vec2& center, double radius) {
  return from_offset(p - center, radius);
}

ObstacleOffset polygon_offset(const Vec2& p, const std::vector<Vec2>& v) {
  const std::size_t n = v.size();
  if (n == 0) return {{Vec2::Zero(), std::numeric_limits<double>::infinity(), 0.0}, false};
  if (n == 1) return {offset_distance(p - v[0], 0.0), false};
  if (n == 2) return {offset_distance(p - closest_point_on_segment(p, v[0], v[1]), 0.0), false};
  // The nearest edge's offset; its gradient is built once, for the winner.
  OffsetDistance nearest{Vec2::Zero(), std::numeric_limits<double>::infinity(), 0.0};
  bool inside = true;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    const Vec2 ab = b - a;
    const Vec2 ap = p - a;
    if (ab.x() * ap.y() - ab.y() * ap.x() < 0.0) inside = false;  // right of a CCW edge
    const OffsetDistance d = offset_distance(p - closest_point_on_segment(p, a, b), 0.0);
    if (d.distance() < nearest.distance()) nearest = d;
  }
  return {nearest, inside};  // inside: the gradient points outward from the nearest edge
}

bool polygon_distance_is_lipschitz(const std::vector<Vec2>& v, double min_width) {
  const std::size_t n = v.size();
  if (n <= 2) return true;
  bool any_edge = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2 ab = v[(i + 1) % n] - a;
    const double length = ab.norm();
    if (length == 0.0) continue;
    any_edge = true;
    double widest = 0.0;
    for (const Vec2& q : v) {
      const Vec2 aq = q - a;
      const double cross = ab.x() * aq.y() - ab.y() * aq.x();  // polygon_offset's side test
      if (cross < 0.0) return false;
      widest = std::max(widest, cross);
    }
    if (!(widest >= min_width * length)) return false;
  }
  return any_edge;
}

PointDistance distance_to_polygon(const Vec2& p, const std::vector<Vec2>& v) {
  const ObstacleOffset o = polygon_offset(p, v);
  return {o.distance(), o.gradient()};
}

double min_clearance(const Vec2& p, double robot_radius, const ObstacleSet& obstacles, double t,
                     bool predict_dynamic) {
  // The distances of distance_to_circle / distance_to_segment / distance_to_polygon, without
  // their gradients.
  double best = std::numeric_limits<double>::infinity();
  for (const CircleObstacle& c : obstacles.circles) {
    const Vec2 center = (predict_dynamic && c.dynamic) ? Vec2(c.center + c.velocity * t) : c.center;
    best = std::min(best, offset_distance(p - center, c.radius).distance());
  }
  for (const SegmentObstacle& s : obstacles.segments)
    best = std::min(best, offset_distance(p - closest_point_on_segment(p, s.first_point, s.last_point), 0.0).distance());
  for (const PolygonObstacle& poly : obstacles.polygons)
    best = std::min(best, polygon_offset(p, poly.vertices).distance());
  return best - robot_radius;
}

std::vector<float> capped_distance_field(const OccupancyGrid& map, double cap) {
  const int w = map.width, h = map.height;
  const double res = map.resolution;
  std::vector<float> dist(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), static_cast<float>(cap));
  const int rc = static_cast<int>(std::ceil(cap / res));
  const int side = 2 * rc + 1;
  std::vector<float> disc(static_cast<std::size_t>(side) * static_cast<std::size_t>(side));  // the stamp, once
  for (int dy = -rc; dy <= rc; ++dy)
    for (int dx = -rc; dx <= rc; ++dx)
      disc[static_cast<std::size_t>(dy + rc) * side + (dx + rc)] = static_cast<float>(std::sqrt(double(dx * dx + dy * dy)) * res);
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      if (!map.is_occupied(ix, iy)) continue;
      dist[static_cast<std::size_t>(iy) * w + ix] = 0.0f;
      const bool boundary = !map.is_occupied(ix + 1, iy) || !map.is_occupied(ix - 1, iy) ||
                            !map.is_occupied(ix, iy + 1) || !map.is_occupied(ix, iy - 1);
      if (!boundary) continue;
      // A minimum over stamps: the order of cells and stamps does not change the field.
      const int x0 = std::max(0, ix - rc), x1 = std::min(w - 1, ix + rc);
      for (int jy = std::max(0, iy - rc); jy <= std::min(h - 1, iy + rc); ++jy) {
        const float* stamp = disc.data() + static_cast<std::size_t>(jy - iy + rc) * side + (x0 - ix + rc);
        float* cell = dist.data() + static_cast<std::size_t>(jy) * w + x0;
        for (int k = 0; k <= x1 - x0; ++k) cell[k] = std::min(cell[k], stamp[k]);
      }
    }
  }
  return dist;
}

}  // namespace sidestep::planner
