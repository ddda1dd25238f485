// Stage: input limits (core/limits.hpp) end to end through build/sidestep. Every input class
// of issue 13 that crashed, aborted or hung ends within 10 s with exit 2 and one line
// naming the limit, or, at the limit itself, with a result.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/bench/cli_runner.hpp"
#include "tests/bench/test_experiment_fakes.hpp"

using sidestep::testing::read_text;
using sidestep::testing::run_cli;
using sidestep::testing::scratch_dir;
namespace fs = std::filesystem;

namespace {

constexpr int kTimeoutS = 10;  // issue 13: every case ends within 10 s

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string nested(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

/// The log of a run: exactly one line (the error), naming `needle`.
void check_one_line_error(const fs::path& dir, const std::string& needle) {
  const std::string log = read_text(dir / "log.txt");
  INFO(log.substr(0, 400));
  CHECK_THAT(log, Catch::Matchers::Contains("sidestep: error: ") && Catch::Matchers::Contains(needle));
  CHECK(std::count(log.begin(), log.end(), '\n') == 1);
  CHECK(log.size() < 600);  // no repeated megabyte values
}

/// Each `run` argument list exits 2 within the timeout, with one line naming its needle.
void check_cases(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& cases) {
  for (const auto& [args, needle] : cases) {
    INFO(args.substr(0, 200));
    CHECK(run_cli(args, dir, kTimeoutS) == 2);
    check_one_line_error(dir, needle);
  }
}

const std::string kRecordHeader = R"({"type":"header","format":"sidestep-record","version":1})";

/// One tick of a sidestep-record with the sensor at (x, 0) and three beams.
std::string record_tick(int tick, const std::string& x) {
  return R"({"type":"tick","tick":)" + std::to_string(tick) + R"(,"scan":{"stamp":)" + std::to_string(0.1 * tick) +
         R"(,"angle_min":-0.1,"angle_increment":0.1,"range_min":0.02,"range_max":20,"sensor_pose":{"x":)" + x +
         R"(,"y":0,"theta":0},"ranges":[1.0,1.0,1.0]},"agents":[]})";
}

/// A small open scenario whose one wall is a zigzag of `points` points along the bottom.
std::string zigzag_scenario(int points) {
  std::string wall = "[";
  for (int i = 0; i < points; ++i)
    wall += (i ? ",[" : "[") + std::to_string(-3.0 + 16.0 * i / points) + (i % 2 ? ",-6]" : ",-5.9]");
  return "map:\n  bounds: {min: [-3.5, -6.5], max: [13.5, 6.5]}\n  walls:\n    - " + wall +
         "]\nrobot:\n  start: [0.0, 0.0, 0.0]\ngoals:\n  points: [[10.0, 0.0]]\ntime_limit_s: 1\n";
}

}  // namespace

TEST_CASE("input_limits: JSON nested 100,000 deep in trials.jsonl, meta.json and records exits 2") {
  const auto dir = scratch_dir("limits-json");
  const std::string deep = nested(100000);
  fs::create_directories(dir / "runs");
  write(dir / "runs" / "trials.jsonl", R"({"experiment":"headon","trial":)" + deep + "}\n");
  fs::create_directories(dir / "resume");
  write(dir / "resume" / "trials.jsonl", R"({"experiment":"headon","trial":)" + deep + "}\n");
  fs::create_directories(dir / "legs");
  write(dir / "legs" / "meta.json", R"({"beams":)" + deep + "}");
  write(dir / "legs" / "scans_000.csv", "scan_index,bag_time,stamp,r0\n0,1,1,1000\n");
  write(dir / "rec.jsonl", kRecordHeader + "\n" + R"({"type":"tick","tick":)" + deep + "}\n");
  check_cases(dir, {
      {"merge '" + (dir / "runs").string() + "' --out '" + (dir / "merged").string() + "'", "nested deeper than the limit"},
      {"experiment headon --methods direct --trials 1 --speeds 0.4 --resume --out '" + (dir / "resume").string() + "'",
       "nested deeper than the limit"},
      {"track '" + (dir / "legs").string() + "'", "nested deeper than the limit"},
      {"track '" + (dir / "rec.jsonl").string() + "'", "nested deeper than the limit"},
  });
}

TEST_CASE("input_limits: finite numbers beyond Box2D's float range exit 2 before any body is made") {
  const auto dir = scratch_dir("limits-float");
  check_cases(dir, {
      {"run scenarios/headon.yaml --set 'obstacles.0.path.0=[-1e39,0]'", "obstacles.0.path.0.0"},
      {"run scenarios/headon.yaml --set randomization.start_xy=1e39", "randomization.start_xy"},
      {"run scenarios/person.yaml --set 'people.0.route.0=[1e39,0]'", "people.0.route.0.0"},
      {"run scenarios/headon.yaml --set time_limit_s=1e300", "time_limit_s"},
  });
  CHECK_THAT(read_text(dir / "log.txt"), Catch::Matchers::Contains("limit of 100000"));
}

TEST_CASE("input_limits: a 2.5 KB YAML alias bomb with a wrong-typed value exits 2 in time") {
  const auto dir = scratch_dir("limits-alias");
  // Ten levels of ten aliases each: 10^10 nodes once expanded.
  std::string yaml = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level < 10; ++level) {
    const std::string prev = "*a" + std::to_string(level - 1);
    yaml += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int k = 0; k < 10; ++k) yaml += prev + (k < 9 ? ", " : "]\n");
  }
  yaml += "time_limit_s: *a9\n";
  write(dir / "bomb.yaml", yaml);
  CHECK(yaml.size() < 2500);
  check_cases(dir, {{"run '" + (dir / "bomb.yaml").string() + "'", "aliases expanded"}});
}

TEST_CASE("input_limits: grids past the cell limit exit 2 instead of overflowing int or memory") {
  const auto dir = scratch_dir("limits-grid");
  check_cases(dir, {
      {"run scenarios/headon.yaml --set 'map.bounds.max=[2147483647,6.5]'", "map.bounds.max.0"},
      {"run scenarios/headon.yaml --set 'map.bounds.max=[13500,13500]'", "grid cells, more than the limit"},
      {"run scenarios/headon.yaml --set map.grid_resolution=1e-6", "map.grid_resolution"},
  });
}

TEST_CASE("input_limits: beams per scan past the limit exit 2, also when fov / increment overflows") {
  const auto dir = scratch_dir("limits-beams");
  check_cases(dir, {
      {"run scenarios/headon.yaml --set lidar.increment_deg=1e-7", "beams, more than the limit of 10000"},
      {"run scenarios/headon.yaml --set lidar.increment_deg=1e-8", "beams, more than the limit of 10000"},
      {"run scenarios/headon.yaml --set lidar.increment_deg=1e-300", "beams, more than the limit of 10000"},
  });
}

TEST_CASE("input_limits: physics rate, robot speed, vertices and solver iterations are bounded") {
  const auto dir = scratch_dir("limits-scale");
  // 100,000 [x, y] points are 300,000 YAML nodes: the node bound stops them before they are
  // read; 20,000 (60,000 nodes) pass it and meet the vertex bound.
  write(dir / "walls.yaml", zigzag_scenario(100000));
  write(dir / "walls20k.yaml", zigzag_scenario(20000));
  check_cases(dir, {
      {"run scenarios/headon.yaml --set physics.rate_hz=1e11", "physics.rate_hz"},
      {"run scenarios/headon.yaml --set robot.max_v=1e-4", "robot.max_v"},
      {"run scenarios/headon.yaml --set physics.velocity_iterations=2000000000", "physics.velocity_iterations"},
      {"run '" + (dir / "walls.yaml").string() + "'", "more than 100000 nodes"},
      {"run '" + (dir / "walls20k.yaml").string() + "'", "more than the scenario limit of 10000"},
  });
}

TEST_CASE("input_limits: values at the limits run to a result in time") {
  const auto dir = scratch_dir("limits-edge");
  // max_v at its floor with the TEB (max_v 1e-4 took over 60 s for 2 s of simulated time).
  CHECK(run_cli("run scenarios/headon.yaml --method proposed --set robot.max_v=0.01 --set time_limit_s=2", dir,
                kTimeoutS) == 0);
  CHECK_THAT(read_text(dir / "log.txt"), Catch::Matchers::Contains("\"outcome\":\"timeout\""));
  // 9,999 wall points and the goal: the vertex limit of 10,000.
  write(dir / "walls.yaml", zigzag_scenario(9999));
  CHECK(run_cli("run '" + (dir / "walls.yaml").string() + "'", dir, kTimeoutS) == 0);
}

TEST_CASE("input_limits: a 100 KB bad value is shortened in the message") {
  const auto dir = scratch_dir("limits-message");
  write(dir / "long.txt", std::string(100000, 'x'));  // one argument holds at most 128 KiB
  check_cases(dir, {{"run scenarios/headon.yaml --set \"robot.radius=$(cat '" + (dir / "long.txt").string() + "')\"",
                     "\u2026"}});
}

TEST_CASE("input_limits: track --background self with a sensor pose of 1e300 exits 2") {
  const auto dir = scratch_dir("limits-background");
  write(dir / "far.jsonl", kRecordHeader + "\n" + record_tick(0, "0") + "\n" + record_tick(1, "1e300") + "\n");
  check_cases(dir, {{"track '" + (dir / "far.jsonl").string() + "' --background self", "background cells"}});
}
