// Tests of the far discs (sim/far_discs.hpp): kinematic discs stepped outside b2World::Step
// while far from the robot must leave every output of the world as Box2D stepping them does.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>
#include <set>

#include "sim/world.hpp"
#include "tests/sim/scenario_text.hpp"

using namespace sidestep;
using sim::Vec2;

namespace {

/// A 20 m x 14 m room with a wall stub, a known box and disc, two cylinders and a box
/// driving through, and 60 people pacing between seeded points: legs, cylinder-model
/// people and social_force walkers. The robot weaves through them at 0.6 m/s and does not
/// avoid anyone, so it touches people and keeps driving (contacts, times of impact).
sim::Scenario crowd(bool far_movers, std::uint64_t seed) {
  auto lines = testing::base_scenario_lines();
  lines[1] = "  bounds: {min: [-1, -1], max: [21, 15]}";
  lines[3] = "    - [[0, 0], [20, 0], [20, 14], [0, 14], [0, 0]]\n    - [[10, 2], [10, 5]]";
  lines[5] = "  start: [2, 7, 0]";
  lines[8] = "  points: [[18, 7]]";
  lines.push_back("obstacles:");
  lines.push_back("  - {shape: box, size: [0.4, 0.6], path: [[1.0, 1.0], [19.0, 13.0]], speed: 0.7, at_end: loop}");
  lines.push_back("  - {shape: cylinder, radius: 0.3, path: [[19.0, 1.0], [1.0, 13.0]], speed: 0.6, at_end: loop}");
  lines.push_back("  - {shape: cylinder, radius: 0.2, path: [[4.0, 7.0], [16.0, 7.0]], speed: 0.5, at_end: loop}");
  sim::Scenario s = testing::scenario_from(lines);
  s.physics.far_movers_outside_box2d = far_movers;
  s.map.boxes.push_back({Vec2(14.0, 10.0), Vec2(1.0, 0.5), 0.3});
  s.map.circles.push_back({Vec2(6.0, 11.0), 0.4});
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.8, 19.2), uy(0.8, 13.2), speed(0.3, 1.3);
  for (int i = 0; i < 60; ++i) {
    sim::PersonSpec p;
    p.route.points = {Vec2(ux(rng), uy(rng)), Vec2(ux(rng), uy(rng))};
    p.route.speed = speed(rng);
    p.route.at_end = sim::PathEnd::loop;
    if (i % 10 == 3) p.model = sim::PersonModel::cylinder;
    if (i % 10 == 7) p.behaviour = sim::PersonBehaviour::social_force;
    s.people.push_back(p);
  }
  return s;
}

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

void require_same_agents(const std::vector<sim::AgentTruth>& a, const std::vector<sim::AgentTruth>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("agent " << i);
    REQUIRE(same_bits(a[i].position.x(), b[i].position.x()));
    REQUIRE(same_bits(a[i].position.y(), b[i].position.y()));
    REQUIRE(a[i].legs.size() == b[i].legs.size());
    for (std::size_t k = 0; k < a[i].legs.size(); ++k) {
      REQUIRE(same_bits(a[i].legs[k].center.x(), b[i].legs[k].center.x()));
      REQUIRE(same_bits(a[i].legs[k].center.y(), b[i].legs[k].center.y()));
    }
  }
}

}  // namespace

TEST_CASE("far_discs the world with far discs stepped outside Box2D keeps every bit of Box2D's") {
  // Two worlds from one seed, one stepping every mover in b2World::Step: at every physics
  // tick the robot and every agent hold the same bits, the first contact is the same, and
  // every scan (10 Hz) is the same, for 20 s of a robot driving into a crowd (four crowds;
  // the robot touches people in at least three).
  int touching_crowds = 0;
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    INFO("seed " << seed);
    const sim::Scenario with = crowd(true, seed), without = crowd(false, seed);
    std::mt19937_64 rng_a(seed), rng_b(seed);
    sim::World a(with, rng_a), b(without, rng_b);
    Scan scan_a, scan_b;
    std::set<int> far_counts;
    int collisions_seen = 0;
    for (int tick = 0; tick < 2000; ++tick) {
      INFO("tick " << tick);
      const double turn = 0.8 * std::sin(0.003 * tick);
      a.set_command(0.6, turn);
      b.set_command(0.6, turn);
      a.step_physics_tick();
      b.step_physics_tick();
      const sim::RobotTruth ra = a.robot(), rb = b.robot();
      REQUIRE(same_bits(ra.pose.x, rb.pose.x));
      REQUIRE(same_bits(ra.pose.y, rb.pose.y));
      REQUIRE(same_bits(ra.pose.theta, rb.pose.theta));
      REQUIRE(same_bits(ra.v, rb.v));
      REQUIRE(a.collided() == b.collided());
      REQUIRE(a.collision().with == b.collision().with);
      REQUIRE(a.collision().tick == b.collision().tick);
      REQUIRE(same_bits(a.clearance(), b.clearance()));
      require_same_agents(a.agents(), b.agents());
      REQUIRE(a.mover_fat_aabbs() == b.mover_fat_aabbs());  // so contacts begin where Box2D's would
      if (tick % 10 == 9) {
        a.scan_into(scan_a);
        b.scan_into(scan_b);
        REQUIRE(scan_a.ranges.size() == scan_b.ranges.size());
        REQUIRE(std::memcmp(scan_a.ranges.data(), scan_b.ranges.data(), scan_a.ranges.size() * sizeof(double)) == 0);
      }
      far_counts.insert(a.far_disc_count());
      collisions_seen += a.clearance() < 0.0 ? 1 : 0;
      CHECK(b.far_disc_count() == 0);
    }
    touching_crowds += collisions_seen > 0 ? 1 : 0;  // ticks spent touching someone, driving on
    CHECK(*far_counts.rbegin() > 100);  // most of the ~110 discs were far most of the time
    CHECK(far_counts.size() > 5);       // discs woke and slept as the robot passed
  }
  CHECK(touching_crowds >= 3);
}
