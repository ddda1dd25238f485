// Social force people (Helbing & Molnar 1995, pedsim's forces): they pass each other, step
// around a standing robot they are aware of, and walk into one they ignore.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "sim/scenario.hpp"
#include "sim/social_force.hpp"
#include "sim/world.hpp"

using namespace sidestep;

namespace {

/// A corridor 2.4 m wide along x (walls at y = +-1.2, x in [-6, 6]); the robot parked at
/// `robot` facing +x; `people` is the YAML list of people.
sim::Scenario corridor(const std::string& robot, const std::string& people) {
  const std::string text =
      "map:\n"
      "  bounds: {min: [-10, -10], max: [10, 10]}\n"
      "  walls: [[[-6, 1.2], [6, 1.2]], [[-6, -1.2], [6, -1.2]]]\n"
      "robot: {start: [" + robot + ", 0]}\n"
      "goals: {points: [[-8, -8]]}\n"
      "people:\n" + people;
  return sim::parse_scenario(text, "corridor.yaml");
}

/// [m] the least gap between leg discs of different people over `ticks` physics ticks.
struct Walk {
  double min_leg_gap = 1e9;
  double min_robot_gap = 1e9;  // robot disc to any leg
  double max_abs_y = 0.0;      // of person 0's centre
};
Walk walk(sim::World& world, int ticks) {
  Walk w;
  const double robot_radius = world.scenario().robot.radius;
  for (int k = 0; k < ticks; ++k) {
    world.step_physics_tick();
    const auto agents = world.agents();
    const sim::RobotTruth r = world.robot();
    for (std::size_t i = 0; i < agents.size(); ++i) {
      for (const auto& leg : agents[i].legs)
        w.min_robot_gap = std::min(w.min_robot_gap, (leg.center - sim::Vec2(r.pose.x, r.pose.y)).norm() - leg.radius - robot_radius);
      for (std::size_t j = i + 1; j < agents.size(); ++j)
        for (const auto& a : agents[i].legs)
          for (const auto& b : agents[j].legs) w.min_leg_gap = std::min(w.min_leg_gap, (a.center - b.center).norm() - a.radius - b.radius);
    }
    w.max_abs_y = std::max(w.max_abs_y, std::abs(agents[0].position.y()));
  }
  return w;
}

}  // namespace

TEST_CASE("social_force interaction pushes back and aside, to the right when head-on") {
  // Self at the origin walking +x at 1 m/s toward a standing other 1 m ahead (point bodies):
  // D = 2 (1, 0) + (1, 0) = (3, 0), B = 0.35 * 3 = 1.05, theta = 0: braking = -exp(-1 / 1.05)
  // = -0.386 along +x, and the tie-break steps right (-y) with the same 0.386.
  const sim::SocialForceSpec p;
  const sim::Vec2 f = sim::interaction_force(p, {sim::Vec2(0, 0), sim::Vec2(1, 0)}, {sim::Vec2(1, 0), sim::Vec2(0, 0)});
  CHECK(f.x() == Approx(-std::exp(-1.0 / 1.05)));
  CHECK(f.y() == Approx(-std::exp(-1.0 / 1.05)));
  // The other slightly to the left: pushed right; slightly to the right: pushed left.
  CHECK(sim::interaction_force(p, {sim::Vec2(0, 0), sim::Vec2(1, 0)}, {sim::Vec2(1, 0.1), sim::Vec2(0, 0)}).y() < 0.0);
  CHECK(sim::interaction_force(p, {sim::Vec2(0, 0), sim::Vec2(1, 0)}, {sim::Vec2(1, -0.1), sim::Vec2(0, 0)}).y() > 0.0);
  // Radii 0.3 + 0.2 leave a gap of 0.5 m: exp(-0.5 / 1.05) = 0.621.
  CHECK(sim::interaction_force(p, {sim::Vec2(0, 0), sim::Vec2(1, 0), 0.3}, {sim::Vec2(1, 0), sim::Vec2(0, 0), 0.2}).x() ==
        Approx(-std::exp(-0.5 / 1.05)));
  // Beyond the neighbourhood range: nothing.
  CHECK(sim::interaction_force(p, {sim::Vec2(0, 0), sim::Vec2(1, 0)}, {sim::Vec2(20, 0), sim::Vec2(0, 0)}).norm() == 0.0);
}

TEST_CASE("social_force desired and obstacle forces follow pedsim") {
  // Desired: (v0 e - v) / tau = (1.0 * (1, 0) - (0.5, 0)) / 0.5 = (1, 0).
  const sim::SocialForceSpec p;
  CHECK(sim::desired_force(p, sim::Vec2(0.5, 0), sim::Vec2(1, 0), 1.0).x() == Approx(1.0));
  // Obstacle 1 m below, radius 0.2: exp(-(1 - 0.2) / 0.8) = e^-1 upward.
  const sim::Vec2 o = sim::obstacle_force(p, sim::Vec2(0, 1), sim::Vec2(0, 0), 0.2);
  CHECK(o.y() == Approx(std::exp(-1.0)));
  CHECK(o.x() == 0.0);
  // The nearest point of a wall segment and of a disc.
  sim::StaticGeometry g;
  g.segments.emplace_back(sim::Vec2(-5, 0), sim::Vec2(5, 0));
  g.discs.push_back({sim::Vec2(0, 3), 0.5});
  CHECK(sim::closest_obstacle_point(g, sim::Vec2(1, 1))->isApprox(sim::Vec2(1, 0)));
  CHECK(sim::closest_obstacle_point(g, sim::Vec2(0, 2.2))->isApprox(sim::Vec2(0, 2.5)));
  CHECK(sim::integrate_velocity(sim::Vec2(1, 0), sim::Vec2(10, 0), 0.1, 1.3).x() == Approx(1.3));
}

TEST_CASE("social_force two people walking head-on in a corridor pass without contact") {
  // Both on the corridor's centre line at 1 m/s toward each other, 8 m apart: they meet after
  // about 4 s; 10 s later each is past the other's start region.
  const sim::Scenario s = corridor("0, -5",
                                   "  - {behaviour: social_force, route: [[-4, 0], [5, 0]], speed: 1.0}\n"
                                   "  - {behaviour: social_force, route: [[4, 0], [-5, 0]], speed: 1.0}\n");
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  const Walk w = walk(world, 1000);
  CHECK(w.min_leg_gap > 0.05);
  const auto agents = world.agents();
  CHECK(agents[0].position.x() > 4.0);
  CHECK(agents[1].position.x() < -4.0);
  CHECK(w.max_abs_y < 1.2 - 0.2);  // stayed off the walls
  CHECK_FALSE(world.collided());
}

TEST_CASE("social_force an aware person steps around a standing robot") {
  // The robot stands on the person's line at x = 0; the person walks from x = -4 to 4.
  const sim::Scenario s = corridor("0, 0", "  - {behaviour: social_force, route: [[-4, 0], [4, 0]], speed: 1.0}\n");
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  const Walk w = walk(world, 1200);
  CHECK_FALSE(world.collided());
  CHECK(w.min_robot_gap > 0.0);
  CHECK(w.max_abs_y > 0.3);  // it went around
  CHECK(world.agents()[0].position.x() > 3.5);
}

TEST_CASE("social_force an unaware person (robot_awareness 0) walks into a standing robot") {
  const sim::Scenario s =
      corridor("0, 0", "  - {behaviour: social_force, robot_awareness: 0, route: [[-4, 0], [4, 0]], speed: 1.0}\n");
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  walk(world, 800);
  REQUIRE(world.collided());
  CHECK(world.collision().with == "person 0");
  CHECK(world.collision().kind == sim::CollisionKind::passive);  // the robot never moved
}

TEST_CASE("social_force is deterministic") {
  const sim::Scenario s = corridor("0, -5",
                                   "  - {behaviour: social_force, route: [[-4, 0], [5, 0]], speed: 1.0}\n"
                                   "  - {behaviour: social_force, route: [[4, 0.1], [-5, 0]], speed: 0.8}\n");
  std::mt19937_64 a(3), b(3);
  sim::World wa(s, a), wb(s, b);
  for (int k = 0; k < 500; ++k) wa.step_physics_tick(), wb.step_physics_tick();
  CHECK(wa.agents()[1].position.x() == wb.agents()[1].position.x());
  CHECK(wa.agents()[1].position.y() == wb.agents()[1].position.y());
}
