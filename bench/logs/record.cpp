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

nlohmann::ordered_json delays_json(const sim::DelaySpec& d) {
  return {{"perception_s", d.perception_s}, {"actuation_s", d.actuation_s}, {"jitter_s", d.jitter_s},
          {"compute_scale", d.compute_scale}, {"compensation", d.compensation == sim::LatencyCompensation::predict ? "predict" : "none"}};
}

nlohmann::ordered_json trial_result_json(const TrialResult& r, const std::string& scenario, bool with_timing) {
  auto number_or_null = [](double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(); };
  nlohmann::ordered_json j;
  j["outcome"] = to_string(r.outcome);
  j["time_to_goal_s"] = number_or_null(r.time_to_goal_s);
  j["path_length_m"] = r.path_length_m;
  j["min_clearance_m"] = number_or_null(r.min_clearance_m);
  j["sim_time_s"] = r.sim_time_s;
  if (with_timing) j["wall_time_s"] = r.wall_time_s;
  j["seed"] = r.seed;
  j["method"] = r.method;
  j["scenario"] = scenario;
  if (!r.collision_with.empty()) j["collision_with"] = r.collision_with;
  if (!r.collision_kind.empty()) j["collision_kind"] = r.collision_kind;
  j["mean_abs_jerk"] = r.mean_abs_jerk;
  j["angular_velocity_variation"] = r.angular_velocity_variation;
  j["time_intimate_s"] = r.time_intimate_s;
  j["time_personal_s"] = r.time_personal_s;
  if (with_timing) {
    j["perception_us_median"] = r.perception_us_median;
    j["planning_us_median"] = r.planning_us_median;
  }
  j["delays"] = delays_json(r.delays);
  j["deterministic"] = r.deterministic;
  if (std::isfinite(r.phantom_dynamic_per_scan)) j["phantom_dynamic_per_scan"] = r.phantom_dynamic_per_scan;
  if (r.mot.gt_objects > 0)
    j["mot"] = {{"gt_objects", r.mot.gt_objects}, {"misses", r.mot.misses}, {"false_positives", r.mot.false_positives},
                {"id_switches", r.mot.id_switches}, {"matches", r.mot.matches}, {"mota", r.mot.mota},
                {"motp", r.mot.motp}, {"velocity_rmse", r.mot.velocity_rmse}};
  return j;
}

}  // namespace sidestep::bench
