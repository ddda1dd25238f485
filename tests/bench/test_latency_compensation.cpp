// Latency compensation (bench/trial/latency_compensation.hpp): the state a command will meet.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "bench/trial/latency_compensation.hpp"
#include "bench/trial/trial.hpp"
#include "sim/scenario.hpp"

using namespace sidestep;

namespace {

/// A planner that records what it was asked and always commands (0.5, 0).
struct RecordingPlanner : bench::LocalPlanner {
  planner::RobotState last_state;
  planner::ObstacleSet last_obstacles;
  planner::LocalPlan plan(const planner::RobotState& s, const std::vector<planner::Vec2>&,
                          const planner::ObstacleSet& o) override {
    last_state = s;
    last_obstacles = o;
    planner::LocalPlan p;
    p.command = {0.5, 0.0};
    return p;
  }
};

}  // namespace

TEST_CASE("latency_compensation predict_state follows the in-flight commands under the acceleration limit") {
  bench::StackContext ctx;  // robot.acc_v 1 m/s^2
  planner::RobotState s;    // at rest at the origin, facing +x
  // A command v = 0.5 issued 0.1 s ago with a 0.2 s actuation delay reaches the wheels 0.1 s
  // from now; over the 0.2 s horizon the robot then accelerates at 1 m/s^2 for 0.1 s:
  // v = 0.1 m/s, x = 1/2 * 1 * 0.1^2 = 0.005 m (Euler at 0.01 s: sum of 0.01 * k * 0.01 for
  // k = 1..10 = 0.0055 m).
  const std::deque<std::pair<double, planner::VelocityCommand>> in_flight = {{-0.1, {0.5, 0.0}}};
  const planner::RobotState ahead = bench::predict_state(s, 0.2, in_flight, 0.2, ctx);
  CHECK(ahead.v == Approx(0.1).margin(1e-9));
  CHECK(ahead.position.x() == Approx(0.0055).margin(1e-9));
  CHECK(ahead.position.y() == Approx(0.0).margin(1e-12));
  // No command in flight: the robot keeps its velocity (0.4 m/s for 0.2 s: 0.08 m).
  s.v = 0.4;
  CHECK(bench::predict_state(s, 0.2, {}, 0.2, ctx).position.x() == Approx(0.08).margin(1e-9));
}

TEST_CASE("latency_compensation the inner planner sees the state and the movers its command will meet") {
  bench::StackContext ctx;  // control period 0.1 s
  auto inner = std::make_unique<RecordingPlanner>();
  RecordingPlanner* seen = inner.get();
  bench::LatencyCompensatedPlanner p(std::move(inner), bench::KnownDelays{0.1, 0.2}, ctx);
  planner::ObstacleSet obstacles;
  planner::CircleObstacle mover;
  mover.center = {5.0, 0.0};
  mover.velocity = {-1.0, 0.0};
  mover.dynamic = true;
  planner::CircleObstacle post;
  post.center = {3.0, 1.0};
  obstacles.circles = {mover, post};
  planner::RobotState s;  // at rest
  p.plan(s, {}, obstacles);
  // First call: nothing in flight, the robot stays put; the mover is predicted 0.1 + 0.2 s on.
  CHECK(seen->last_state.position.x() == Approx(0.0));
  CHECK(seen->last_obstacles.circles[0].center.x() == Approx(5.0 - 0.3));
  CHECK(seen->last_obstacles.circles[1].center.x() == Approx(3.0));  // static: unchanged
  // Second call, 0.1 s later: the first command (issued 0.1 s ago) reaches the wheels 0.1 s
  // from now, so the predicted state has accelerated for 0.1 s, as in the test above.
  p.plan(s, {}, obstacles);
  CHECK(seen->last_state.v == Approx(0.1).margin(1e-9));
  CHECK(seen->last_state.position.x() == Approx(0.0055).margin(1e-9));
}

namespace {

planner::RobotState moving(double v, double omega) {
  planner::RobotState s;
  s.v = v;
  s.omega = omega;
  return s;
}

/// The estimator fed as a stack would: measure now, then issue this call's command, one period per call.
struct EstimatorHarness {
  bench::StackContext ctx;  // control period 0.1 s, acc_v 1 m/s^2, acc_omega 2 rad/s^2
  bench::ActuationDelayEstimator estimator{planner::DelayEstimateParams{}, ctx};
  bench::CommandSchedule issued;

  double call(const planner::RobotState& measured, const planner::VelocityCommand& command) {
    estimator.measure(measured, issued);
    for (auto& entry : issued) entry.first -= ctx.control_period;
    issued.emplace_back(-ctx.control_period, command);  // as seen from the next call
    return estimator.estimate_s();
  }
};

}  // namespace

TEST_CASE("latency_compensation the delay estimate is the lag that explains the odometry by the commands") {
  EstimatorHarness h;
  // From rest the stack commands (0.5 m/s, 0) at every call; the wheels get each command
  // 0.2 s late and accelerate at 1 m/s^2, so the odometry reads 0 at calls 0, 1, 2 and then
  // 0.1, 0.2, ... (0.1 m/s per period) until 0.5.
  const double measured_v[] = {0.0, 0.0, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.5, 0.5};
  std::vector<double> estimates;
  for (double v : measured_v) estimates.push_back(h.call(moving(v, 0.0), {0.5, 0.0}));
  // Call 0: no history, 0. Call 1: v still 0 rules out delays below 0.1 s (a delay d < 0.1
  // predicts (0.1 - d) m/s); the shortest delay left is 0.1. Call 2: v still 0 rules out
  // d < 0.2; from call 3 on, 0.1 m/s exactly is what only d = 0.2 predicts (d = 0.21 predicts 0.09).
  CHECK(estimates[0] == 0.0);
  CHECK(estimates[1] == Approx(0.1));
  for (std::size_t k = 2; k < estimates.size(); ++k) CHECK(estimates[k] == Approx(0.2));
  // Steady driving is no evidence either way: the estimate holds.
  for (int k = 0; k < 100; ++k) h.call(moving(0.5, 0.0), {0.5, 0.0});
  CHECK(h.estimator.estimate_s() == Approx(0.2));
}

TEST_CASE("latency_compensation the delay estimate of a robot without delay is 0, also in turns") {
  EstimatorHarness h;
  // Commands alternate omega = +1 / -1 rad/s each call and reach the wheels at once; omega
  // changes by at most 2 rad/s^2 x 0.1 s = 0.2 rad/s per period, so it reads 0, 0.2, 0, 0.2, ...
  // Every delay > 0 predicts a different omega somewhere, so the estimate stays 0.
  for (int k = 0; k < 20; ++k) CHECK(h.call(moving(0.0, k % 2 == 0 ? 0.0 : 0.2), {0.0, k % 2 == 0 ? 1.0 : -1.0}) == 0.0);
}

TEST_CASE("latency_compensation a planner not told its delay predicts across the delay it estimated") {
  bench::StackContext ctx;
  auto inner = std::make_unique<RecordingPlanner>();  // commands (0.5, 0) at every call
  RecordingPlanner* seen = inner.get();
  bench::LatencyCompensatedPlanner p(std::move(inner), planner::DelayEstimateParams{}, ctx);
  planner::ObstacleSet none;
  // The odometry of the first test (0.2 s delay); from call 2 on the estimate is 0.2 s, so the
  // planner sees the velocity 0.2 s on: the measured one + 0.2 (two periods at 1 m/s^2), at most 0.5.
  const double measured_v[] = {0.0, 0.0, 0.0, 0.1, 0.2, 0.3};
  std::vector<double> planned_v;
  for (double v : measured_v) {
    p.plan(moving(v, 0.0), {}, none);
    planned_v.push_back(seen->last_state.v);
  }
  CHECK(planned_v[0] == 0.0);  // no estimate yet: the measured state
  for (std::size_t k = 2; k < planned_v.size(); ++k) CHECK(planned_v[k] == Approx(std::min(0.5, measured_v[k] + 0.2)));
}

TEST_CASE("latency_compensation a stack not told its 0.3 s actuation delay measures it and reaches the goal") {
  // Head-on at 0.4 m/s with 0.3 s between a command and the wheels, not told
  // (headon_stress's cell; 50 trials: 14 of 50 successes without the estimate, 50 with it).
  // Without the estimate the robot weaves around its path until the 30 s limit; with it the
  // estimate is 0.3 s from the fourth call on and the robot passes the cylinder in about 15 s.
  for (const bool estimate : {true, false}) {
    const sim::Scenario s = sim::load_scenario(
        std::filesystem::path(SIDESTEP_SOURCE_DIR) / "scenarios" / "headon.yaml",
        {"obstacles.0.speed=0.4", "delays.actuation_s=0.3",
         std::string("planner.delay_estimate.enabled=") + (estimate ? "true" : "false")});
    for (std::uint64_t seed : {1, 2, 3}) {
      INFO("estimate " << estimate << ", seed " << seed);
      bench::TrialRequest req;
      req.scenario = &s;
      req.method = "proposed";
      req.seed = seed;
      CHECK(bench::run_trial(req).outcome == (estimate ? bench::Outcome::success : bench::Outcome::timeout));
    }
  }
}
