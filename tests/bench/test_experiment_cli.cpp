// The CLI end to end on real short trials (method `direct` on the head-on scenario, a few
// tenths of a second each): exit codes 0 / 2 / 3, outputs, JUnit, resume and merge.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "bench/experiment/experiment_record.hpp"
#include "tests/bench/cli_runner.hpp"
#include "tests/bench/test_experiment_fakes.hpp"

using namespace sidestep::bench;
using sidestep::testing::read_text;
using sidestep::testing::run_cli;
using sidestep::testing::scratch_dir;
namespace fs = std::filesystem;

namespace {

/// A short real experiment: direct stack, head-on at two speeds.
const std::string kShort = "experiment headon --methods direct --trials 2 --speeds 0.4,1.2";

}  // namespace

TEST_CASE("experiment_cli: a short real run writes trials, summaries and JUnit") {
  const auto dir = scratch_dir("cli-run");
  REQUIRE(run_cli(kShort + " --jobs 2 --out '" + dir.string() + "' --junit '" + (dir / "j.xml").string() + "'", dir) == 0);
  const auto records = read_trials_file(dir / "trials.jsonl").records;
  CHECK(records.size() == 4);
  for (const auto& r : records) {
    CHECK(r.key.method == "direct");
    CHECK(r.result.sim_time_s > 0.0);
  }
  CHECK(read_text(dir / "summary.md").find("| direct | speed=0.4 | 2 |") != std::string::npos);
  const std::string junit = read_text(dir / "j.xml");
  CHECK(junit.find("<testsuites name=\"sidestep\" tests=\"4\"") != std::string::npos);
  long cases = 0;
  for (auto p = junit.find("<testcase"); p != std::string::npos; p = junit.find("<testcase", p + 1)) ++cases;
  CHECK(cases == 4);
}

TEST_CASE("experiment_cli: bad flags and files exit 2 with a message naming them") {
  const auto dir = scratch_dir("cli-bad");
  const std::string out = " --out '" + dir.string() + "/o'";
  const std::vector<std::pair<std::string, std::string>> cases{
      {kShort + " --jobs 0", "--jobs"},
      {kShort + " --shard 3/2", "--shard"},
      {"experiment headon --methods direct --trials 1 --speeds 1:0:0.1", "--speeds"},
      {"experiment headon --methods direct --trials -1", "--trials"},
      {"experiment headon --methods teleport --trials 1", "teleport"},
      {"experiment no_such_study", "no_such_study"},
      {kShort + " --require-success 1.5", "--require-success"},
      {"experiment zshape3 --speeds 0.4 --trials 1", "has no sweep"},
      {"merge '" + dir.string() + "/nothing' --out '" + dir.string() + "/m'", "no trials.jsonl"},
      {"reproduce --quick --jobs 0", "--jobs"},
      {"experiment headon --methods direct --trials 1 --sweep lidar.range_maxx=3", "lidar.range_maxx"},
      {"experiment headon --methods direct --trials 1 --sweep lidar.range_max=", "--sweep lidar.range_max"},
      {"experiment headon --methods direct --trials 1 --sweep lidar.range_max=3 --sweep lidar.range_max=4",
       "duplicate axis 'lidar.range_max'"},
      {"experiment headon --methods direct --trials 1 --sweep robot.max_v=0.5:0.1:0.1", "B must be >= A"},
  };
  for (const auto& [args, needle] : cases) {
    INFO(args);
    CHECK(run_cli(args + (args.rfind("merge", 0) == 0 ? "" : out), dir) == 2);
    CHECK_THAT(read_text(dir / "log.txt"), Catch::Matchers::Contains(needle));
  }
}

TEST_CASE("experiment_cli: a malformed experiment block exits 2 naming file, key and line") {
  const auto dir = scratch_dir("cli-block");
  std::string yaml = read_text(fs::path(SIDESTEP_SOURCE_DIR) / "scenarios/headon.yaml");
  yaml = yaml.substr(0, yaml.find("\nexperiment:"));
  const long block_line = std::count(yaml.begin(), yaml.end(), '\n') + 2;  // "experiment:" line
  std::ofstream(dir / "bad.yaml") << yaml << "\nexperiment:\n  trials: lots\n";
  CHECK(run_cli("experiment '" + (dir / "bad.yaml").string() + "' --out '" + dir.string() + "/o'", dir) == 2);
  const std::string log = read_text(dir / "log.txt");
  CHECK_THAT(log, Catch::Matchers::Contains("bad.yaml:" + std::to_string(block_line + 1)));
  CHECK_THAT(log, Catch::Matchers::Contains("experiment.trials") && Catch::Matchers::Contains("'lots'"));
}

TEST_CASE("experiment_cli: --require-success below the rate exits 3") {
  // `direct` drives straight into the head-on obstacle: 0 % success, below 0.5.
  const auto dir = scratch_dir("cli-gate");
  CHECK(run_cli(kShort + " --require-success 0.5 --out '" + dir.string() + "'", dir) == 3);
  CHECK_THAT(read_text(dir / "log.txt"), Catch::Matchers::Contains("--require-success failed"));
  CHECK(run_cli(kShort + " --require-success 0 --out '" + dir.string() + "'", dir) == 0);
}

TEST_CASE("experiment_cli: stop, resume, shard and merge reproduce the plain run") {
  const auto whole = scratch_dir("cli-whole"), part = scratch_dir("cli-part"), s1 = scratch_dir("cli-s1"),
             s2 = scratch_dir("cli-s2"), merged = scratch_dir("cli-merged");
  REQUIRE(run_cli(kShort + " --jobs 1 --out '" + whole.string() + "'", whole) == 0);
  REQUIRE(run_cli(kShort + " --jobs 2 --stop-after 1 --out '" + part.string() + "'", part) == 0);
  CHECK(read_trials_file(part / "trials.jsonl").records.size() == 1);
  REQUIRE(run_cli(kShort + " --jobs 2 --resume --out '" + part.string() + "'", part) == 0);
  REQUIRE(run_cli(kShort + " --shard 1/2 --out '" + s1.string() + "'", s1) == 0);
  REQUIRE(run_cli(kShort + " --shard 2/2 --out '" + s2.string() + "'", s2) == 0);
  REQUIRE(run_cli("merge '" + s1.string() + "' '" + s2.string() + "' --out '" + merged.string() + "'", merged) == 0);
  auto sorted = [](const fs::path& file) {
    auto r = read_trials_file(file).records;
    std::sort(r.begin(), r.end(), record_order);
    return r;
  };
  const auto a = sorted(whole / "trials.jsonl"), b = sorted(part / "trials.jsonl"), c = sorted(merged / "trials.jsonl");
  REQUIRE(a.size() == 4);
  REQUIRE(b.size() == 4);
  REQUIRE(c.size() == 4);
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(same_deterministic_fields(a[i], b[i]));
    CHECK(same_deterministic_fields(a[i], c[i]));
  }
}

TEST_CASE("experiment_cli: a grid run carries every axis in its records and summary rows") {
  // 1 speed x 2 ranges x 2 robot speeds = 4 conditions, x 1 method x 1 trial = 4 records.
  const auto dir = scratch_dir("cli-grid");
  REQUIRE(run_cli("experiment headon --methods direct --trials 1 --speeds 0.8 --sweep lidar.range_max=3,20 "
                  "--sweep robot.max_v=0.5,0.7 --out '" + dir.string() + "'", dir) == 0);
  const auto records = read_trials_file(dir / "trials.jsonl").records;
  REQUIRE(records.size() == 4);
  const std::string line = read_text(dir / "trials.jsonl");
  CHECK(line.find("\"axes\":{\"speed\":0.8,\"lidar.range_max\":") != std::string::npos);
  const std::string md = read_text(dir / "summary.md");
  CHECK(md.find("| direct | speed=0.8,lidar.range_max=3,robot.max_v=0.5 | 1 |") != std::string::npos);
  CHECK(md.find("**all**") == std::string::npos);
  std::ifstream csv(dir / "summary.csv");
  long lines = 0;
  for (std::string l; std::getline(csv, l);) ++lines;
  CHECK(lines == 5);  // header + 4 condition rows
  CHECK(fs::is_regular_file(dir / "headon_heatmap_lidar.range_max_robot.max_v.svg"));
  // One KEY=VALUES per --sweep: a flag before NAME does not swallow it.
  const auto before = scratch_dir("cli-grid-before");
  REQUIRE(run_cli("experiment --sweep lidar.range_max=3,20 headon --methods direct --trials 1 --speeds 0.8 --out '" +
                      before.string() + "'", before) == 0);
  CHECK(read_trials_file(before / "trials.jsonl").records.size() == 2);
}
