#pragma once
/// The planar pose and point types every layer shares. Eigen only.
#include <Eigen/Core>

namespace sidestep {

/// A 2D point or vector [m] (or [m/s]) in the world frame unless stated otherwise.
using Vec2 = Eigen::Vector2d;

/// A planar pose in the world frame: position [m] and heading [rad], CCW positive.
struct Pose2 {
  double x = 0.0;      ///< [m]
  double y = 0.0;      ///< [m]
  double theta = 0.0;  ///< [rad]
};

}  // namespace sidestep
