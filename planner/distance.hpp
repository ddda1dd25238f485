#pragma once
/// Point-to-obstacle distances with their gradient, used by the TEB obstacle terms,
/// the feasibility check and the tests. Eigen only.
#include "planner/types.hpp"

namespace sidestep::planner {

/// Signed distance from a point to an obstacle's boundary and d(distance)/d(point).
struct PointDistance {
  double distance = 0.0;        ///< [m] > 0 outside, < 0 inside (polygons, circles)
  Vec2 gradient = Vec2::Zero();  ///< unit vector (zero when undefined)
};

/// A point's offset from an obstacle's nearest point, as PointDistance {norm - shift,
/// offset / norm} with the gradient built only on demand (shift: a circle's radius).
struct OffsetDistance {
  Vec2 offset = Vec2::Zero();
  double norm = 0.0;
  double shift = 0.0;
  double distance() const { return norm - shift; }
  Vec2 gradient() const { return norm > 1e-12 ? Vec2(offset / norm) : Vec2(Vec2::Zero()); }
};
inline OffsetDistance offset_distance(const Vec2& offset, double shift) { return {offset, offset.norm(), shift}; }

/// An OffsetDistance whose distance and gradient are negated when the point is inside (a
/// polygon's signed depth, see distance_to_polygon); the gradient is built on demand.
struct ObstacleOffset {
  OffsetDistance nearest;
  bool inside = false;
  double distance() const { return inside ? -nearest.distance() : nearest.distance(); }
  Vec2 gradient() const { return inside ? Vec2(-nearest.gradient()) : nearest.gradient(); }
};

/// Distance from p to the segment [a, b].
PointDistance distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);
/// Distance from p to a circle's rim (negative inside).
PointDistance distance_to_circle(const Vec2& p, const Vec2& center, double radius);
/// Distance from p to a convex polygon (1 vertex: point, 2: segment); negative inside.
/// (Upstream TEB reports 0 inside a polygon; a signed depth keeps a gradient there.)
PointDistance distance_to_polygon(const Vec2& p, const std::vector<Vec2>& vertices);
/// distance_to_polygon as an ObstacleOffset (the same bits, the gradient only when asked).
ObstacleOffset polygon_offset(const Vec2& p, const std::vector<Vec2>& vertices);
/// True when polygon_offset's distance is 1-Lipschitz in the point up to rounding: at most two
/// vertices (a point or a segment), or a convex CCW polygon (every vertex left of or on every
/// edge) at least min_width [m] wide across each edge, so "inside" is the polygon itself.
bool polygon_distance_is_lipschitz(const std::vector<Vec2>& vertices, double min_width);

/// Per cell of `map` (row-major), the distance [m] from its centre to the nearest occupied
/// cell's centre, capped at `cap` (0 on occupied cells): a disc of exact distances stamped
/// around every boundary occupied cell (one with a free 4-neighbour).
std::vector<float> capped_distance_field(const OccupancyGrid& map, double cap);

/// Smallest footprint clearance of a circular robot at `p` to every obstacle in the set,
/// dynamic circles predicted at c + v t when predict_dynamic is true. [m]
double min_clearance(const Vec2& p, double robot_radius, const ObstacleSet& obstacles, double t,
                     bool predict_dynamic);

}  // namespace sidestep::planner
