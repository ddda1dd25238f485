// Latency compensation (bench/trial/latency_compensation.hpp): the state a command will meet.
#include <catch2/catch.hpp>

#include <cmath>

#include "bench/trial/latency_compensation.hpp"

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
