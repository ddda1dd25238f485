#pragma once
/// Point-to-segment geometry shared by the map metrics (sim), the converter and the TEB.
#include "core/pose.hpp"

namespace sidestep {

/// Where p projects onto segment [a, b], as the fraction s in [0, 1] of the way from a to b
/// (0 when the segment is shorter than 1e-9 m).
double segment_fraction(const Vec2& p, const Vec2& a, const Vec2& b);

/// The point of segment [a, b] nearest to p: a + segment_fraction(p, a, b) (b - a).
Vec2 closest_point_on_segment(const Vec2& p, const Vec2& a, const Vec2& b);

/// [m] distance from p to the segment [a, b].
double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace sidestep
