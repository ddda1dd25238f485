#pragma once
/// One closed-loop trial: a scenario, a stack (method) and a seed in; an outcome and its
/// metrics out. Every random draw of the trial comes from one std::mt19937_64 seeded
/// with `seed`; the same request gives the same bits.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "bench/snapshot/snapshot.hpp"
#include "bench/trial/stack.hpp"
#include "sim/scenario.hpp"

namespace sidestep::bench {

class KnownMapCache;  // bench/trial/global_path.hpp

enum class Outcome { success, collision, timeout };
const char* to_string(Outcome o);

/// CLEAR MOT of the perception's dynamic tracks against ground truth over one trial
/// (protocol: ../shared/reference/anchors.md). Empty (gt_objects == 0) for stacks
/// without tracks.
struct TrialMot {
  long gt_objects = 0;      ///< ground-truth object instances summed over scans
  long misses = 0;
  long false_positives = 0;
  long id_switches = 0;
  long matches = 0;
  double mota = 0.0;        ///< 1 - (misses + fp + idsw) / gt_objects
  double motp = 0.0;        ///< [m] mean matched distance
  double velocity_rmse = 0.0;  ///< [m/s] of matched dynamic tracks
};

struct TrialResult {
  Outcome outcome = Outcome::timeout;
  double time_to_goal_s = 0.0;       ///< [s] sim time at success; NaN otherwise
  double path_length_m = 0.0;        ///< [m] ground-truth distance driven
  double min_clearance_m = 0.0;      ///< [m] least footprint-to-obstacle gap (any agent or static)
  double sim_time_s = 0.0;           ///< [s]
  double wall_time_s = 0.0;          ///< [s] measured outside the simulated loop
  std::uint64_t seed = 0;
  std::string method;
  std::string collision_with;        ///< what the robot touched ("wall 0", "person 1", ...); empty otherwise
  std::string collision_kind;        ///< "active" or "passive" (sim::CollisionKind) for a collision; empty otherwise
  sim::DelaySpec delays;             ///< the scenario's `delays:` the trial ran with
  bool deterministic = true;         ///< false when delays.compute_scale > 0 (wall time feeds the command delay)
  double mean_abs_jerk = 0.0;            ///< [m/s^3] of the commanded linear velocity
  double angular_velocity_variation = 0.0;  ///< [rad/s] mean |omega_k - omega_{k-1}|
  double time_intimate_s = 0.0;      ///< [s] a person closer than 0.45 m (centre gap minus radii)
  double time_personal_s = 0.0;      ///< [s] a person closer than 1.2 m
  double perception_us_median = 0.0; ///< [us] median wall time of Perception::perceive
  double planning_us_median = 0.0;   ///< [us] median wall time of LocalPlanner::plan
  TrialMot mot;
  /// Confirmed dynamic tracks that match no mover, per scan (TrialMotScorer); NaN for stacks without tracks.
  double phantom_dynamic_per_scan = std::numeric_limits<double>::quiet_NaN();
};

/// Per-tick observer for recording and rendering; reads a const snapshot.
using TickObserver = std::function<void(const FrameSnapshot&)>;

struct TrialRequest {
  const sim::Scenario* scenario = nullptr;  ///< loaded and validated, overrides applied
  std::string method = "direct";            ///< a name in the registry
  std::uint64_t seed = 1;
  const StackRegistry* registry = nullptr;  ///< null: builtin_stacks()
  TickObserver observer;                    ///< optional, called once per control tick
  KnownMapCache* known_maps = nullptr;      ///< optional: known-map planners shared by an experiment's trials
};

/// Runs the trial to success, collision or the scenario's time limit.
/// Throws InputError for an unknown method.
TrialResult run_trial(const TrialRequest& request);

}  // namespace sidestep::bench
