#include "planner/rolling_costmap.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "planner/raytrace.hpp"

namespace sidestep::planner {

void scan_end_points(const Vec2& origin, double heading, double angle_min, double angle_increment,
                     const std::vector<double>& ranges, double range_min, double range_max,
                     std::vector<Vec2>& hits, std::vector<Vec2>& no_return_ends) {
  hits.clear();
  no_return_ends.clear();
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const double r = ranges[i];
    if (std::isnan(r) || r < range_min) continue;
    const double a = heading + angle_min + static_cast<double>(i) * angle_increment;
    const Vec2 dir(std::cos(a), std::sin(a));
    if (std::isinf(r) || r > range_max) {
      if (r > 0.0) no_return_ends.push_back(origin + dir * range_max);
      continue;
    }
    hits.push_back(origin + dir * r);
  }
}

RollingCostmap::RollingCostmap(const CostmapParams& params, const OccupancyGrid* static_map)
    : params_(params), static_map_(params.use_static_map ? static_map : nullptr) {
  nx_ = std::max(1, static_cast<int>(std::lround(params_.width / params_.resolution)));
  ny_ = std::max(1, static_cast<int>(std::lround(params_.height / params_.resolution)));
  obstacle_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
  static_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
}

bool RollingCostmap::lethal(int ix, int iy) const {
  if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) return false;
  const std::size_t i = static_cast<std::size_t>(iy) * nx_ + ix;
  return obstacle_[i] != 0 || static_[i] != 0;
}

Vec2 RollingCostmap::cell_center(int ix, int iy) const {
  return origin_ + Vec2((ix + 0.5) * params_.resolution, (iy + 0.5) * params_.resolution);
}

std::vector<Vec2> RollingCostmap::lethal_cell_centers() const {
  // A row-major scan (eight cells at a time where both layers are clear), then the cells
  // regrouped by column, rows ascending within each: the ix-major order of the converter.
  std::vector<int> lethal;
  const std::size_t n = obstacle_.size();
  auto take = [&](std::size_t i) {
    if (obstacle_[i] != 0 || static_[i] != 0) lethal.push_back(static_cast<int>(i));
  };
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t a, b;
    std::memcpy(&a, obstacle_.data() + i, sizeof a);
    std::memcpy(&b, static_.data() + i, sizeof b);
    if ((a | b) == 0) continue;
    for (std::size_t k = i; k < i + 8; ++k) take(k);
  }
  for (; i < n; ++i) take(i);
  std::vector<int> next(static_cast<std::size_t>(nx_) + 1, 0);  // per column: its next slot in out
  for (int j : lethal) ++next[static_cast<std::size_t>(j % nx_) + 1];
  for (int x = 0; x < nx_; ++x) next[static_cast<std::size_t>(x) + 1] += next[static_cast<std::size_t>(x)];
  std::vector<Vec2> out(lethal.size());
  for (int j : lethal) out[static_cast<std::size_t>(next[static_cast<std::size_t>(j % nx_)]++)] = cell_center(j % nx_, j / nx_);
  return out;
}

bool RollingCostmap::world_to_cell(const Vec2& p, int& ix, int& iy) const {
  const double fx = (p.x() - origin_.x()) / params_.resolution, fy = (p.y() - origin_.y()) / params_.resolution;
  if (!(fx >= 0.0 && fy >= 0.0 && fx < nx_ && fy < ny_)) return false;
  ix = static_cast<int>(std::floor((p.x() - origin_.x()) / params_.resolution));
  iy = static_cast<int>(std::floor((p.y() - origin_.y()) / params_.resolution));
  return ix >= 0 && iy >= 0 && ix < nx_ && iy < ny_;
}

namespace {
/// Moves a window layer to an origin shifted by (sx, sy) cells: cell (ix, iy) takes old
/// cell (ix + sx, iy + sy), cells the old window did not cover become 0. One run per row.
void shift_layer(std::vector<std::uint8_t>& layer, std::vector<std::uint8_t>& scratch, int nx, int ny, long sx, long sy) {
  scratch.assign(layer.size(), 0);
  const long x0 = std::max(0L, -sx), x1 = std::min(static_cast<long>(nx), nx - sx);
  for (int iy = 0; iy < ny && x0 < x1; ++iy) {
    const long oy = iy + sy;
    if (oy < 0 || oy >= ny) continue;
    const auto from = layer.begin() + (oy * nx + x0 + sx);
    std::copy(from, from + (x1 - x0), scratch.begin() + (static_cast<long>(iy) * nx + x0));
  }
  layer.swap(scratch);
}
}  // namespace

void RollingCostmap::recenter(const Vec2& center) {
  // costmap_2d updateOrigin: snap the new origin to the cell grid, keep the overlap.
  const double res = params_.resolution;
  const long cx = static_cast<long>(std::floor((center.x() - 0.5 * nx_ * res) / res));
  const long cy = static_cast<long>(std::floor((center.y() - 0.5 * ny_ * res) / res));
  if (initialised_ && cx == origin_cx_ && cy == origin_cy_) return;
  const long sx = cx - origin_cx_, sy = cy - origin_cy_;
  if (initialised_) shift_layer(obstacle_, scratch_, nx_, ny_, sx, sy);
  else std::fill(obstacle_.begin(), obstacle_.end(), 0);
  origin_cx_ = cx;
  origin_cy_ = cy;
  origin_ = Vec2(cx * res, cy * res);
  if (static_map_) refresh_static_layer(initialised_, sx, sy);
  initialised_ = true;
}

void RollingCostmap::refresh_static_layer(bool shifted, long sx, long sy) {
  // A cell centre's known-map column depends on its x only and its row on its y only:
  // each computed once per window column and row (the same expressions as cell_center).
  const OccupancyGrid& m = *static_map_;
  map_column_.swap(old_column_);
  map_row_.swap(old_row_);
  map_column_.resize(static_cast<std::size_t>(nx_));
  map_row_.resize(static_cast<std::size_t>(ny_));
  for (int ix = 0; ix < nx_; ++ix)
    map_column_[static_cast<std::size_t>(ix)] =
        static_cast<int>(std::floor((cell_center(ix, 0).x() - m.origin.x()) / m.resolution));
  for (int iy = 0; iy < ny_; ++iy)
    map_row_[static_cast<std::size_t>(iy)] =
        static_cast<int>(std::floor((cell_center(0, iy).y() - m.origin.y()) / m.resolution));
  // Outside the known map counts as unknown (not lethal), as in a static layer.
  for (int& mx : map_column_) if (mx < 0 || mx >= m.width) mx = -1;
  for (int& my : map_row_) if (my < 0 || my >= m.height) my = -1;
  // A cell's static value is a function of its column's and row's known-map cells alone:
  // where the window's overlap keeps every column and row on the same map cells, the
  // overlap's values move with the window and only the uncovered cells are computed.
  auto same_cells = [](const std::vector<int>& now, const std::vector<int>& before, long shift) {
    if (before.size() != now.size()) return false;
    for (long i = 0; i < static_cast<long>(now.size()); ++i) {
      const long o = i + shift;
      if (o >= 0 && o < static_cast<long>(now.size()) && now[static_cast<std::size_t>(i)] != before[static_cast<std::size_t>(o)])
        return false;
    }
    return true;
  };
  const bool keep = shifted && same_cells(map_column_, old_column_, sx) && same_cells(map_row_, old_row_, sy);
  if (keep) shift_layer(static_, scratch_, nx_, ny_, sx, sy);
  for (int iy = 0; iy < ny_; ++iy) {
    const int my = map_row_[static_cast<std::size_t>(iy)];
    std::uint8_t* window_row = static_.data() + static_cast<std::size_t>(iy) * nx_;
    const long oy = iy + sy;
    const bool row_covered = keep && oy >= 0 && oy < ny_;
    // Covered rows: only the columns the old window did not hold (ix + sx outside it).
    const int x0 = row_covered ? static_cast<int>(std::clamp(-sx, 0L, static_cast<long>(nx_))) : 0;
    const int x1 = row_covered ? static_cast<int>(std::clamp(nx_ - sx, 0L, static_cast<long>(nx_))) : 0;
    auto compute = [&](int from, int to) {
      for (int ix = from; ix < to; ++ix) {
        const int mx = map_column_[static_cast<std::size_t>(ix)];
        window_row[ix] = my >= 0 && mx >= 0 && m.occupied[static_cast<std::size_t>(my) * m.width + mx] != 0 ? 1 : 0;
      }
    };
    if (!row_covered) {
      compute(0, nx_);
    } else {
      compute(0, x0);
      compute(x1, nx_);
    }
  }
}

void RollingCostmap::raytrace_clear(const Vec2& from, const Vec2& to, double max_len) {
  clear_ray(obstacle_, nx_, ny_, origin_, params_.resolution, from, to, max_len, lethal_counts_);
}

void RollingCostmap::update(const Vec2& sensor_origin, const std::vector<Vec2>& hit_points,
                            const std::vector<Vec2>& no_return_ray_ends) {
  if (!std::isfinite(sensor_origin.x()) || !std::isfinite(sensor_origin.y())) return;  // keep the last map
  recenter(sensor_origin);
  // Clear first, then mark (costmap_2d ObstacleLayer::updateBounds order). Clearing only
  // lowers cells, so counts taken now let each ray skip the stretches with nothing to clear.
  lethal_counts_.build(obstacle_, nx_, ny_);
  for (const Vec2& hit : hit_points) {
    if (!std::isfinite(hit.x()) || !std::isfinite(hit.y())) continue;
    raytrace_clear(sensor_origin, hit, params_.raytrace_range);
  }
  if (params_.inf_is_valid) {
    for (const Vec2& end : no_return_ray_ends) {
      if (!std::isfinite(end.x()) || !std::isfinite(end.y())) continue;
      raytrace_clear(sensor_origin, end, params_.raytrace_range);
    }
  }
  for (const Vec2& hit : hit_points) {
    if (!std::isfinite(hit.x()) || !std::isfinite(hit.y())) continue;
    if ((hit - sensor_origin).norm() > params_.obstacle_range) continue;
    int ix, iy;
    if (world_to_cell(hit, ix, iy)) obstacle_[static_cast<std::size_t>(iy) * nx_ + ix] = 1;
  }
}

}  // namespace sidestep::planner
