#include "planner/global_planner.hpp"

#include "planner/distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace sidestep::planner {

namespace {
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
}  // namespace

const char* to_string(GlobalPlanStatus s) {
  switch (s) {
    case GlobalPlanStatus::ok: return "ok";
    case GlobalPlanStatus::start_blocked: return "start_blocked";
    case GlobalPlanStatus::goal_blocked: return "goal_blocked";
    case GlobalPlanStatus::no_path: return "no_path";
  }
  return "?";
}

GlobalPlanner::GlobalPlanner(const OccupancyGrid& map, const GlobalPlannerParams& params)
    : map_(map), params_(params), field_(std::make_shared<const GoalField>()) {
  const int w = map_.width, h = map_.height;
  const double res = map_.resolution;
  cap_ = params_.inflation_radius + std::max(params_.cost_decay_dist, params_.shortcut_clearance) + res;
  dist_ = capped_distance_field(map_, cap_);
  const std::size_t n = static_cast<std::size_t>(w) * h;
  known_occupied_ = map_.occupied;
  known_dist_ = dist_;
  flags_.assign(static_cast<std::size_t>(w + 2) * static_cast<std::size_t>(h + 2), kOccupiedFlag);  // border: off the map
  for (int iy = 0; iy < h; ++iy)
    for (int ix = 0; ix < w; ++ix) refresh_flags(static_cast<std::size_t>(iy) * w + ix);
  is_touched_.assign(n, 0);
  g_.assign(n, 0.0);
  parent_.assign(n, -1);
  stamp_.assign(n, 0u);
  closed_.assign(n, 0);
}

void GlobalPlanner::stamp_distances(int ix, int iy) {
  // The disc of exact distances the constructor stamps around a boundary cell.
  const int w = map_.width;
  const double res = map_.resolution;
  const int rc = static_cast<int>(std::ceil(cap_ / res));
  for (int dy = -rc; dy <= rc; ++dy) {
    for (int dx = -rc; dx <= rc; ++dx) {
      const int jx = ix + dx, jy = iy + dy;
      if (!map_.in_bounds(jx, jy)) continue;
      const float d = static_cast<float>(std::sqrt(double(dx * dx + dy * dy)) * res);
      const std::size_t j = static_cast<std::size_t>(jy) * w + jx;
      if (d < dist_[j]) {
        if (!is_touched_[j]) {
          is_touched_[j] = 1;
          touched_.push_back(static_cast<int>(j));
        }
        dist_[j] = d;
      }
    }
  }
}

void GlobalPlanner::set_sensed_cells(const std::vector<int>& cells) {
  // Undo the previous set, then stamp the new one. Every sensed cell is treated as a
  // boundary cell (scan hits are outlines); stamping is order-independent (a minimum).
  for (int j : touched_) {
    dist_[static_cast<std::size_t>(j)] = known_dist_[static_cast<std::size_t>(j)];
    is_touched_[static_cast<std::size_t>(j)] = 0;
    refresh_flags(static_cast<std::size_t>(j));
  }
  touched_.clear();
  for (int j : sensed_) {
    map_.occupied[static_cast<std::size_t>(j)] = known_occupied_[static_cast<std::size_t>(j)];
    refresh_flags(static_cast<std::size_t>(j));
  }
  sensed_.clear();
  const int n = map_.width * map_.height;
  for (int j : cells) {
    if (j < 0 || j >= n || map_.occupied[static_cast<std::size_t>(j)]) continue;
    map_.occupied[static_cast<std::size_t>(j)] = 1;
    sensed_.push_back(j);
    stamp_distances(j % map_.width, j / map_.width);
  }
  for (int j : sensed_) refresh_flags(static_cast<std::size_t>(j));
  for (int j : touched_) refresh_flags(static_cast<std::size_t>(j));
  field_ = std::make_shared<const GoalField>();  // the cost-to-go field was computed on the old costs
}

void GlobalPlanner::refresh_flags(std::size_t j) {
  const int w = map_.width;
  const std::size_t padded = (j / static_cast<std::size_t>(w) + 1) * static_cast<std::size_t>(w + 2) + j % w + 1;
  flags_[padded] = static_cast<std::uint8_t>((map_.occupied[j] != 0 ? kOccupiedFlag : 0) |
                                             (dist_[j] < params_.inflation_radius ? kInflatedFlag : 0));
}

double GlobalPlanner::obstacle_distance(int ix, int iy) const {
  if (!map_.in_bounds(ix, iy)) return 0.0;
  return dist_[static_cast<std::size_t>(iy) * map_.width + ix];
}

bool GlobalPlanner::inflated(int ix, int iy) const {
  return obstacle_distance(ix, iy) < params_.inflation_radius;
}

bool GlobalPlanner::cell_of(const Vec2& p, int& ix, int& iy) const {
  ix = iy = -1;
  if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return false;
  const double fx = (p.x() - map_.origin.x()) / map_.resolution, fy = (p.y() - map_.origin.y()) / map_.resolution;
  if (fx < 0.0 || fy < 0.0 || fx >= map_.width || fy >= map_.height) return false;
  ix = static_cast<int>(std::floor((p.x() - map_.origin.x()) / map_.resolution));
  iy = static_cast<int>(std::floor((p.y() - map_.origin.y()) / map_.resolution));
  return map_.in_bounds(ix, iy);
}

Vec2 GlobalPlanner::center_of(int idx) const {
  const int ix = idx % map_.width, iy = idx / map_.width;
  return map_.origin + Vec2((ix + 0.5) * map_.resolution, (iy + 0.5) * map_.resolution);
}

bool GlobalPlanner::segment_clear(const Vec2& a, const Vec2& b, double min_dist) const {
  const double len = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.5 * map_.resolution))));
  for (int k = 0; k <= steps; ++k) {
    const Vec2 p = a + (b - a) * (static_cast<double>(k) / steps);
    int ix, iy;
    if (!cell_of(p, ix, iy) || obstacle_distance(ix, iy) < min_dist) return false;
  }
  return true;
}

GlobalPlanStatus GlobalPlanner::end_cells(const Vec2& start, const Vec2& goal, int& sx, int& sy, int& gx,
                                          int& gy) const {
  if (!cell_of(start, sx, sy) || map_.is_occupied(sx, sy)) return GlobalPlanStatus::start_blocked;
  if (!cell_of(goal, gx, gy) || inflated(gx, gy)) return GlobalPlanStatus::goal_blocked;
  return GlobalPlanStatus::ok;
}

GlobalPlanResult GlobalPlanner::plan(const Vec2& start, const Vec2& goal) { return astar(start, goal, nullptr); }

GlobalPlanResult GlobalPlanner::plan_guided(const Vec2& start, const Vec2& goal, const std::vector<double>& lower_bound) {
  if (lower_bound.size() != static_cast<std::size_t>(map_.width) * static_cast<std::size_t>(map_.height))
    return astar(start, goal, nullptr);  // not this map's field: plain octile A*
  return astar(start, goal, &lower_bound);
}

GlobalPlanResult GlobalPlanner::astar(const Vec2& start, const Vec2& goal, const std::vector<double>* lower_bound) {
  GlobalPlanResult out;
  int sx, sy, gx, gy;
  out.status = end_cells(start, goal, sx, sy, gx, gy);
  if (out.status != GlobalPlanStatus::ok) return out;
  const int w = map_.width;
  const double res = map_.resolution;
  const int s_idx = sy * w + sx, g_idx = gy * w + gx;
  if (++generation_ == 0) {  // wrapped: clear stamps once
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    generation_ = 1;
  }
  auto heuristic = [&](int ix, int iy) {
    if (lower_bound) return (*lower_bound)[static_cast<std::size_t>(iy) * w + ix];
    const double dx = std::abs(ix - gx), dy = std::abs(iy - gy);
    return res * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
  };
  AStarHeap& open = open_;
  open.clear();
  stamp_[s_idx] = generation_;
  closed_[s_idx] = 0;
  g_[s_idx] = 0.0;
  parent_[s_idx] = -1;
  open.push({heuristic(sx, sy), heuristic(sx, sy), s_idx});
  bool found = false;
  while (!open.empty()) {
    const int idx = open.top().idx;
    if (closed_[idx]) {
      open.pop();
      continue;
    }
    bool top_gone = false;  // open.push_successor: the first successor takes the top's place
    closed_[idx] = 1;
    ++out.expanded;
    if (idx == g_idx) {
      found = true;
      break;
    }
    const int ix = idx % w, iy = idx / w;
    for (int k = 0; k < 8; ++k) {
      if (!edge_allowed(ix, iy, k)) continue;
      const int j = (iy + kDy[k]) * w + ix + kDx[k];
      const int jx = ix + kDx[k], jy = iy + kDy[k];
      const double g_new = g_[idx] + step_cost(j, k);
      if (stamp_[j] != generation_) {
        stamp_[j] = generation_;
        closed_[j] = 0;
      } else if (closed_[j] || g_new >= g_[j]) {
        continue;
      }
      g_[j] = g_new;
      parent_[j] = idx;
      const double hj = heuristic(jx, jy);
      if (!std::isfinite(hj)) continue;  // no way to the goal from there even without sensed cells
      open.push_successor({g_new + hj, hj, j}, top_gone);
    }
    if (!top_gone) open.pop();
  }
  if (!found) {
    out.status = GlobalPlanStatus::no_path;
    return out;
  }
  std::vector<Vec2> raw;
  for (int idx = g_idx; idx != -1; idx = parent_[idx]) raw.push_back(center_of(idx));
  std::reverse(raw.begin(), raw.end());
  return finish(raw, start, goal, out.expanded);
}

inline bool GlobalPlanner::edge_allowed(int ix, int iy, int k) const {
  // The tests of map_.is_occupied / inflated / obstacle_distance, read from flags_ (cell
  // (ix, iy) is on the map; its neighbours may be on the border, which counts as occupied).
  const int pw = map_.width + 2;
  const std::uint8_t* from = flags_.data() + static_cast<std::ptrdiff_t>(iy + 1) * pw + (ix + 1);
  const std::uint8_t to = from[kDy[k] * pw + kDx[k]];
  if (to & kOccupiedFlag) return false;
  // Inflated cells are forbidden, except to leave them (start near a wall).
  if ((to & kInflatedFlag) &&
      !((from[0] & kInflatedFlag) && dist_[static_cast<std::size_t>(iy + kDy[k]) * map_.width + ix + kDx[k]] >=
                                         dist_[static_cast<std::size_t>(iy) * map_.width + ix]))
    return false;
  if (k >= 4 && ((from[kDx[k]] | from[kDy[k] * pw]) & kOccupiedFlag)) return false;
  return true;
}

double GlobalPlanner::step_cost(int j, int k) const {
  double clearance = 0.0;
  const double d = dist_[static_cast<std::size_t>(j)] - params_.inflation_radius;
  if (params_.cost_decay_dist > 0.0 && d < params_.cost_decay_dist)
    clearance = params_.clearance_cost_weight * (1.0 - std::max(d, 0.0) / params_.cost_decay_dist);
  return (k >= 4 ? std::sqrt(2.0) : 1.0) * map_.resolution * (1.0 + clearance);
}

GlobalPlanResult GlobalPlanner::finish(const std::vector<Vec2>& raw_cells, const Vec2& start, const Vec2& goal,
                                       int expanded) const {
  GlobalPlanResult out;
  out.expanded = expanded;
  std::vector<Vec2> raw = raw_cells;
  raw.front() = start;
  raw.back() = goal;
  if (raw.size() == 1) raw.push_back(goal);
  out.path = resample_and_smooth(prune(raw));
  for (std::size_t i = 1; i < out.path.size(); ++i) out.length += (out.path[i] - out.path[i - 1]).norm();
  out.status = GlobalPlanStatus::ok;
  return out;
}

std::shared_ptr<const GoalField> GlobalPlanner::dijkstra_from(int g_idx) const {
  // Dijkstra from the goal over reversed edges: cost(i) = min_k step(i -> j) + cost(j).
  const int w = map_.width;
  const std::size_t n = static_cast<std::size_t>(w) * map_.height;
  auto field = std::make_shared<GoalField>();
  field->goal = g_idx;
  field->cost.assign(n, std::numeric_limits<double>::infinity());
  field->next.assign(n, -1);
  std::vector<unsigned char> done(n, 0);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  field->cost[static_cast<std::size_t>(g_idx)] = 0.0;
  open.emplace(0.0, g_idx);
  while (!open.empty()) {
    const auto [c, j] = open.top();
    open.pop();
    if (done[static_cast<std::size_t>(j)]) continue;
    done[static_cast<std::size_t>(j)] = 1;
    ++field->expanded;
    const int jx = j % w, jy = j / w;
    const double step_into_j[2] = {step_cost(j, 0), step_cost(j, 4)};  // straight, diagonal
    for (int k = 0; k < 8; ++k) {
      // predecessor i = j - d_k moves into j with direction k
      const int ix = jx - kDx[k], iy = jy - kDy[k];
      if (!map_.in_bounds(ix, iy)) continue;
      const int i = iy * w + ix;
      // A settled predecessor has cost <= c < c + step: it would not improve, skip its tests.
      const std::uint8_t flags = flags_[static_cast<std::size_t>(iy + 1) * (w + 2) + (ix + 1)];
      if (done[static_cast<std::size_t>(i)] || (flags & kOccupiedFlag) || !edge_allowed(ix, iy, k)) continue;
      const double ci = c + step_into_j[k >= 4 ? 1 : 0];
      if (ci < field->cost[static_cast<std::size_t>(i)]) {
        field->cost[static_cast<std::size_t>(i)] = ci;
        field->next[static_cast<std::size_t>(i)] = j;
        open.emplace(ci, i);
      }
    }
  }
  return field;
}

std::shared_ptr<const GoalField> GlobalPlanner::compute_goal_field(const Vec2& goal) const {
  int gx, gy;
  if (!cell_of(goal, gx, gy) || inflated(gx, gy)) return nullptr;  // end_cells' goal test
  return dijkstra_from(gy * map_.width + gx);
}

GlobalPlanResult GlobalPlanner::plan_with_goal_field(const Vec2& start, const Vec2& goal) {
  int sx, sy, gx, gy;
  if (end_cells(start, goal, sx, sy, gx, gy) == GlobalPlanStatus::ok && field_->goal != gy * map_.width + gx)
    field_ = dijkstra_from(gy * map_.width + gx);
  return plan_with_goal_field(*field_, start, goal);
}

GlobalPlanResult GlobalPlanner::plan_with_goal_field(const GoalField& field, const Vec2& start, const Vec2& goal) const {
  GlobalPlanResult out;
  int sx, sy, gx, gy;
  out.status = end_cells(start, goal, sx, sy, gx, gy);
  if (out.status != GlobalPlanStatus::ok) return out;
  const int w = map_.width;
  const int g_idx = gy * w + gx;
  if (field.goal != g_idx) return plan_with_goal_field(*dijkstra_from(g_idx), start, goal);
  const int s_idx = sy * w + sx;
  if (!std::isfinite(field.cost[static_cast<std::size_t>(s_idx)])) {
    out.status = GlobalPlanStatus::no_path;
    return out;
  }
  std::vector<Vec2> raw;
  for (int idx = s_idx; idx != -1; idx = field.next[static_cast<std::size_t>(idx)]) raw.push_back(center_of(idx));
  return finish(raw, start, goal, field.expanded);
}

std::vector<Vec2> GlobalPlanner::prune(const std::vector<Vec2>& raw) const {
  // Greedy line of sight: from each kept waypoint advance while the chord to the next raw
  // point keeps inflation_radius + shortcut_clearance; the next raw point is always allowed.
  const double min_dist = params_.inflation_radius + params_.shortcut_clearance;
  std::vector<Vec2> out{raw.front()};
  std::size_t i = 0;
  while (i + 1 < raw.size()) {
    // Galloping then bisection for the farthest visible point (visibility along a grid
    // path is treated as monotone; a missed shortcut only leaves an extra waypoint).
    std::size_t best = i + 1, bad = raw.size();
    for (std::size_t step = 1; best + step < raw.size(); step *= 2) {
      if (!segment_clear(raw[i], raw[best + step], min_dist)) {
        bad = best + step;
        break;
      }
      best += step;
    }
    if (bad == raw.size() && best + 1 < raw.size()) {
      if (segment_clear(raw[i], raw.back(), min_dist)) best = raw.size() - 1; else bad = raw.size() - 1;
    }
    while (bad < raw.size() && bad - best > 1) {
      const std::size_t mid = best + (bad - best) / 2;
      if (segment_clear(raw[i], raw[mid], min_dist)) best = mid; else bad = mid;
    }
    out.push_back(raw[best]);
    i = best;
  }
  return out;
}

std::vector<Vec2> GlobalPlanner::resample_and_smooth(const std::vector<Vec2>& pruned) const {
  std::vector<Vec2> pts{pruned.front()};
  const double ds = params_.waypoint_spacing;
  for (std::size_t i = 1; i < pruned.size(); ++i) {
    const Vec2 a = pruned[i - 1], b = pruned[i];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / ds)));
    for (int k = 1; k <= n; ++k) pts.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  for (int pass = 0; pass < params_.smoothing_iterations; ++pass) {
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
      const Vec2 target = 0.5 * (pts[i - 1] + pts[i + 1]);
      const Vec2 moved = pts[i] + params_.smoothing_weight * (target - pts[i]);
      int ix, iy;
      if (cell_of(moved, ix, iy) && !inflated(ix, iy)) pts[i] = moved;
    }
  }
  return pts;
}

}  // namespace sidestep::planner
