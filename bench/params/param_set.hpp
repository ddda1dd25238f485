#pragma once
/// The parameters a navigation stack is built with, their named presets, and how a trial's
/// values are resolved. Precedence, later wins:
///   1. the stack's preset (`proposed`, `baseline`, `direct`: experiments; `proposed-paper`: paper);
///   2. the scenario's `tracker:` and `planner:` blocks;
///   3. `--set tracker.x=v` / `--set planner.x=v` (applied to the scenario's tree before 2 is read,
///      so a --set replaces the block's value) and an experiment's sweep values, which are --sets.
/// The robot's limits are not here: they are the scenario's `robot:` block (sim::RobotSpec).
#include <string>
#include <vector>

#include "planner/params.hpp"
#include "sim/param_reader.hpp"
#include "tracker/params.hpp"

namespace sidestep::bench {

struct ParamSet {
  tracker::TrackerParams tracker;
  planner::PlannerParams planner;

  template <class A>
  void serialize(A& a) {
    a.group("tracker", tracker);
    a.group("planner", planner);
  }
};

/// One value a preset sets over the struct defaults, as a scenario block would.
struct PresetValue {
  const char* key;    ///< e.g. "tracker.classification.safety_margin"
  const char* value;  ///< YAML text
};

struct Preset {
  const char* name;
  const char* summary;  ///< one line for `sidestep params`
  std::vector<PresetValue> values;
};

/// "paper" (the struct defaults: the paper as printed) and "experiments" (the variants the
/// experiments run), in that order.
std::vector<Preset> presets();
std::vector<std::string> preset_names();

/// The preset's parameters. Throws InputError for an unknown name (naming `where`, e.g. "--preset").
ParamSet preset_params(const std::string& name, const std::string& where = "preset");

/// preset, then the scenario's blocks (values from `file`). Throws InputError naming the
/// file, line, key and value for an unknown key, a wrong type or an out-of-range value.
ParamSet resolve_params(const std::string& preset, const std::vector<sim::ParamValue>& values,
                        const std::string& file);

/// `--set tracker.KEY=VALUE` assignments over `params` (sidestep track). Throws InputError
/// for a malformed assignment, a key outside `tracker.`, an unknown key, a wrong type or an
/// out-of-range value, naming the assignment.
tracker::TrackerParams with_tracker_sets(tracker::TrackerParams params, const std::vector<std::string>& sets);

}  // namespace sidestep::bench
