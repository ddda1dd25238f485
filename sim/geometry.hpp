#pragma once
/// Small exact 2D geometry for validation, clearance metrics and rasterization.
#include <vector>

#include "core/geometry.hpp"
#include "sim/scenario.hpp"

namespace sidestep::sim {

/// [m] distance from p to a filled convex polygon (CCW corners); 0 inside.
double distance_to_convex_polygon(const Vec2& p, const std::vector<Vec2>& corners);
/// [m] distance from p to a filled disc; 0 inside.
double distance_to_disc(const Vec2& p, const Vec2& center, double radius);
/// [m] distance from p to the nearest shape of the known map (walls, boxes, circles);
/// +inf when the map is empty.
double distance_to_map(const Vec2& p, const MapSpec& map);

/// Position at arc length s along an open polyline (clamped to its ends).
Vec2 point_along(const std::vector<Vec2>& points, double s);
/// [m] total length of a polyline.
double polyline_length(const std::vector<Vec2>& points);

}  // namespace sidestep::sim
