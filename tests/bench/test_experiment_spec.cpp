// The experiment block of a scenario file and the CLI's value lists: good input parses to
// the documented spec, bad input is an InputError that names file, key, line and value.
#include <catch2/catch.hpp>

#include "bench/experiment/experiment_runner.hpp"
#include "bench/experiment/experiment_spec.hpp"
#include "core/input_error.hpp"

using namespace sidestep::bench;
using Catch::Matchers::Contains;

namespace {
const std::vector<std::string> kKnown{"baseline", "direct", "proposed"};

ExperimentSpec parse(const std::string& yaml) {
  return parse_experiment_block(YAML::Load(yaml)["experiment"], "scenarios/x.yaml", kKnown);
}
}  // namespace

TEST_CASE("experiment_spec: the headon block gives 9 speeds x 2 methods") {
  const auto spec = parse(
      "map: {}\n"
      "experiment:\n"
      "  name: headon\n"
      "  trials: 200\n"
      "  methods: [proposed, baseline]\n"
      "  sweep: {key: obstacles.0.speed, label: speed, unit: m/s, values: \"0.4:1.2:0.1\"}\n"
      "  paper: {text: t, success_rate: 0.9112, margin: 0.405}\n");
  CHECK(spec.name == "headon");
  CHECK(spec.trials == 200);
  CHECK(spec.methods == std::vector<std::string>{"proposed", "baseline"});
  REQUIRE(spec.sweeps.size() == 1);
  CHECK(spec.sweeps.front().line == 6);
  const auto conds = conditions_of(spec);
  REQUIRE(conds.size() == 9);  // (1.2 - 0.4) / 0.1 + 1
  CHECK(conds[0].label == "speed=0.4");
  CHECK(conds[6].label == "speed=1");
  CHECK(conds[8].label == "speed=1.2");
  CHECK(conds[3].overrides == std::vector<std::string>{"obstacles.0.speed=0.7"});
  CHECK(*spec.paper.margin == Approx(0.405));
  CHECK(spec.paper.margin_over == "baseline");
}

TEST_CASE("experiment_spec: no block gives the defaults named after the file") {
  const auto spec = parse("map: {}\n");
  CHECK(spec.name == "x");
  CHECK(spec.trials == 50);
  CHECK(spec.methods == std::vector<std::string>{"proposed"});
  CHECK(spec.sweeps.empty());
  REQUIRE(conditions_of(spec).size() == 1);
  CHECK(conditions_of(spec)[0].label.empty());
}

TEST_CASE("experiment_spec: malformed blocks name file, key, line and value") {
  // Line numbers are 1-based; "experiment:" is line 1.
  CHECK_THROWS_WITH(parse("experiment:\n  trials: -3\n"),
                    Contains("scenarios/x.yaml:2") && Contains("experiment.trials") && Contains("'-3'"));
  CHECK_THROWS_WITH(parse("experiment:\n  trials: many\n"), Contains("expected an integer"));
  CHECK_THROWS_WITH(parse("experiment:\n  methods: [proposed, teleport]\n"),
                    Contains(":2") && Contains("experiment.methods.1") && Contains("'teleport'"));
  CHECK_THROWS_WITH(parse("experiment:\n  method: [proposed]\n"), Contains("unknown key") && Contains("'method'"));
  CHECK_THROWS_WITH(parse("experiment:\n  sweep: {key: a.b, values: \"1:0:0.1\"}\n"),
                    Contains("experiment.sweep.values") && Contains("B must be >= A"));
  CHECK_THROWS_WITH(parse("experiment:\n  sweep: {values: [1, 2]}\n"), Contains("experiment.sweep.key"));
  CHECK_THROWS_WITH(parse("experiment:\n  sweep: {key: a.b, values: [1, .nan]}\n"), Contains("finite"));
  CHECK_THROWS_WITH(parse("experiment:\n  paper: {success_rate: 96}\n"), Contains("[0, 1]") && Contains("'96'"));
  CHECK_THROWS_AS(parse("experiment: [1, 2]\n"), sidestep::InputError);
}

TEST_CASE("experiment_spec: value lists and ranges") {
  CHECK(parse_value_list("0.4,0.8, 1.2", "--speeds") == std::vector<double>{0.4, 0.8, 1.2});
  const auto r = parse_value_list("0.4:1.2:0.1", "--speeds");
  REQUIRE(r.size() == 9);
  CHECK(format_condition_value(r[2]) == "0.6");  // 0.4 + 2 * 0.1, rounded to 1e-9
  CHECK(parse_value_list("1:1:0.5", "--speeds") == std::vector<double>{1.0});
  CHECK_THROWS_WITH(parse_value_list("1:0:0.1", "--speeds"), Contains("--speeds") && Contains("'1:0:0.1'"));
  CHECK_THROWS_WITH(parse_value_list("0:1:0", "--speeds"), Contains("STEP must be > 0"));
  CHECK_THROWS_WITH(parse_value_list("0.4,fast", "--speeds"), Contains("'fast' is not a finite number"));
  CHECK_THROWS_WITH(parse_value_list("0.4,0.4", "--speeds"), Contains("duplicate"));
  CHECK_THROWS_AS(parse_value_list("0:1", "--speeds"), sidestep::InputError);
}

TEST_CASE("experiment_spec: method lists and shards") {
  CHECK(parse_method_list("proposed,baseline", "--methods", kKnown) ==
        std::vector<std::string>{"proposed", "baseline"});
  CHECK_THROWS_WITH(parse_method_list("proposed,teleport", "--methods", kKnown),
                    Contains("unknown method 'teleport'") && Contains("known: baseline, direct, proposed"));
  CHECK_THROWS_AS(parse_method_list("", "--methods", kKnown), sidestep::InputError);
  CHECK_THROWS_AS(parse_method_list("direct,direct", "--methods", kKnown), sidestep::InputError);
  const Shard s = parse_shard("2/3");
  CHECK(s.index == 2);
  CHECK(s.count == 3);
  for (const char* bad : {"3/2", "0/2", "1/0", "2", "a/b", "1/2x", "-1/2"})
    CHECK_THROWS_WITH(parse_shard(bad), Contains("--shard"));
}
