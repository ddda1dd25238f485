// People and moving obstacles: routes at constant speed, the two-leg gait, triggers.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "scenario_text.hpp"
#include "sim/geometry.hpp"
#include "sim/motion.hpp"
#include "sim/world.hpp"

using namespace sidestep;

TEST_CASE("people route point walks the polyline and stops or loops") {
  const std::vector<sim::Vec2> pts = {{0, 0}, {2, 0}, {2, 2}};
  // s = 3: 2 m along x, then 1 m up -> (2, 1), heading +y.
  const auto p = sim::route_point(pts, sim::PathEnd::stop, 3.0);
  CHECK(p.position.x() == Approx(2.0));
  CHECK(p.position.y() == Approx(1.0));
  CHECK(p.direction.y() == Approx(1.0));
  CHECK(sim::route_point(pts, sim::PathEnd::stop, 10.0).finished);
  // loop closes back to (0,0): total 4 + sqrt(8) = 6.828; s = 7.828 -> 1 m past the start.
  const auto q = sim::route_point(pts, sim::PathEnd::loop, 4.0 + std::sqrt(8.0) + 1.0);
  CHECK(q.position.x() == Approx(1.0));
  CHECK(q.position.y() == Approx(0.0).margin(1e-12));
}

TEST_CASE("people legs alternate with a stride that follows the speed") {
  const sim::Vec2 c(0, 0), d(1, 0);
  // speed 0.5, step time 0.6 -> step 0.3 m. At s = 0 the left leg starts its swing 0.15 m
  // behind, the right leg is 0.15 m ahead; after one step (s = 0.3) they have swapped.
  auto legs = sim::leg_positions(c, d, 0.0, 0.5, 0.6, 0.2);
  CHECK(legs.left.x() == Approx(-0.15));
  CHECK(legs.right.x() == Approx(0.15));
  CHECK(legs.left.y() == Approx(0.1));
  CHECK(legs.right.y() == Approx(-0.1));
  legs = sim::leg_positions(c, d, 0.3, 0.5, 0.6, 0.2);
  CHECK(legs.left.x() == Approx(0.15));
  CHECK(legs.right.x() == Approx(-0.15));
  // Faster walking, longer stride: at 1.0 m/s the step is 0.6 m.
  legs = sim::leg_positions(c, d, 0.0, 1.0, 0.6, 0.2);
  CHECK(legs.left.x() == Approx(-0.3));
  // Standing: side by side.
  legs = sim::leg_positions(c, d, 0.0, 0.0, 0.6, 0.2);
  CHECK(legs.left.x() == 0.0);
  CHECK(legs.right.x() == 0.0);
}

TEST_CASE("people walking person moves at its speed, a stance leg stays on the ground") {
  auto lines = testing::base_scenario_lines();
  lines.push_back("people:");
  lines.push_back("  - {model: legs, route: [[-2.0, 2.0], [-2.0, 8.0]], speed: 0.5}");
  const sim::Scenario s = testing::scenario_from(lines);
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  for (int i = 0; i < 4; ++i) world.step_control_period();  // t = 0.4 s
  const auto a = world.agents();
  REQUIRE(a.size() == 1);
  CHECK(a[0].kind == sim::AgentKind::person);
  CHECK(a[0].position.y() == Approx(2.0 + 0.5 * 0.4));
  CHECK(a[0].velocity.y() == Approx(0.5));
  // s = 0.2 m is inside step 0 (s < 0.3 m, t < 0.6 s): the left leg swings
  // and the right leg is in stance, so it must not move between t = 0.4 and 0.5 s.
  const sim::Vec2 right_before = a[0].legs[1].center;
  world.step_control_period();
  const sim::Vec2 right_after = world.agents()[0].legs[1].center;
  CHECK((right_after - right_before).norm() < 1e-5);
}

TEST_CASE("people trigger: a person waits until the robot comes within the distance") {
  auto lines = testing::base_scenario_lines();
  lines.push_back("people:");
  lines.push_back("  - {model: cylinder, route: [[1.5, 3.0], [1.5, -3.0]], speed: 0.5, trigger_distance: 2.0}");
  const sim::Scenario s = testing::scenario_from(lines);
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  for (int i = 0; i < 20; ++i) world.step_control_period();  // robot at rest, 3.35 m away
  CHECK(world.agents()[0].position.y() == Approx(3.0));
  CHECK(world.agents()[0].velocity.norm() == 0.0);
  // Drive toward (1.5, 3) ... straight up: the robot is within 2 m once y > 3 - sqrt(4 - 2.25) = 1.68.
  world.set_command(0.0, 1.0);
  while (world.robot().pose.theta < 1.2) world.step_physics_tick();
  world.set_command(0.7, 0.0);
  for (int i = 0; i < 60 && world.agents()[0].velocity.norm() == 0.0; ++i) world.step_control_period();
  CHECK(world.agents()[0].velocity.y() == Approx(-0.5));
}

TEST_CASE("people moving obstacle drives its path at constant speed and stops at the end") {
  auto lines = testing::base_scenario_lines();
  lines.push_back("obstacles:");
  lines.push_back("  - {shape: cylinder, radius: 0.3, path: [[2.0, 4.0], [-2.0, 4.0]], speed: 0.8}");
  const sim::Scenario s = testing::scenario_from(lines);
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  for (int i = 0; i < 25; ++i) world.step_control_period();  // 2.5 s * 0.8 = 2 m
  CHECK(world.agents()[0].position.x() == Approx(0.0).margin(1e-4));
  CHECK(world.agents()[0].velocity.x() == Approx(-0.8));
  for (int i = 0; i < 40; ++i) world.step_control_period();  // 6.5 s: past the 5 s end
  CHECK(world.agents()[0].position.x() == Approx(-2.0).margin(1e-4));
  CHECK(world.agents()[0].velocity.norm() == 0.0);
}

TEST_CASE("people a person at the end of a stop route stands still: its legs stop stepping") {
  // Route 1 m at 0.5 m/s: finished at t = 2 s. Between t = 3 s and 4 s the body stands at
  // (-2, 3); its legs must not move (before the fix they kept stepping on the spot, and the
  // lidar saw motion where the ground truth says none).
  auto lines = testing::base_scenario_lines();
  lines.push_back("people:");
  lines.push_back("  - {model: legs, route: [[-2.0, 2.0], [-2.0, 3.0]], speed: 0.5, at_end: stop}");
  const sim::Scenario s = testing::scenario_from(lines);
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  for (int i = 0; i < 30; ++i) world.step_control_period();  // t = 3 s
  const auto before = world.agents()[0];
  for (int i = 0; i < 10; ++i) world.step_control_period();  // t = 4 s
  const auto after = world.agents()[0];
  CHECK(after.position.y() == Approx(3.0));
  CHECK(after.velocity.norm() == 0.0);
  CHECK((after.legs[0].center - before.legs[0].center).norm() < 1e-6);
  CHECK((after.legs[1].center - before.legs[1].center).norm() < 1e-6);
  // The gait holds the pose it had on arrival: s = 1 m = 3.33 steps of 0.3 m.
  const sim::LegPositions arrival = sim::leg_positions({-2.0, 3.0}, {0.0, 1.0}, 1.0, 0.5, 0.6, s.people[0].leg_spacing);
  CHECK((after.legs[0].center - arrival.left).norm() < 1e-4);
}

TEST_CASE("people clearance is the gap to the nearest shape agents() reports, for every kind") {
  // A legs person, a cylinder person, a cylinder and a box obstacle walk past the robot;
  // each tick, clearance() must equal (bit for bit) the minimum over the wall and the
  // shapes in agents(): the leg discs, the box polygon, the other discs, minus 0.177 m.
  auto lines = testing::base_scenario_lines();
  lines.push_back("people:");
  lines.push_back("  - {route: [[1.0, 2.0], [1.0, -2.0]], speed: 0.6, at_end: loop}");
  lines.push_back("  - {model: cylinder, route: [[-1.5, -2.0], [-1.5, 2.0]], speed: 0.5}");
  lines.push_back("obstacles:");
  lines.push_back("  - {shape: cylinder, radius: 0.3, path: [[2.0, 2.0], [-2.0, -1.0]], speed: 0.8}");
  lines.push_back("  - {shape: box, size: [0.4, 0.6], path: [[0.5, -2.5], [0.5, 2.5]], speed: 0.7}");
  const sim::Scenario s = testing::scenario_from(lines);
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  int differing = 0, ticks = 0;
  for (; ticks < 60; ++ticks) {
    const sim::Vec2 p(world.robot().pose.x, world.robot().pose.y);
    double d = sim::distance_to_map(p, s.map);
    for (const auto& g : world.agents()) {
      if (!g.legs.empty()) {
        for (const auto& leg : g.legs) d = std::min(d, sim::distance_to_disc(p, leg.center, leg.radius));
      } else if (!g.polygon.empty()) {
        d = std::min(d, sim::distance_to_convex_polygon(p, g.polygon));
      } else {
        d = std::min(d, sim::distance_to_disc(p, g.position, g.radius));
      }
    }
    if (world.clearance() != d - 0.177) ++differing;
    world.step_control_period();
  }
  CHECK(ticks == 60);
  CHECK(differing == 0);
}
