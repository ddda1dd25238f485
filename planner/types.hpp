#pragma once
/// Value types the planner consumes and produces. Eigen only.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/grid.hpp"
#include "core/pose.hpp"

namespace sidestep::planner {

using sidestep::OccupancyGrid;
using sidestep::Vec2;

/// The robot's state as the planner sees it (world frame).
struct RobotState {
  Vec2 position = Vec2::Zero();  ///< [m]
  double theta = 0.0;            ///< [rad]
  double v = 0.0;                ///< [m/s] current linear velocity
  double omega = 0.0;            ///< [rad/s] current angular velocity
};

/// A circular obstacle; dynamic ones carry a constant-velocity prediction
/// (mirrors obstacle_detector's CircleObstacle, plus the track id its users ask for).
struct CircleObstacle {
  Vec2 center = Vec2::Zero();    ///< [m]
  Vec2 velocity = Vec2::Zero();  ///< [m/s]
  double radius = 0.0;           ///< [m] including any safety margin
  double true_radius = 0.0;      ///< [m] as measured, without margin
  bool dynamic = false;          ///< true: predict center + velocity * t
  std::int64_t id = -1;          ///< persistent track id, -1 when untracked
};

/// A line-segment obstacle (obstacle_detector's SegmentObstacle).
struct SegmentObstacle {
  Vec2 first_point = Vec2::Zero();  ///< [m]
  Vec2 last_point = Vec2::Zero();   ///< [m]
};

/// A convex polygon (costmap_converter output), vertices CCW. One vertex is a point
/// obstacle, two a line.
struct PolygonObstacle {
  std::vector<Vec2> vertices;  ///< [m]
};

/// Everything a perception stage hands to the local planner.
struct ObstacleSet {
  std::vector<CircleObstacle> circles;
  std::vector<SegmentObstacle> segments;
  std::vector<PolygonObstacle> polygons;
};

/// A (v, omega) command for the next control period.
struct VelocityCommand {
  double v = 0.0;      ///< [m/s]
  double omega = 0.0;  ///< [rad/s]
};

/// One pose of a predicted trajectory with its time from now.
struct TimedPose {
  Vec2 position = Vec2::Zero();  ///< [m]
  double theta = 0.0;            ///< [rad]
  double t = 0.0;                ///< [s] from the planning instant
};

/// Outcome of one local planning cycle, as a value.
enum class PlanStatus {
  ok,              ///< command follows the optimized band
  recovering,      ///< band infeasible: a documented recovery (slow, stop, rotate) is commanded
  no_global_path,  ///< nothing to follow
};

struct LocalPlan {
  VelocityCommand command;
  PlanStatus status = PlanStatus::ok;
  std::vector<TimedPose> trajectory;  ///< predicted poses, for rendering and metrics
  int iterations = 0;                 ///< solver iterations spent this cycle
};

}  // namespace sidestep::planner
