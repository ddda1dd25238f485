#pragma once
/// The clearing ray of costmap_2d's ObstacleLayer (raytrace_range), shared by the rolling
/// local costmap and the global obstacle layer.
#include <cstdint>
#include <vector>

#include "planner/types.hpp"

namespace sidestep::planner {

/// Zeroes the cells of `cells` (width x height, row-major, square cells of `resolution` [m],
/// cell (0, 0)'s corner at `origin`) on the Bresenham line from `from` toward `to`, clipped
/// at max_len [m]. The end cell is kept (it holds what the beam hit) unless the ray was
/// clipped, when it is free space and cleared too. Stops where the line leaves the grid.
void clear_ray(std::vector<std::uint8_t>& cells, int width, int height, const Vec2& origin, double resolution,
               const Vec2& from, const Vec2& to, double max_len);

}  // namespace sidestep::planner
