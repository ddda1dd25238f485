// run_trial with the `direct` stack: collision, success and timeout end trials as values.
#include <catch2/catch.hpp>

#include <cmath>

#include "bench/trial/trial.hpp"
#include "core/input_error.hpp"
#include "sim/scenario.hpp"

using namespace sidestep;

namespace {
/// A wall across x = 3; the robot at the origin facing it; the goal at `goal_x`.
sim::Scenario wall_scenario(const std::string& goals, double time_limit = 20) {
  const std::string text =
      "map:\n"
      "  bounds: {min: [-10, -10], max: [10, 10]}\n"
      "  walls: [[[3, -5], [3, 5]]]\n"
      "robot: {start: [0, 0, 0]}\n"
      "goals: {points: " + goals + "}\n"
      "time_limit_s: " + std::to_string(time_limit) + "\n";
  return sim::parse_scenario(text, "wall.yaml");
}
}  // namespace

TEST_CASE("trial_direct driving into a wall ends as collision") {
  const sim::Scenario s = wall_scenario("[[5, 0]]");  // behind the wall
  bench::TrialRequest req;
  req.scenario = &s;
  const bench::TrialResult r = bench::run_trial(req);
  CHECK(r.outcome == bench::Outcome::collision);
  CHECK(r.collision_with == "wall 0");
  CHECK(std::isnan(r.time_to_goal_s));
  // Contact when the front reaches x = 3 - 0.177 = 2.823: 0.7 s ramp covers 0.245 m, the
  // remaining 2.578 m at 0.7 m/s take 3.68 s -> 4.38 s; detected at the next 0.1 s tick.
  CHECK(r.sim_time_s == Approx(4.45).margin(0.1));
  CHECK(r.path_length_m == Approx(2.823).margin(0.08));
  CHECK(r.min_clearance_m < 0.01);
}

TEST_CASE("trial_direct reaches a free goal as success") {
  const sim::Scenario s = wall_scenario("[[-4, 0], [-4, 3]]");  // away from the wall, two goals
  bench::TrialRequest req;
  req.scenario = &s;
  const bench::TrialResult r = bench::run_trial(req);
  CHECK(r.outcome == bench::Outcome::success);
  CHECK(r.collision_with.empty());
  // Turn 180 deg in place, 3.7 m to within 0.3 m of (-4, 0), turn 90 deg, then 2.7 m more:
  // at least 6.4 m driven and at most ~7.5 m (corner cut while within the tolerance).
  CHECK(r.path_length_m > 6.0);
  CHECK(r.path_length_m < 7.5);
  CHECK(r.time_to_goal_s == r.sim_time_s);
  CHECK(r.time_to_goal_s > 6.4 / 0.7);
  CHECK(r.min_clearance_m > 2.5);  // never near the wall at x = 3
}

TEST_CASE("trial_direct ends as timeout at the time limit") {
  const sim::Scenario s = wall_scenario("[[-9, 0]]", 3.0);  // 9 m needs ~14 s
  bench::TrialRequest req;
  req.scenario = &s;
  const bench::TrialResult r = bench::run_trial(req);
  CHECK(r.outcome == bench::Outcome::timeout);
  CHECK(r.sim_time_s == Approx(3.0));
  CHECK(std::isnan(r.time_to_goal_s));
}

TEST_CASE("trial_direct unknown method is an InputError listing the known ones") {
  const sim::Scenario s = wall_scenario("[[-4, 0]]");
  bench::TrialRequest req;
  req.scenario = &s;
  req.method = "teleport";
  try {
    bench::run_trial(req);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("teleport"));
    CHECK_THAT(std::string(e.what()), Catch::Contains("direct"));
  }
}

TEST_CASE("trial_direct observer sees every control tick") {
  const sim::Scenario s = wall_scenario("[[-9, 0]]", 2.0);
  bench::TrialRequest req;
  req.scenario = &s;
  int ticks = 0;
  double last_t = -1;
  req.observer = [&](const bench::FrameSnapshot& f) {
    CHECK(f.time_s > last_t);
    last_t = f.time_s;
    CHECK(f.scan != nullptr);
    CHECK(f.map != nullptr);
    ++ticks;
  };
  bench::run_trial(req);
  CHECK(ticks == 20);  // 2 s at 10 Hz: ticks 0..19, the limit ends it at tick 20
}

TEST_CASE("trial_direct global path goes round an obstacle the lidar sees and the known map lacks") {
  // A spawned disc r 0.4 at (2.5, 0) (new: not in the known map) on the straight line from
  // the start (0, 0) to the goal (6, 0). Its near rim is 2.1 m away, within the obstacle
  // layer's obstacle_range 2.5 m, so the first scan marks it and the tick-0 path (planned
  // after that scan) bends round it: at x = 2.5 the path keeps at least the disc radius plus
  // the inflation 0.177 m = 0.577 m from its centre (cells: allow 0.05 m).
  const std::string text =
      "map:\n"
      "  bounds: {min: [-2, -4], max: [8, 4]}\n"
      "  walls: [[[-1, -3], [7, -3], [7, 3], [-1, 3], [-1, -3]]]\n"
      "robot: {start: [0, 0, 0]}\n"
      "goals: {points: [[6, 0]]}\n"
      "time_limit_s: 1\n"
      "randomization:\n"
      "  spawn: [{name: one, min: [2.5, 0], max: [2.5, 0], count: 1, circle_fraction: 1.0,\n"
      "           radius: [0.4, 0.4], side: [0.3, 0.3]}]\n";
  const sim::Scenario s = sim::parse_scenario(text, "sensed.yaml");
  std::vector<planner::Vec2> first_path;
  bench::TrialRequest req;
  req.scenario = &s;
  req.observer = [&](const bench::FrameSnapshot& snap) {
    if (snap.tick == 0) first_path = snap.global_path;
  };
  bench::run_trial(req);
  REQUIRE(first_path.size() > 2);
  double closest = 1e9;
  for (const planner::Vec2& q : first_path) closest = std::min(closest, (q - planner::Vec2(2.5, 0.0)).norm());
  CHECK(closest >= 0.577 - 0.05);
  CHECK(first_path.back().isApprox(planner::Vec2(6.0, 0.0)));
}
