// The trial loop under issue 11's realism axes: delayed scans and commands (whole physics
// ticks), compute time as latency, and collision kinds in results, records and summaries.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "bench/experiment/experiment_record.hpp"
#include "bench/logs/record.hpp"
#include "bench/experiment/summary_stats.hpp"
#include "bench/trial/trial.hpp"
#include "sim/scenario.hpp"

using namespace sidestep;

namespace {

/// Open floor; the robot at the origin facing +x, the goal 8 m ahead; the `direct` stack
/// commands max_v = 0.7 m/s straight ahead from the first cycle.
sim::Scenario open_floor(const std::vector<std::string>& sets, const std::string& extra = "") {
  const std::string text =
      "map:\n"
      "  bounds: {min: [-10, -10], max: [10, 10]}\n"
      "  walls: [[[-9, -9], [9, -9]]]\n"
      "robot: {start: [0, 0, 0]}\n"
      "goals: {points: [[8, 0]]}\n"
      "time_limit_s: 3\n"
      "lidar: {noise_sigma: 0}\n" + extra;
  return sim::parse_scenario(text, "floor.yaml", sets);
}

struct Tick {
  double time_s, v, stamp;
  std::int64_t tick;
};
std::vector<Tick> observe(const sim::Scenario& s, bench::TrialResult* result = nullptr) {
  std::vector<Tick> out;
  bench::TrialRequest req;
  req.scenario = &s;
  req.observer = [&](const bench::FrameSnapshot& f) { out.push_back({f.time_s, f.robot_v, f.scan->stamp, f.tick}); };
  const bench::TrialResult r = bench::run_trial(req);
  if (result != nullptr) *result = r;
  return out;
}

}  // namespace

TEST_CASE("trial_realism actuation delay: the wheels start d ticks after the command") {
  // The first command (0.7 m/s) is issued at physics tick 0 and reaches the wheels at tick d;
  // from then on speed grows 1 m/s^2 * 0.01 s = 0.01 m/s per tick. At the control tick k
  // (physics tick 10 k) the robot's speed is 0.01 * max(0, 10 k - d), until 0.7.
  for (const auto& [delay, ticks] : {std::pair{"0", 0}, std::pair{"0.05", 5}, std::pair{"0.15", 15}, std::pair{"0.2", 20}}) {
    INFO("actuation_s " << delay);
    const auto frames = observe(open_floor({std::string("delays.actuation_s=") + delay}));
    REQUIRE(frames.size() >= 4);
    for (int k = 1; k <= 3; ++k) CHECK(frames[k].v == Approx(0.01 * std::max(0, 10 * k - ticks)).margin(1e-6));
  }
}

TEST_CASE("trial_realism perception delay: the stack sees each scan d ticks late, with its capture stamp") {
  // perception_s 0.03 -> 3 ticks: the cycle for the scan taken at 0.1 k s runs at 0.1 k + 0.03 s.
  // Its command then reaches the wheels at once, at tick 3: the speed at tick 13 is
  // 0.01 * (13 - 3) = 0.10, and at tick 3 (the first snapshot) still 0.
  const auto frames = observe(open_floor({"delays.perception_s=0.03"}));
  REQUIRE(frames.size() >= 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(frames[k].tick == static_cast<std::int64_t>(k));
    CHECK(frames[k].stamp == Approx(0.1 * k).margin(1e-12));
    CHECK(frames[k].time_s == Approx(0.1 * k + 0.03).margin(1e-12));
  }
  CHECK(frames[0].v == 0.0);
  CHECK(frames[1].v == Approx(0.10).margin(1e-6));
}

TEST_CASE("trial_realism delays sum: perception 0.05 s plus actuation 0.1 s is 15 ticks") {
  // First command issued at tick 5, applied at tick 15: at control tick 2 (tick 20), 0.05 m/s;
  // the snapshot of scan 2 is taken at tick 25, when the speed is 0.10.
  const auto frames = observe(open_floor({"delays.perception_s=0.05", "delays.actuation_s=0.1"}));
  REQUIRE(frames.size() >= 3);
  CHECK(frames[2].v == Approx(0.10).margin(1e-6));
}

TEST_CASE("trial_realism without delays the results carry zeros and stay deterministic") {
  bench::TrialResult r;
  observe(open_floor({}), &r);
  CHECK(r.deterministic);
  CHECK(r.delays.actuation_s == 0.0);
  const auto j = bench::trial_result_json(r, false);
  CHECK(j.at("delays").at("actuation_s") == 0.0);
  CHECK(j.at("deterministic") == true);
}

TEST_CASE("trial_realism compute_scale marks the trial non-deterministic and carries its delays") {
  bench::TrialResult r;
  observe(open_floor({"delays.compute_scale=10", "delays.actuation_s=0.1"}), &r);
  CHECK_FALSE(r.deterministic);
  CHECK(r.delays.compute_scale == 10.0);
  CHECK(r.delays.actuation_s == 0.1);
  bench::TrialRecord rec;
  rec.result = r;
  const auto j = bench::record_to_json(rec);
  CHECK(j.at("deterministic") == false);
  CHECK(j.at("delays").at("compute_scale") == 10.0);
  const bench::TrialRecord back = bench::record_from_json(nlohmann::json::parse(bench::record_line(rec)), "mem", 1);
  CHECK_FALSE(back.result.deterministic);
  CHECK(back.result.delays.actuation_s == 0.1);
  CHECK(back.result.delays.compute_scale == 10.0);
}

TEST_CASE("trial_realism collision kinds: driving into a wall is active, being run over while crawling is passive") {
  // Active: a wall across x = 2, the goal behind it.
  const std::string wall_text =
      "map:\n  bounds: {min: [-10, -10], max: [10, 10]}\n  walls: [[[2, -5], [2, 5]]]\n"
      "robot: {start: [0, 0, 0]}\ngoals: {points: [[4, 0]]}\ntime_limit_s: 10\n";
  const sim::Scenario into_wall = sim::parse_scenario(wall_text, "wall.yaml");
  bench::TrialRequest req;
  req.scenario = &into_wall;
  const bench::TrialResult active = bench::run_trial(req);
  REQUIRE(active.outcome == bench::Outcome::collision);
  CHECK(active.collision_kind == "active");
  // Passive: the robot may crawl at most 0.02 m/s (<= 0.05); a cylinder drives into it head-on.
  const sim::Scenario crawl = open_floor({"robot.max_v=0.02", "time_limit_s=10"},
                                         "obstacles:\n  - {path: [[4, 0], [-4, 0]], speed: 1.0}\n");
  req.scenario = &crawl;
  const bench::TrialResult passive = bench::run_trial(req);
  REQUIRE(passive.outcome == bench::Outcome::collision);
  CHECK(passive.collision_with == "obstacle 0");
  CHECK(passive.collision_kind == "passive");
  const auto j = bench::trial_result_json(passive, false);
  CHECK(j.at("collision_kind") == "passive");
  // Records carry the kind; summaries count both kinds, and both as failures.
  std::vector<bench::TrialRecord> records(3);
  for (std::size_t i = 0; i < records.size(); ++i) {
    records[i].key = {"e", "direct", "", static_cast<long>(i)};
  }
  records[0].result = active;
  records[1].result = passive;
  records[2].result = passive;
  const auto back = bench::record_from_json(nlohmann::json::parse(bench::record_line(records[1])), "mem", 1);
  CHECK(back.result.collision_kind == "passive");
  const auto rows = bench::summarize(bench::rows_of(records));
  REQUIRE_FALSE(rows.empty());
  CHECK(rows[0].collisions == 3);
  CHECK(rows[0].collisions_active == 1);
  CHECK(rows[0].collisions_passive == 2);
  CHECK(rows[0].successes == 0);
}

TEST_CASE("trial_realism the snapshot's trail is the trial's, one position per control tick so far") {
  // Without delays the snapshot of control tick k sees k + 1 trail points, the last one the
  // robot's ground-truth position at that tick; the span points into the trial's own buffer.
  const sim::Scenario s = open_floor({});
  bench::TrialRequest req;
  req.scenario = &s;
  std::size_t frames = 0;
  bool all_match = true;
  req.observer = [&](const bench::FrameSnapshot& f) {
    ++frames;
    all_match = all_match && f.robot_trail.size() == static_cast<std::size_t>(f.tick) + 1 &&
                f.robot_trail.back().x() == f.robot_pose.x && f.robot_trail.back().y() == f.robot_pose.y;
  };
  bench::run_trial(req);
  CHECK(frames == 30);  // 3 s at 10 Hz
  CHECK(all_match);
}

TEST_CASE("trial_realism every random axis on: the same seed gives the same bits, another seed others") {
  // Jittered delays, odometry noise, localization drift, a random_turns obstacle with speed
  // jitter and a social_force person: all draws come from the trial's generator.
  const std::string movers =
      "obstacles:\n  - {path: [[6, 0.5], [-4, 0.5]], speed: 0.6, motion: {profile: random_turns, speed_jitter: 0.1}}\n"
      "people:\n  - {behaviour: social_force, route: [[6, -1], [-4, -1]], speed: 0.8}\n";
  const sim::Scenario s = open_floor({"delays.perception_s=0.03", "delays.actuation_s=0.05", "delays.jitter_s=0.02",
                                      "robot.odometry_noise_v=0.02", "robot.localization_error_sigma_xy=0.05",
                                      "time_limit_s=8"},
                                     movers);
  auto run = [&](std::uint64_t seed) {
    bench::TrialRequest req;
    req.scenario = &s;
    req.seed = seed;
    return bench::run_trial(req);
  };
  const bench::TrialResult a = run(5), b = run(5), c = run(6);
  CHECK(a.outcome == b.outcome);
  CHECK(a.path_length_m == b.path_length_m);
  CHECK(a.min_clearance_m == b.min_clearance_m);
  CHECK(a.sim_time_s == b.sim_time_s);
  CHECK(a.deterministic);
  CHECK((c.path_length_m != a.path_length_m || c.min_clearance_m != a.min_clearance_m));
}
