#pragma once
/// Point-to-segment geometry shared by the map metrics (sim), the converter and the TEB.
#include "core/pose.hpp"

namespace sidestep {

/// The point of segment [a, b] nearest to p (a when the segment is shorter than 1e-9 m).
Vec2 closest_point_on_segment(const Vec2& p, const Vec2& a, const Vec2& b);

/// [m] distance from p to the segment [a, b].
double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace sidestep
