// Random new obstacles: rejection sampling keeps the start, goals and passages clear.
#include <catch2/catch.hpp>

#include <filesystem>
#include <random>

#include "sim/geometry.hpp"
#include "core/input_error.hpp"
#include "sim/world.hpp"

using namespace sidestep;

TEST_CASE("spawn forest places 18 obstacles that keep the gaps, for 20 seeds") {
  const sim::Scenario s = sim::load_scenario(std::filesystem::path(SIDESTEP_SOURCE_DIR) / "scenarios/forest.yaml");
  const auto& rnd = s.randomization;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    INFO("seed " << seed);
    std::mt19937_64 rng(seed);
    sim::World world(s, rng);
    struct Disc { sim::Vec2 c; double r; };
    std::vector<Disc> discs;  // bounding discs, as the sampler uses them
    for (const auto& c : world.spawned_circles()) discs.push_back({c.center, c.radius});
    for (const auto& b : world.spawned_boxes()) discs.push_back({b.center, 0.5 * b.size.norm()});
    REQUIRE(discs.size() == 18);  // 6 in each of top, middle, bottom
    const sim::Vec2 start(world.start_pose().x, world.start_pose().y);
    for (std::size_t i = 0; i < discs.size(); ++i) {
      CHECK(sim::distance_to_map(discs[i].c, s.map) - discs[i].r >= rnd.min_gap - 1e-9);
      CHECK((discs[i].c - start).norm() - discs[i].r >= rnd.keep_clear);  // bounding disc: conservative
      for (const auto& g : s.goals.points) CHECK((discs[i].c - g).norm() - discs[i].r >= rnd.keep_clear - 0.3);
      for (std::size_t j = 0; j < i; ++j)
        CHECK((discs[i].c - discs[j].c).norm() - discs[i].r - discs[j].r >= rnd.min_gap - 1e-9);
    }
  }
}

TEST_CASE("spawn differs between seeds and repeats for a seed") {
  const sim::Scenario s = sim::load_scenario(std::filesystem::path(SIDESTEP_SOURCE_DIR) / "scenarios/zshape6.yaml");
  auto first_centre = [&](std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    sim::World world(s, rng);
    return world.spawned_circles().empty() ? world.spawned_boxes().front().center : world.spawned_circles().front().center;
  };
  CHECK(first_centre(4) == first_centre(4));
  CHECK(first_centre(4) != first_centre(5));
}

TEST_CASE("spawn that cannot fit is an InputError naming the region") {
  const sim::Scenario base = sim::load_scenario(std::filesystem::path(SIDESTEP_SOURCE_DIR) / "scenarios/forest.yaml",
                                                {"randomization.spawn.1.count=60", "randomization.max_attempts=200"});
  std::mt19937_64 rng(1);
  try {
    sim::World world(base, rng);
    FAIL("60 obstacles fitted into the middle leg");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("randomization.spawn.1.count"));
    CHECK_THAT(std::string(e.what()), Catch::Contains("middle"));
  }
}

TEST_CASE("spawn obstacles are in the world but not in the known map grid") {
  const sim::Scenario s = sim::load_scenario(std::filesystem::path(SIDESTEP_SOURCE_DIR) / "scenarios/zshape3.yaml");
  std::mt19937_64 rng(2);
  sim::World world(s, rng);
  const OccupancyGrid& g = world.known_grid();
  std::vector<sim::Vec2> centres;
  for (const auto& c : world.spawned_circles()) centres.push_back(c.center);
  for (const auto& b : world.spawned_boxes()) centres.push_back(b.center);
  REQUIRE(centres.size() == 3);
  for (const auto& c : centres) {
    const int ix = static_cast<int>(std::floor((c.x() - g.origin.x()) / g.resolution));
    const int iy = static_cast<int>(std::floor((c.y() - g.origin.y()) / g.resolution));
    CHECK(g.occupied[static_cast<std::size_t>(iy) * g.width + ix] == 0);  // unknown to the map
  }
  // ...but real for the robot: its clearance counts them as well as the walls, so it is at
  // most the known-map-only clearance.
  const sim::RobotTruth r = world.robot();
  CHECK(world.clearance() <= sim::distance_to_map({r.pose.x, r.pose.y}, s.map) - s.robot.radius + 1e-9);
}
