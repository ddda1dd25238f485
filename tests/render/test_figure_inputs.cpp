// Stage: figure_inputs (Fig. 7/8 inputs from a recorded trial, speed series from trials.jsonl).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "bench/render/figure_inputs.hpp"
#include "core/statistics.hpp"
#include "core/input_error.hpp"

namespace sidestep::render {
namespace {

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::path(SIDESTEP_BINARY_DIR) / "test_render_tmp" / "inputs";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::string tick_line(int k, double t, double x, double theta, double ox) {
  return "{\"type\":\"tick\",\"tick\":" + std::to_string(k) + ",\"t\":" + std::to_string(t) +
         ",\"robot\":{\"x\":" + std::to_string(x) + ",\"y\":0,\"theta\":" +
         std::to_string(theta) + ",\"v\":0.7,\"omega\":0.1},\"command\":{\"v\":0.7,\"omega\":0}" +
         ",\"scan\":{\"ranges\":[]},\"agents\":[{\"id\":3,\"kind\":\"cylinder\",\"x\":" +
         std::to_string(ox) + ",\"y\":0.1,\"vx\":-0.8,\"vy\":0,\"radius\":0.3}]}\n";
}

/// 31 ticks at 10 Hz (t = 0.0 .. 3.0 s), heading creeping past +pi at tick 20.
std::string recording_text() {
  std::string s = "{\"type\":\"header\",\"format\":\"sidestep-record\",\"version\":1,"
                  "\"scenario\":\"head_on.yaml\",\"method\":\"tracker\",\"seed\":7}\n";
  for (int k = 0; k <= 30; ++k) {
    double theta = 3.0 + 0.01 * k;  // 3.20 at k = 20 > pi: written wrapped
    if (theta > std::numbers::pi) theta -= 2.0 * std::numbers::pi;
    s += tick_line(k, 0.1 * k, 0.07 * k, theta, 5.0 - 0.08 * k);
  }
  return s;
}

}  // namespace

TEST_CASE("figure_inputs reads a recording and samples footprints every 0.2 s") {
  const auto file = write_file("rec.jsonl", recording_text());
  const TrialRecording rec = read_trial_recording(file);
  CHECK(rec.method == "tracker");
  CHECK(rec.scenario == "head_on.yaml");
  REQUIRE(rec.ticks.size() == 31);
  CHECK(rec.ticks[5].agents.at(0).position.x() == Approx(4.6));
  const TrajectoryPanel p = trajectory_panel(rec, "(a)");
  // t = 0.0, 0.2, ..., 3.0: 16 footprints each for the robot and obstacle 3.
  REQUIRE(p.series.size() == 2);
  CHECK(p.series[0].is_robot);
  CHECK(p.series[0].samples.size() == 16);
  CHECK(p.series[1].label == "cylinder 3");
  CHECK(p.series[1].radius == Approx(0.3));
  CHECK(p.series[1].samples.size() == 16);
  CHECK(p.series[0].samples[3].t == Approx(0.6));
  CHECK(p.series[0].samples[3].position.x() == Approx(0.42));  // tick 6: 0.07 * 6
  // Every 0.5 s instead: t = 0, 0.5, ..., 3.0 -> 7.
  CHECK(trajectory_panel(rec, "", 0.177, 0.5).series[0].samples.size() == 7);
}

TEST_CASE("figure_inputs unwraps the heading for Fig. 8") {
  const TrialRecording rec = read_trial_recording(write_file("rec2.jsonl", recording_text()));
  const MotionPanel m = motion_panel(rec, "(a)");
  REQUIRE(m.samples.size() == 31);
  // Unwrapped: theta_k = 3.0 + 0.01 k, continuous through pi: 3.30 at k = 30.
  CHECK(m.samples[30].theta == Approx(3.30).margin(1e-6));
  CHECK(m.samples[30].v == Approx(0.7));
  CHECK(m.samples[30].omega == Approx(0.1));
}

TEST_CASE("figure_inputs names the file, line and key of a broken recording") {
  std::string text = recording_text();
  text += "{\"type\":\"tick\",\"tick\":31,\"t\":3.1,\"robot\":{\"x\":1,\"y\":0,\"theta\":0,\"v\":0}}\n";
  const auto file = write_file("broken.jsonl", text);
  // Line 1 header + 31 ticks -> the broken tick is line 33, missing robot.omega.
  CHECK_THROWS_WITH(read_trial_recording(file),
                    Catch::Contains("broken.jsonl:33") && Catch::Contains("omega"));
  CHECK_THROWS_WITH(read_trial_recording(write_file("nohdr.jsonl", tick_line(0, 0, 0, 0, 1))),
                    Catch::Contains("nohdr.jsonl:1") && Catch::Contains("header"));
  CHECK_THROWS_WITH(read_trial_recording(write_file("junk.jsonl", "{\"type\":\"header\"}\n{oops\n")),
                    Catch::Contains("junk.jsonl:2") && Catch::Contains("JSON"));
  CHECK_THROWS_AS(read_trial_recording(write_file("empty.jsonl", "")), InputError);
  CHECK_THROWS_AS(read_trial_recording("/nonexistent/rec.jsonl"), InputError);
}

TEST_CASE("figure_inputs counts successes per method and speed from trials.jsonl") {
  std::string text;
  auto rec = [](const char* exp, const char* method, double speed, const char* outcome) {
    return std::string("{\"experiment\":\"") + exp + "\",\"method\":\"" + method +
           "\",\"condition\":\"speed=" + std::to_string(speed) + "\",\"condition_value\":" +
           std::to_string(speed) + ",\"trial\":0,\"outcome\":\"" + outcome + "\"}\n";
  };
  // tracker: 0.4 -> 2/2, 0.8 -> 1/2; baseline: 0.4 -> 0/1. Another experiment is ignored.
  text += rec("head_on", "tracker", 0.8, "success");
  text += rec("head_on", "tracker", 0.4, "success");
  text += rec("head_on", "baseline", 0.4, "collision");
  text += rec("head_on", "tracker", 0.4, "success");
  text += rec("head_on", "tracker", 0.8, "timeout");
  text += "{\"experiment\":\"forest\",\"method\":\"tracker\",\"condition\":\"\","
          "\"condition_value\":null,\"trial\":0,\"outcome\":\"success\"}\n";
  const auto file = write_file("trials.jsonl", text);
  const auto series = speed_series_from_trials(file, "head_on");
  REQUIRE(series.size() == 2);
  CHECK(series[0].method == "tracker");  // first appearance
  REQUIRE(series[0].points.size() == 2);
  CHECK(series[0].points[0].speed == Approx(0.4));
  CHECK(series[0].points[0].successes == 2);
  CHECK(series[0].points[0].trials == 2);
  CHECK(series[0].points[1].successes == 1);
  CHECK(series[0].points[1].lo == Approx(sidestep::wilson_interval(1, 2).low));
  CHECK(series[1].method == "baseline");
  CHECK(series[1].points.at(0).successes == 0);
  // Without a filter, the forest record (no speed) is skipped: same counts.
  CHECK(speed_series_from_trials(file).at(0).points.at(0).trials == 2);
  // A bad outcome names the line.
  const auto bad = write_file("bad_trials.jsonl", rec("head_on", "tracker", 0.4, "exploded"));
  CHECK_THROWS_WITH(speed_series_from_trials(bad, "head_on"),
                    Catch::Contains("bad_trials.jsonl:1") && Catch::Contains("exploded"));
}

}  // namespace sidestep::render
