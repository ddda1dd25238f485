// Robot motion: unicycle integration, saturation and acceleration limits as Box2D velocities.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "scenario_text.hpp"
#include "sim/world.hpp"

using namespace sidestep;

namespace {
/// Open space: the wall moved far away.
sim::Scenario open_scenario() {
  auto lines = testing::base_scenario_lines();
  lines[3] = "    - [[9, -9], [9, 9]]";
  return testing::scenario_from(lines);
}
}  // namespace

TEST_CASE("robot constant (v, omega) traces a circle of radius v/omega") {
  const sim::Scenario s = open_scenario();
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  const double v = 0.5, omega = 1.0;  // R = v / omega = 0.5 m
  world.set_command(v, omega);
  // Ramp: v reaches 0.5 after 0.5 s at 1 m/s^2, omega 1 after 0.5 s at 2 rad/s^2.
  for (int i = 0; i < 100; ++i) world.step_physics_tick();
  const sim::RobotTruth t0 = world.robot();
  CHECK(t0.v == Approx(v).margin(1e-5));
  CHECK(t0.omega == Approx(omega).margin(1e-5));
  // Centre: R to the left of the heading. Each 10 ms tick drives the chord of an arc of
  // radius v dt / (2 sin(omega dt / 2)) = 0.5000002 m, so every later position lies on it.
  const double R = v / omega;
  const sim::Vec2 centre(t0.pose.x - R * std::sin(t0.pose.theta), t0.pose.y + R * std::cos(t0.pose.theta));
  double worst = 0.0;
  for (int i = 0; i < 700; ++i) {  // 7 s > one lap (2 pi s)
    world.step_physics_tick();
    const sim::RobotTruth t = world.robot();
    worst = std::max(worst, std::abs((sim::Vec2(t.pose.x, t.pose.y) - centre).norm() - R));
  }
  CHECK(worst < 1e-3);  // float positions in Box2D: ~1e-6 per step
}

TEST_CASE("robot acceleration limits hold and commands saturate") {
  const sim::Scenario s = open_scenario();
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  const double dt = world.physics_period();
  world.set_command(5.0, 10.0);  // saturates to 0.7 m/s and pi rad/s
  double v_prev = 0.0, w_prev = 0.0;
  double v_max_seen = 0.0, w_max_seen = 0.0;
  for (int i = 0; i < 300; ++i) {
    if (i == 200) world.set_command(-5.0, -10.0);  // full reverse: decelerate within limits
    world.step_physics_tick();
    const sim::RobotTruth t = world.robot();
    // |dv| <= 1.0 m/s^2 * 0.01 s, |domega| <= 2.0 rad/s^2 * 0.01 s (float slack 1e-5)
    CHECK(std::abs(t.v - v_prev) <= 1.0 * dt + 1e-5);
    CHECK(std::abs(t.omega - w_prev) <= 2.0 * dt + 1e-5);
    v_max_seen = std::max(v_max_seen, std::abs(t.v));
    w_max_seen = std::max(w_max_seen, std::abs(t.omega));
    v_prev = t.v;
    w_prev = t.omega;
  }
  // After 0.3 s of full acceleration v = 0.3 m/s (checked by the ramp: 0.7 reached at 0.7 s).
  CHECK(v_max_seen == Approx(0.7).margin(1e-5));
  CHECK(w_max_seen == Approx(3.14159).margin(1e-4));
}

TEST_CASE("robot estimated pose is ground truth unless pose noise is set") {
  auto lines = testing::base_scenario_lines();
  lines.insert(lines.begin() + 7, "  pose_noise_xy: 0.05");
  const sim::Scenario noisy = testing::scenario_from(lines);
  const sim::Scenario exact = testing::scenario_from(testing::base_scenario_lines());
  std::mt19937_64 rng(1);
  sim::World a(exact, rng);
  const Pose2 p = a.estimated_pose();
  CHECK(p.x == 0.0);
  CHECK(p.y == 0.0);
  sim::World b(noisy, rng);
  const Pose2 q = b.estimated_pose();
  CHECK((q.x != 0.0 || q.y != 0.0));
  CHECK(std::abs(q.x) < 0.3);  // 6 sigma
}
