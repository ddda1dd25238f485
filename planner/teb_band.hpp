#pragma once
/// The timed elastic band: poses (x, y, theta) and the time intervals dT between them
/// (Rösmann et al., "Trajectory modification considering dynamic constraints of
/// autonomous robots", 2012). Initialisation from a path, auto-resize and warm-start
/// pruning follow teb_local_planner's TimedElasticBand.
#include <vector>

#include "planner/params.hpp"
#include "planner/types.hpp"
#include "core/angle.hpp"

namespace sidestep::planner {

struct BandPose {
  double x = 0.0;      ///< [m]
  double y = 0.0;      ///< [m]
  double theta = 0.0;  ///< [rad]
  Vec2 position() const { return {x, y}; }
};

struct Band {
  std::vector<BandPose> poses;  ///< poses.front() = robot (fixed), poses.back() = local goal (fixed)
  std::vector<double> dts;      ///< [s] dts[k] between poses[k] and poses[k+1]; size = poses.size() - 1

  std::size_t size() const { return poses.size(); }
  double total_time() const;
  /// [s] time of pose k from the band start (sum of dts before k).
  std::vector<double> pose_times() const;
};

/// A band along `path` (polyline from the robot towards the goal) from `start` to `goal`,
/// sampled every max_v * dt_ref, headings along the path, dT estimated from the limits
/// (teb_local_planner initTrajectoryToGoal + estimateDeltaT).
Band init_band_along_path(const std::vector<Vec2>& path, const BandPose& start, const BandPose& goal,
                          const TebParams& teb, const RobotLimits& robot);

/// Inserts / removes poses until every dT is within dt_ref +- dt_hysteresis, keeping
/// min_samples..max_samples poses (teb_local_planner autoResize).
void auto_resize(Band& band, const TebParams& teb);

/// Warm start: drops poses the robot has passed, sets the first pose to `start` and the
/// last to `goal` (teb_local_planner updateAndPruneTEB). Returns false when the band is
/// too short to reuse.
bool update_and_prune(Band& band, const BandPose& start, const BandPose& goal, const TebParams& teb);

}  // namespace sidestep::planner
