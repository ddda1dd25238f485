#include "bench/render/figure_inputs.hpp"

#include "core/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>

#include <nlohmann/json.hpp>

#include "bench/io/json_bounds.hpp"  // header-only, as the error type below
#include "core/input_error.hpp"  // header-only error type; no sim code is linked

namespace sidestep::render {

namespace {

using nlohmann::json;

/// Field access that names the file, line and key on every failure.
struct LineReader {
  std::string file;
  long line = 0;

  [[noreturn]] void fail(const std::string& key, const std::string& message,
                         const std::string& value = {}) const {
    throw InputError(describe_input_error(file, static_cast<int>(line), key, message, value));
  }
  const json& at(const json& j, const std::string& key) const {
    if (!j.is_object()) fail(key, "expected a JSON object around this key", bench::json_brief(j));
    const auto it = j.find(key);
    if (it == j.end()) fail(key, "missing field");
    return *it;
  }
  double number(const json& j, const std::string& key) const {
    const json& v = at(j, key);
    if (!v.is_number()) fail(key, "expected a number", bench::json_brief(v));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(key, "expected a finite number", bench::json_brief(v));
    return d;
  }
  std::string text(const json& j, const std::string& key) const {
    const json& v = at(j, key);
    if (!v.is_string()) fail(key, "expected a string", bench::json_brief(v));
    return v.get<std::string>();
  }
  json parse(const std::string& text) const {
    bench::check_json_depth(text, file, line);
    try {
      return json::parse(text);
    } catch (const json::exception& e) {  // parse_error, and out_of_range for a number overflow
      fail("", "not a valid JSON line: " + shorten_for_message(e.what()),
           text.substr(0, std::min<std::size_t>(text.size(), 60)));
    }
  }
};

/// Calls `each(json, reader)` for every non-empty line of `file`.
template <typename Each>
void for_each_json_line(const std::filesystem::path& file, Each each) {
  std::ifstream in(file);
  if (!in) throw InputError(describe_input_error(file.string(), 0, "", "cannot open for reading"));
  LineReader r{file.string(), 0};
  std::string text;
  while (std::getline(in, text)) {
    ++r.line;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    each(r.parse(text), r);
  }
}

double unwrap_step(double previous_unwrapped, double previous_raw, double raw) {
  double d = raw - previous_raw;
  while (d > std::numbers::pi) d -= 2.0 * std::numbers::pi;
  while (d < -std::numbers::pi) d += 2.0 * std::numbers::pi;
  return previous_unwrapped + d;
}

}  // namespace

TrialRecording read_trial_recording(const std::filesystem::path& file) {
  TrialRecording rec;
  bool seen_header = false;
  for_each_json_line(file, [&](const json& j, const LineReader& r) {
    const std::string type = r.text(j, "type");
    if (!seen_header) {
      if (type != "header") r.fail("type", "the first line must be the header", type);
      const auto fmt = j.find("format");
      if (fmt != j.end() && *fmt != "sidestep-record") {
        r.fail("format", "not a sidestep record", bench::json_brief(*fmt));
      }
      if (j.contains("method") && j["method"].is_string()) rec.method = j["method"];
      if (j.contains("scenario") && j["scenario"].is_string()) rec.scenario = j["scenario"];
      seen_header = true;
      return;
    }
    if (type != "tick") return;
    RecordedTick t;
    t.tick = static_cast<std::int64_t>(r.number(j, "tick"));
    t.t = r.number(j, "t");
    const json& robot = r.at(j, "robot");
    t.robot = Pose2{r.number(robot, "x"), r.number(robot, "y"), r.number(robot, "theta")};
    t.v = r.number(robot, "v");
    t.omega = r.number(robot, "omega");
    if (j.contains("command")) {
      const json& c = j["command"];
      t.command = planner::VelocityCommand{r.number(c, "v"), r.number(c, "omega")};
    }
    if (j.contains("agents")) {
      const json& agents = j["agents"];
      if (!agents.is_array()) r.fail("agents", "expected an array", bench::json_brief(agents));
      for (const json& a : agents) {
        RecordedAgent ra;
        ra.id = static_cast<std::int64_t>(r.number(a, "id"));
        ra.kind = r.text(a, "kind");
        ra.position = Vec2(r.number(a, "x"), r.number(a, "y"));
        ra.velocity = Vec2(r.number(a, "vx"), r.number(a, "vy"));
        ra.radius = r.number(a, "radius");
        t.agents.push_back(std::move(ra));
      }
    }
    if (!rec.ticks.empty() && !(t.t >= rec.ticks.back().t)) {
      r.fail("t", "time goes backwards", std::to_string(t.t));
    }
    rec.ticks.push_back(std::move(t));
  });
  if (!seen_header) {
    throw InputError(describe_input_error(file.string(), 0, "", "empty file: no header line"));
  }
  return rec;
}

TrajectoryPanel trajectory_panel(const TrialRecording& rec, const std::string& title,
                                 double robot_radius, double interval_s) {
  TrajectoryPanel panel;
  panel.title = title;
  FootprintSeries robot{"robot", robot_radius, true, {}};
  std::map<std::int64_t, FootprintSeries> agents;  // by id: stable, ascending order
  if (rec.ticks.empty() || !(interval_s > 0.0)) {
    panel.series.push_back(robot);
    return panel;
  }
  const double t0 = rec.ticks.front().t;
  double next = t0;
  for (const auto& tick : rec.ticks) {
    if (tick.t < next - 1e-9) continue;
    // The next footprint is due at the following multiple of the interval.
    next = t0 + (std::floor((tick.t - t0) / interval_s + 1e-9) + 1.0) * interval_s;
    robot.samples.push_back({tick.t, Vec2(tick.robot.x, tick.robot.y)});
    for (const auto& a : tick.agents) {
      auto [it, inserted] = agents.try_emplace(a.id);
      if (inserted) it->second = FootprintSeries{a.kind + " " + std::to_string(a.id), a.radius,
                                                 false, {}};
      it->second.samples.push_back({tick.t, a.position});
    }
  }
  panel.series.push_back(std::move(robot));
  for (auto& [id, s] : agents) panel.series.push_back(std::move(s));
  return panel;
}

MotionPanel motion_panel(const TrialRecording& rec, const std::string& title) {
  MotionPanel panel;
  panel.title = title;
  double unwrapped = 0.0, previous_raw = 0.0;
  for (std::size_t i = 0; i < rec.ticks.size(); ++i) {
    const auto& t = rec.ticks[i];
    unwrapped = i == 0 ? t.robot.theta : unwrap_step(unwrapped, previous_raw, t.robot.theta);
    previous_raw = t.robot.theta;
    panel.samples.push_back({t.t, t.v, t.omega, unwrapped});
  }
  return panel;
}

std::vector<SpeedSeries> speed_series_from_trials(const std::filesystem::path& file,
                                                  const std::string& experiment) {
  std::vector<std::string> methods;  // first appearance order
  std::map<std::string, std::map<double, std::pair<long, long>>> counts;  // successes, trials
  for_each_json_line(file, [&](const json& j, const LineReader& r) {
    if (!experiment.empty() && r.text(j, "experiment") != experiment) return;
    double speed = 0.0;
    if (j.contains("speed") && !j["speed"].is_null()) {
      speed = r.number(j, "speed");
    } else if (j.contains("condition_value") && !j["condition_value"].is_null()) {
      speed = r.number(j, "condition_value");
    } else {
      if (experiment.empty()) return;  // another experiment without a speed sweep
      r.fail("speed", "missing field (nor condition_value)");
    }
    const std::string method = r.text(j, "method");
    const std::string outcome = r.text(j, "outcome");
    if (outcome != "success" && outcome != "collision" && outcome != "timeout") {
      r.fail("outcome", "unknown outcome", outcome);
    }
    if (!counts.count(method)) methods.push_back(method);
    auto& c = counts[method][speed];
    c.first += outcome == "success" ? 1 : 0;
    c.second += 1;
  });
  std::vector<SpeedSeries> out;
  for (const auto& m : methods) {
    SpeedSeries s{m, {}};
    for (const auto& [speed, c] : counts[m]) {
      const auto [lo, hi] = wilson_interval(c.first, c.second);
      s.points.push_back({speed, c.first, c.second, lo, hi});
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace sidestep::render
