// `sidestep params`, `sidestep schema`, parameters through `run --set` and a scenario's
// blocks, and the parameters experiment.json records, end to end through the binary.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <fstream>

#include "bench/params/param_listing.hpp"
#include "bench/params/scenario_schema.hpp"
#include "tests/bench/cli_runner.hpp"
#include "tests/bench/test_experiment_fakes.hpp"

using sidestep::testing::read_text;
using sidestep::testing::run_cli;
using sidestep::testing::scratch_dir;
namespace fs = std::filesystem;
using json = nlohmann::json;

TEST_CASE("params_cli: sidestep params lists every field in every format") {
  const auto dir = scratch_dir("params-cli-list");
  const auto fields = sidestep::bench::listed_fields("paper");
  REQUIRE(run_cli("params --preset paper --format md", dir) == 0);
  const std::string md = read_text(dir / "log.txt");
  REQUIRE(run_cli("params --preset paper --format yaml", dir) == 0);
  const std::string yaml = read_text(dir / "log.txt");
  REQUIRE(run_cli("params --preset paper --format json", dir) == 0);
  const json listed = json::parse(read_text(dir / "log.txt"));
  REQUIRE(listed["fields"].size() == fields.size());
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string& key = fields[i].field.key;
    INFO(key);
    CHECK(md.find("| `" + key + "` |") != std::string::npos);
    const std::string yaml_key = std::string(" ").append(key.substr(key.rfind('.') + 1)).append(": ");
    CHECK(yaml.find(yaml_key) != std::string::npos);
    CHECK(listed["fields"][i]["key"] == key);
    CHECK(listed["fields"][i].contains("default"));
    CHECK(listed["fields"][i].contains("unit"));
    CHECK(!listed["fields"][i]["source"].get<std::string>().empty());
  }
  CHECK(run_cli("params --preset fast", dir) == 2);
  CHECK_THAT(read_text(dir / "log.txt"), Catch::Contains("unknown preset") && Catch::Contains("fast"));
  CHECK(run_cli("params --format xml", dir) == 2);
}

TEST_CASE("params_cli: sidestep schema writes the scenario schema") {
  const auto dir = scratch_dir("params-cli-schema");
  REQUIRE(run_cli("schema", dir) == 0);
  CHECK(json::parse(read_text(dir / "log.txt")) == json(sidestep::bench::scenario_schema()));
}

TEST_CASE("params_cli: run defaults to proposed and rejects bad parameters with exit 2") {
  const auto dir = scratch_dir("params-cli-run");
  const std::string run = "run scenarios/headon.yaml --set time_limit_s=0.5 ";
  REQUIRE(run_cli(run + "--set planner.teb.min_obstacle_dist=0.3 --set tracker.classification.circle_variant=chord_midpoint", dir) == 0);
  CHECK_THAT(read_text(dir / "log.txt"), Catch::Contains("\"method\":\"proposed\""));
  const std::vector<std::pair<std::string, std::string>> bad{
      {"--set planner.teb.min_obstacle_dst=0.3", "planner.teb.min_obstacle_dst': unknown key"},
      {"--set planner.teb.min_obstacle_dist=near", "expected a number (set on the command line) (value 'near')"},
      {"--set planner.teb.min_obstacle_dist=-1", "must not be negative"},
      {"--set tracker.classification.circle_variant=fit", "expected one of chord_midpoint|least_squares"},
      {"--set tracker.management.confirmation_count=0", "tracker.management.confirmation_count"},
  };
  for (const auto& [args, needle] : bad) {
    INFO(args);
    CHECK(run_cli(run + args, dir) == 2);
    CHECK_THAT(read_text(dir / "log.txt"), Catch::Contains(needle));
  }
  // A block in the file: the error names its line.
  std::string yaml = read_text(fs::path(SIDESTEP_SOURCE_DIR) / "scenarios/headon.yaml");
  yaml = yaml.substr(0, yaml.find("\nexperiment:"));
  const long line = std::count(yaml.begin(), yaml.end(), '\n') + 3;  // "  teb: {...}" below
  std::ofstream(dir / "bad.yaml") << yaml << "\nplanner:\n  teb: {min_obstacle_dist: -0.5}\n";
  CHECK(run_cli("run '" + (dir / "bad.yaml").string() + "'", dir) == 2);
  CHECK_THAT(read_text(dir / "log.txt"), Catch::Contains("bad.yaml:" + std::to_string(line) + ":") &&
                                             Catch::Contains("planner.teb.min_obstacle_dist"));
}

TEST_CASE("params_cli: experiment.json records every parameter in effect per method and condition") {
  // A sweep over a planner parameter: each condition's recorded value is the swept one, the
  // tracker's is the method's preset (proposed: experiments, proposed-paper: paper).
  const auto dir = scratch_dir("params-cli-experiment");
  std::string yaml = read_text(fs::path(SIDESTEP_SOURCE_DIR) / "scenarios/headon.yaml");
  yaml = yaml.substr(0, yaml.find("\nexperiment:"));
  std::ofstream(dir / "sweep.yaml") << yaml << "\nexperiment:\n  trials: 1\n  methods: [proposed, proposed-paper]\n"
                                    << "  sweep: {key: planner.teb.min_obstacle_dist, label: clearance, values: [0.2, 0.3]}\n";
  REQUIRE(run_cli("experiment '" + (dir / "sweep.yaml").string() + "' --set time_limit_s=0.3 --out '" +
                      (dir / "out").string() + "'",
                  dir) == 0);
  const json spec = json::parse(read_text(dir / "out/experiment.json"))["experiments"][0];
  const json& params = spec["parameters"];
  REQUIRE(params.size() == 4);  // 2 methods x 2 conditions
  const std::size_t listed = sidestep::bench::listed_fields("paper").size();
  for (const json& p : params) {
    INFO(p["method"] << " " << p["condition"]);
    std::size_t leaves = 0;
    const auto count = [&](const auto& self, const json& j) -> void {
      for (const auto& [k, v] : j.items()) leaves += v.is_object() ? (self(self, v), 0) : 1;
    };
    count(count, p["values"]);
    CHECK(leaves == listed);
    CHECK(p["values"]["planner"]["teb"]["min_obstacle_dist"] == (p["condition"] == "clearance=0.2" ? 0.2 : 0.3));
    CHECK(p["values"]["tracker"]["classification"]["safety_margin"] == (p["method"] == "proposed" ? 0.1 : 0.25));
    CHECK(p["preset"] == (p["method"] == "proposed" ? "experiments" : "paper"));
  }
}
