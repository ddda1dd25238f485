// The presets. Each is a list of values over the struct defaults, applied through the same
// strict reader as a scenario's blocks, so a preset cannot name a field that does not exist.
#include "bench/params/param_set.hpp"

#include "core/input_error.hpp"

namespace sidestep::bench {

std::vector<Preset> presets() {
  return {
      {"paper", "every tracker stage as the paper prints it (the struct defaults)", {}},
      {"experiments",
       "the tracker variants the experiments run (docs/variants.md); planner defaults",
       {
           // (Moved verbatim from bench/trial/stack_proposed.cpp experiment_tracker_params().)
           // Eq. (4) as printed shrinks the split threshold beyond T_d although III-A-2 says it grows
           // with range; `growing` does what the text says (docs/variants.md).
           {"tracker.segmentation.variant", "growing"},
           // At 0.36 deg a person closer than ~5 m gives >= T_N = 10 points, so Algorithm 1 makes it
           // a line and it is never tracked; a block with a chord under 0.7 m is person-sized: a circle.
           {"tracker.classification.circle_rule", "point_count_or_chord"},
           // A person whose legs are more than W apart gives two blocks; one obstacle, not two tracks.
           {"tracker.classification.circle_merge_distance", "0.45"},
           // With the paper's 5 m gates every new person near an old track is a fission of it. The
           // Mahalanobis gate follows the Kalman prediction; the motion gate (max_speed x time since
           // the last hit) let a track coasting behind one person grab the next person's leg, then
           // fuse with that person's track (tests/bench/test_tracker_accuracy.cpp, 3 crossing people:
           // velocity RMSE 0.26 -> 0.10 m/s with accel_std 0.5, MOTA 0.93 -> 0.96). accel_std 0.5
           // m/s^2: walking people keep their velocity over a scan; 1.0 let the leg swing into the
           // velocity. On the studies the pair is neutral (proposed, 100 person trials: 56 % ->
           // 57 %; 30 trials each: zshape3 28 -> 26, zshape6 22 -> 22, forest 0 -> 0, headon 90/90).
           {"tracker.association.gate", "mahalanobis"},
           {"tracker.kalman.accel_std", "0.5"},  // see above; library default (ours) stays 1.0
           // Algorithm 1's printed test (a line when D_max < 0.2 |S|) keeps L-shaped wall corners
           // as one line cutting through free space; in the Z map those phantom walls pin the robot
           // against real ones (zshape3, 20 trials: 26 % success with 17 wall collisions printed,
           // 55 % with none using obstacle_detector's absolute test). Those numbers predate the TEB's
           // rejection of bands that cross segments (planner reject_obstacle_crossing_bands); with it
           // the printed test is no worse: results/variants/zshape3 (50 trials) gives proposed 96 %
           // against proposed-paper 98 %, within the Wilson intervals. See docs/variants.md.
           {"tracker.classification.split_criterion", "absolute"},
           // No person walks in zshape3, yet its 20 trials logged 69..1635 dynamic-track scans each
           // (MOT false positives); the 9 timeouts all had >= 634, the fast successes ~70. A chord
           // midpoint slides along a static post as the viewpoint moves, the KF reads that as motion
           // past the 0.3 m/s gate, and TEB steers round phantom movers. The least-squares centre of
           // a round post does not move with the viewpoint. The margin: TEB already keeps
           // min_obstacle_dist 0.25 m, so 0.25 m more on every circle closed 2.5 m legs to a
           // 0.3 m post; 0.1 m keeps the lidar's noise and the robot still passes.
           // 20 trials each, split absolute only -> + least_squares + safety_margin 0.1:
           // zshape3 55 % -> 90 %, zshape6 35 % -> 65 %, person 60 % -> 65 %, forest 0 % -> 0 %,
           // headon (10 x 9 speeds) 100 % -> 100 %. Margin 0.1 alone: zshape3 85 %; lsq alone 65 %.
           {"tracker.classification.circle_variant", "least_squares"},
           {"tracker.classification.safety_margin", "0.1"},  // see above; library default stays 0.25
           // Motion from evidence (issue 12): dynamic only where free space was violated (DATMO),
           // so posts, boxes and walls whose fitted centres slide with the viewpoint stay static:
           // median phantom movers per scan 0.26 / 0.97 / 2.9 / 0.84 (zshape3 / zshape6 / forest /
           // person) -> 0 (docs/robustness.md, results/summary.md).
           {"tracker.motion_evidence.variant", "free_space"},
           // A walker hidden for 1 s behind another keeps its track and id (test_motion_evidence.cpp).
           {"tracker.management.deletion_time", "1.5"},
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
