#pragma once
/// Aggregates trial records per experiment x method x condition: counts, the success rate
/// with its 95 % Wilson score interval, mean metrics and the real-time factor.
#include <optional>
#include <string>
#include <vector>

#include "bench/experiment/trial_rows.hpp"
#include "core/statistics.hpp"

namespace sidestep::bench {

struct SummaryRow {
  std::string experiment;
  std::string method;
  std::string condition;          ///< label, "" without a sweep, "all" for the overall row
  int condition_index = 0;        ///< -1 for the overall row
  std::optional<double> condition_value;
  std::vector<AxisSetting> axes;  ///< the condition's axis values; none for the overall row
  long trials = 0, successes = 0, collisions = 0, timeouts = 0;
  long collisions_active = 0, collisions_passive = 0;  ///< collisions by sim::CollisionKind (both are failures)
  double success_rate = 0.0;
  WilsonInterval wilson;
  double mean_time_to_goal_s = 0.0;   ///< over successes; NaN when none
  double mean_path_length_m = 0.0;
  double mean_min_clearance_m = 0.0;
  double mean_abs_jerk = 0.0;
  double mean_angular_velocity_variation = 0.0;
  double mean_time_intimate_s = 0.0;
  double mean_time_personal_s = 0.0;
  double mean_perception_us = 0.0;    ///< of the per-trial medians
  double mean_planning_us = 0.0;
  double mean_mota = 0.0;             ///< over trials with ground-truth objects; NaN when none
  double median_mota = 0.0;           ///< the same trials' median; NaN when none
  double median_phantom_dynamic_per_scan = 0.0;  ///< over trials of stacks with tracks; NaN when none
  double sim_time_s = 0.0;            ///< summed
  double wall_time_s = 0.0;           ///< summed
  double real_time_factor = 0.0;      ///< sim_time_s / wall_time_s
  bool is_overall() const { return condition_index < 0; }
};

/// One row per experiment x method x condition (record_order), and after each experiment x
/// method of a one-axis sweep with more than one value an overall row (condition "all")
/// pooling them (the paper's headline pools its speeds). A grid (two or more axes) has no
/// overall row: pooling across stress levels is no finding.
std::vector<SummaryRow> summarize(const std::vector<TrialRow>& trials);

}  // namespace sidestep::bench
