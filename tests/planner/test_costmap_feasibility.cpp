// Tests of the costmap feasibility check (planner/costmap_feasibility.hpp: isTrajectoryFeasible).
#include <catch2/catch.hpp>

#include "planner/costmap_feasibility.hpp"

using namespace sidestep::planner;

TEST_CASE("costmap_feasibility a footprint on a lethal cell makes the first poses infeasible") {
  RollingCostmap map;  // 6 m x 6 m at 0.05 m around the sensor at the origin
  map.update({0.0, 0.0}, {{1.02, 0.02}});  // one lethal cell, centre (1.025, 0.025)
  const double r = 0.177;
  // The cell centre is 0.025 m off (1, 0) and 0.2 + 0.025 = 0.226 m off (0.8, 0) > r.
  CHECK(footprint_on_lethal(map, {1.0, 0.0}, r));
  CHECK_FALSE(footprint_on_lethal(map, {0.8, 0.0}, r));
  // Poses every 0.2 m along +x: pose 5 (x = 1.0) is on the cell.
  std::vector<TimedPose> plan;
  for (int k = 0; k <= 8; ++k) plan.push_back({Vec2(0.2 * k, 0.0), 0.0, 0.3 * k});
  CHECK_FALSE(trajectory_feasible_on_costmap(map, plan, r, 5));  // poses 1..5 include x = 1.0
  CHECK(trajectory_feasible_on_costmap(map, plan, r, 4));        // poses 1..4 end at x = 0.8
  // Pose 0 (the robot now) is not checked: footprint clearing keeps it free.
  const std::vector<TimedPose> on_cell{{Vec2(1.0, 0.0), 0.0, 0.0}, {Vec2(0.6, 0.0), 0.0, 0.3}};
  CHECK(trajectory_feasible_on_costmap(map, on_cell, r, 5));
}
