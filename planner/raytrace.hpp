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
/// Nonzero cells of a grid counted over boxes (a summed-area table). Built from a grid, it
/// stays an upper bound of the grid's counts while cells are only cleared.
class CellCounts {
 public:
  void build(const std::vector<std::uint8_t>& cells, int width, int height);
  /// Nonzero cells at build time in columns x0..x1 and rows y0..y1 (inclusive, in the grid).
  int in_box(int x0, int y0, int x1, int y1) const;

 private:
  int stride_ = 0;          ///< width + 1
  std::vector<int> sums_;   ///< sums_[(y) * stride_ + x]: cells with column < x and row < y
};

void clear_ray(std::vector<std::uint8_t>& cells, int width, int height, const Vec2& origin, double resolution,
               const Vec2& from, const Vec2& to, double max_len);
/// The same with `counts` built from `cells` (cells cleared since then are fine): stretches
/// of the line whose box held no nonzero cell are not walked (writing zeros there changes
/// nothing), the cells of the others are the same Bresenham cells.
void clear_ray(std::vector<std::uint8_t>& cells, int width, int height, const Vec2& origin, double resolution,
               const Vec2& from, const Vec2& to, double max_len, const CellCounts& counts);

}  // namespace sidestep::planner
