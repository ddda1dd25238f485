// The trial's global planner: A* replanned at a fixed tick rate over known map + sensed cells.
#include "bench/trial/global_path.hpp"

#include <algorithm>
#include <cmath>

namespace sidestep::bench {

std::vector<planner::Vec2> straight_path(const planner::Vec2& start, const planner::Vec2& goal, double step) {
  const double length = (goal - start).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
  std::vector<planner::Vec2> path;
  path.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) path.push_back(start + (static_cast<double>(i) / n) * (goal - start));
  return path;
}

namespace {
planner::GlobalPlannerParams inflated_by(planner::GlobalPlannerParams p, double robot_radius) {
  p.inflation_radius = robot_radius;
  return p;
}

bool same_grid(const planner::OccupancyGrid& a, const planner::OccupancyGrid& b) {
  return a.origin == b.origin && a.resolution == b.resolution && a.width == b.width && a.height == b.height &&
         a.occupied == b.occupied;
}
}  // namespace

KnownMapCache::Entry& KnownMapCache::entry(const planner::OccupancyGrid& map, const planner::GlobalPlannerParams& params) {
  for (const auto& e : entries_)
    if (e->params == params && same_grid(e->map, map)) return *e;
  auto e = std::make_unique<Entry>();
  e->map = map;
  e->params = params;
  e->planner = std::make_unique<const planner::GlobalPlanner>(map, params);
  entries_.push_back(std::move(e));
  return *entries_.back();
}

const planner::GlobalPlanner& KnownMapCache::planner(const planner::OccupancyGrid& map,
                                                     const planner::GlobalPlannerParams& params) {
  std::lock_guard lock(mutex_);
  return *entry(map, params).planner;
}

std::shared_ptr<const planner::GoalField> KnownMapCache::goal_field(const planner::OccupancyGrid& map,
                                                                    const planner::GlobalPlannerParams& params,
                                                                    const planner::Vec2& goal) {
  std::lock_guard lock(mutex_);
  Entry& e = entry(map, params);
  for (const auto& [g, field] : e.fields)
    if (g == goal) return field;
  e.fields.emplace_back(goal, e.planner->compute_goal_field(goal));
  return e.fields.back().second;
}

KnownMapCache::LentPlanner KnownMapCache::lend_planner(const planner::OccupancyGrid& map,
                                                       const planner::GlobalPlannerParams& params) {
  std::lock_guard lock(mutex_);
  Entry& e = entry(map, params);
  std::unique_ptr<planner::GlobalPlanner> p;
  if (e.idle.empty()) {
    p = std::make_unique<planner::GlobalPlanner>(*e.planner);
  } else {
    p = std::move(e.idle.back());
    e.idle.pop_back();
  }
  return LentPlanner(p.release(), GiveBack{this, &e});
}

void KnownMapCache::GiveBack::operator()(planner::GlobalPlanner* p) const {
  std::unique_ptr<planner::GlobalPlanner> owned(p);  // never null: unique_ptr calls no deleter on null
  if (cache == nullptr) return;
  owned->set_sensed_cells({});  // back to the known map, outside the lock
  std::lock_guard lock(cache->mutex_);
  entry->idle.push_back(std::move(owned));
}

GlobalPathProvider::GlobalPathProvider(const planner::OccupancyGrid& known_map, double robot_radius,
                                       const GlobalPathParams& params,
                                       const planner::GlobalPlannerParams& planner_params, KnownMapCache* cache)
    : planner_params_(inflated_by(planner_params, robot_radius)),
      own_cache_(cache ? nullptr : std::make_unique<KnownMapCache>()),
      cache_(cache ? cache : own_cache_.get()),
      known_(&cache_->planner(known_map, planner_params_)),
      sensed_(planner_params.plan_with_sensed_obstacles ? cache_->lend_planner(known_map, planner_params_) : nullptr),
      layer_(planner_params.plan_with_sensed_obstacles ? known_map : planner::OccupancyGrid{}, planner_params),
      use_sensed_(planner_params.plan_with_sensed_obstacles),
      params_(params) {}

void GlobalPathProvider::observe(const planner::Vec2& sensor_origin, const std::vector<planner::Vec2>& hits) {
  if (use_sensed_) layer_.update(sensor_origin, hits);
}

const std::vector<planner::Vec2>& GlobalPathProvider::path(std::int64_t control_tick, const planner::Vec2& position,
                                                           const planner::Vec2& goal) {
  const bool new_goal = goal != goal_;
  const bool due = last_plan_tick_ < 0 || control_tick - last_plan_tick_ >= params_.replan_every_ticks;
  if (!new_goal && !due) return path_;
  if (new_goal) {
    have_path_ = false;
    field_ = cache_->goal_field(known_->map(), planner_params_, goal);
  }
  goal_ = goal;
  last_plan_tick_ = control_tick;
  planner::GlobalPlanResult r;
  // Known map: the goal's cost-to-go field is computed once per goal; each replan walks it.
  static const planner::GoalField kNoField;  // goal blocked: the plan stops at that test
  planner::GlobalPlanResult known = known_->plan_with_goal_field(field_ ? *field_ : kNoField, position, goal);
  if (use_sensed_ && known.status == planner::GlobalPlanStatus::ok) {
    // Known map + sensed cells: A* guided by the known field (a lower bound of these costs),
    // so only the detours around sensed obstacles are searched.
    sensed_->set_sensed_cells(layer_.marked_cells());
    r = sensed_->plan_guided(position, goal, field_->cost);
    if (r.status != planner::GlobalPlanStatus::ok) ++sensed_fallbacks_;
  }
  // Without an obstacle layer, or when the sensed cells leave no way: the known-map path.
  if (!use_sensed_ || r.status != planner::GlobalPlanStatus::ok) r = std::move(known);
  if (r.status == planner::GlobalPlanStatus::ok) {
    path_ = std::move(r.path);
    have_path_ = true;
  } else {
    ++failures_;
    if (!have_path_) path_ = straight_path(position, goal, params_.path_step);
  }
  return path_;
}

}  // namespace sidestep::bench
