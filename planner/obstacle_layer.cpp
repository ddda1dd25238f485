#include "planner/obstacle_layer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <numbers>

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
  std::vector<int> out = marked_;
  std::sort(out.begin(), out.end());
  return out;
}

void ObstacleLayer::raytrace_clear(const Vec2& from, const Vec2& to) {
  clear_ray(marks_, width_, height_, origin_, resolution_, from, to, raytrace_range_);
}

// A ray only changes marked cells. Bresenham's cells lie within half a cell of the line
// between its end cells' centres, which lies within half a cell diagonal of the ray itself:
// a marked cell whose centre is farther than kNear cells from every point of the ray stays
// marked. So a ray whose bearing is outside every marked cell's cone (its bearing +-
// asin(kNear / distance)) is not traced: the same marks, without the walk.
namespace {
constexpr double kNear = 3.0;  ///< [cells] > 0.5 + sqrt(2) / 2, with margin
}  // namespace

bool ObstacleLayer::clearing_bearings(const Vec2& sensor) {
  constexpr double pi = std::numbers::pi;
  const double near = kNear * resolution_;
  bearings_.clear();
  for (int j : marked_) {
    const Vec2 centre = origin_ + resolution_ * Vec2(j % width_ + 0.5, j / width_ + 0.5);
    const Vec2 v = centre - sensor;
    const double d = v.norm();
    if (d <= near) return false;
    if (d > raytrace_range_ + near) continue;  // beyond every clipped ray
    const double bearing = std::atan2(v.y(), v.x()), half = std::asin(near / d) + 1e-9;
    bearings_.emplace_back(std::max(-pi, bearing - half), std::min(pi, bearing + half));
    if (bearing - half < -pi) bearings_.emplace_back(bearing - half + 2.0 * pi, pi);
    if (bearing + half > pi) bearings_.emplace_back(-pi, bearing + half - 2.0 * pi);
  }
  std::sort(bearings_.begin(), bearings_.end());
  std::size_t kept = 0;  // merge overlapping intervals in place
  for (const auto& b : bearings_) {
    if (kept > 0 && b.first <= bearings_[kept - 1].second) bearings_[kept - 1].second = std::max(bearings_[kept - 1].second, b.second);
    else bearings_[kept++] = b;
  }
  bearings_.resize(kept);
  return true;
}

bool ObstacleLayer::may_clear(double bearing) const {
  auto after = std::upper_bound(bearings_.begin(), bearings_.end(), bearing,
                                [](double b, const std::pair<double, double>& r) { return b < r.first; });
  return after != bearings_.begin() && bearing <= std::prev(after)->second;
}

void ObstacleLayer::update(const Vec2& sensor_origin, const std::vector<Vec2>& hit_points) {
  if (!std::isfinite(sensor_origin.x()) || !std::isfinite(sensor_origin.y())) return;
  int sx, sy;
  if (!cell_of(sensor_origin, sx, sy)) return;  // off the map: nothing to trace from
  const bool every_ray = !clearing_bearings(sensor_origin);
  for (const Vec2& hit : hit_points) {
    if (!std::isfinite(hit.x()) || !std::isfinite(hit.y())) continue;
    const Vec2 v = hit - sensor_origin;
    if (every_ray || may_clear(std::atan2(v.y(), v.x()))) raytrace_clear(sensor_origin, hit);
  }
  std::erase_if(marked_, [&](int j) { return marks_[static_cast<std::size_t>(j)] == 0; });
  for (const Vec2& hit : hit_points) {
    if (!std::isfinite(hit.x()) || !std::isfinite(hit.y())) continue;
    if ((hit - sensor_origin).norm() > obstacle_range_) continue;
    int ix, iy;
    if (!cell_of(hit, ix, iy)) continue;
    const std::size_t j = static_cast<std::size_t>(iy) * width_ + ix;
    if (!marks_[j]) marked_.push_back(static_cast<int>(j));
    marks_[j] = 1;
  }
}

}  // namespace sidestep::planner
