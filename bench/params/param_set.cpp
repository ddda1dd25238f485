// The presets. Each is a list of values over the struct defaults, applied through the same
// strict reader as a scenario's blocks, so a preset cannot name a field that does not exist.
#include "bench/params/param_set.hpp"

#include "core/input_error.hpp"

namespace sidestep::bench {

std::vector<Preset> presets() {
  return {
      {"paper", "every tracker stage as the paper prints it (the struct defaults)", {}},
      {"experiments",
       "the tracker variants the experiments run (docs/variants.md); planner defaults and the online delay estimate",
       {
           // Each entry's reason in a line; its measured effect: results/ablations/KEY.md
           // (scripts/ablations.sh, both values on the same seeds).
           // Eq. (4) as printed shrinks the split threshold with range; III-A-2 says it grows.
           {"tracker.segmentation.variant", "growing"},
           // At 0.36 deg a near person gives >= T_N points and would become a line, never tracked.
           {"tracker.classification.circle_rule", "point_count_or_chord"},
           // Two leg blocks closer than this are one person, not two tracks (0.45 m split a fast walker's stride).
           {"tracker.classification.circle_merge_distance", "0.6"},
           // A box's fitted circle (up to max_fit_radius plus the margin) closes the gap beside it: the planner gets what the lidar saw.
           {"tracker.classification.static_shape", "surface_hull"},
           // The paper's 5 m gates make every new person near an old track a fission of it.
           {"tracker.association.gate", "mahalanobis"},
           // Walking people keep their velocity over a scan; 1.0 lets the leg swing in.
           {"tracker.kalman.accel_std", "0.5"},
           // Algorithm 1's printed relative test keeps L-shaped corners as one line through free space.
           {"tracker.classification.split_criterion", "absolute"},
           // A chord midpoint slides along a post as the viewpoint moves: phantom motion.
           {"tracker.classification.circle_variant", "least_squares"},
           // The TEB already keeps min_obstacle_dist; 0.25 m more closes gaps a robot fits through.
           {"tracker.classification.safety_margin", "0.1"},
           // Dynamic only where free space was violated (DATMO), not from a sliding fitted centre.
           {"tracker.motion_evidence.variant", "free_space"},
           // A walker hidden for 1 s behind another keeps its track and id.
           {"tracker.management.deletion_time", "1.5"},
           // The temporal median drops a leg that moves more than its width per scan and delays every track a scan.
           {"tracker.preprocess.median_mode", "spatial"},
           // Free-space evidence keeps static structure static; a 0.3 m/s gate held slow walkers and starts static.
           {"tracker.management.dynamic_speed", "0.15"},
           {"tracker.management.static_speed", "0.1"},
           // A walker who turns back leaves the Mahalanobis gate; its own track takes it back instead of a ghost.
           {"tracker.association.maneuver_recovery", "true"},
           // Starts, stops and turns are followed within a few scans instead of lagging the fixed-Q prediction.
           {"tracker.kalman.maneuver_nis", "5.99"},
           // Weaving under an actuation delay the stack is not told: it measures the delay and predicts across it.
           {"planner.delay_estimate.enabled", "true"},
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
    sim::ParamReader reader(std::string("preset ").append(p.name), values);
    set.serialize(reader);
    reader.finish();
    return set;
  }
  std::string known;
  for (const auto& n : preset_names()) known.append(known.empty() ? "" : ", ").append(n);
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

tracker::TrackerParams with_tracker_sets(tracker::TrackerParams params, const std::vector<std::string>& sets) {
  std::vector<sim::ParamValue> values;
  for (const std::string& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || s.rfind("tracker.", 0) != 0)
      throw InputError(describe_input_error("command line", 0, "--set", "expects tracker.KEY=VALUE", s));
    values.push_back({s.substr(0, eq), s.substr(eq + 1), true, 0});
  }
  sim::ParamReader reader("command line", values, "tracker");
  params.serialize(reader);
  reader.finish();
  return params;
}

}  // namespace sidestep::bench
