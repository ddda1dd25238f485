// Motion profiles: the path of each profile, per-trial speed jitter, and movers in the world.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "scenario_text.hpp"
#include "sim/motion_profile.hpp"
#include "sim/world.hpp"

using namespace sidestep;

namespace {
sim::MotionSpec profile(sim::MotionProfile p) {
  sim::MotionSpec m;
  m.profile = p;
  return m;
}
}  // namespace

TEST_CASE("motion_profile constant walks at its speed and draws nothing") {
  std::mt19937_64 rng(1);
  const std::mt19937_64 before = rng;
  const sim::ProfiledMotion m(profile(sim::MotionProfile::constant), 0.8, 30.0, rng);
  CHECK(rng == before);
  CHECK(m.at(2.5).along == Approx(2.0));
  CHECK(m.at(2.5).lateral == 0.0);
  CHECK(m.time_to_walk(4.0) == Approx(5.0));
}

TEST_CASE("motion_profile stop_and_go walks T1, stands T2, repeats") {
  // walk 2 s, stop 1 s, 1 m/s: a 3 s cycle covering 2 m.
  sim::MotionSpec spec = profile(sim::MotionProfile::stop_and_go);
  spec.walk_s = 2.0;
  spec.stop_s = 1.0;
  std::mt19937_64 rng(1);
  const sim::ProfiledMotion m(spec, 1.0, 30.0, rng);
  CHECK(m.at(1.0).along == Approx(1.0));
  CHECK(m.at(1.0).along_rate == 1.0);
  CHECK(m.at(2.5).along == Approx(2.0));  // standing
  CHECK(m.at(2.5).along_rate == 0.0);
  CHECK(m.at(3.5).along == Approx(2.5));  // walking again
  CHECK(m.at(6.5).along == Approx(4.5));  // two cycles (4 m) + 0.5 s
  // 2.5 m is reached 0.5 s into the second walk: tau = 3.5 s.
  CHECK(m.time_to_walk(2.5) == Approx(3.5).margin(1e-9));
}

TEST_CASE("motion_profile weave sways sinusoidally across the route") {
  // amplitude 0.3 m, period 4 s at 0.5 m/s: a quarter period (1 s) in, the offset peaks at
  // +0.3 m with zero lateral rate; at 2 s it crosses back with rate -0.3 * 2 pi / 4.
  sim::MotionSpec spec = profile(sim::MotionProfile::weave);
  spec.amplitude = 0.3;
  spec.period_s = 4.0;
  std::mt19937_64 rng(1);
  const sim::ProfiledMotion m(spec, 0.5, 30.0, rng);
  CHECK(m.at(1.0).lateral == Approx(0.3));
  CHECK(m.at(1.0).lateral_rate == Approx(0.0).margin(1e-12));
  CHECK(m.at(1.0).along == Approx(0.5));
  CHECK(m.at(2.0).lateral == Approx(0.0).margin(1e-12));
  CHECK(m.at(2.0).lateral_rate == Approx(-0.3 * std::numbers::pi / 2.0));
  CHECK(m.at(3.0).lateral == Approx(-0.3));
}

TEST_CASE("motion_profile random_turns turns at Poisson times, bounded, at its speed") {
  // 1 m/s, mean 2 s between turns, |delta| <= 0.5 rad, over 2000 s: the turn count is
  // Poisson with mean 1000 (sd 32): within +-130. The path is continuous, its speed is 1 m/s
  // throughout, and its heading never leaves +-0.5 rad of the route's.
  sim::MotionSpec spec = profile(sim::MotionProfile::random_turns);
  spec.turn_interval_s = 2.0;
  spec.turn_max = 0.5;
  std::mt19937_64 rng(42);
  const sim::ProfiledMotion m(spec, 1.0, 2000.0, rng);
  CHECK(m.at(0.0).lateral_rate == 0.0);  // it starts along the route
  int turns = 0;
  double max_delta = 0.0, max_jump = 0.0;
  sim::ProfilePoint last = m.at(0.0);
  for (int i = 1; i <= 200000; ++i) {
    const sim::ProfilePoint p = m.at(0.01 * i);
    CHECK(std::hypot(p.along_rate, p.lateral_rate) == Approx(1.0));
    max_delta = std::max(max_delta, std::abs(std::atan2(p.lateral_rate, p.along_rate)));
    max_jump = std::max(max_jump, std::hypot(p.along - last.along, p.lateral - last.lateral));
    if (p.along_rate != last.along_rate) ++turns;
    last = p;
  }
  CHECK(turns == Approx(1000).margin(130));
  CHECK(max_delta <= 0.5 + 1e-12);
  CHECK(max_delta > 0.45);
  CHECK(max_jump <= 0.01 + 1e-9);  // at most speed * sample step: no jumps
  // Same seed, same path; another seed, another path.
  std::mt19937_64 again(42), other(43);
  CHECK(sim::ProfiledMotion(spec, 1.0, 2000.0, again).at(100.0).lateral == m.at(100.0).lateral);
  CHECK(sim::ProfiledMotion(spec, 1.0, 2000.0, other).at(100.0).lateral != m.at(100.0).lateral);
}

TEST_CASE("motion_profile a weaving obstacle in the world follows route plus offset") {
  // Path (5, 5) -> (-5, 5) at 1 m/s: heading -x, so "left" is -y. At t = 1 s (a quarter
  // period) the centre is at x = 4, y = 5 - 0.3.
  auto lines = testing::base_scenario_lines();
  lines.push_back("obstacles:");
  lines.push_back("  - {path: [[5, 5], [-5, 5]], speed: 1.0, motion: {profile: weave, amplitude: 0.3, period_s: 4}}");
  const sim::Scenario s = testing::scenario_from(lines);
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  for (int i = 0; i < 10; ++i) world.step_control_period();
  const auto a = world.agents();
  REQUIRE(a.size() == 1);
  CHECK(a[0].position.x() == Approx(4.0).margin(1e-4));
  CHECK(a[0].position.y() == Approx(4.7).margin(1e-4));
  CHECK(a[0].velocity.x() == Approx(-1.0));
  CHECK(a[0].velocity.y() == Approx(0.0).margin(1e-9));
}

TEST_CASE("motion_profile a stop_and_go person stands still during the stop") {
  // walk 1 s, stop 1 s at 0.5 m/s: between t = 1.2 s and 1.8 s both legs and the body stay put.
  auto lines = testing::base_scenario_lines();
  lines.push_back("people:");
  lines.push_back("  - {route: [[-2, 2], [-2, 8]], speed: 0.5, motion: {profile: stop_and_go, walk_s: 1, stop_s: 1}}");
  const sim::Scenario s = testing::scenario_from(lines);
  std::mt19937_64 rng(1);
  sim::World world(s, rng);
  for (int i = 0; i < 12; ++i) world.step_control_period();
  const auto at_12 = world.agents()[0];
  for (int i = 0; i < 6; ++i) world.step_control_period();
  const auto at_18 = world.agents()[0];
  CHECK(at_12.position.y() == Approx(2.5));
  CHECK(at_18.position.y() == Approx(2.5));
  CHECK(at_18.velocity.norm() == 0.0);
  REQUIRE(at_18.legs.size() == 2);
  CHECK((at_18.legs[0].center - at_12.legs[0].center).norm() < 1e-5);
  CHECK((at_18.legs[1].center - at_12.legs[1].center).norm() < 1e-5);
  for (int i = 0; i < 4; ++i) world.step_control_period();  // t = 2.2 s: walking again, 0.1 m on
  CHECK(world.agents()[0].position.y() == Approx(2.6));
}

TEST_CASE("motion_profile speed jitter changes the speed per trial within its bound") {
  // speed 0.8 +- 0.2: every seed's speed is in [0.6, 1.0], and seeds differ.
  auto lines = testing::base_scenario_lines();
  lines.push_back("obstacles:");
  lines.push_back("  - {path: [[5, 5], [-5, 5]], speed: 0.8, motion: {speed_jitter: 0.2}}");
  const sim::Scenario s = testing::scenario_from(lines);
  double lo = 10.0, hi = 0.0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    std::mt19937_64 rng(seed);
    sim::World world(s, rng);
    world.step_control_period();
    const double v = world.agents()[0].velocity.norm();
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  CHECK(lo >= 0.6);
  CHECK(hi <= 1.0);
  CHECK(hi - lo > 0.2);  // 50 uniform draws span most of the 0.4 m/s range
}
