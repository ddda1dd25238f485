#pragma once
/// CLEAR MOT of a stack's dynamic tracks against the simulator's ground truth, one frame
/// per control tick (protocol: tracker/clear_mot.hpp, 0.75 m gate).
/// Ground truth: the movers that this scan saw (some return lies on a leg or on the agent's
/// disc, so occlusion and the field of view count). A mover is an agent faster than
/// `moving_speed` at some instant of the last `pause_s` seconds: a walker pausing for less
/// than that is still one, as a tracker cannot tell a pause from a stop any sooner.
/// Hypotheses: the perceived circles flagged dynamic with a track id, except those within the
/// gate of a mover the scan did not see and of no seen one: a track coasting through an
/// occlusion is neither a match nor a false positive (a "don't care" region, as in KITTI), nor
/// is one where the scan observed nothing (out of view, beyond range_max or behind an occluder:
/// a track coasting past a mover that stopped out of range). Phantoms count all of them.
#include <cstdint>
#include <map>
#include <vector>

#include "bench/trial/trial.hpp"
#include "planner/types.hpp"
#include "sim/world.hpp"
#include "tracker/clear_mot.hpp"

namespace sidestep::bench {

class TrialMotScorer {
 public:
  explicit TrialMotScorer(double moving_speed = 0.05, double pause_s = 1.0)
      : moving_speed_(moving_speed), pause_s_(pause_s) {}

  void add_frame(const Scan& scan, const std::vector<sim::AgentTruth>& agents, const planner::ObstacleSet& perceived);
  TrialMot result() const;
  /// Confirmed dynamic tracks farther than the MOT gate from every mover (seen or not),
  /// summed over frames and divided by the frame count; 0 before any frame.
  double phantom_dynamic_per_scan() const;

 private:
  double moving_speed_;  ///< [m/s] an agent faster than this is moving
  double pause_s_;       ///< [s] a mover stays one this long after it last moved
  std::map<std::int64_t, double> last_moving_;  ///< agent id -> [s] scan stamp it last moved
  tracker::ClearMot mot_;
  long frames_ = 0;
  long phantom_tracks_ = 0;  ///< summed over frames
  std::vector<tracker::MotObject> gt_, hyp_;  ///< reused buffers
  std::vector<Vec2> unseen_movers_;           ///< reused buffer
};

}  // namespace sidestep::bench
