#include "planner/obstacle_layer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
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
constexpr int kBins = 4096;    ///< bearing bins over the diamond angle's [0, 4)
constexpr std::size_t kMaxCones = 400;  ///< more marked cells: every ray is traced (cost only)

/// A monotone stand-in for the bearing of (x, y) in [0, 4) without trigonometry (the
/// "diamond angle"); it turns by at most one unit per radian, so a cone of half-width h
/// [rad] lies within +- h of its centre's value (up to the wrap at 4).
double diamond_angle(double x, double y) {
  if (x == 0.0 && y == 0.0) return 0.0;
  if (y >= 0.0) return x >= 0.0 ? y / (x + y) : 1.0 - x / (-x + y);
  return x < 0.0 ? 2.0 - y / (-x - y) : 3.0 + x / (x - y);
}

int bin_of(double diamond) { return std::clamp(static_cast<int>(diamond * (kBins / 4.0)), 0, kBins - 1); }
}  // namespace

bool ObstacleLayer::clearing_bearings(const Vec2& sensor) {
  const double near = kNear * resolution_, reach = raytrace_range_ + near;
  if (marked_.size() > kMaxCones) return false;  // the cones would cost about what they save
  std::vector<int>& starts = bin_starts_;  // +1 where a cone's bins begin, -1 after they end
  starts.assign(kBins + 1, 0);
  auto add = [&](int lo, int hi) { ++starts[static_cast<std::size_t>(lo)], --starts[static_cast<std::size_t>(hi) + 1]; };
  for (int j : marked_) {
    const Vec2 v = origin_ + resolution_ * Vec2(j % width_ + 0.5, j / width_ + 0.5) - sensor;
    const double d2 = v.squaredNorm();
    if (d2 <= near * near) return false;
    if (d2 > reach * reach) continue;  // beyond every clipped ray
    // The cone's edges: v turned by -+ asin(near / d), without trigonometry.
    const double sin_a = near / std::sqrt(d2), cos_a = std::sqrt(1.0 - sin_a * sin_a);
    const int lo = (bin_of(diamond_angle(cos_a * v.x() + sin_a * v.y(), cos_a * v.y() - sin_a * v.x())) - 1 + kBins) % kBins;
    const int hi = (bin_of(diamond_angle(cos_a * v.x() - sin_a * v.y(), cos_a * v.y() + sin_a * v.x())) + 1) % kBins;
    if (lo <= hi) {
      add(lo, hi);
    } else {  // across the wrap at 4
      add(lo, kBins - 1);
      add(0, hi);
    }
  }
  bearings_.resize(kBins);
  int depth = 0;
  for (int k = 0; k < kBins; ++k) {
    depth += starts[static_cast<std::size_t>(k)];
    bearings_[static_cast<std::size_t>(k)] = depth > 0 ? 1 : 0;
  }
  return true;
}

bool ObstacleLayer::may_clear(const Vec2& direction) const {
  return bearings_[static_cast<std::size_t>(bin_of(diamond_angle(direction.x(), direction.y())))] != 0;
}

void ObstacleLayer::update(const Vec2& sensor_origin, const std::vector<Vec2>& hit_points) {
  if (!std::isfinite(sensor_origin.x()) || !std::isfinite(sensor_origin.y())) return;
  int sx, sy;
  if (!cell_of(sensor_origin, sx, sy)) return;  // off the map: nothing to trace from
  const bool every_ray = !clearing_bearings(sensor_origin);
  for (const Vec2& hit : hit_points) {
    if (!std::isfinite(hit.x()) || !std::isfinite(hit.y())) continue;
    const Vec2 v = hit - sensor_origin;
    if (every_ray || may_clear(v)) raytrace_clear(sensor_origin, hit);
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
