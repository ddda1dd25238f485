#include "bench/experiment/summary_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/statistics.hpp"

namespace sidestep::bench {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Mean of the finite values; NaN when there are none.
struct Mean {
  double sum = 0.0;
  long n = 0;
  void add(double v) {
    if (std::isfinite(v)) {
      sum += v;
      ++n;
    }
  }
  double value() const { return n > 0 ? sum / static_cast<double>(n) : kNaN; }
};

/// Median of the finite values (mean of the middle two for an even count); NaN when none.
struct Median {
  std::vector<double> values;
  void add(double v) {
    if (std::isfinite(v)) values.push_back(v);
  }
  double value() {
    if (values.empty()) return kNaN;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  }
};

SummaryRow aggregate(const std::vector<const TrialRecord*>& group) {
  SummaryRow row;
  const TrialRecord& first = *group.front();
  row.experiment = first.key.experiment;
  row.method = first.key.method;
  row.condition = first.key.condition;
  row.condition_index = first.condition_index;
  row.condition_value = first.condition_value;
  row.axes = first.axes;
  Mean ttg, path, clearance, jerk, angvar, intimate, personal, perception, planning, mota;
  Median mota_median, phantom_median;
  for (const TrialRecord* r : group) {
    const TrialResult& t = r->result;
    ++row.trials;
    row.successes += t.outcome == Outcome::success;
    row.collisions += t.outcome == Outcome::collision;
    row.collisions_passive += t.outcome == Outcome::collision && t.collision_kind == "passive";
    row.collisions_active += t.outcome == Outcome::collision && t.collision_kind != "passive";
    row.timeouts += t.outcome == Outcome::timeout;
    if (t.outcome == Outcome::success) ttg.add(t.time_to_goal_s);
    path.add(t.path_length_m);
    clearance.add(t.min_clearance_m);
    jerk.add(t.mean_abs_jerk);
    angvar.add(t.angular_velocity_variation);
    intimate.add(t.time_intimate_s);
    personal.add(t.time_personal_s);
    perception.add(t.perception_us_median);
    planning.add(t.planning_us_median);
    if (t.mot.gt_objects > 0) mota.add(t.mot.mota), mota_median.add(t.mot.mota);
    phantom_median.add(t.phantom_dynamic_per_scan);
    if (std::isfinite(t.sim_time_s)) row.sim_time_s += t.sim_time_s;
    if (std::isfinite(t.wall_time_s)) row.wall_time_s += t.wall_time_s;
  }
  row.success_rate = static_cast<double>(row.successes) / static_cast<double>(row.trials);
  row.wilson = wilson_interval(row.successes, row.trials);
  row.mean_time_to_goal_s = ttg.value();
  row.mean_path_length_m = path.value();
  row.mean_min_clearance_m = clearance.value();
  row.mean_abs_jerk = jerk.value();
  row.mean_angular_velocity_variation = angvar.value();
  row.mean_time_intimate_s = intimate.value();
  row.mean_time_personal_s = personal.value();
  row.mean_perception_us = perception.value();
  row.mean_planning_us = planning.value();
  row.mean_mota = mota.value();
  row.median_mota = mota_median.value();
  row.median_phantom_dynamic_per_scan = phantom_median.value();
  row.real_time_factor = row.wall_time_s > 0.0 ? row.sim_time_s / row.wall_time_s : kNaN;
  return row;
}

}  // namespace

std::vector<SummaryRow> summarize(std::vector<TrialRecord> records) {
  std::sort(records.begin(), records.end(), record_order);
  std::vector<SummaryRow> rows;
  std::size_t i = 0;
  while (i < records.size()) {
    // One experiment x method block.
    std::size_t block_end = i;
    while (block_end < records.size() && records[block_end].key.experiment == records[i].key.experiment &&
           records[block_end].key.method == records[i].key.method)
      ++block_end;
    std::vector<const TrialRecord*> all;
    int conditions = 0;
    for (std::size_t j = i; j < block_end;) {
      std::vector<const TrialRecord*> group;
      std::size_t k = j;
      for (; k < block_end && records[k].key.condition == records[j].key.condition; ++k) {
        group.push_back(&records[k]);
        all.push_back(&records[k]);
      }
      rows.push_back(aggregate(group));
      ++conditions;
      j = k;
    }
    if (conditions > 1 && records[i].axes.size() <= 1) {
      SummaryRow overall = aggregate(all);
      overall.condition = "all";
      overall.condition_index = -1;
      overall.condition_value.reset();
      overall.axes.clear();
      rows.push_back(overall);
    }
    i = block_end;
  }
  return rows;
}

}  // namespace sidestep::bench
