#pragma once
/// CLEAR MOT of a stack's dynamic tracks against the simulator's ground truth, one frame
/// per control tick (protocol: tracker/clear_mot.hpp, 0.75 m gate).
/// Ground truth: the moving agents (speed above `moving_speed`) that the lidar could see:
/// within range_max and inside the field of view. Occlusion is not modelled, so a person
/// hidden behind another counts as a miss (a conservative MOTA).
/// Hypotheses: the perceived circles flagged dynamic with a track id.
#include <vector>

#include "bench/trial.hpp"
#include "planner/types.hpp"
#include "sim/world.hpp"
#include "tracker/clear_mot.hpp"

namespace sidestep::bench {

class TrialMotScorer {
 public:
  explicit TrialMotScorer(double moving_speed = 0.05) : moving_speed_(moving_speed) {}

  void add_frame(const Scan& scan, const std::vector<sim::AgentTruth>& agents, const planner::ObstacleSet& perceived);
  TrialMot result() const;

 private:
  double moving_speed_;  ///< [m/s] agents slower than this are static: not scored
  tracker::ClearMot mot_;
  std::vector<tracker::MotObject> gt_, hyp_;  ///< reused buffers
};

}  // namespace sidestep::bench
