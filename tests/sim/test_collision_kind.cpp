// Who hit whom: a collision is passive when a mover walks into a robot that has stopped.
#include <catch2/catch.hpp>

#include <random>

#include "scenario_text.hpp"
#include "sim/world.hpp"

using namespace sidestep;

TEST_CASE("collision_kind a cylinder driving into a standing robot is passive") {
  auto lines = testing::base_scenario_lines();
  lines.push_back("obstacles:");
  lines.push_back("  - {path: [[-3, 0], [3, 0]], speed: 1.0}");
  const sim::Scenario s = testing::scenario_from(lines);
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  // Gap 3 - 0.3 - 0.177 = 2.523 m at 1 m/s: contact after about 2.5 s.
  for (int k = 0; k < 40 && !world.collided(); ++k) world.step_control_period();
  REQUIRE(world.collided());
  CHECK(world.collision().with == "obstacle 0");
  CHECK(world.collision().robot_speed == 0.0);
  CHECK(world.collision().kind == sim::CollisionKind::passive);
  CHECK(std::string(sim::to_string(world.collision().kind)) == "passive");
}

TEST_CASE("collision_kind the robot driving into a wall is active") {
  const sim::Scenario s = testing::scenario_from(testing::base_scenario_lines());
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  world.set_command(0.5, 0.0);
  for (int k = 0; k < 100 && !world.collided(); ++k) world.step_control_period();
  REQUIRE(world.collided());
  CHECK(world.collision().with == "wall 0");
  CHECK(world.collision().robot_speed == Approx(0.5));
  CHECK(world.collision().kind == sim::CollisionKind::active);
}

TEST_CASE("collision_kind a robot creeping at most 0.05 m/s into a mover is passive, faster is active") {
  // An obstacle approaching head-on; the robot creeps toward it at 0.04 m/s (passive) or
  // 0.06 m/s (active).
  auto lines = testing::base_scenario_lines();
  lines.push_back("obstacles:");
  lines.push_back("  - {path: [[2, 0], [-3, 0]], speed: 0.5}");
  const sim::Scenario s = testing::scenario_from(lines);
  for (const auto& [v, kind] : {std::pair{0.04, sim::CollisionKind::passive}, std::pair{0.06, sim::CollisionKind::active}}) {
    std::mt19937_64 rng(1);
    sim::World world(s, rng);
    world.set_command(v, 0.0);
    for (int k = 0; k < 60 && !world.collided(); ++k) world.step_control_period();
    REQUIRE(world.collided());
    CHECK(world.collision().kind == kind);
  }
}
