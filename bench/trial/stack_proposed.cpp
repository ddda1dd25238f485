// The `proposed` stack: tracker + TEB.
#include "bench/trial/stack_proposed.hpp"

#include <cmath>
#include <memory>

#include "bench/params/param_set.hpp"
#include "planner/costmap_to_polygons.hpp"

namespace sidestep::bench {

namespace {

bool explained_by_dynamic_track(const tracker::Circle& c, const std::vector<tracker::TrackedCircle>& tracks) {
  for (const auto& t : tracks) {
    if (!t.confirmed || !t.dynamic || t.coasting) continue;
    // The detection lies inside the track's (margin-enlarged) disc: it is that track.
    if ((c.center - t.center).norm() <= t.radius) return true;
  }
  return false;
}

/// True when some sampled return lies farther than `tolerance` from the detection's circle.
bool circle_misfits(const tracker::Circle& c, double tolerance) {
  for (int k = 0; k < c.surface.n; ++k)
    if (std::abs((c.surface.p[k] - c.center).norm() - c.true_radius) > tolerance) return true;
  return false;
}

/// The detection's surface sample as a CCW convex polygon (a point or a line when degenerate).
planner::PolygonObstacle surface_hull(const tracker::SurfacePoints& surface) {
  std::vector<planner::Vec2> points(surface.p.begin(), surface.p.begin() + surface.n);
  return {planner::convex_hull(std::move(points), 0.0)};
}

}  // namespace

planner::ObstacleSet to_obstacle_set(const tracker::TrackerOutput& out,
                                     const tracker::TrackerParams::Classification& shape) {
  planner::ObstacleSet set;
  set.segments.reserve(out.segments.size());
  for (const auto& s : out.segments) set.segments.push_back({s.first_point, s.last_point});
  for (const auto& t : out.tracks) {
    if (!t.confirmed || !t.dynamic) continue;
    planner::CircleObstacle c;
    c.center = t.center + t.velocity * out.latency_s;
    c.velocity = t.velocity;
    c.radius = t.radius;
    c.true_radius = t.true_radius;
    c.dynamic = true;
    c.id = t.id;
    set.circles.push_back(c);
  }
  for (const auto& d : out.circles) {
    if (explained_by_dynamic_track(d, out.tracks)) continue;
    if (shape.static_shape == tracker::StaticShape::surface_hull && d.surface.n > 0 &&
        (shape.circle_fit_tolerance <= 0.0 || circle_misfits(d, shape.circle_fit_tolerance))) {
      set.polygons.push_back(surface_hull(d.surface));
      continue;
    }
    planner::CircleObstacle c;
    c.center = d.center;
    c.radius = d.radius;
    c.true_radius = d.true_radius;
    c.dynamic = false;
    set.circles.push_back(c);
  }
  return set;
}

TrackerPerception::TrackerPerception(const tracker::TrackerParams& params, const planner::OccupancyGrid* known_map)
    : tracker_(params, known_map ? std::optional<OccupancyGrid>(*known_map)
                                 : std::nullopt),
      shape_(params.classification) {}

planner::ObstacleSet TrackerPerception::perceive(const Scan& scan) {
  return to_obstacle_set(tracker_.process(scan), shape_);
}

TebLocalPlanner::TebLocalPlanner(const planner::PlannerParams& params, const StackContext& ctx)
    : teb_(params, ctx.robot) {
  if (ctx.known_map) teb_.set_static_map(*ctx.known_map);  // the static layer upstream TEB sees (planner params)
}

planner::LocalPlan TebLocalPlanner::plan(const planner::RobotState& state, const std::vector<planner::Vec2>& global_path,
                                         const planner::ObstacleSet& obstacles) {
  return teb_.plan(state, global_path, obstacles);
}

tracker::TrackerParams experiment_tracker_params() { return preset_params("experiments").tracker; }

tracker::TrackerParams paper_tracker_params() { return preset_params("paper").tracker; }

Stack make_proposed_stack(const StackContext& ctx) {
  Stack s;
  s.perception = std::make_unique<TrackerPerception>(ctx.tracker, ctx.known_map);
  s.local_planner = std::make_unique<TebLocalPlanner>(ctx.planner, ctx);
  return s;
}

}  // namespace sidestep::bench
