#include "sim/motion.hpp"

#include <cmath>

#include "sim/geometry.hpp"

namespace sidestep::sim {

RoutePoint route_point(const std::vector<Vec2>& points, PathEnd at_end, double s) {
  RoutePoint out;
  out.position = points.front();
  out.walked = s;
  if (points.size() < 2) return out;
  // Segment k runs from point k to point k+1; a loop adds the closing segment back to 0.
  const std::size_t segments = points.size() - 1 + (at_end == PathEnd::loop ? 1 : 0);
  auto seg_end = [&](std::size_t k) -> const Vec2& { return points[(k + 1) % points.size()]; };
  double total = 0.0;
  for (std::size_t k = 0; k < segments; ++k) total += (seg_end(k) - points[k]).norm();
  if (total <= 0.0) return out;
  if (at_end == PathEnd::loop) {
    s = std::fmod(std::max(0.0, s), total);
  } else if (s >= total) {
    out.finished = true;
    s = total;
    out.walked = total;
  }
  s = std::max(0.0, s);
  for (std::size_t k = 0; k < segments; ++k) {
    const Vec2 seg = seg_end(k) - points[k];
    const double len = seg.norm();
    if (len <= 0.0) continue;
    out.direction = seg / len;
    if (s <= len || k + 1 == segments) {
      out.position = points[k] + (std::min(s, len) / len) * seg;
      return out;
    }
    s -= len;
  }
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
