#pragma once
/// Test and benchmark helper: an analytic ray-cast of discs and wall segments, so tracker
/// tests do not depend on the simulator. Exact ranges, no noise.
#include <cmath>
#include <limits>
#include <vector>

#include "tracker/scan.hpp"

namespace sidestep::testing {

struct Disc {
  double x = 0.0, y = 0.0, r = 0.1;  ///< [m] world
};
struct Wall {
  double ax = 0.0, ay = 0.0, bx = 0.0, by = 0.0;  ///< [m] world end points
};

/// Beam i at angle_min + i * increment from `sensor`; +inf where nothing is within range_max.
inline Scan cast_scan(const Pose2& sensor, const std::vector<Disc>& discs, const std::vector<Wall>& walls,
                      double stamp, int beams = 751, double angle_min = -2.0943951, double increment = 0.0062831853,
                      double range_max = 20.0) {
  Scan s;
  s.stamp = stamp;
  s.angle_min = angle_min;
  s.angle_increment = increment;
  s.range_min = 0.05;
  s.range_max = range_max;
  s.sensor_pose = sensor;
  s.ranges.assign(static_cast<std::size_t>(beams), std::numeric_limits<double>::infinity());
  for (int i = 0; i < beams; ++i) {
    const double a = sensor.theta + angle_min + i * increment;
    const double dx = std::cos(a), dy = std::sin(a);
    double best = std::numeric_limits<double>::infinity();
    for (const Disc& d : discs) {
      const double cx = d.x - sensor.x, cy = d.y - sensor.y;
      const double along = cx * dx + cy * dy;
      const double perp2 = cx * cx + cy * cy - along * along;
      if (perp2 > d.r * d.r || along <= 0.0) continue;
      const double t = along - std::sqrt(d.r * d.r - perp2);
      if (t > 0.0 && t < best) best = t;
    }
    for (const Wall& w : walls) {
      const double ex = w.bx - w.ax, ey = w.by - w.ay;
      const double den = dx * ey - dy * ex;
      if (std::abs(den) < 1e-12) continue;
      const double ox = w.ax - sensor.x, oy = w.ay - sensor.y;
      const double t = (ox * ey - oy * ex) / den;
      const double u = (ox * dy - oy * dx) / den;
      if (t > 0.0 && u >= 0.0 && u <= 1.0 && t < best) best = t;
    }
    if (best <= range_max) s.ranges[static_cast<std::size_t>(i)] = best;
  }
  return s;
}

}  // namespace sidestep::testing
