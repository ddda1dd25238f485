#include "planner/costmap_feasibility.hpp"

#include <algorithm>
#include <cmath>

namespace sidestep::planner {

bool footprint_on_lethal(const RollingCostmap& costmap, const Vec2& p, double radius) {
  const double res = costmap.resolution();
  const Vec2 local = (p - costmap.origin()) / res;  // in cells from the window corner
  const int x0 = static_cast<int>(std::floor(local.x() - radius / res)), x1 = static_cast<int>(std::floor(local.x() + radius / res));
  const int y0 = static_cast<int>(std::floor(local.y() - radius / res)), y1 = static_cast<int>(std::floor(local.y() + radius / res));
  for (int iy = std::max(0, y0); iy <= std::min(costmap.size_y() - 1, y1); ++iy)
    for (int ix = std::max(0, x0); ix <= std::min(costmap.size_x() - 1, x1); ++ix)
      if (costmap.lethal(ix, iy) && (costmap.cell_center(ix, iy) - p).norm() <= radius) return true;
  return false;
}

bool trajectory_feasible_on_costmap(const RollingCostmap& costmap, const std::vector<TimedPose>& trajectory,
                                    double radius, int no_poses) {
  const std::size_t last = std::min(trajectory.size(), static_cast<std::size_t>(std::max(0, no_poses)) + 1);
  for (std::size_t k = 1; k < last; ++k)
    if (footprint_on_lethal(costmap, trajectory[k].position, radius)) return false;
  return true;
}

}  // namespace sidestep::planner
