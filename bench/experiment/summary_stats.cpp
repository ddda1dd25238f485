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

SummaryRow aggregate(const std::vector<const TrialRow*>& group) {
  SummaryRow row;
  const TrialGroup& first = *group.front()->group;
  row.experiment = first.experiment;
  row.method = first.method;
  row.condition = first.condition;
  row.condition_index = first.condition_index;
  row.condition_value = first.condition_value;
  row.axes = first.axes;
  Mean ttg, path, clearance, jerk, angvar, intimate, personal, perception, planning, mota;
  Median mota_median, phantom_median;
  for (const TrialRow* r : group) {
    const TrialRow& t = *r;
    ++row.trials;
    row.successes += t.outcome == Outcome::success;
    row.collisions += t.outcome == Outcome::collision;
    row.collisions_passive += t.outcome == Outcome::collision && t.passive_collision;
    row.collisions_active += t.outcome == Outcome::collision && !t.passive_collision;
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
    if (t.has_ground_truth) mota.add(t.mota), mota_median.add(t.mota);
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

std::vector<SummaryRow> summarize(const std::vector<TrialRow>& trials) {
  std::vector<const TrialRow*> sorted;
  sorted.reserve(trials.size());
  for (const TrialRow& t : trials) sorted.push_back(&t);
  std::sort(sorted.begin(), sorted.end(), [](const TrialRow* a, const TrialRow* b) { return row_order(*a, *b); });
  const auto same_block = [](const TrialRow* a, const TrialRow* b) {
    return a->group->experiment == b->group->experiment && a->group->method == b->group->method;
  };
  std::vector<SummaryRow> rows;
  std::size_t i = 0;
  while (i < sorted.size()) {
    // One experiment x method block.
    std::size_t block_end = i;
    while (block_end < sorted.size() && same_block(sorted[block_end], sorted[i])) ++block_end;
    std::vector<const TrialRow*> all;
    int conditions = 0;
    for (std::size_t j = i; j < block_end;) {
      std::vector<const TrialRow*> group;
      std::size_t k = j;
      for (; k < block_end && sorted[k]->group->condition == sorted[j]->group->condition; ++k) {
        group.push_back(sorted[k]);
        all.push_back(sorted[k]);
      }
      rows.push_back(aggregate(group));
      ++conditions;
      j = k;
    }
    if (conditions > 1 && sorted[i]->group->axes.size() <= 1) {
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
