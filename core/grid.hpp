#pragma once
/// The one occupancy grid type: the known map (sim), the tracker's background and the
/// planners' static map are all this grid.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/pose.hpp"

namespace sidestep {

/// Cell (ix, iy) covers [origin + ix*resolution, origin + (ix+1)*resolution).
struct OccupancyGrid {
  Vec2 origin = Vec2::Zero();          ///< [m] world position of cell (0,0)'s corner
  double resolution = 0.05;            ///< [m] cell side
  int width = 0;                       ///< cells along x
  int height = 0;                      ///< cells along y
  std::vector<std::uint8_t> occupied;  ///< width*height, row-major (iy*width+ix), nonzero = occupied

  bool in_bounds(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  /// Outside the grid counts as occupied.
  bool is_occupied(int ix, int iy) const {
    return !in_bounds(ix, iy) || occupied[static_cast<std::size_t>(iy) * width + ix] != 0;
  }
};

}  // namespace sidestep
