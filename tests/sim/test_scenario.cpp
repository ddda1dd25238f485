// Scenario files: every bad input is an InputError naming the file, key, line and value.
#include <catch2/catch.hpp>

#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "scenario_text.hpp"
#include "core/input_error.hpp"

using namespace sidestep;
using sidestep::testing::error_of;

namespace {

std::vector<std::string> with_line(int line, const std::string& text) {
  auto lines = testing::base_scenario_lines();
  lines[static_cast<std::size_t>(line - 1)] = text;
  return lines;
}

}  // namespace

TEST_CASE("scenario base text loads with the documented defaults") {
  const sim::Scenario s = testing::scenario_from(testing::base_scenario_lines());
  CHECK(s.robot.radius == 0.177);
  CHECK(s.robot.max_v == 0.7);
  CHECK(s.lidar.range_max == 20.0);
  CHECK(s.physics.rate_hz == 100.0);
  CHECK(s.ticks_per_control() == 10);
  CHECK(s.goals.points.size() == 1);
  CHECK(s.experiment.IsNull());
}

TEST_CASE("scenario unknown key names file, key, line and value") {
  // line 7 "radius" misspelt
  const std::string e = error_of(with_line(7, "  raduis: 0.2"));
  CHECK_THAT(e, Catch::Contains("test.yaml:7:"));
  CHECK_THAT(e, Catch::Contains("robot.raduis"));
  CHECK_THAT(e, Catch::Contains("unknown key"));
  CHECK_THAT(e, Catch::Contains("value 'raduis'"));
}

TEST_CASE("scenario missing key names file, key, line and value") {
  // goals without points: the goals mapping (line 9 holds its only key) is named.
  const std::string e = error_of(with_line(9, "  tolerance: 0.4"));
  CHECK_THAT(e, Catch::Contains("test.yaml:9:"));
  CHECK_THAT(e, Catch::Contains("goals.points"));
  CHECK_THAT(e, Catch::Contains("missing required key"));
  CHECK_THAT(e, Catch::Contains("value '{tolerance: 0.4}'"));
}

TEST_CASE("scenario wrong type names file, key, line and value") {
  const std::string e = error_of(with_line(7, "  radius: wide"));
  CHECK_THAT(e, Catch::Contains("test.yaml:7:"));
  CHECK_THAT(e, Catch::Contains("robot.radius"));
  CHECK_THAT(e, Catch::Contains("expected a number"));
  CHECK_THAT(e, Catch::Contains("value 'wide'"));
  const std::string e2 = error_of(with_line(9, "  points: 5"));
  CHECK_THAT(e2, Catch::Contains("test.yaml:9:"));
  CHECK_THAT(e2, Catch::Contains("goals.points"));
  CHECK_THAT(e2, Catch::Contains("value '5'"));
}

TEST_CASE("scenario negative radius names file, key, line and value") {
  const std::string e = error_of(with_line(7, "  radius: -0.1"));
  CHECK_THAT(e, Catch::Contains("test.yaml:7:"));
  CHECK_THAT(e, Catch::Contains("robot.radius"));
  CHECK_THAT(e, Catch::Contains("value '-0.1'"));
  auto lines = testing::base_scenario_lines();
  lines.insert(lines.begin() + 4, "  circles: [{center: [5, 5], radius: -1}]");  // line 5
  const std::string e2 = error_of(lines);
  CHECK_THAT(e2, Catch::Contains("test.yaml:5:"));
  CHECK_THAT(e2, Catch::Contains("map.circles.0.radius"));
  CHECK_THAT(e2, Catch::Contains("value '-1'"));
}

TEST_CASE("scenario NaN and inf name file, key, line and value") {
  const std::string e = error_of(with_line(10, "time_limit_s: .nan"));
  CHECK_THAT(e, Catch::Contains("test.yaml:10:"));
  CHECK_THAT(e, Catch::Contains("time_limit_s"));
  CHECK_THAT(e, Catch::Contains("finite"));
  CHECK_THAT(e, Catch::Contains("value '.nan'"));
  const std::string e2 = error_of(with_line(6, "  start: [0, .inf, 0]"));
  CHECK_THAT(e2, Catch::Contains("test.yaml:6:"));
  CHECK_THAT(e2, Catch::Contains("robot.start.1"));
  CHECK_THAT(e2, Catch::Contains("value '.inf'"));
}

TEST_CASE("scenario start inside a wall names file, key, line and value") {
  // The wall runs along x = 3; a start at x = 2.9 puts the 0.177 m footprint across it.
  const std::string e = error_of(with_line(6, "  start: [2.9, 0, 0]"));
  CHECK_THAT(e, Catch::Contains("test.yaml:6:"));
  CHECK_THAT(e, Catch::Contains("robot.start"));
  CHECK_THAT(e, Catch::Contains("inside a wall"));
  CHECK_THAT(e, Catch::Contains("value '[2.9, 0, 0]'"));
}

TEST_CASE("scenario goal outside the map names file, key, line and value") {
  const std::string e = error_of(with_line(9, "  points: [[-5, 0], [50, 0]]"));
  CHECK_THAT(e, Catch::Contains("test.yaml:9:"));
  CHECK_THAT(e, Catch::Contains("goals.points.1"));
  CHECK_THAT(e, Catch::Contains("outside"));
  CHECK_THAT(e, Catch::Contains("value '[50, 0]'"));
}

TEST_CASE("scenario overrides set known keys and reject unknown paths") {
  auto lines = testing::base_scenario_lines();
  lines.push_back("obstacles:");
  lines.push_back("  - {shape: cylinder, path: [[-2, 4], [-2, -4]]}");
  const sim::Scenario s = testing::scenario_from(lines, {"obstacles.0.speed=1.2", "lidar.dropout_prob=0.1"});
  CHECK(s.obstacles[0].route.speed == 1.2);
  CHECK(s.obstacles[0].route.speed != 0.8);  // the default it replaced
  CHECK(s.lidar.dropout_prob == 0.1);
  const std::string e = error_of(lines, {"obstacles.0.sped=1.2"});
  CHECK_THAT(e, Catch::Contains("test.yaml"));
  CHECK_THAT(e, Catch::Contains("obstacles.0.sped"));
  CHECK_THAT(e, Catch::Contains("unknown key"));
  CHECK_THAT(e, Catch::Contains("command line"));
  CHECK_THAT(error_of(lines, {"obstacles.3.speed=1"}), Catch::Contains("out of range"));
  CHECK_THAT(error_of(lines, {"robot.radius=-2"}), Catch::Contains("value '-2'"));
  CHECK_THAT(error_of(lines, {"no_equals_sign"}), Catch::Contains("key=value"));
}

TEST_CASE("scenario experiment block is kept verbatim with its line") {
  auto lines = testing::base_scenario_lines();
  lines.push_back("experiment:");  // line 13
  lines.push_back("  trials: 50");
  const sim::Scenario s = testing::scenario_from(lines);
  CHECK(s.experiment_line == 13);
  CHECK(s.experiment["trials"].as<int>() == 50);
}

TEST_CASE("scenario shipped files all load") {
  const std::filesystem::path dir = std::filesystem::path(SIDESTEP_SOURCE_DIR) / "scenarios";
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    // An experiment file naming its scene (experiment.scenario) is no scene itself;
    // tests/bench prepares those.
    if (YAML::LoadFile(entry.path().string())["experiment"]["scenario"]) continue;
    INFO(entry.path().string());
    CHECK_NOTHROW(sim::load_scenario(entry.path()));
    ++loaded;
  }
  CHECK(loaded >= 5);
  CHECK_THROWS_AS(sim::load_scenario(dir / "no_such_file.yaml"), InputError);
}

TEST_CASE("scenario start on a moving obstacle or person is an error naming robot.start") {
  auto lines = testing::base_scenario_lines();
  lines.push_back("people:");
  lines.push_back("  - {model: legs, route: [[0.1, 0.1]], speed: 0}");
  const std::string e = error_of(lines);
  CHECK_THAT(e, Catch::Contains("test.yaml:6:"));
  CHECK_THAT(e, Catch::Contains("robot.start"));
  CHECK_THAT(e, Catch::Contains("person 0"));
  lines.pop_back();
  lines.pop_back();
  lines.push_back("obstacles:");
  lines.push_back("  - {shape: cylinder, radius: 0.3, path: [[0.2, 0.0], [-3, 0]]}");
  CHECK_THAT(error_of(lines), Catch::Contains("moving obstacle 0"));
}
