#include "sim/motion.hpp"

#include <cmath>

#include "sim/geometry.hpp"

namespace sidestep::sim {

RoutePoint route_point(const std::vector<Vec2>& points, PathEnd at_end, double s) {
  RoutePoint out;
  out.position = points.front();
  if (points.size() < 2) return out;
  std::vector<Vec2> path = points;
  if (at_end == PathEnd::loop) path.push_back(points.front());
  const double total = polyline_length(path);
  if (total <= 0.0) return out;
  if (at_end == PathEnd::loop) {
    s = std::fmod(std::max(0.0, s), total);
  } else if (s >= total) {
    out.finished = true;
    s = total;
  }
  s = std::max(0.0, s);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 seg = path[i + 1] - path[i];
    const double len = seg.norm();
    if (len <= 0.0) continue;
    out.direction = seg / len;
    if (s <= len || i + 2 == path.size()) {
      out.position = path[i] + (std::min(s, len) / len) * seg;
      return out;
    }
    s -= len;
  }
  out.position = path.back();
  return out;
}

LegPositions leg_positions(const Vec2& c, const Vec2& direction, double s, double speed, double step_time,
                           double leg_spacing) {
  const Vec2 normal(-direction.y(), direction.x());
  const double step = speed * step_time;  // L [m]
  double offset = 0.0;                    // left leg's along-track offset [m]
  if (step > 0.0) {
    const double u = s / step;  // steps walked
    const double whole = std::floor(u);
    const double f = u - whole;
    const bool left_swings = static_cast<long long>(whole) % 2 == 0;
    offset = left_swings ? (-0.5 + f) * step : (0.5 - f) * step;
  }
  LegPositions legs;
  legs.left = c + offset * direction + 0.5 * leg_spacing * normal;
  legs.right = c - offset * direction - 0.5 * leg_spacing * normal;
  return legs;
}

double person_extent(const PersonSpec& p) {
  if (p.model == PersonModel::cylinder) return p.body_radius;
  const double half_step = 0.5 * p.route.speed * p.step_time;
  return std::hypot(half_step, 0.5 * p.leg_spacing) + p.leg_radius;
}

}  // namespace sidestep::sim
