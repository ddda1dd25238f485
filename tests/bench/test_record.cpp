// The --record JSON Lines format that `sidestep track` replays.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bench/logs/record.hpp"
#include "bench/trial/trial.hpp"

using namespace sidestep;

TEST_CASE("record range convention: +inf -> -1, NaN -> 0") {
  CHECK(bench::record_range(std::numeric_limits<double>::infinity()) == -1.0);
  CHECK(bench::record_range(std::numeric_limits<double>::quiet_NaN()) == 0.0);
  CHECK(bench::record_range(2.5) == 2.5);
}

TEST_CASE("record writes a header and one line per control tick") {
  const sim::Scenario s = sim::parse_scenario(
      "map: {bounds: {min: [-10, -10], max: [10, 10]}, walls: [[[3, -5], [3, 5]]]}\n"
      "robot: {start: [0, 0, 0]}\n"
      "goals: {points: [[2.5, 0]]}\n"
      "time_limit_s: 1.0\n"
      "people: [{model: legs, route: [[-2, 3], [-2, -3]], speed: 0.5}]\n",
      "rec.yaml");
  const auto path = std::filesystem::temp_directory_path() / "sidestep_test_record.jsonl";
  {
    bench::TrialRecorder rec(path, "rec.yaml", "direct", 9);
    bench::TrialRequest req;
    req.scenario = &s;
    req.seed = 9;
    req.observer = rec.observer();
    bench::run_trial(req);
  }
  std::ifstream in(path);
  std::string line;
  REQUIRE(std::getline(in, line));
  const auto header = nlohmann::json::parse(line);
  CHECK(header["type"] == "header");
  CHECK(header["format"] == "sidestep-record");
  CHECK(header["version"] == 1);
  CHECK(header["seed"] == 9);
  int ticks = 0;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    CHECK(j["type"] == "tick");
    CHECK(j["tick"] == ticks);
    const auto& ranges = j["scan"]["ranges"];
    REQUIRE(ranges.size() == 751);
    CHECK(ranges[0] == -1.0);                      // -135 deg: nothing there, +inf
    // Driving straight at the wall x = 3: beam 375 (straight ahead) reads 3 - x (1 cm noise).
    const double x = j["robot"]["x"].get<double>();
    CHECK(ranges[375].get<double>() == Approx(3.0 - x).margin(0.05));
    CHECK(j["scan"]["sensor_pose"]["x"].get<double>() == x);
    REQUIRE(j["agents"].size() == 1);
    CHECK(j["agents"][0]["kind"] == "person");
    CHECK(j["agents"][0]["vy"].get<double>() == Approx(-0.5));
    ++ticks;
  }
  CHECK(ticks == 10);  // 1 s at 10 Hz
  std::filesystem::remove(path);
}
