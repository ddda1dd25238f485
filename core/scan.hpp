#pragma once
/// One laser scan: sim/ produces it, tracker/ consumes it, bench/ logs it.
#include <cstddef>
#include <vector>

#include "core/pose.hpp"

namespace sidestep {

/// One 2D laser scan, laid out like ROS sensor_msgs/LaserScan.
/// Beam i points at angle_min + i * angle_increment in the sensor frame
/// (x forward, y left). A beam with no return reads +inf (ROS convention);
/// an invalid reading is NaN.
struct Scan {
  double stamp = 0.0;            ///< [s] time the scan describes (sim time, or the log's stamp)
  double angle_min = 0.0;        ///< [rad] angle of beam 0
  double angle_increment = 0.0;  ///< [rad] between consecutive beams
  double range_min = 0.0;        ///< [m] readings below are invalid
  double range_max = 0.0;        ///< [m] readings above are invalid / no return
  std::vector<double> ranges;    ///< [m] one per beam
  Pose2 sensor_pose;             ///< the sensor's pose in the world frame at `stamp`

  std::size_t size() const { return ranges.size(); }
  double angle(std::size_t i) const { return angle_min + static_cast<double>(i) * angle_increment; }
};

}  // namespace sidestep
