#include "bench/experiment/trial_rows.hpp"

#include <tuple>

namespace sidestep::bench {

bool row_order(const TrialRow& a, const TrialRow& b) {
  const TrialGroup &x = *a.group, &y = *b.group;
  return std::tie(x.experiment, x.method, x.condition_index, x.condition, a.trial) <
         std::tie(y.experiment, y.method, y.condition_index, y.condition, b.trial);
}

TrialRow TrialRowMaker::operator()(const TrialRecord& record, long line) {
  TrialGroup group{record.key.experiment, record.key.method, record.key.condition,
                   record.condition_index, record.condition_value, record.axes};
  if (last_ >= groups_.size() || !(*groups_[last_] == group)) {
    last_ = 0;
    while (last_ < groups_.size() && !(*groups_[last_] == group)) ++last_;
    if (last_ == groups_.size()) groups_.push_back(std::make_shared<const TrialGroup>(std::move(group)));
  }
  const TrialResult& t = record.result;
  TrialRow row;
  row.group = groups_[last_];
  row.trial = record.key.trial;
  row.seed = record.seed;
  row.line = line;
  row.outcome = t.outcome;
  row.passive_collision = t.collision_kind == "passive";
  row.has_ground_truth = t.mot.gt_objects > 0;
  row.time_to_goal_s = t.time_to_goal_s;
  row.path_length_m = t.path_length_m;
  row.min_clearance_m = t.min_clearance_m;
  row.mean_abs_jerk = t.mean_abs_jerk;
  row.angular_velocity_variation = t.angular_velocity_variation;
  row.time_intimate_s = t.time_intimate_s;
  row.time_personal_s = t.time_personal_s;
  row.perception_us_median = t.perception_us_median;
  row.planning_us_median = t.planning_us_median;
  row.mota = t.mot.mota;
  row.phantom_dynamic_per_scan = t.phantom_dynamic_per_scan;
  row.sim_time_s = t.sim_time_s;
  row.wall_time_s = t.wall_time_s;
  return row;
}

std::vector<TrialRow> rows_of(const std::vector<TrialRecord>& records) {
  TrialRowMaker make;
  std::vector<TrialRow> rows;
  rows.reserve(records.size());
  for (const TrialRecord& r : records) rows.push_back(make(r));
  return rows;
}

}  // namespace sidestep::bench
