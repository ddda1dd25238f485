#include "bench/experiment/experiment_record.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "bench/experiment/experiment_grid.hpp"
#include "bench/io/json_bounds.hpp"
#include "bench/logs/record.hpp"
#include "sim/bounded_input.hpp"
#include "core/input_error.hpp"
#include "core/limits.hpp"
#include "core/output_error.hpp"

namespace sidestep::bench {
namespace {

using nlohmann::json;

Outcome outcome_from_text(const std::string& s, const std::string& file, long line) {
  for (const Outcome o : {Outcome::success, Outcome::collision, Outcome::timeout})
    if (s == to_string(o)) return o;
  throw InputError(describe_input_error(file, static_cast<int>(line), "outcome", "unknown outcome", s));
}

/// JSON has no NaN: it is written as null, and null reads back as NaN.
nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

struct FieldReader {
  const json& j;
  const std::string& file;
  long line;

  const json& at(const json& obj, const char* key) const {
    const auto it = obj.find(key);
    if (it == obj.end())
      throw InputError(describe_input_error(file, static_cast<int>(line), key, "missing field"));
    return *it;
  }
  double real(const json& obj, const char* key) const {
    const json& v = at(obj, key);
    if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!v.is_number())
      throw InputError(describe_input_error(file, static_cast<int>(line), key, "expected a number", json_brief(v)));
    return v.get<double>();
  }
  long integer(const json& obj, const char* key) const {
    const json& v = at(obj, key);
    if (!v.is_number_integer())
      throw InputError(describe_input_error(file, static_cast<int>(line), key, "expected an integer", json_brief(v)));
    return v.get<long>();
  }
  std::string text(const json& obj, const char* key) const {
    const json& v = at(obj, key);
    if (!v.is_string())
      throw InputError(describe_input_error(file, static_cast<int>(line), key, "expected a string", json_brief(v)));
    return v.get<std::string>();
  }
  bool boolean(const json& obj, const char* key) const {
    const json& v = at(obj, key);
    if (!v.is_boolean())
      throw InputError(describe_input_error(file, static_cast<int>(line), key, "expected true or false", json_brief(v)));
    return v.get<bool>();
  }
};

/// {"speed": 0.8, "behaviour": "social_force"}: numbers as numbers, words as strings.
nlohmann::ordered_json axes_to_json(const std::vector<AxisSetting>& axes) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const AxisSetting& a : axes)
    j[a.label] = a.value.number ? nlohmann::ordered_json(*a.value.number) : nlohmann::ordered_json(a.value.text);
  return j;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b));
}

/// A trial's `delays:` as a JSON object (keys as in the scenario).
nlohmann::ordered_json delays_json(const sim::DelaySpec& d) {
  return {{"perception_s", d.perception_s}, {"actuation_s", d.actuation_s}, {"jitter_s", d.jitter_s},
          {"compute_scale", d.compute_scale},
          {"compensation", d.compensation == sim::LatencyCompensation::predict ? "predict" : "none"}};
}

}  // namespace

bool record_order(const TrialRecord& a, const TrialRecord& b) {
  return std::tie(a.key.experiment, a.key.method, a.condition_index, a.key.condition, a.key.trial) <
         std::tie(b.key.experiment, b.key.method, b.condition_index, b.key.condition, b.key.trial);
}

nlohmann::ordered_json trial_result_json(const TrialResult& t, bool with_timing) {
  nlohmann::ordered_json j;
  j["outcome"] = to_string(t.outcome);
  j["collision_with"] = t.collision_with;
  j["collision_kind"] = t.collision_kind;
  j["time_to_goal_s"] = number_or_null(t.time_to_goal_s);
  j["path_length_m"] = number_or_null(t.path_length_m);
  j["min_clearance_m"] = number_or_null(t.min_clearance_m);
  j["smoothness"] = nlohmann::ordered_json{{"mean_abs_jerk", number_or_null(t.mean_abs_jerk)},
                     {"angular_velocity_variation", number_or_null(t.angular_velocity_variation)}};
  j["time_intimate_s"] = number_or_null(t.time_intimate_s);
  j["time_personal_s"] = number_or_null(t.time_personal_s);
  if (with_timing) {
    j["perception_us_median"] = number_or_null(t.perception_us_median);
    j["planning_us_median"] = number_or_null(t.planning_us_median);
  }
  j["mot"] = nlohmann::ordered_json{{"gt_objects", t.mot.gt_objects},       {"misses", t.mot.misses},
              {"false_positives", t.mot.false_positives}, {"id_switches", t.mot.id_switches},
              {"matches", t.mot.matches},             {"mota", number_or_null(t.mot.mota)},
              {"motp", number_or_null(t.mot.motp)},   {"velocity_rmse", number_or_null(t.mot.velocity_rmse)}};
  if (std::isfinite(t.phantom_dynamic_per_scan)) j["phantom_dynamic_per_scan"] = t.phantom_dynamic_per_scan;
  j["sim_time_s"] = number_or_null(t.sim_time_s);
  if (with_timing) j["wall_time_s"] = number_or_null(t.wall_time_s);
  j["delays"] = delays_json(t.delays);
  j["deterministic"] = t.deterministic;
  return j;
}

nlohmann::ordered_json record_to_json(const TrialRecord& r) {
  nlohmann::ordered_json j;
  j["experiment"] = r.key.experiment;
  j["method"] = r.key.method;
  j["condition"] = r.key.condition;
  j["condition_index"] = r.condition_index;
  j["condition_value"] = r.condition_value ? nlohmann::ordered_json(*r.condition_value) : nlohmann::ordered_json(nullptr);
  j["axes"] = axes_to_json(r.axes);
  j["trial"] = r.key.trial;
  j["seed"] = r.seed;
  j.update(trial_result_json(r.result, true));
  return j;
}

TrialRecord record_from_json(const json& j, const std::string& file, long line) {
  if (!j.is_object())
    throw InputError(describe_input_error(file, static_cast<int>(line), "", "a record must be a JSON object"));
  const FieldReader f{j, file, line};
  TrialRecord r;
  r.key.experiment = f.text(j, "experiment");
  r.key.method = f.text(j, "method");
  r.key.condition = f.text(j, "condition");
  r.key.trial = f.integer(j, "trial");
  r.condition_index = static_cast<int>(f.integer(j, "condition_index"));
  try {
    r.axes = parse_condition_label(r.key.condition);
  } catch (const InputError&) {
    throw InputError(describe_input_error(file, static_cast<int>(line), "condition", "malformed condition label",
                                          r.key.condition));
  }
  if (!f.at(j, "condition_value").is_null()) r.condition_value = f.real(j, "condition_value");
  const json& seed = f.at(j, "seed");
  if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<long long>() >= 0))
    throw InputError(describe_input_error(file, static_cast<int>(line), "seed", "expected an unsigned integer", json_brief(seed)));
  r.seed = seed.get<std::uint64_t>();
  TrialResult& t = r.result;
  t.seed = r.seed;
  t.method = r.key.method;
  t.outcome = outcome_from_text(f.text(j, "outcome"), file, line);
  if (j.contains("collision_with")) t.collision_with = f.text(j, "collision_with");
  if (j.contains("collision_kind")) t.collision_kind = f.text(j, "collision_kind");
  if (j.contains("delays")) {  // records written before issue 11 have none: all 0
    const json& d = f.at(j, "delays");
    t.delays = {f.real(d, "perception_s"), f.real(d, "actuation_s"), f.real(d, "jitter_s"), f.real(d, "compute_scale")};
    if (d.contains("compensation") && f.text(d, "compensation") == "predict")
      t.delays.compensation = sim::LatencyCompensation::predict;
  }
  if (j.contains("deterministic")) t.deterministic = f.boolean(j, "deterministic");
  t.time_to_goal_s = f.real(j, "time_to_goal_s");
  t.path_length_m = f.real(j, "path_length_m");
  t.min_clearance_m = f.real(j, "min_clearance_m");
  const json& sm = f.at(j, "smoothness");
  t.mean_abs_jerk = f.real(sm, "mean_abs_jerk");
  t.angular_velocity_variation = f.real(sm, "angular_velocity_variation");
  t.time_intimate_s = f.real(j, "time_intimate_s");
  t.time_personal_s = f.real(j, "time_personal_s");
  t.perception_us_median = f.real(j, "perception_us_median");
  t.planning_us_median = f.real(j, "planning_us_median");
  const json& mot = f.at(j, "mot");
  t.mot.gt_objects = f.integer(mot, "gt_objects");
  t.mot.misses = f.integer(mot, "misses");
  t.mot.false_positives = f.integer(mot, "false_positives");
  t.mot.id_switches = f.integer(mot, "id_switches");
  t.mot.matches = f.integer(mot, "matches");
  t.mot.mota = f.real(mot, "mota");
  t.mot.motp = f.real(mot, "motp");
  t.mot.velocity_rmse = f.real(mot, "velocity_rmse");
  if (j.contains("phantom_dynamic_per_scan")) t.phantom_dynamic_per_scan = f.real(j, "phantom_dynamic_per_scan");
  t.sim_time_s = f.real(j, "sim_time_s");
  t.wall_time_s = f.real(j, "wall_time_s");
  return r;
}

std::string record_line(const TrialRecord& r) { return record_to_json(r).dump() + "\n"; }

bool same_deterministic_fields(const TrialRecord& a, const TrialRecord& b) {
  const TrialResult &x = a.result, &y = b.result;
  const bool cond_same = a.condition_value.has_value() == b.condition_value.has_value() &&
                         (!a.condition_value || same_bits(*a.condition_value, *b.condition_value));
  return a.key == b.key && x.collision_with == y.collision_with && x.collision_kind == y.collision_kind && a.condition_index == b.condition_index && cond_same && a.seed == b.seed &&
         x.outcome == y.outcome && same_bits(x.time_to_goal_s, y.time_to_goal_s) &&
         same_bits(x.path_length_m, y.path_length_m) && same_bits(x.min_clearance_m, y.min_clearance_m) &&
         same_bits(x.mean_abs_jerk, y.mean_abs_jerk) &&
         same_bits(x.angular_velocity_variation, y.angular_velocity_variation) &&
         same_bits(x.time_intimate_s, y.time_intimate_s) && same_bits(x.time_personal_s, y.time_personal_s) &&
         x.mot.gt_objects == y.mot.gt_objects && x.mot.misses == y.mot.misses &&
         x.mot.false_positives == y.mot.false_positives && x.mot.id_switches == y.mot.id_switches &&
         x.mot.matches == y.mot.matches && same_bits(x.mot.mota, y.mot.mota) &&
         same_bits(x.mot.motp, y.mot.motp) && same_bits(x.mot.velocity_rmse, y.mot.velocity_rmse) &&
         same_bits(x.phantom_dynamic_per_scan, y.phantom_dynamic_per_scan) && same_bits(x.sim_time_s, y.sim_time_s);
}

TrialsFileExtent for_each_record(const std::filesystem::path& path,
                                 const std::function<void(const TrialRecord&, long line)>& visit) {
  TrialsFileExtent extent;
  if (!std::filesystem::exists(path)) return extent;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(describe_input_error(path.string(), 0, "", "cannot open file"));
  std::string row;
  long line = 0;
  while (std::getline(in, row)) {
    if (in.eof()) {  // no '\n' after it: a write cut short
      extent.partial_tail = true;
      break;
    }
    ++line;
    extent.complete_bytes += row.size() + 1;
    if (extent.complete_bytes > kMaxRecordFileBytes)
      throw InputError(describe_input_error(path.string(), static_cast<int>(line), "",
                                            "input is more than the limit of " +
                                                std::to_string(kMaxRecordFileBytes) + " bytes"));
    if (row.find_first_not_of(" \t\r") == std::string::npos) continue;
    check_json_depth(row, path.string(), line);
    json j;
    try {
      j = json::parse(row);
    } catch (const json::exception& e) {
      throw InputError(describe_input_error(path.string(), static_cast<int>(line), "",
                                            "malformed JSON record: " + shorten_for_message(e.what())));
    }
    visit(record_from_json(j, path.string(), line), line);
  }
  return extent;
}

TrialsFile read_trials_file(const std::filesystem::path& path) {
  TrialsFile out;
  static_cast<TrialsFileExtent&>(out) =
      for_each_record(path, [&](const TrialRecord& r, long) { out.records.push_back(r); });
  return out;
}

namespace {

json sweep_to_json(const Sweep& w) {
  json values = json::array();
  for (const AxisValue& v : w.values) values.push_back(v.number ? json(*v.number) : json(v.text));
  return {{"key", w.key}, {"label", w.label}, {"unit", w.unit}, {"values", values}};
}

/// Throws json::exception on a missing field or a value that is neither number nor word.
Sweep sweep_from_json(const json& w) {
  Sweep s{w.at("key").get<std::string>(), w.at("label").get<std::string>(), w.at("unit").get<std::string>(), {}};
  for (const json& v : w.at("values")) {
    if (v.is_number()) s.values.emplace_back(v.get<double>());
    else s.values.push_back(AxisValue::word(v.get<std::string>()));
  }
  return s;
}

}  // namespace

json spec_to_json(const ExperimentSpec& s) {
  json j;
  j["name"] = s.name;
  j["scenario_file"] = s.scenario_file.string();
  j["trials"] = s.trials;
  j["methods"] = s.methods;
  j["seed"] = s.seed;
  j["overrides"] = s.overrides;
  // One axis: today's "sweep" object; a grid: "sweeps", the axes in order.
  if (s.sweeps.size() == 1) j["sweep"] = sweep_to_json(s.sweeps.front());
  if (s.sweeps.size() > 1)
    for (const Sweep& w : s.sweeps) j["sweeps"].push_back(sweep_to_json(w));
  if (!s.scene_file.empty()) j["scene_file"] = s.scene_file.string();
  json p;
  p["text"] = s.paper.text;
  p["method"] = s.paper.method;
  p["margin_over"] = s.paper.margin_over;
  if (s.paper.success_rate) p["success_rate"] = *s.paper.success_rate;
  if (s.paper.margin) p["margin"] = *s.paper.margin;
  j["paper"] = p;
  if (!s.parameters.is_null()) j["parameters"] = s.parameters;
  return j;
}

ExperimentSpec spec_from_json(const json& j, const std::string& file) {
  try {
    ExperimentSpec s;
    s.name = j.at("name").get<std::string>();
    s.scenario_file = j.at("scenario_file").get<std::string>();
    // get<integer>() of a JSON float casts it (undefined beyond the integer's range): check first.
    if (!j.at("trials").is_number_integer() || !j.at("seed").is_number_unsigned())
      throw InputError(describe_input_error(file, 0, "experiments", "trials and seed must be whole numbers >= 0",
                                            json_brief(j.at("trials")) + ", " + json_brief(j.at("seed"))));
    s.trials = j.at("trials").get<long>();
    s.methods = j.at("methods").get<std::vector<std::string>>();
    s.seed = j.at("seed").get<std::uint64_t>();
    s.overrides = j.value("overrides", std::vector<std::string>{});
    if (j.contains("sweep")) s.sweeps.push_back(sweep_from_json(j.at("sweep")));
    if (j.contains("sweeps"))
      for (const json& w : j.at("sweeps")) s.sweeps.push_back(sweep_from_json(w));
    if (j.contains("scene_file")) s.scene_file = j.at("scene_file").get<std::string>();
    const json& p = j.at("paper");
    s.paper.text = p.at("text").get<std::string>();
    s.paper.method = p.at("method").get<std::string>();
    s.paper.margin_over = p.at("margin_over").get<std::string>();
    if (p.contains("success_rate")) s.paper.success_rate = p.at("success_rate").get<double>();
    if (p.contains("margin")) s.paper.margin = p.at("margin").get<double>();
    if (j.contains("parameters")) s.parameters = j.at("parameters");
    return s;
  } catch (const json::exception& e) {
    throw InputError(describe_input_error(file, 0, "experiments", "malformed spec: " + shorten_for_message(e.what())));
  }
}

void write_specs_file(const std::filesystem::path& path, const std::vector<ExperimentSpec>& specs) {
  json j;
  j["experiments"] = json::array();
  for (const auto& s : specs) j["experiments"].push_back(spec_to_json(s));
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << j.dump(2) << "\n";
  if (!out) throw_output_error(path, "--out", "cannot write");
}

std::vector<ExperimentSpec> read_specs_file(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return {};
  const std::string text = read_file_bounded(path, kMaxDocumentBytes);
  check_json_depth(text, path.string(), 0);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(describe_input_error(path.string(), 0, "", "malformed JSON: " + shorten_for_message(e.what())));
  }
  std::vector<ExperimentSpec> out;
  if (!j.contains("experiments") || !j["experiments"].is_array())
    throw InputError(describe_input_error(path.string(), 0, "experiments", "missing list"));
  for (const auto& s : j["experiments"]) out.push_back(spec_from_json(s, path.string()));
  return out;
}

}  // namespace sidestep::bench
