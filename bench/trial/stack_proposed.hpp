#pragma once
/// The `proposed` stack: the paper's tracker (tracker/, Section III) feeding the compact
/// TEB (planner/) with segments, static circles and dynamic circles with velocity.
#include "bench/trial/stack.hpp"
#include "planner/params.hpp"
#include "planner/teb_planner.hpp"
#include "tracker/params.hpp"
#include "tracker/tracker.hpp"
#include "tracker/types.hpp"

namespace sidestep::bench {

/// TrackerOutput -> what the planner reads:
/// - every line segment;
/// - every confirmed dynamic track as a dynamic circle, its centre moved forward by the
///   output's latency (the centred median reports the previous scan), velocity kept;
/// - every detection circle (background ones included: known structure is still solid)
///   that no confirmed dynamic track explains, as a static circle; with shape.static_shape
///   surface_hull, one whose circle misfits its surface sample by more than
///   shape.circle_fit_tolerance as the sample's convex hull instead.
planner::ObstacleSet to_obstacle_set(const tracker::TrackerOutput& out,
                                     const tracker::TrackerParams::Classification& shape = {});

class TrackerPerception final : public Perception {
 public:
  TrackerPerception(const tracker::TrackerParams& params, const planner::OccupancyGrid* known_map);
  planner::ObstacleSet perceive(const Scan& scan) override;
  bool tracks_obstacles() const override { return true; }

 private:
  tracker::Tracker tracker_;
  tracker::TrackerParams::Classification shape_;  ///< static_shape and circle_fit_tolerance
};

/// The TEB local planner behind the LocalPlanner interface (shared by proposed and baseline).
class TebLocalPlanner final : public LocalPlanner {
 public:
  TebLocalPlanner(const planner::PlannerParams& params, const StackContext& ctx);
  planner::LocalPlan plan(const planner::RobotState& state, const std::vector<planner::Vec2>& global_path,
                          const planner::ObstacleSet& obstacles) override;
  void clear() override { teb_.reset(); }

 private:
  planner::TebPlanner teb_;
};

/// The `experiments` preset's tracker parameters (bench/params/param_set.cpp).
tracker::TrackerParams experiment_tracker_params();

/// The `paper` preset's: every tracker stage in its printed form (TrackerParams' defaults).
tracker::TrackerParams paper_tracker_params();

/// The factory registered as "proposed" (experiments preset) and "proposed-paper" (paper
/// preset): the tracker with ctx.tracker feeding the TEB with ctx.planner.
Stack make_proposed_stack(const StackContext& ctx);

}  // namespace sidestep::bench
