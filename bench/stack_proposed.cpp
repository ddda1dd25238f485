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
    : teb_(params, robot_limits(ctx)) {
  if (ctx.known_map) teb_.set_static_map(*ctx.known_map);  // the static layer upstream TEB sees (planner params)
}

planner::LocalPlan TebLocalPlanner::plan(const planner::RobotState& state, const std::vector<planner::Vec2>& global_path,
                                         const planner::ObstacleSet& obstacles) {
  return teb_.plan(state, global_path, obstacles);
}

tracker::TrackerParams experiment_tracker_params() {
  tracker::TrackerParams p;  // the paper as printed; then the sensible variants, with reasons
  // Eq. (4) as printed shrinks the split threshold beyond T_d although III-A-2 says it grows
  // with range; `growing` does what the text says (README "Variants").
  p.segmentation.variant = tracker::SegmentationVariant::growing;
  // At 0.36 deg a person closer than ~5 m gives >= T_N = 10 points, so Algorithm 1 makes it
  // a line and it is never tracked; a block with a chord under 0.7 m is person-sized: a circle.
  p.classification.circle_rule = tracker::CircleRule::point_count_or_chord;
  // A person whose legs are more than W apart gives two blocks; one obstacle, not two tracks.
  p.classification.circle_merge_distance = 0.45;
  // With the paper's 5 m gates every new person near an old track is a fission of it. The
  // Mahalanobis gate follows the Kalman prediction; the motion gate (max_speed x time since
  // the last hit) let a track coasting behind one person grab the next person's leg, then
  // fuse with that person's track (tests/bench/test_tracker_accuracy.cpp, 3 crossing people:
  // velocity RMSE 0.26 -> 0.10 m/s with accel_std 0.5, MOTA 0.93 -> 0.96). accel_std 0.5
  // m/s^2: walking people keep their velocity over a scan; 1.0 let the leg swing into the
  // velocity. On the studies the pair is neutral (proposed, 100 person trials: 56 % ->
  // 57 %; 30 trials each: zshape3 28 -> 26, zshape6 22 -> 22, forest 0 -> 0, headon 90/90).
  p.association.gate = tracker::GateVariant::mahalanobis;
  p.kalman.accel_std = 0.5;  // [m/s^2] see above; library default (ours) stays 1.0
  // Algorithm 1's printed test (a line when D_max < 0.2 |S|) keeps L-shaped wall corners
  // as one line cutting through free space; in the Z map those phantom walls pin the robot
  // against real ones (zshape3, 20 trials: 26 % success with 17 wall collisions printed,
  // 55 % with none using obstacle_detector's absolute test). Those numbers predate the TEB's
  // rejection of bands that cross segments (planner reject_obstacle_crossing_bands); with it
  // the printed test is no worse: results/variants/zshape3 (50 trials) gives proposed 96 %
  // against proposed-paper 98 %, within the Wilson intervals. See README "Variants".
  p.classification.split_criterion = tracker::SplitCriterion::absolute;
  // No person walks in zshape3, yet its 20 trials logged 69..1635 dynamic-track scans each
  // (MOT false positives); the 9 timeouts all had >= 634, the fast successes ~70. A chord
  // midpoint slides along a static post as the viewpoint moves, the KF reads that as motion
  // past the 0.3 m/s gate, and TEB steers round phantom movers. The least-squares centre of
  // a round post does not move with the viewpoint. The margin: TEB already keeps
  // min_obstacle_dist 0.25 m, so 0.25 m more on every circle closed 2.5 m legs to a
  // 0.3 m post; 0.1 m keeps the lidar's noise and the robot still passes.
  // 20 trials each, split absolute only -> + least_squares + safety_margin 0.1:
  // zshape3 55 % -> 90 %, zshape6 35 % -> 65 %, person 60 % -> 65 %, forest 0 % -> 0 %,
  // headon (10 x 9 speeds) 100 % -> 100 %. Margin 0.1 alone: zshape3 85 %; lsq alone 65 %.
  p.classification.circle_variant = tracker::CircleVariant::least_squares;
  p.classification.safety_margin = 0.1;  // [m] see above; library default stays obstacle_detector's 0.25
  // Motion from evidence: dynamic only where free space was violated (DATMO), so posts, boxes
  // and walls whose fitted centres slide with the viewpoint stay static.
  p.motion_evidence.variant = tracker::MotionEvidenceVariant::free_space;
  // A walker hidden for 1 s behind another keeps its track and id (test_motion_evidence.cpp).
  p.management.deletion_time = 1.5;  // [s]
  return p;
}

tracker::TrackerParams paper_tracker_params() {
  tracker::TrackerParams p;  // the defaults ARE the paper; spelled out so this stack reads on its own
  p.preprocess.median_mode = tracker::MedianMode::centered;                 // eq. (2), t-1..t+1
  p.segmentation.variant = tracker::SegmentationVariant::printed;           // eq. (4) as printed
  p.classification.split_criterion = tracker::SplitCriterion::relative_chord;  // Algorithm 1
  p.classification.circle_variant = tracker::CircleVariant::chord_midpoint;    // III-A-3
  p.classification.circle_rule = tracker::CircleRule::point_count;          // circles: < T_N points
  p.classification.circle_merge_distance = 0.0;                             // no merging of circles
  p.association.gate = tracker::GateVariant::paper;                         // gates 5, 3, T_max only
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

Stack make_proposed_paper_stack(const StackContext& ctx) { return make_tracker_teb_stack(ctx, paper_tracker_params()); }

}  // namespace sidestep::bench
