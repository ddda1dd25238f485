#include "sim/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sidestep::sim {

std::vector<Vec2> BoxShape::corners() const {
  const double c = std::cos(angle), s = std::sin(angle);
  const double hx = 0.5 * size.x(), hy = 0.5 * size.y();
  const Vec2 local[4] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  std::vector<Vec2> out;
  out.reserve(4);
  for (const Vec2& q : local) out.emplace_back(center.x() + c * q.x() - s * q.y(), center.y() + s * q.x() + c * q.y());
  return out;
}

double distance_to_convex_polygon(const Vec2& p, const std::vector<Vec2>& corners) {
  bool inside = true;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Vec2& a = corners[i];
    const Vec2& b = corners[(i + 1) % corners.size()];
    const Vec2 e = b - a, d = p - a;
    if (e.x() * d.y() - e.y() * d.x() < 0.0) inside = false;  // right of a CCW edge: outside
    best = std::min(best, distance_to_segment(p, a, b));
  }
  return inside ? 0.0 : best;
}

double distance_to_disc(const Vec2& p, const Vec2& center, double radius) {
  return std::max(0.0, (p - center).norm() - radius);
}

double distance_to_map(const Vec2& p, const MapSpec& map) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& wall : map.walls)
    for (std::size_t i = 0; i + 1 < wall.size(); ++i) best = std::min(best, distance_to_segment(p, wall[i], wall[i + 1]));
  for (const auto& box : map.boxes) best = std::min(best, distance_to_convex_polygon(p, box.corners()));
  for (const auto& c : map.circles) best = std::min(best, distance_to_disc(p, c.center, c.radius));
  return best;
}

Vec2 point_along(const std::vector<Vec2>& points, double s) {
  if (points.size() == 1 || s <= 0.0) return points.front();
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double len = (points[i + 1] - points[i]).norm();
    if (s <= len && len > 0.0) return points[i] + (s / len) * (points[i + 1] - points[i]);
    s -= len;
  }
  return points.back();
}

double polyline_length(const std::vector<Vec2>& points) {
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) total += (points[i + 1] - points[i]).norm();
  return total;
}

}  // namespace sidestep::sim
