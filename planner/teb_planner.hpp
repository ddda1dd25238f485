#pragma once
/// TebPlanner: the compact TEB local planner with alternatives in distinct topologies
/// (teb_local_planner's HomotopyClassPlanner, simplified). One plan() per control cycle:
///  1. cut the global path to max_global_plan_lookahead_dist (its end is the band's fixed goal),
///     via-points on it when global_plan_viapoint_sep > 0 (off by default, as upstream);
///  2. warm-start the kept candidate bands (prune passed poses, new start and goal);
///  3. seed new candidates passing left and right of the nearest obstacles near the path,
///     keep one band per topology class (winding angle around each such obstacle), at
///     most max_number_classes;
///  4. optimize every candidate (TebOptimizer: the kept choice with no_outer_iterations, the
///     others with alternative_outer_iterations), pick the cheapest, the kept choice's cost
///     scaled by selection_cost_hysteresis; candidates whose edges cross a segment obstacle are
///     dropped first (reject_obstacle_crossing_bands);
///  5. check the first feasibility_check_no_poses poses (and the midpoints between them)
///     against the obstacles (dynamic ones predicted at t_i) and their edges against the
///     segments; when the best band fails,
///     take the next feasible candidate; when none is feasible: RECOVERY = stop (v = 0)
///     and rotate in place toward the path at recovery_omega_fraction * max_omega (safe
///     for a circular footprint), reset all bands, status `recovering`;
///  6. command (v, omega) from the first band segment, saturated to the velocity limits and to
///     acc * control_period around the current (v, omega);
///  7. with mover_evasion, while a mover comes at the robot in its corridor, a command that
///     stops, backs off or brakes hard (and a recovery) becomes planner/mover_evasion.hpp's forward arc out
///     of the corridor, held until the threat is gone.
/// Deterministic: fixed iteration counts, no wall clock, no randomness.
#include <vector>

#include "planner/params.hpp"
#include "planner/teb_band.hpp"
#include "planner/teb_optimizer.hpp"
#include "planner/types.hpp"

namespace sidestep::planner {

/// Per-cycle statistics of the last plan() call.
struct TebPlanStats {
  int candidates = 0;          ///< bands optimized this cycle
  int iterations = 0;          ///< LM iterations summed over candidates (= LocalPlan::iterations)
  int solves = 0;              ///< linear solves summed over candidates
  int selected = -1;           ///< index of the chosen candidate, -1 when recovering
  double selected_cost = 0.0;  ///< its selection cost
  double single_band_cost = 0.0;  ///< selection cost of the candidate seeded on the global path
  bool feasible = false;       ///< the commanded band passed the feasibility check
  int band_poses = 0;          ///< poses in the chosen band
};

class TebPlanner {
 public:
  explicit TebPlanner(const PlannerParams& params = {});
  TebPlanner(const PlannerParams& params, const RobotLimits& robot);

  /// One control cycle; global_path runs from near the robot to the final goal.
  LocalPlan plan(const RobotState& state, const std::vector<Vec2>& global_path, const ObstacleSet& obstacles);
  /// Forgets every band (next plan() starts cold).
  void reset();
  /// The known static map (the local costmap's static layer in ROS, which upstream TEB
  /// always sees): with reject_static_map_crossing_bands, candidates whose poses or edges
  /// enter its walls are dropped whenever some candidate stays clear of them. Copied.
  void set_static_map(const OccupancyGrid& map);

  const TebPlanStats& last_stats() const { return stats_; }
  /// Candidate bands after the last plan(), for rendering and tests.
  std::vector<Band> candidate_bands() const;
  const PlannerParams& params() const { return params_; }

 private:
  struct Candidate {
    Band band;
    bool from_global_path = false;  ///< seeded on the unmodified global path
    double cost = 0.0;
  };
  struct HomotopyPoint { Vec2 point; double radius; };

  /// Removes the candidates for which keep(index, candidate) is false; selected_ follows.
  template <class Keep>
  void keep_candidates_if(Keep keep);
  /// Step 2: warm start, passed poses pruned; bands too short to reuse are dropped.
  void prune_candidates(const BandPose& start, const BandPose& goal);
  /// Step 3: the band on the path, then bands left and right of each homotopy point, one per class.
  void seed_candidates(const std::vector<Vec2>& local, const BandPose& start, const BandPose& goal,
                       const std::vector<HomotopyPoint>& hps);
  /// Step 4: optimizes every candidate and stores its selection cost.
  void optimize_candidates(const TebProblem& problem);
  /// Step 4: drops bands that converged into one class, cross a wall segment or enter the known map.
  void drop_unusable_candidates(const std::vector<HomotopyPoint>& hps, const ObstacleSet& obstacles);
  /// Step 5: candidate indices by selection cost (last choice scaled by the hysteresis).
  std::vector<int> selection_order() const;
  /// Step 5: the first candidate in `order` that passes feasible(), or -1.
  int first_feasible(const std::vector<int>& order, const ObstacleSet& obstacles) const;
  /// Step 6: command_from saturated to acc * control_period around the current state.
  VelocityCommand saturated_command(const Band& band, const RobotState& state) const;
  LocalPlan stop_at_goal(const RobotState& state);
  LocalPlan recover(const RobotState& state, const Vec2& goal);
  /// Step 7: replaces `out`'s command by the best escape rollout when the plan runs into a
  /// mover's prediction, or a mover threatens and the command stops, backs off or brakes hard
  /// (or evasion is already under way).
  void evade_movers(const RobotState& state, const ObstacleSet& obstacles, LocalPlan& out);
  TebProblem problem_for(const std::vector<Vec2>& local, const RobotState& state, const ObstacleSet& obstacles) const;

  std::vector<HomotopyPoint> homotopy_points(const std::vector<Vec2>& local_path, const ObstacleSet& obstacles) const;
  std::vector<double> signature(const Band& band, const std::vector<HomotopyPoint>& points) const;
  bool feasible(const Band& band, const ObstacleSet& obstacles) const;
  VelocityCommand command_from(const Band& band) const;
  /// [m] distance from p to the static map's nearest occupied cell centre (capped; +inf
  /// without a map, 0 off the map).
  double static_distance(const Vec2& p) const;
  /// True when the band, sampled along its edges, comes closer to a static-map cell than
  /// the footprint allows (radius minus one cell for the rasterization) and closer than
  /// the robot is now.
  bool enters_static_map(const Band& band) const;

  PlannerParams params_;
  TebOptimizer optimizer_;
  OccupancyGrid static_map_;          ///< geometry of the known map (occupied left empty), width 0 = none
  std::vector<float> static_dist_;    ///< capped_distance_field of the known map
  std::vector<Candidate> candidates_;
  int selected_ = -1;  ///< index into candidates_ of last cycle's choice
  Vec2 last_goal_ = Vec2::Zero();
  bool evading_ = false;  ///< step 7 replaced last cycle's command
  TebPlanStats stats_;
};

/// True when the segment [a, b] properly or touchingly intersects a segment obstacle or a
/// polygon edge in `obstacles` (circles ignored: their depth is checked by distance).
bool edge_crosses_obstacle(const Vec2& a, const Vec2& b, const ObstacleSet& obstacles);
/// True when a pose-to-pose edge k -> k+1 with k < edge_count crosses a segment or polygon edge;
/// polygons that contain the band's first pose (the robot) are skipped: leaving them is allowed.
bool band_crosses_obstacle(const Band& band, const ObstacleSet& obstacles, std::size_t edge_count);

/// The part of `path` from its point closest to `position` forward until
/// `lookahead` [m] of arc length (teb transformGlobalPlan, max_global_plan_lookahead_dist).
std::vector<Vec2> lookahead_path(const std::vector<Vec2>& path, const Vec2& position, double lookahead);

/// Toward standstill at the acceleration limits over one control period (control_period <= 0:
/// at once); the stop of a reached goal, and of an infeasible plan.
VelocityCommand braking_command(const RobotState& state, const RobotLimits& robot, double control_period);

}  // namespace sidestep::planner
