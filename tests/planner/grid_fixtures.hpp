#pragma once
// Occupancy grids shared by the planner tests.
#include <cstddef>

#include "planner/types.hpp"

namespace sidestep::testing {

/// 10 m x 6 m at 0.05 m with the origin at (0, 0), border walls one cell thick.
inline planner::OccupancyGrid bordered_box_map() {
  planner::OccupancyGrid g;
  g.origin = {0.0, 0.0};
  g.resolution = 0.05;
  g.width = 200;
  g.height = 120;
  g.occupied.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  for (int ix = 0; ix < g.width; ++ix) {
    g.occupied[static_cast<std::size_t>(ix)] = 1;
    g.occupied[static_cast<std::size_t>(g.height - 1) * g.width + ix] = 1;
  }
  for (int iy = 0; iy < g.height; ++iy) {
    g.occupied[static_cast<std::size_t>(iy) * g.width] = 1;
    g.occupied[static_cast<std::size_t>(iy) * g.width + g.width - 1] = 1;
  }
  return g;
}

}  // namespace sidestep::testing
