#include "planner/obstacle_layer.hpp"

#include <cmath>
#include <cstdlib>

#include "planner/raytrace.hpp"

namespace sidestep::planner {

ObstacleLayer::ObstacleLayer(const OccupancyGrid& frame, const GlobalPlannerParams& params)
    : origin_(frame.origin),
      resolution_(frame.resolution),
      width_(frame.width),
      height_(frame.height),
      obstacle_range_(params.obstacle_range),
      raytrace_range_(params.raytrace_range),
      marks_(static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height), 0) {}

bool ObstacleLayer::cell_of(const Vec2& p, int& ix, int& iy) const {
  const double fx = (p.x() - origin_.x()) / resolution_, fy = (p.y() - origin_.y()) / resolution_;
  if (!(fx >= 0.0 && fy >= 0.0 && fx < width_ && fy < height_)) return false;
  ix = static_cast<int>(std::floor(fx));
  iy = static_cast<int>(std::floor(fy));
  return ix < width_ && iy < height_;
}

bool ObstacleLayer::marked(int ix, int iy) const {
  if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_) return false;
  return marks_[static_cast<std::size_t>(iy) * width_ + ix] != 0;
}

std::vector<int> ObstacleLayer::marked_cells() const {
  std::vector<int> out;
  for (std::size_t i = 0; i < marks_.size(); ++i)
    if (marks_[i]) out.push_back(static_cast<int>(i));
  return out;
}

void ObstacleLayer::raytrace_clear(const Vec2& from, const Vec2& to) {
  clear_ray(marks_, width_, height_, origin_, resolution_, from, to, raytrace_range_);
}

void ObstacleLayer::update(const Vec2& sensor_origin, const std::vector<Vec2>& hit_points) {
  if (!std::isfinite(sensor_origin.x()) || !std::isfinite(sensor_origin.y())) return;
  int sx, sy;
  if (!cell_of(sensor_origin, sx, sy)) return;  // off the map: nothing to trace from
  for (const Vec2& hit : hit_points)
    if (std::isfinite(hit.x()) && std::isfinite(hit.y())) raytrace_clear(sensor_origin, hit);
  for (const Vec2& hit : hit_points) {
    if (!std::isfinite(hit.x()) || !std::isfinite(hit.y())) continue;
    if ((hit - sensor_origin).norm() > obstacle_range_) continue;
    int ix, iy;
    if (cell_of(hit, ix, iy)) marks_[static_cast<std::size_t>(iy) * width_ + ix] = 1;
  }
}

}  // namespace sidestep::planner
