#pragma once
/// A trial as the summaries, the grid figures, JUnit and `reproduce` read it: the few fields
/// they use, with the experiment x method x condition shared by its trials. About 150 bytes
/// a trial against a TrialRecord's 1.3 kB, so reading back a batch's records for its
/// summaries costs little memory at any batch size.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench/experiment/experiment_record.hpp"

namespace sidestep::bench {

/// The experiment x method x condition of a trial: its TrialRecord's fields but the index.
struct TrialGroup {
  std::string experiment;
  std::string method;
  std::string condition;
  int condition_index = 0;
  std::optional<double> condition_value;
  std::vector<AxisSetting> axes;
  bool operator==(const TrialGroup&) const = default;
};

/// The same values as the TrialRecord's fields of the same names.
struct TrialRow {
  std::shared_ptr<const TrialGroup> group;
  long trial = 0;
  std::uint64_t seed = 0;
  long line = 0;                   ///< line of the trials file it was read from; 0 when not read
  Outcome outcome = Outcome::timeout;
  bool passive_collision = false;  ///< result.collision_kind == "passive"
  bool has_ground_truth = false;   ///< result.mot.gt_objects > 0
  double time_to_goal_s = 0.0;
  double path_length_m = 0.0;
  double min_clearance_m = 0.0;
  double mean_abs_jerk = 0.0;
  double angular_velocity_variation = 0.0;
  double time_intimate_s = 0.0;
  double time_personal_s = 0.0;
  double perception_us_median = 0.0;
  double planning_us_median = 0.0;
  double mota = 0.0;               ///< result.mot.mota
  double phantom_dynamic_per_scan = 0.0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  TrialKey key() const { return {group->experiment, group->method, group->condition, trial}; }
};

/// record_order on rows.
bool row_order(const TrialRow& a, const TrialRow& b);

/// Makes rows of records; records of one experiment x method x condition share one group.
class TrialRowMaker {
 public:
  TrialRow operator()(const TrialRecord& record, long line = 0);

 private:
  std::vector<std::shared_ptr<const TrialGroup>> groups_;  // few: one per condition and method
  std::size_t last_ = 0;                                   // the group found last (records come in runs)
};

/// The rows of `records`, in their order.
std::vector<TrialRow> rows_of(const std::vector<TrialRecord>& records);

}  // namespace sidestep::bench
