#pragma once
/// CLEAR MOT of a stack's dynamic tracks against the simulator's ground truth, one frame
/// per control tick (protocol: tracker/clear_mot.hpp, 0.75 m gate).
/// Ground truth: the moving agents (speed above `moving_speed`) that this scan saw: some
/// return lies on a leg or on the agent's disc (so occlusion and the field of view count).
/// Hypotheses: the perceived circles flagged dynamic with a track id, except those within the
/// gate of a mover the scan did not see and of no seen one: a track coasting through an
/// occlusion is neither a match nor a false positive (a "don't care" region, as in KITTI).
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
  /// Confirmed dynamic tracks farther than the MOT gate from every moving agent (seen or
  /// not), summed over frames and divided by the frame count; 0 before any frame.
  double phantom_dynamic_per_scan() const;

 private:
  double moving_speed_;  ///< [m/s] agents slower than this are static: not scored
  tracker::ClearMot mot_;
  long frames_ = 0;
  long phantom_tracks_ = 0;  ///< summed over frames
  std::vector<tracker::MotObject> gt_, hyp_;  ///< reused buffers
  std::vector<Vec2> unseen_movers_;           ///< reused buffer
};

}  // namespace sidestep::bench
