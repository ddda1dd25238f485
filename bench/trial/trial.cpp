// One closed-loop trial: sense (scan) -> perceive -> plan (with a global path) -> act
// (command) -> step physics -> score, at the scenario's control rate, in lockstep with the
// simulated world. Scans and commands travel through delay lines (delays:, whole physics
// ticks). Wall-clock time is measured only around perceive() and plan() and at the ends; it
// goes into the timing fields and, only with delays.compute_scale > 0, into the command delay.
#include "bench/trial/trial.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "bench/trial/costmap_guard.hpp"
#include "bench/trial/global_path.hpp"
#include "bench/trial/latency_compensation.hpp"
#include "bench/trial/stack_baseline.hpp"
#include "bench/trial/stack_context.hpp"
#include "bench/trial/trial_mot.hpp"
#include "sim/delay_line.hpp"
#include "core/input_error.hpp"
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


/// A scan on its way to the stack, with the ground truth of its capture instant.
struct Capture {
  Scan scan;                            ///< stamped and posed (the estimate) at capture
  std::int64_t control_tick = 0;
  std::int64_t physics_tick = 0;
  std::vector<sim::AgentTruth> agents;  ///< at capture (tracking is scored against these)
};

/// One trial's state; run() is the loop, each step a member named after it.
class TrialLoop {
 public:
  TrialLoop(const TrialRequest& request, const StackRegistry& registry, std::mt19937_64& rng)
      : request_(request),
        scenario_(*request.scenario),
        rng_(rng),
        world_(scenario_, rng),
        grid_(world_.known_grid()),
        ctx_(make_stack_context(scenario_, registry.preset(request.method), &grid_, world_.control_period())),
        stack_(make_stack(registry, request.method)),
        global_planner_(grid_, scenario_.robot.radius, GlobalPathParams{}, ctx_.planner.global, request.known_maps),
        score_tracks_(stack_.perception && stack_.perception->tracks_obstacles()),
        observing_(static_cast<bool>(request.observer)) {
    if (observing_) map_view_ = make_map_view(world_);
    if (ctx_.planner.teb.costmap_feasibility_check) feasibility_guard_.emplace(ctx_);
  }

  TrialResult run() {
    result_.seed = request_.seed;
    result_.method = request_.method;
    result_.time_to_goal_s = std::numeric_limits<double>::quiet_NaN();
    result_.min_clearance_m = std::numeric_limits<double>::infinity();
    result_.delays = scenario_.delays;
    result_.deterministic = !(scenario_.delays.compute_scale > 0.0);
    // The control loop ends on the first tick whose time reaches the limit.
    const auto last_tick = static_cast<std::int64_t>(std::llround(scenario_.time_limit_s / world_.control_period()));
    for (std::int64_t control_tick = 0;; ++control_tick) {
      const sim::RobotTruth truth = world_.robot();
      if (score_instant(truth, control_tick >= last_tick)) break;
      sense(truth, control_tick);
      step_control_period();
      const sim::RobotTruth after = world_.robot();
      result_.path_length_m += std::hypot(after.pose.x - truth.pose.x, after.pose.y - truth.pose.y);
    }
    finish_metrics();
    return result_;
  }

 private:
  /// The method's stack; with delays.compensation: predict its planner knows the delays, else
  /// with planner.delay_estimate.enabled it estimates its actuation delay.
  Stack make_stack(const StackRegistry& registry, const std::string& method) const {
    Stack stack = registry.make(method, ctx_);
    const sim::DelaySpec& d = scenario_.delays;
    if (d.compensation == sim::LatencyCompensation::predict) {
      if (d.perception_s > 0.0 || d.actuation_s > 0.0)
        stack.local_planner = std::make_unique<LatencyCompensatedPlanner>(
            std::move(stack.local_planner), KnownDelays{d.perception_s, d.actuation_s}, ctx_);
    } else if (ctx_.planner.delay_estimate.enabled) {
      stack.local_planner = std::make_unique<LatencyCompensatedPlanner>(std::move(stack.local_planner),
                                                                        ctx_.planner.delay_estimate, ctx_);
    }
    return stack;
  }

  Vec2 position(const sim::RobotTruth& t) const { return Vec2(t.pose.x, t.pose.y); }

  /// Clearance, goals reached; true (with the outcome set) on success, collision or time out.
  bool score_instant(const sim::RobotTruth& truth, bool out_of_time) {
    const auto& goals = scenario_.goals.points;
    result_.min_clearance_m = std::min(result_.min_clearance_m, world_.clearance());
    while (goal_index_ < goals.size() && (goals[goal_index_] - position(truth)).norm() <= scenario_.goals.tolerance)
      ++goal_index_;
    if (goal_index_ == goals.size()) {
      result_.outcome = Outcome::success;
      result_.time_to_goal_s = world_.time_s();
      return true;
    }
    if (world_.collided()) {
      result_.outcome = Outcome::collision;
      result_.collision_with = world_.collision().with;
      result_.collision_kind = sim::to_string(world_.collision().kind);
      return true;
    }
    if (out_of_time) {
      result_.outcome = Outcome::timeout;
      return true;
    }
    return false;
  }

  /// Takes this control tick's scan and sends it toward the stack; counts comfort metrics.
  void sense(const sim::RobotTruth& truth, std::int64_t control_tick) {
    Capture c;
    c.scan = std::move(spare_scan_);
    world_.scan_into(c.scan);
    c.scan.sensor_pose = world_.estimated_pose();  // the stack sees the scan where it believes the robot is
    c.control_tick = control_tick;
    c.physics_tick = world_.tick();
    c.agents = world_.agents();
    motion_.add_people(position(truth), scenario_.robot.radius, c.agents);
    if (observing_) trail_.push_back(position(truth));
    const sim::DelaySpec& d = scenario_.delays;
    scans_.push(world_.tick(), sim::jittered_delay_ticks(d.perception_s, d.jitter_s, scenario_.physics.rate_hz, rng_),
                std::move(c));
  }

  /// The physics ticks to the next control tick; scans and commands arrive when they are due.
  void step_control_period() {
    for (int i = 0; i < scenario_.ticks_per_control(); ++i) {
      while (scans_.ready(world_.tick())) {
        Capture c = scans_.pop();
        cycle(c);
        spare_scan_ = std::move(c.scan);
      }
      while (commands_.ready(world_.tick())) {
        const planner::VelocityCommand cmd = commands_.pop();
        world_.set_command(cmd.v, cmd.omega);
      }
      world_.step_physics_tick();
    }
  }

  /// One stack cycle on an arrived scan: perceive, plan, send the command to the wheels.
  void cycle(const Capture& c) {
    const planner::ObstacleSet obstacles = perceive(c.scan);
    const planner::RobotState state = robot_state(c);
    const std::vector<Vec2>& global_path =
        global_planner_.path(c.control_tick, state.position, scenario_.goals.points[goal_index_]);
    const Clock::time_point t0 = Clock::now();
    planner::LocalPlan plan = stack_.local_planner->plan(state, global_path, obstacles);
    if (feasibility_guard_ && !feasibility_guard_->check(state, plan)) stack_.local_planner->clear();
    planning_us_.push_back(micros_since(t0));
    act(plan.command);
    motion_.add_command(plan.command);
    if (score_tracks_) mot_.add_frame(c.scan, c.agents, obstacles);
    if (observing_) observe(c, plan, obstacles, global_path);
  }

  planner::ObstacleSet perceive(const Scan& scan) {
    if (global_planner_.uses_sensed_obstacles()) {  // the global costmap's obstacle layer, same for every stack
      scan_end_points(scan, ctx_.planner.global.raytrace_range, layer_hits_, layer_no_returns_);
      global_planner_.observe(Vec2(scan.sensor_pose.x, scan.sensor_pose.y), layer_hits_);
    }
    if (feasibility_guard_) feasibility_guard_->observe(scan);
    if (!stack_.perception) return {};
    const Clock::time_point t0 = Clock::now();
    planner::ObstacleSet obstacles = stack_.perception->perceive(scan);
    perception_us_.push_back(micros_since(t0));
    return obstacles;
  }

  /// The robot as the stack sees it now: estimated pose (the scan's, unless the scan came
  /// late) and odometry velocities.
  planner::RobotState robot_state(const Capture& c) {
    const Pose2 pose = world_.tick() == c.physics_tick ? c.scan.sensor_pose : world_.estimated_pose();
    const sim::RobotTruth odom = world_.odometry();
    planner::RobotState state;
    state.position = Vec2(pose.x, pose.y);
    state.theta = pose.theta;
    state.v = odom.v;
    state.omega = odom.omega;
    return state;
  }

  /// Sends a command toward the wheels: actuation delay (jittered), plus the scaled compute time.
  void act(const planner::VelocityCommand& command) {
    const sim::DelaySpec& d = scenario_.delays;
    const double rate = scenario_.physics.rate_hz;
    std::int64_t ticks = sim::jittered_delay_ticks(d.actuation_s, d.jitter_s, rate, rng_);
    if (d.compute_scale > 0.0) {
      const double compute_s = 1e-6 * ((stack_.perception ? perception_us_.back() : 0.0) + planning_us_.back());
      ticks += sim::delay_ticks(d.compute_scale * compute_s, rate);
    }
    commands_.push(world_.tick(), ticks, command);
  }

  void observe(const Capture& c, const planner::LocalPlan& plan, const planner::ObstacleSet& obstacles,
               const std::vector<Vec2>& global_path) {
    const sim::RobotTruth truth = world_.robot();
    FrameSnapshot snap;
    snap.tick = c.control_tick;
    snap.time_s = world_.time_s();
    snap.robot_pose = truth.pose;
    snap.robot_v = truth.v;
    snap.robot_omega = truth.omega;
    snap.robot_radius = scenario_.robot.radius;
    snap.command = plan.command;
    snap.map = &*map_view_;
    snap.agents = to_views(world_.tick() == c.physics_tick ? c.agents : world_.agents());
    snap.scan = &c.scan;
    snap.perceived = obstacles;
    snap.global_path = global_path;
    snap.local_plan = plan.trajectory;
    snap.robot_trail = trail_;
    snap.goals = scenario_.goals.points;
    request_.observer(snap);
  }

  void finish_metrics() {
    const double period = world_.control_period();
    result_.sim_time_s = world_.time_s();
    if (score_tracks_) {
      result_.mot = mot_.result();
      result_.phantom_dynamic_per_scan = mot_.phantom_dynamic_per_scan();
    }
    result_.mean_abs_jerk = motion_.mean_abs_jerk(period);
    result_.angular_velocity_variation = motion_.angular_variation();
    result_.time_intimate_s = static_cast<double>(motion_.intimate_ticks) * period;
    result_.time_personal_s = static_cast<double>(motion_.personal_ticks) * period;
    result_.perception_us_median = median_us(std::move(perception_us_));
    result_.planning_us_median = median_us(std::move(planning_us_));
  }

  const TrialRequest& request_;
  const sim::Scenario& scenario_;
  std::mt19937_64& rng_;
  sim::World world_;
  const planner::OccupancyGrid grid_;
  const StackContext ctx_;  // the robot's limits and the stack's parameters (bench/trial/stack_context.hpp)
  Stack stack_;
  GlobalPathProvider global_planner_;
  const bool score_tracks_;
  const bool observing_;
  std::optional<MapView> map_view_;
  TrialResult result_;
  std::size_t goal_index_ = 0;
  MotionMetrics motion_;
  TrialMotScorer mot_;
  std::vector<double> perception_us_, planning_us_;
  std::vector<Vec2> layer_hits_, layer_no_returns_;
  std::optional<CostmapFeasibilityGuard> feasibility_guard_;  ///< planner.teb.costmap_feasibility_check
  std::vector<Vec2> trail_;            // [m] robot positions at each control tick (observing only)
  Scan spare_scan_;                    // a delivered scan's buffer, reused by the next capture
  sim::DelayLine<Capture> scans_;      // to the stack
  sim::DelayLine<planner::VelocityCommand> commands_;  // to the wheels
};

}  // namespace

TrialResult run_trial(const TrialRequest& request) {
  const Clock::time_point wall_start = Clock::now();
  if (request.scenario == nullptr) throw InputError("run_trial: no scenario given");
  std::optional<StackRegistry> own_registry;
  if (request.registry == nullptr) own_registry = builtin_stacks();
  const StackRegistry& registry = request.registry != nullptr ? *request.registry : *own_registry;
  if (!registry.contains(request.method)) {
    std::string known;
    for (const auto& n : registry.names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError(describe_input_error("", 0, "method", "unknown method; known: " + known, request.method));
  }
  std::mt19937_64 rng(request.seed);
  TrialLoop loop(request, registry, rng);
  TrialResult result = loop.run();
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return result;
}

}  // namespace sidestep::bench
