// Tests of the evasion from an approaching mover (planner/mover_evasion.hpp, TebPlanner step 7).
#include <catch2/catch.hpp>

#include <cmath>

#include "planner/mover_evasion.hpp"
#include "planner/teb_planner.hpp"

using namespace sidestep::planner;

namespace {

CircleObstacle mover(const Vec2& center, const Vec2& velocity, double radius) {
  CircleObstacle c;
  c.center = center;
  c.velocity = velocity;
  c.radius = radius;
  c.true_radius = radius;
  c.dynamic = true;
  return c;
}

struct EvasionRun {
  double min_v_while_threatened = 1e9;  ///< [m/s] smallest command while approaching_mover() reported a threat
  double min_gap = 1e9;                 ///< [m] smallest centre distance minus both radii
  double final_lateral = 0.0;           ///< [m] robot y at the end
};

/// The robot drives +x at 0.7 m/s toward (10, 0); a 0.3 m mover seen late at `start` comes at it
/// along -x at `speed`, the planner told `seen_speed`. Closed loop at 10 Hz, unicycle
/// integrated in 10 sub-steps.
EvasionRun run_head_on(const PlannerParams& params, const Vec2& start, double speed, double seen_speed, int cycles) {
  TebPlanner planner(params);
  RobotState state;
  state.v = 0.7;
  const std::vector<Vec2> path{Vec2(0.0, 0.0), Vec2(10.0, 0.0)};
  const Vec2 velocity(-speed, 0.0);
  EvasionRun r;
  for (int k = 0; k < cycles; ++k) {
    ObstacleSet obstacles;
    obstacles.circles.push_back(mover(start + velocity * (0.1 * k), Vec2(-seen_speed, 0.0), 0.3));
    const VelocityCommand c = planner.plan(state, path, obstacles).command;
    if (approaching_mover(state, obstacles, params.robot, params.teb))
      r.min_v_while_threatened = std::min(r.min_v_while_threatened, c.v);
    for (int s = 0; s < 10; ++s) {
      state.position += Vec2(std::cos(state.theta), std::sin(state.theta)) * (c.v * 0.01);
      state.theta += c.omega * 0.01;
    }
    state.v = c.v;
    state.omega = c.omega;
    const Vec2 mover_now = start + velocity * (0.1 * (k + 1));
    r.min_gap = std::min(r.min_gap, (state.position - mover_now).norm() - 0.3 - params.robot.radius);
  }
  r.final_lateral = state.position.y();
  return r;
}

}  // namespace

TEST_CASE("mover_evasion approaching_mover finds a mover whose corridor holds the robot") {
  const PlannerParams p;  // robot radius 0.177, min_obstacle_dist 0.25, horizon 2.5 s
  RobotState robot;       // at the origin
  ObstacleSet o;
  // (2, 0.2) moving -x at 1 m/s: closest approach after 2 s (<= 2.5), 0.2 m off its line, inside
  // the corridor's half width 0.3 + 0.177 + 0.25 = 0.727 m. The robot (y = 0) is on the mover's
  // left (heading -x, left is -y): away = (0, -1).
  o.circles = {mover(Vec2(2.0, 0.2), Vec2(-1.0, 0.0), 0.3)};
  const auto threat = approaching_mover(robot, o, p.robot, p.teb);
  REQUIRE(threat);
  CHECK(threat->time_to_reach == Approx(2.0));
  CHECK(threat->away.x() == Approx(0.0).margin(1e-12));
  CHECK(threat->away.y() == Approx(-1.0));
  // 3 m away: closest approach after 3 s > 2.5 s: not yet.
  o.circles = {mover(Vec2(3.0, 0.2), Vec2(-1.0, 0.0), 0.3)};
  CHECK_FALSE(approaching_mover(robot, o, p.robot, p.teb));
  // 0.8 m off its line: outside the 0.727 m corridor.
  o.circles = {mover(Vec2(2.0, 0.8), Vec2(-1.0, 0.0), 0.3)};
  CHECK_FALSE(approaching_mover(robot, o, p.robot, p.teb));
  // Moving away (+x): the closest approach is in the past.
  o.circles = {mover(Vec2(2.0, 0.2), Vec2(1.0, 0.0), 0.3)};
  CHECK_FALSE(approaching_mover(robot, o, p.robot, p.teb));
  // A static circle on the line is no mover.
  o.circles = {mover(Vec2(2.0, 0.0), Vec2(0.0, 0.0), 0.3)};
  o.circles[0].dynamic = false;
  CHECK_FALSE(approaching_mover(robot, o, p.robot, p.teb));
}

TEST_CASE("mover_evasion score_rollout counts the first contact and the capped clearance") {
  PlannerParams p;  // horizon 2.5 s, steps of 0.1 s (control_period), min_obstacle_dist 0.25
  RobotState robot;  // at rest at the origin, heading +x
  // A static post at (1, 0), radius 0.3: driving at 0.7 m/s (reached after 0.7 s at acc 1) the
  // footprint (0.177) touches the post at x = 1 - 0.3 - 0.177 = 0.523 m: after 0.1 + 0.2 + ... at
  // steps 1..: x = 0.01, 0.03, 0.06, 0.10, 0.15, 0.21, 0.28, 0.35, 0.42, 0.49, 0.56 -> step 11
  // (t = 1.1 s) is the first with clearance < 0: first contact 1.0 s (the last clear step).
  ObstacleSet post;
  post.circles.push_back(mover(Vec2(1.0, 0.0), Vec2::Zero(), 0.3));
  post.circles[0].dynamic = false;
  const RolloutScore drive = score_rollout(robot, {0.7, 0.0}, post, p.robot, p.teb);
  CHECK(drive.first_contact_s == Approx(1.0));
  // Standing still: never in contact; clearance 1 - 0.3 - 0.177 = 0.523 > 0.25 at every one of
  // the 25 steps: capped sum 25 x 0.25 x 0.1 = 0.625.
  const RolloutScore stand = score_rollout(robot, {0.0, 0.0}, post, p.robot, p.teb);
  CHECK(stand.first_contact_s == Approx(2.5));
  CHECK(stand.capped_clearance == Approx(0.625));
}

TEST_CASE("mover_evasion escape_command steps out of a mover's corridor, away from a wall") {
  PlannerParams p;
  RobotState robot;  // heading +x, at rest
  robot.v = 0.0;
  // A 0.3 m mover 2 m ahead on the robot's line coming at 1 m/s: standing, it arrives in about
  // 1.5 s; the best held command turns and drives out of its corridor.
  ObstacleSet o;
  o.circles.push_back(mover(Vec2(2.0, 0.0), Vec2(-1.0, 0.0), 0.3));
  const auto threat = approaching_mover(robot, o, p.robot, p.teb);
  REQUIRE(threat);
  const VelocityCommand free = escape_command(robot, threat, {0.0, 0.0}, o, p.robot, p.teb);
  CHECK(free.v > 0.0);
  CHECK(free.omega != 0.0);
  CHECK(score_rollout(robot, free, o, p.robot, p.teb).first_contact_s == Approx(2.5));
  // A wall along y = 0.5 on the left: the escape turns right (omega < 0).
  o.segments.push_back({Vec2(-5.0, 0.5), Vec2(5.0, 0.5)});
  const VelocityCommand walled = escape_command(robot, threat, {0.0, 0.0}, o, p.robot, p.teb);
  CHECK(walled.omega < 0.0);
  CHECK(score_rollout(robot, walled, o, p.robot, p.teb).first_contact_s == Approx(2.5));
}

TEST_CASE("mover_evasion trajectory_meets_mover checks poses against the mover at their time") {
  const PlannerParams p;
  ObstacleSet o;
  o.circles.push_back(mover(Vec2(3.0, 0.0), Vec2(-1.0, 0.0), 0.3));
  // Standing at the origin for 2.5 s: at t = 2.5 the mover is at x = 0.5; 0.5 - 0.3 - 0.177 =
  // 0.023 > 0: clear; at t = 2.6 (x = 0.4, clearance -0.077) but that is past the horizon.
  std::vector<TimedPose> stand;
  for (int k = 0; k <= 30; ++k) stand.push_back({Vec2::Zero(), 0.0, 0.1 * k});
  CHECK_FALSE(trajectory_meets_mover(stand, o, p.robot, p.teb));
  // Standing at x = 0.2: at t = 2.5 the gap is 0.3 - 0.3 - 0.177 < 0: it meets the mover.
  for (auto& pose : stand) pose.position = Vec2(0.2, 0.0);
  CHECK(trajectory_meets_mover(stand, o, p.robot, p.teb));
}

TEST_CASE("mover_evasion a band never commands reverse toward an approaching mover") {
  // A 1.2 m/s mover first seen 3 m ahead, 0.1 m off the robot's line (a 3 m lidar's late
  // detection): closing at 1.9 m/s, the robot has about 1.6 s to step 0.727 - 0.1 m aside.
  PlannerParams p;
  const EvasionRun with = run_head_on(p, Vec2(3.0, -0.1), 1.2, 1.2, 40);
  CHECK(with.min_v_while_threatened >= 0.0);
  CHECK(with.min_gap > 0.0);
  CHECK(with.final_lateral > 0.0);  // out to the robot's side of the mover's line (y = -0.1): +y
  // The TEB's own command (what the option changes): it backs off at max_v_backwards and is hit.
  p.teb.mover_evasion = false;
  const EvasionRun without = run_head_on(p, Vec2(3.0, -0.1), 1.2, 1.2, 40);
  CHECK(without.min_v_while_threatened < 0.0);
  CHECK(without.min_gap < 0.0);
}

TEST_CASE("mover_evasion the robot waits before a doorway with an oncoming walker") {
  // A wall at x = 5 with a 0.9 m door at |y| < 0.45 (scenarios/doorway.yaml's); the robot from
  // (2, 0) to (8, 0); a walker (0.3 m, margin included) comes through the door from (7, 0)
  // along -x at 0.8 m/s, non-reactive. Both cannot be in the door: the robot must give way
  // (not enter the door, x < 5 - radius, until the walker is through, x < 5 - 0.3), keep clear
  // of the walker, and then pass the door.
  PlannerParams p;
  TebPlanner planner(p);
  RobotState state;
  state.position = Vec2(2.0, 0.0);
  const std::vector<Vec2> path{state.position, Vec2(8.0, 0.0)};
  const Vec2 walker_start(7.0, 0.0), walker_velocity(-0.8, 0.0);
  double min_gap = 1e9;
  bool entered_before_walker_through = false;
  for (int k = 0; k < 200; ++k) {
    const Vec2 walker = walker_start + walker_velocity * (0.1 * k);
    ObstacleSet o;
    o.segments = {{Vec2(5.0, -4.0), Vec2(5.0, -0.45)}, {Vec2(5.0, 0.45), Vec2(5.0, 4.0)}};
    o.circles.push_back(mover(walker, walker_velocity, 0.3));
    const VelocityCommand c = planner.plan(state, path, o).command;
    for (int s = 0; s < 10; ++s) {
      state.position += Vec2(std::cos(state.theta), std::sin(state.theta)) * (c.v * 0.01);
      state.theta += c.omega * 0.01;
    }
    state.v = c.v;
    state.omega = c.omega;
    const Vec2 walker_next = walker + walker_velocity * 0.1;
    min_gap = std::min(min_gap, (state.position - walker_next).norm() - 0.3 - p.robot.radius);
    if (walker_next.x() > 5.0 - 0.3 && state.position.x() > 5.0 - p.robot.radius) entered_before_walker_through = true;
  }
  CHECK_FALSE(entered_before_walker_through);
  CHECK(min_gap > 0.0);
  CHECK(state.position.x() > 7.5);  // through the door and near the goal after 20 s
}
