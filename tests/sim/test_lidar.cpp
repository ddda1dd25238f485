// Lidar model: ray-cast ranges against walls and legs, beam layout, no-return = +inf.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

#include "scenario_text.hpp"
#include "sim/world.hpp"

using namespace sidestep;

TEST_CASE("lidar range to a wall at a known distance") {
  const sim::Scenario s = testing::scenario_from(testing::base_scenario_lines());
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  const Scan scan = world.scan();
  // Beam 375 points straight ahead (-135 deg + 375 * 0.36 deg = 0): the wall x = 3 is 3 m away.
  CHECK(scan.angle(375) == Approx(0.0).margin(1e-12));
  CHECK(scan.ranges[375] == Approx(3.0).margin(1e-5));
  // Beam 500 is at +45 deg: 3 / cos(45 deg) = 4.242641 m.
  CHECK(scan.ranges[500] == Approx(3.0 / std::cos(std::numbers::pi / 4)).margin(1e-5));
  CHECK(scan.stamp == 0.0);
  CHECK(scan.sensor_pose.x == 0.0);
}

TEST_CASE("lidar range noise has the configured sigma") {
  auto lines = testing::base_scenario_lines();
  lines[11] = "  noise_sigma: 0.05";
  const sim::Scenario s = testing::scenario_from(lines);
  std::mt19937_64 rng(3);
  sim::World world(s, rng);
  // 200 scans of beam 375 (true range 3 m): sample sd within 15 % of 0.05 (sd of the sd
  // estimate is 0.05 / sqrt(2 * 200) = 0.0025, so 15 % is 3 of those).
  double sum = 0, sum2 = 0;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    const double e = world.scan().ranges[375] - 3.0;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  CHECK(std::abs(mean) < 0.02);
  CHECK(sd == Approx(0.05).epsilon(0.15));
}

TEST_CASE("lidar has 751 beams for 270 deg at 0.36 deg") {
  const sim::Scenario s = testing::scenario_from(testing::base_scenario_lines());
  CHECK(s.lidar.beam_count() == 751);  // 270 / 0.36 = 750 gaps -> 751 beams
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  const Scan scan = world.scan();
  REQUIRE(scan.size() == 751);
  CHECK(scan.angle(0) == Approx(-135.0 * std::numbers::pi / 180.0));
  CHECK(scan.angle(750) == Approx(135.0 * std::numbers::pi / 180.0));
  CHECK(scan.range_min == 0.02);
  CHECK(scan.range_max == 20.0);
}

TEST_CASE("lidar beyond max range reads +inf") {
  auto lines = testing::base_scenario_lines();
  lines[11] = "  range_max: 2.5";  // the wall is 3 m away
  const sim::Scenario s = testing::scenario_from(lines);
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  const Scan scan = world.scan();
  CHECK(std::isinf(scan.ranges[375]));
  CHECK(scan.ranges[375] > 0);
  // Nothing behind the robot at all: every beam there is +inf too (beam 0 points at -135 deg).
  CHECK(std::isinf(scan.ranges[0]));
}

TEST_CASE("lidar dropout reads NaN at about the configured rate") {
  auto lines = testing::base_scenario_lines();
  lines[11] = "  dropout_prob: 0.2";
  const sim::Scenario s = testing::scenario_from(lines);
  std::mt19937_64 rng(5);
  sim::World world(s, rng);
  const Scan scan = world.scan();
  int nan = 0;
  for (double r : scan.ranges) nan += std::isnan(r) ? 1 : 0;
  // Binomial(751, 0.2): mean 150.2, sd 11: accept 150 +- 45 (4 sd).
  CHECK(nan > 105);
  CHECK(nan < 195);
}

TEST_CASE("lidar beam hits a walking person's leg") {
  auto lines = testing::base_scenario_lines();
  lines[3] = "    - [[9, -5], [9, 5]]";  // wall far away, behind the person
  lines.push_back("people:");
  lines.push_back("  - {model: legs, route: [[2.0, -2.0], [2.0, 5.0]], speed: 0.5}");
  const sim::Scenario s = testing::scenario_from(lines);
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  for (int step = 0; step < 3; ++step) {  // t = 0, 1, 2 s: the legs have moved
    const Scan scan = world.scan();
    const auto agents = world.agents();
    REQUIRE(agents.size() == 1);
    REQUIRE(agents[0].legs.size() == 2);
    // The nearer leg (the far one may hide behind it mid-stride).
    const auto& legs = agents[0].legs;
    const auto& leg = legs[0].center.norm() < legs[1].center.norm() ? legs[0] : legs[1];
    {
      // The beam aimed nearest the leg centre c passes within d = |c| sin(0.18 deg) of it and
      // reads |c| - r up to r - sqrt(r^2 - d^2) < 1e-3 m (r = 0.06, |c| <= 2.9).
      const double bearing = std::atan2(leg.center.y(), leg.center.x());
      const auto i = static_cast<std::size_t>(std::lround((bearing - scan.angle_min) / scan.angle_increment));
      CHECK(scan.ranges[i] == Approx(leg.center.norm() - 0.06).margin(2e-3));
    }
    for (int k = 0; k < 10; ++k) world.step_control_period();
  }
}

TEST_CASE("lidar sees a moving box obstacle and the robot clearance to it") {
  auto lines = testing::base_scenario_lines();
  lines[3] = "    - [[9, -5], [9, 5]]";
  lines.push_back("obstacles:");
  // A 0.4 x 0.6 box centred on (2, 0), driving away along +x (long side across the beam):
  // its near face is at x = 2 - 0.2 = 1.8 at t = 0.
  lines.push_back("  - {shape: box, size: [0.4, 0.6], path: [[2.0, 0.0], [6.0, 0.0]], speed: 1.0}");
  const sim::Scenario s = testing::scenario_from(lines);
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  CHECK(world.scan().ranges[375] == Approx(1.8).margin(1e-4));
  CHECK(world.clearance() == Approx(1.8 - 0.177).margin(1e-4));
  for (int i = 0; i < 10; ++i) world.step_control_period();  // 1 s at 1 m/s: face at 2.8
  CHECK(world.scan().ranges[375] == Approx(2.8).margin(1e-3));
  const auto a = world.agents();
  REQUIRE(a[0].polygon.size() == 4);
  CHECK(a[0].kind == sim::AgentKind::box);
}

namespace {

/// A 12 m x 10 m room with a wall stub, a known box and disc, a box and a cylinder driving
/// through, and 40 walkers pacing between seeded points (legs pass close to each other and
/// to the robot, which turns on the spot so every bearing sweeps past everything).
sim::Scenario crowded_room(double fov_deg) {
  auto lines = testing::base_scenario_lines();
  lines[1] = "  bounds: {min: [-1, -1], max: [13, 11]}";
  lines[3] = "    - [[0, 0], [12, 0], [12, 10], [0, 10], [0, 0]]\n    - [[6, 2], [6, 4]]";
  lines[5] = "  start: [3, 5, 0]";
  lines[8] = "  points: [[10, 5]]";
  lines.push_back("  fov_deg: " + std::to_string(fov_deg));
  lines.push_back("obstacles:");
  lines.push_back("  - {shape: box, size: [0.4, 0.6], path: [[1.0, 1.0], [11.0, 9.0]], speed: 0.7, at_end: loop}");
  lines.push_back("  - {shape: cylinder, radius: 0.3, path: [[11.0, 1.0], [1.0, 9.0]], speed: 0.6, at_end: loop}");
  sim::Scenario s = testing::scenario_from(lines);
  s.map.boxes.push_back({Vec2(9.0, 7.0), Vec2(1.0, 0.5), 0.3});
  s.map.circles.push_back({Vec2(4.0, 8.0), 0.4});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(0.5, 11.5), uy(0.5, 9.5), speed(0.3, 1.2);
  for (int i = 0; i < 40; ++i) {
    sim::PersonSpec p;
    p.route.points = {Vec2(ux(rng), uy(rng)), Vec2(ux(rng), uy(rng))};
    p.route.speed = speed(rng);
    p.route.at_end = sim::PathEnd::loop;
    s.people.push_back(p);
  }
  return s;
}

}  // namespace

TEST_CASE("lidar scan with culled shapes equals one b2World::RayCast per beam, bit for bit") {
  for (const double fov : {270.0, 360.0}) {
    const sim::Scenario s = crowded_room(fov);
    std::mt19937_64 rng(1);
    sim::World world(s, rng);
    world.set_command(0.0, 1.0);  // turning: beams sweep every bearing
    Scan fast, reference;
    long hits = 0;
    for (int tick = 0; tick < 150; ++tick) {
      world.scan_into(fast);
      world.scan_brute_force_into(reference);
      REQUIRE(fast.ranges.size() == reference.ranges.size());
      for (std::size_t i = 0; i < fast.ranges.size(); ++i) {
        INFO("fov " << fov << ", tick " << tick << ", beam " << i);
        REQUIRE(std::memcmp(&fast.ranges[i], &reference.ranges[i], sizeof(double)) == 0);
        hits += std::isfinite(fast.ranges[i]) ? 1 : 0;
      }
      world.step_control_period();
    }
    CHECK(hits > 100000);  // the room's walls bound every beam: nearly all of 150 x 751+ beams return
  }
}
