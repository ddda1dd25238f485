// The presets. Each is a list of values over the struct defaults, applied through the same
// strict reader as a scenario's blocks, so a preset cannot name a field that does not exist.
#include "bench/params/param_set.hpp"

#include "sim/input_error.hpp"

namespace sidestep::bench {

std::vector<Preset> presets() {
  return {
      {"paper", "every tracker stage as the paper prints it (the struct defaults)", {}},
      {"experiments",
       "the tracker variants the experiments run (README \"Variants\"); planner defaults",
       {
           // Eq. (4) as printed shrinks the split threshold beyond T_d although III-A-2 says
           // it grows with range; `growing` does what the text says.
           {"tracker.segmentation.variant", "growing"},
           // At 0.36 deg a person closer than ~5 m gives >= T_N points and becomes a line;
           // a block with a chord under max_circle_chord is person-sized: a circle.
           {"tracker.classification.circle_rule", "point_count_or_chord"},
           // A person whose legs are more than W apart gives two blocks: one obstacle.
           {"tracker.classification.circle_merge_distance", "0.45"},
           // The paper's 5 m gates make every new person near a track a fission of it; the
           // Mahalanobis gate follows the Kalman prediction (tests/bench/test_tracker_accuracy.cpp,
           // 3 crossing people: velocity RMSE 0.26 -> 0.10 m/s with accel_std 0.5).
           {"tracker.association.gate", "mahalanobis"},
           {"tracker.kalman.accel_std", "0.5"},
           // Algorithm 1's printed test keeps L-shaped corners as one line through free space
           // (results/variants/zshape3 compares the two).
           {"tracker.classification.split_criterion", "absolute"},
           // A chord midpoint slides along a static post as the viewpoint moves and reads as
           // motion; the least-squares centre does not. TEB already keeps min_obstacle_dist,
           // so the margin drops to 0.1 m (the lidar's noise).
           {"tracker.classification.circle_variant", "least_squares"},
           {"tracker.classification.safety_margin", "0.1"},
       }},
  };
}

std::vector<std::string> preset_names() {
  std::vector<std::string> out;
  for (const Preset& p : presets()) out.emplace_back(p.name);
  return out;
}

ParamSet preset_params(const std::string& name, const std::string& where) {
  for (const Preset& p : presets()) {
    if (name != p.name) continue;
    std::vector<sim::ParamValue> values;
    for (const PresetValue& v : p.values) values.push_back({v.key, v.value, true, 0});
    ParamSet set;
    sim::ParamReader reader(std::string("preset ") + p.name, values);
    set.serialize(reader);
    reader.finish();
    return set;
  }
  std::string known;
  for (const auto& n : preset_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError(describe_input_error("command line", 0, where, "unknown preset; known: " + known, name));
}

ParamSet resolve_params(const std::string& preset, const std::vector<sim::ParamValue>& values,
                        const std::string& file) {
  ParamSet set = preset_params(preset);
  sim::ParamReader reader(file, values);
  set.serialize(reader);
  reader.finish();
  return set;
}

}  // namespace sidestep::bench
