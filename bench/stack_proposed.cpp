// The `proposed` stack: tracker + TEB.
#include "bench/stack_proposed.hpp"

#include <memory>

namespace sidestep::bench {

tracker::BackgroundMap to_background_map(const planner::OccupancyGrid& grid) {
  tracker::BackgroundMap m;
  m.origin = grid.origin;
  m.resolution = grid.resolution;
  m.width = grid.width;
  m.height = grid.height;
  m.occupied = grid.occupied;
  return m;
}

namespace {

bool explained_by_dynamic_track(const tracker::Circle& c, const std::vector<tracker::TrackedCircle>& tracks) {
  for (const auto& t : tracks) {
    if (!t.confirmed || !t.dynamic || t.coasting) continue;
    // The detection lies inside the track's (margin-enlarged) disc: it is that track.
    if ((c.center - t.center).norm() <= t.radius) return true;
  }
  return false;
}

}  // namespace

planner::ObstacleSet to_obstacle_set(const tracker::TrackerOutput& out) {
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
    : tracker_(params, known_map ? std::optional<tracker::BackgroundMap>(to_background_map(*known_map))
                                 : std::nullopt) {}

planner::ObstacleSet TrackerPerception::perceive(const Scan& scan) {
  return to_obstacle_set(tracker_.process(scan));
}

planner::RobotLimits robot_limits(const StackContext& ctx) {
  planner::RobotLimits r;
  r.radius = ctx.robot_radius;
  r.max_v = ctx.max_v;
  r.max_omega = ctx.max_omega;
  r.acc_v = ctx.max_acc_v;
  r.acc_omega = ctx.max_acc_omega;
  return r;
}

TebLocalPlanner::TebLocalPlanner(const planner::PlannerParams& params, const StackContext& ctx)
    : teb_(params, robot_limits(ctx)) {}

planner::LocalPlan TebLocalPlanner::plan(const planner::RobotState& state, const std::vector<planner::Vec2>& global_path,
                                         const planner::ObstacleSet& obstacles) {
  return teb_.plan(state, global_path, obstacles);
}

tracker::TrackerParams experiment_tracker_params() {
  tracker::TrackerParams p;
  // Algorithm 1's printed test (a line when D_max < 0.2 |S|) keeps L-shaped wall corners
  // as one line cutting through free space; in the Z map those phantom walls pin the robot
  // against real ones (zshape3, 20 trials: 26 % success with 17 wall collisions printed,
  // 55 % with none using obstacle_detector's absolute test). See README "Variants".
  p.classification.split_criterion = tracker::SplitCriterion::absolute;
  return p;
}

namespace {

Stack make_tracker_teb_stack(const StackContext& ctx, const tracker::TrackerParams& tracker_params) {
  planner::PlannerParams params;
  params.teb.control_period = ctx.control_period;
  Stack s;
  s.perception = std::make_unique<TrackerPerception>(tracker_params, ctx.known_map);
  s.local_planner = std::make_unique<TebLocalPlanner>(params, ctx);
  return s;
}

}  // namespace

Stack make_proposed_stack(const StackContext& ctx) { return make_tracker_teb_stack(ctx, experiment_tracker_params()); }

Stack make_proposed_paper_stack(const StackContext& ctx) { return make_tracker_teb_stack(ctx, tracker::TrackerParams{}); }

}  // namespace sidestep::bench
