#include "bench/logs/record.hpp"

#include <cmath>

#include "core/input_error.hpp"
#include "core/output_error.hpp"

namespace sidestep::bench {

double record_range(double r) {
  if (std::isnan(r)) return 0.0;
  if (std::isinf(r)) return -1.0;
  return r;
}

TrialRecorder::TrialRecorder(const std::filesystem::path& out, const std::string& scenario, const std::string& method,
                             std::uint64_t seed)
    : path_(out), out_(out) {
  if (!out_) throw_output_error(out, "--record", "cannot open for writing");
  nlohmann::ordered_json h;
  h["type"] = "header";
  h["format"] = "sidestep-record";
  h["version"] = 1;
  h["scenario"] = scenario;
  h["method"] = method;
  h["seed"] = seed;
  out_ << h.dump() << '\n';
}

void TrialRecorder::write(const FrameSnapshot& f) {
  nlohmann::ordered_json j;
  j["type"] = "tick";
  j["tick"] = f.tick;
  j["t"] = f.time_s;
  j["robot"] = {{"x", f.robot_pose.x}, {"y", f.robot_pose.y}, {"theta", f.robot_pose.theta},
                {"v", f.robot_v}, {"omega", f.robot_omega}};
  j["command"] = {{"v", f.command.v}, {"omega", f.command.omega}};
  if (f.scan != nullptr) {
    const Scan& s = *f.scan;
    nlohmann::ordered_json scan;
    scan["stamp"] = s.stamp;
    scan["angle_min"] = s.angle_min;
    scan["angle_increment"] = s.angle_increment;
    scan["range_min"] = s.range_min;
    scan["range_max"] = s.range_max;
    scan["sensor_pose"] = {{"x", s.sensor_pose.x}, {"y", s.sensor_pose.y}, {"theta", s.sensor_pose.theta}};
    nlohmann::ordered_json ranges = nlohmann::ordered_json::array();
    for (double r : s.ranges) ranges.push_back(record_range(r));
    scan["ranges"] = std::move(ranges);
    j["scan"] = std::move(scan);
  }
  nlohmann::ordered_json agents = nlohmann::ordered_json::array();
  for (const auto& a : f.agents)
    agents.push_back({{"id", a.id}, {"kind", a.kind}, {"x", a.position.x()}, {"y", a.position.y()},
                      {"vx", a.velocity.x()}, {"vy", a.velocity.y()}, {"radius", a.radius}});
  j["agents"] = std::move(agents);
  out_ << j.dump() << '\n';
  if (!out_) throw_output_error(path_, "--record", "write failed");
}

}  // namespace sidestep::bench
