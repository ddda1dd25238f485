#include "sim/motion.hpp"

#include <cmath>

#include "sim/geometry.hpp"

namespace sidestep::sim {

RouteTable::RouteTable(const std::vector<Vec2>& points, PathEnd at_end)
    : first_(points.front()), at_end_(at_end), single_(points.size() < 2) {
  if (single_) return;
  // Segment k runs from point k to point k+1; a loop adds the closing segment back to 0.
  const std::size_t segments = points.size() - 1 + (at_end == PathEnd::loop ? 1 : 0);
  for (std::size_t k = 0; k < segments; ++k) {
    Segment seg;
    seg.start = points[k];
    seg.delta = points[(k + 1) % points.size()] - points[k];
    seg.length = seg.delta.norm();
    if (seg.length > 0.0) seg.direction = seg.delta / seg.length;
    total_ += seg.length;
    segments_.push_back(seg);
  }
}

RoutePoint RouteTable::at(double s) const {
  RoutePoint out;
  out.position = first_;
  out.walked = s;
  if (single_ || total_ <= 0.0) return out;
  if (at_end_ == PathEnd::loop) {
    s = std::fmod(std::max(0.0, s), total_);
  } else if (s >= total_) {
    out.finished = true;
    s = total_;
    out.walked = total_;
  }
  s = std::max(0.0, s);
  for (std::size_t k = 0; k < segments_.size(); ++k) {
    const Segment& seg = segments_[k];
    if (seg.length <= 0.0) continue;
    out.direction = seg.direction;
    if (s <= seg.length || k + 1 == segments_.size()) {
      out.position = seg.start + (std::min(s, seg.length) / seg.length) * seg.delta;
      return out;
    }
    s -= seg.length;
  }
  return out;
}

RoutePoint route_point(const std::vector<Vec2>& points, PathEnd at_end, double s) {
  return RouteTable(points, at_end).at(s);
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
