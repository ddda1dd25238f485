// One closed-loop trial: scan -> perception -> local planner (with a global path) -> command
// -> physics, at the scenario's control rate, in lockstep with the simulated world.
// Wall-clock time is measured only around perceive() and plan() and at the ends; it goes
// into the timing fields and never back into the simulation.
#include "bench/trial.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "bench/global_path.hpp"
#include "bench/stack_baseline.hpp"
#include "bench/stack_context.hpp"
#include "bench/trial_mot.hpp"
#include "sim/input_error.hpp"
#include "sim/world.hpp"

namespace sidestep::bench {

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::success: return "success";
    case Outcome::collision: return "collision";
    case Outcome::timeout: return "timeout";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

planner::OccupancyGrid to_planner_grid(const sim::KnownMapGrid& g) {
  planner::OccupancyGrid out;
  out.origin = g.origin;
  out.resolution = g.resolution;
  out.width = g.width;
  out.height = g.height;
  out.occupied = g.occupied;
  return out;
}

/// The ground-truth static geometry for drawing: the known map plus the spawned obstacles.
MapView make_map_view(const sim::World& world) {
  MapView m;
  const sim::MapSpec& map = world.known_map();
  m.wall_polylines = map.walls;
  for (const auto& b : map.boxes) m.boxes.push_back(b.corners());
  for (const auto& b : world.spawned_boxes()) m.boxes.push_back(b.corners());
  for (const auto& c : map.circles) m.circles.push_back({c.center, c.radius});
  for (const auto& c : world.spawned_circles()) m.circles.push_back({c.center, c.radius});
  m.bounds_min = map.bounds_min;
  m.bounds_max = map.bounds_max;
  return m;
}

std::vector<AgentView> to_views(const std::vector<sim::AgentTruth>& agents) {
  std::vector<AgentView> out;
  out.reserve(agents.size());
  for (const auto& a : agents) {
    AgentView v;
    v.id = a.id;
    v.kind = sim::to_string(a.kind);
    v.position = a.position;
    v.velocity = a.velocity;
    v.radius = a.radius;
    for (const auto& leg : a.legs) v.legs.push_back({leg.center, leg.radius});
    v.polygon = a.polygon;
    out.push_back(std::move(v));
  }
  return out;
}

double median_us(std::vector<double> samples) {
  if (samples.empty()) return 0.0;
  const auto mid = samples.begin() + static_cast<std::ptrdiff_t>(samples.size() / 2);
  std::nth_element(samples.begin(), mid, samples.end());
  if (samples.size() % 2 == 1) return *mid;
  const double upper = *mid;
  return 0.5 * (upper + *std::max_element(samples.begin(), mid));
}

double micros_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

/// Comfort and smoothness metrics accumulated once per control tick.
struct MotionMetrics {
  std::vector<double> v_cmd, omega_cmd;
  long intimate_ticks = 0, personal_ticks = 0;  // counted, so the seconds are exact multiples

  void add_command(const planner::VelocityCommand& c) {
    v_cmd.push_back(c.v);
    omega_cmd.push_back(c.omega);
  }
  void add_people(const Vec2& robot, double robot_radius, const std::vector<sim::AgentTruth>& agents) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& a : agents)
      if (a.kind == sim::AgentKind::person) nearest = std::min(nearest, (a.position - robot).norm() - a.radius - robot_radius);
    if (nearest < 0.45) ++intimate_ticks;
    if (nearest < 1.2) ++personal_ticks;
  }
  /// mean |v_k - 2 v_{k-1} + v_{k-2}| / T^2 over the commands [m/s^3].
  double mean_abs_jerk(double period) const {
    if (v_cmd.size() < 3) return 0.0;
    double sum = 0.0;
    for (std::size_t k = 2; k < v_cmd.size(); ++k) sum += std::abs(v_cmd[k] - 2.0 * v_cmd[k - 1] + v_cmd[k - 2]);
    return sum / (period * period) / static_cast<double>(v_cmd.size() - 2);
  }
  /// mean |omega_k - omega_{k-1}| [rad/s].
  double angular_variation() const {
    if (omega_cmd.size() < 2) return 0.0;
    double sum = 0.0;
    for (std::size_t k = 1; k < omega_cmd.size(); ++k) sum += std::abs(omega_cmd[k] - omega_cmd[k - 1]);
    return sum / static_cast<double>(omega_cmd.size() - 1);
  }
};

}  // namespace

TrialResult run_trial(const TrialRequest& request) {
  const Clock::time_point wall_start = Clock::now();
  if (request.scenario == nullptr) throw InputError("run_trial: no scenario given");
  const sim::Scenario& scenario = *request.scenario;
  std::optional<StackRegistry> own_registry;
  if (request.registry == nullptr) own_registry = builtin_stacks();
  const StackRegistry& registry = request.registry != nullptr ? *request.registry : *own_registry;
  if (!registry.contains(request.method)) {
    std::string known;
    for (const auto& n : registry.names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError(describe_input_error("", 0, "method", "unknown method; known: " + known, request.method));
  }

  std::mt19937_64 rng(request.seed);
  sim::World world(scenario, rng);
  const planner::OccupancyGrid grid = to_planner_grid(world.known_grid());
  const StackContext ctx = make_stack_context(scenario, registry.preset(request.method), &grid, world.control_period());
  Stack stack = registry.make(request.method, ctx);
  const planner::GlobalPlannerParams& global_params = ctx.planner.global;
  GlobalPathProvider global_planner(grid, scenario.robot.radius, GlobalPathParams{}, global_params);
  std::vector<Vec2> layer_hits, layer_no_returns;
  const bool score_tracks = stack.perception && stack.perception->tracks_obstacles();
  TrialMotScorer mot;

  TrialResult result;
  result.seed = request.seed;
  result.method = request.method;
  result.time_to_goal_s = std::numeric_limits<double>::quiet_NaN();
  result.min_clearance_m = std::numeric_limits<double>::infinity();

  const double period = world.control_period();
  const auto& goals = scenario.goals.points;
  std::size_t goal_index = 0;
  MotionMetrics motion;
  std::vector<double> perception_us, planning_us;
  const bool observing = static_cast<bool>(request.observer);
  std::optional<MapView> map_view;
  if (observing) map_view = make_map_view(world);
  std::vector<Vec2> trail;
  Scan scan;
  std::int64_t control_tick = 0;
  // The control loop ends on the first tick whose time reaches the limit.
  const auto last_tick = static_cast<std::int64_t>(std::llround(scenario.time_limit_s / period));

  for (;; ++control_tick) {
    const sim::RobotTruth truth = world.robot();
    const Vec2 position(truth.pose.x, truth.pose.y);
    result.min_clearance_m = std::min(result.min_clearance_m, world.clearance());
    while (goal_index < goals.size() && (goals[goal_index] - position).norm() <= scenario.goals.tolerance) ++goal_index;
    if (goal_index == goals.size()) {
      result.outcome = Outcome::success;
      result.time_to_goal_s = world.time_s();
      break;
    }
    if (world.collided()) {
      result.outcome = Outcome::collision;
      result.collision_with = world.collision().with;
      break;
    }
    if (control_tick >= last_tick) {
      result.outcome = Outcome::timeout;
      break;
    }

    world.scan_into(scan);
    const Pose2 estimate = world.estimated_pose();
    scan.sensor_pose = estimate;  // the stack sees the scan where it believes the robot is
    if (global_planner.uses_sensed_obstacles()) {  // the global costmap's obstacle layer, same for every stack
      scan_end_points(scan, global_params.raytrace_range, layer_hits, layer_no_returns);
      global_planner.observe(Vec2(estimate.x, estimate.y), layer_hits);
    }

    planner::ObstacleSet obstacles;
    if (stack.perception) {
      const Clock::time_point t0 = Clock::now();
      obstacles = stack.perception->perceive(scan);
      perception_us.push_back(micros_since(t0));
    }
    planner::RobotState state;
    state.position = Vec2(estimate.x, estimate.y);
    state.theta = estimate.theta;
    state.v = truth.v;
    state.omega = truth.omega;
    const std::vector<Vec2>& global_path = global_planner.path(control_tick, state.position, goals[goal_index]);
    const Clock::time_point t1 = Clock::now();
    const planner::LocalPlan plan = stack.local_planner->plan(state, global_path, obstacles);
    planning_us.push_back(micros_since(t1));
    world.set_command(plan.command.v, plan.command.omega);

    const std::vector<sim::AgentTruth> agents = world.agents();
    motion.add_command(plan.command);
    motion.add_people(position, scenario.robot.radius, agents);
    if (score_tracks) mot.add_frame(scan, agents, obstacles);

    if (observing) {
      trail.push_back(position);
      FrameSnapshot snap;
      snap.tick = control_tick;
      snap.time_s = world.time_s();
      snap.robot_pose = truth.pose;
      snap.robot_v = truth.v;
      snap.robot_omega = truth.omega;
      snap.robot_radius = scenario.robot.radius;
      snap.command = plan.command;
      snap.map = &*map_view;
      snap.agents = to_views(agents);
      snap.scan = &scan;
      snap.perceived = obstacles;
      snap.global_path = global_path;
      snap.local_plan = plan.trajectory;
      snap.robot_trail = trail;
      snap.goals = goals;
      request.observer(snap);
    }

    world.step_control_period();
    const sim::RobotTruth after = world.robot();
    result.path_length_m += std::hypot(after.pose.x - truth.pose.x, after.pose.y - truth.pose.y);
  }

  result.sim_time_s = world.time_s();
  if (score_tracks) result.mot = mot.result();
  result.mean_abs_jerk = motion.mean_abs_jerk(period);
  result.angular_velocity_variation = motion.angular_variation();
  result.time_intimate_s = static_cast<double>(motion.intimate_ticks) * period;
  result.time_personal_s = static_cast<double>(motion.personal_ticks) * period;
  result.perception_us_median = median_us(std::move(perception_us));
  result.planning_us_median = median_us(std::move(planning_us));
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return result;
}

}  // namespace sidestep::bench
