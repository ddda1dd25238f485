#pragma once
/// sidestep::planner::PlannerParams: the ONE params struct of planner/ (global planner,
/// compact TEB, rolling costmap, costmap converter). Every field: default, unit, source.
/// Sources: teb_local_planner (noetic, TebConfig / TebLocalPlannerReconfigure.cfg),
/// costmap_2d (ObstacleLayer, Costmap2DROS), costmap_converter (CostmapToPolygonsDBSMCCH),
/// global_planner / navfn. Facts in ../shared/reference/anchors.md.
/// A "CHANGED" note marks a value that differs from upstream, with the reason.
///
/// Each struct's serialize(a) visits its fields, Drake-Serialize style, so reading, listing
/// and the schema come from one list: a.field(name, field, unit, range, source) per field,
/// a.group(name, sub) per nested struct; `range` is an interval ("[0, inf)"), "" for bools.
#include <numbers>

namespace sidestep::planner {

/// The robot the planner drives. Defaults: Turtlebot-2 (Kobuki), anchors.md "Hardware".
struct RobotLimits {
  double radius = 0.177;                 ///< [m] circular footprint (TEB footprint_model type "circular", radius)
  double max_v = 0.7;                    ///< [m/s] TEB max_vel_x; CHANGED from 0.4: Turtlebot-2 / paper's 0.7 m/s
  double max_v_backwards = 0.2;          ///< [m/s] TEB max_vel_x_backwards, upstream 0.2
  double max_omega = std::numbers::pi;   ///< [rad/s] TEB max_vel_theta; CHANGED from 0.3: Kobuki max ~pi
  double acc_v = 1.0;                    ///< [m/s^2] TEB acc_lim_x; CHANGED from 0.5: Turtlebot-2 limit
  double acc_omega = 2.0;                ///< [rad/s^2] TEB acc_lim_theta; CHANGED from 0.5: Turtlebot-2 limit

  template <class A>
  void serialize(A& a) {
    a.field("radius", radius, "m", "(0, inf)", "TEB footprint_model circular radius");
    a.field("max_v", max_v, "m/s", "(0, inf)", "TEB max_vel_x; CHANGED from 0.4: Turtlebot-2");
    a.field("max_v_backwards", max_v_backwards, "m/s", "[0, inf)", "TEB max_vel_x_backwards, upstream 0.2");
    a.field("max_omega", max_omega, "rad/s", "(0, inf)", "TEB max_vel_theta; CHANGED from 0.3: Kobuki");
    a.field("acc_v", acc_v, "m/s^2", "(0, inf)", "TEB acc_lim_x; CHANGED from 0.5: Turtlebot-2");
    a.field("acc_omega", acc_omega, "rad/s^2", "(0, inf)",
            "TEB acc_lim_theta; CHANGED from 0.5: Turtlebot-2");
  }
};

/// A* on the known map (ROS global_planner with use_dijkstra=false, 8-connected).
struct GlobalPlannerParams {
  double inflation_radius = 0.177;  ///< [m] obstacles grown by the robot radius (costmap_2d inscribed radius)
  double clearance_cost_weight = 2.0;  ///< [1] extra cost per cell for cells within cost_decay_dist of a wall;
                                       ///< like costmap_2d's inflation cost; 0 = pure shortest path
  double cost_decay_dist = 0.3;     ///< [m] beyond the inflated obstacle; costmap_2d's inflation_radius is 0.55,
                                    ///< CHANGED to 0.3 so doorways and narrow corridors stay cheap to cross
  double shortcut_clearance = 0.15;  ///< [m] pruning: a shortcut between waypoints must keep this much beyond
                                     ///< inflation_radius (own choice; keeps pruned corners off the walls)
  int smoothing_iterations = 10;     ///< [1] fixed passes of Laplacian smoothing after pruning (own choice)
  double smoothing_weight = 0.25;    ///< [1] per pass: point moves this fraction toward its neighbours' mean
  double waypoint_spacing = 0.1;     ///< [m] output path resampled at this arc-length step
  // --- global costmap obstacle layer (move_base global_costmap: StaticLayer + ObstacleLayer) ---
  bool plan_with_sensed_obstacles = true;  ///< the trial's global planner plans over the known map PLUS the
                                           ///< cells the lidar marked (planner/obstacle_layer.hpp), as
                                           ///< move_base does with an obstacle layer in its global costmap
                                           ///< (the common navigation config; the paper ran move_base). Same
                                           ///< raw scan for every stack, so the comparison stays fair.
                                           ///< false = known map only (the previous behaviour): the path runs
                                           ///< straight through new obstacles and every band starts there.
                                           ///< Measured (20 trials, narrow_passage_min_dist on, tracker of
                                           ///< 12c79bf): forest proposed 25 % -> 50 %, baseline 95 % -> 100 %;
                                           ///< zshape6 100/100 % -> 95/100 %, person 55/100 % -> 55/100 %
                                           ///< (proposed/baseline): it helps in clutter, elsewhere within noise
  double obstacle_range = 2.5;   ///< [m] costmap_2d ObstacleLayer obstacle_range, upstream 2.5: hits farther
                                 ///< are not marked
  double raytrace_range = 3.0;   ///< [m] costmap_2d raytrace_range, upstream 3.0: clearing ray length

  bool operator==(const GlobalPlannerParams&) const = default;

  template <class A>
  void serialize(A& a) {
    // inflation_radius is not visited: a trial sets it from robot.radius.
    a.field("clearance_cost_weight", clearance_cost_weight, "1", "[0, inf)",
            "like costmap_2d inflation cost; 0 = shortest path");
    a.field("cost_decay_dist", cost_decay_dist, "m", "[0, inf)",
            "costmap_2d inflation_radius 0.55; CHANGED: doorways stay cheap");
    a.field("shortcut_clearance", shortcut_clearance, "m", "[0, inf)",
            "ours: pruned shortcuts keep this beyond the inflation");
    a.field("smoothing_iterations", smoothing_iterations, "1", "[0, inf)",
            "ours: Laplacian smoothing passes after pruning");
    a.field("smoothing_weight", smoothing_weight, "1", "[0, 1]",
            "ours: per pass, the move toward the neighbours' mean");
    a.field("waypoint_spacing", waypoint_spacing, "m", "(0, inf)",
            "ours: output path resampled at this arc-length step");
    a.field("plan_with_sensed_obstacles", plan_with_sensed_obstacles, "", "",
            "move_base global costmap ObstacleLayer (planner/obstacle_layer.hpp)");
    a.field("obstacle_range", obstacle_range, "m", "(0, inf)",
            "costmap_2d ObstacleLayer obstacle_range, upstream 2.5");
    a.field("raytrace_range", raytrace_range, "m", "(0, inf)", "costmap_2d raytrace_range, upstream 3.0");
  }
};

/// Compact TEB (Rösmann et al.; teb_local_planner names).
struct TebParams {
  // --- trajectory ---
  double dt_ref = 0.3;             ///< [s] dt_ref, upstream 0.3
  double dt_hysteresis = 0.1;      ///< [s] dt_hysteresis, upstream 0.1
  int min_samples = 3;             ///< [1] min_samples, upstream 3
  int max_samples = 60;            ///< [1] max_samples; CHANGED from 500: bounds per-cycle cost (a 3 m band
                                   ///< at 0.7 m/s has ~15 poses; 60 only binds while waiting)
  double max_global_plan_lookahead_dist = 3.0;  ///< [m] upstream cfg 1.0, common configs 3.0 (issue 4)
  double global_plan_viapoint_sep = -1.0;  ///< [m] via-points on the global path every this (EdgeViaPoint);
                                          ///< upstream -1 = off, kept: the band follows the global path via
                                          ///< its local goal at the lookahead and its initialisation along the
                                          ///< path. Tried 0.5: in the head-on test at 0.8 m/s the via-points held
                                          ///< the band on the obstacle's line and the robot backed off and touched it
  double force_reinit_new_goal_dist = 1.0;  ///< [m] force_reinit_new_goal_dist, upstream 1.0
  // --- obstacles ---
  double min_obstacle_dist = 0.25;  ///< [m] footprint-to-obstacle clearance; CHANGED from 0.5, which upstream
                                    ///< pairs with its default "point" footprint (0.5 from the centre); here
                                    ///< the circular 0.177 m footprint is used, 0.177 + 0.25 ~ 0.43 m from the
                                    ///< centre; tracked circles already carry their own margin
  bool narrow_passage_min_dist = true;  ///< ours (upstream has no such rule): a pose with static obstacles
                                        ///< on both sides (within obstacle_association_cutoff_factor x
                                        ///< min_obstacle_dist) asks only for the clearance h the passage's
                                        ///< centre gives, max(0, min(min_obstacle_dist, h - penalty_epsilon)),
                                        ///< instead of min_obstacle_dist from both walls. Without it a passage
                                        ///< narrower than 2 (radius + min_obstacle_dist) = 0.854 m is a saddle
                                        ///< that pushes every pose out along the band: the band hops the gap
                                        ///< with one long edge and the robot stalls in front of it. The forest
                                        ///< spawner guarantees only 0.45 m gaps; the largest clearance a grid
                                        ///< path keeps through forest seeds is 0.05..0.25 m beyond the radius
                                        ///< (median 0.15 m, 49 of 50 seeds below 0.25 m). Dynamic obstacles
                                        ///< keep min_obstacle_dist. false = upstream. Measured (20 trials,
                                        ///< with plan_with_sensed_obstacles, tracker of 12c79bf): forest
                                        ///< proposed 0 % -> 50 %, baseline 5 % -> 100 %; zshape6 75/90 % ->
                                        ///< 95/100 %; zshape3 100/100 %; person 65/100 % -> 55..75/95..100 %
                                        ///< (two runs differing only in A* ties); headon baseline 44 -> 52 %.
                                        ///< Lowering min_obstacle_dist to 0.1 m instead also opened the forest
                                        ///< (baseline 100 %, proposed 65 %) but cost the person study
                                        ///< (proposed 25 %, baseline 65 %: the walker came too close)
  double inflation_dist = 0.6;      ///< [m] inflation_dist, upstream 0.6
  double dynamic_obstacle_inflation_dist = 0.6;  ///< [m] upstream 0.6
  bool include_dynamic_obstacles = true;  ///< predict circles at c + v t_i; upstream default false (experimental),
                                          ///< CHANGED: the paper's method is exactly this
  double dynamic_obstacle_uncertainty_growth = 0.3;  ///< [m/s] ours (upstream predicts a fixed radius): in the
                                                    ///< optimizer a dynamic circle predicted t s ahead has radius
                                                    ///< r + this * t, the position error a velocity error of this
                                                    ///< size makes (a person turning, the tracker's lag). 0 = upstream.
                                                    ///< person study (walker turns head-on 1 m before the robot; the
                                                    ///< KF velocity lags the turn and the TEB tucked in 0.25 m beside
                                                    ///< the walker's new line, then waited and was walked into):
                                                    ///< proposed 40 % -> 95 % (20 trials, HEAD 6cda498 + this, capped
                                                    ///< at dynamic_obstacle_uncertainty_max); headon 100 % -> 100 %
                                                    ///< (10 x 5 speeds, time to goal 14.9 -> 15.3 s); forest, zshape6,
                                                    ///< zshape3 100 %. Baseline has no dynamic obstacles: unchanged
  double dynamic_obstacle_uncertainty_max = 0.3;  ///< [m] ours: the growth above stops at this; unbounded, three
                                                 ///< people in BM_TebCycle's 3 m corridor grew over its whole width
                                                 ///< within 2 s of prediction and the robot froze (recovery every
                                                 ///< cycle, 1.9 ms per cycle instead of 0.7)
  double obstacle_association_force_inclusion_factor = 1.5;  ///< [1] upstream 1.5
  double obstacle_association_cutoff_factor = 5.0;           ///< [1] upstream 5
  // --- optimization ---
  int no_inner_iterations = 5;     ///< [1] upstream 5 (LM iterations per outer loop)
  int no_outer_iterations = 4;     ///< [1] upstream 4 (resize + weight adaptation loops)
  double penalty_epsilon = 0.05;   ///< [m|m/s|...] penalty_epsilon (anchors.md 0.05)
  double weight_max_vel_x = 2.0;   ///< [1] upstream 2
  double weight_max_vel_theta = 1.0;  ///< [1] upstream 1
  double weight_acc_lim_x = 1.0;   ///< [1] upstream 1
  double weight_acc_lim_theta = 1.0;  ///< [1] upstream 1
  double weight_kinematics_nh = 1000.0;  ///< [1] upstream 1000
  double weight_kinematics_forward_drive = 1.0;  ///< [1] upstream 1
  double weight_optimaltime = 1.0;  ///< [1] upstream 1
  double weight_obstacle = 50.0;    ///< [1] upstream 50
  double weight_inflation = 0.1;    ///< [1] upstream 0.1
  double weight_dynamic_obstacle = 50.0;  ///< [1] upstream 50
  double weight_dynamic_obstacle_inflation = 0.1;  ///< [1] upstream 0.1
  double weight_viapoint = 1.0;     ///< [1] upstream 1
  double weight_adapt_factor = 2.0;  ///< [1] obstacle weights x this per outer loop, upstream 2
  double convergence_rel_tol = 1e-2;  ///< [1] inner loop stops early when the cost falls by less than this
                                      ///< fraction; own (g2o runs every iteration); deterministic, no clock
  // --- homotopy classes ---
  bool enable_homotopy_class_planning = true;  ///< upstream true
  int max_number_classes = 5;        ///< [1] upstream 5
  int alternative_outer_iterations = 1;  ///< [1] outer loops for candidates other than last cycle's choice;
                                         ///< own choice: upstream optimizes every candidate fully but in
                                         ///< parallel threads; sidestep runs one thread per trial, and the
                                         ///< kept candidates go on converging over the next cycles
  double selection_cost_hysteresis = 0.9;  ///< [1] the kept band's cost is scaled by this when comparing;
                                           ///< CHANGED from 1.0 (= no hysteresis): issue 4 asks for hysteresis
  double selection_obst_cost_scale = 100.0;  ///< [1] obstacle terms scaled in the selection cost, upstream 100
  double homotopy_obstacle_max_path_dist = 1.5;  ///< [m] obstacles within this of the path ahead spawn
                                                 ///< left/right candidates (upstream: roadmap region)
  int homotopy_max_obstacles = 3;    ///< [1] nearest such obstacles considered for new classes
  // --- feasibility and goal ---
  int feasibility_check_no_poses = 5;  ///< [1] upstream 5
  int control_look_ahead_poses = 1;    ///< [1] upstream 1: the command is the band's motion from pose 0 to this
                                       ///< pose (cut where the summed time reaches dt_ref x it)
  bool reject_obstacle_crossing_bands = true;  ///< a candidate whose pose-to-pose edges cross a segment
                                               ///< obstacle (tracker wall line) is dropped, and such a crossing
                                               ///< in the first feasibility_check_no_poses edges is infeasible;
                                               ///< own addition (upstream penalises poses only, so a band can hop
                                               ///< through a thin wall). Segments only: applied to costmap
                                               ///< polygons too it regressed the baseline (headon 41 -> 35 of 90,
                                               ///< zshape3 20 -> 17 of 20: hulls of people and of boxes on the
                                               ///< global path block every band). false = upstream
  bool costmap_feasibility_check = false;  ///< teb_local_planner_ros isTrajectoryFeasible: the plan's poses
                                           ///< 1..feasibility_check_no_poses against the rolling local costmap
                                           ///< (planner.costmap) for every stack; infeasible = stop and reset
                                           ///< the band. Upstream always on; false = sidestep's TEB as before
                                           ///< (results/ablations/planner.teb.costmap_feasibility_check.md)
  bool reject_static_map_crossing_bands = true;  ///< ours: with a static map given (TebPlanner::set_static_map,
                                                ///< the known map; in ROS the local costmap's static layer, which
                                                ///< upstream TEB always sees), candidates whose edges come within
                                                ///< radius - 1 cell of a known-occupied cell (and closer than the
                                                ///< robot is now) are dropped while another candidate stays clear.
                                                ///< The tracker shows walls only where the lidar sees them: in the
                                                ///< first 6 forest trials `proposed` commanded a band through a wall
                                                ///< in 6..27 % of its control ticks (timeouts the most), `baseline`
                                                ///< (static layer in its costmap) in none of 3. false = no such check
  double xy_goal_tolerance = 0.2;   ///< [m] upstream 0.2: stop when this close to the final goal
  double control_period = 0.1;      ///< [s] command period (sidestep's 10 Hz loop); the command's change from
                                    ///< the current (v, omega) is limited to acc * control_period (the Kobuki's
                                    ///< velocity smoother does this on the robot); <= 0 disables
  double recovery_omega_fraction = 0.5;  ///< [1] recovery rotates in place at this x max_omega (move_base
                                         ///< rotate recovery); own choice
  bool mover_evasion = true;  ///< ours (planner/mover_evasion.hpp): a safety filter on the TEB's command; while
                              ///< a dynamic circle comes at the robot (and the command waits or brakes), or the
                              ///< plan runs into a mover's prediction, the command becomes the best of a fan of
                              ///< held (v, omega) rollouts (latest contact, most clearance, nearest the TEB's).
                              ///< false = the TEB's command as is (docs/robustness.md, "Mover evasion")
  double mover_evasion_horizon = 2.5;  ///< [s] ours: movers whose closest approach is later are no threat yet,
                                       ///< and the rollouts' length (1.5 m/s closing x 2.5 s = 3.75 m > a 3 m lidar)

  template <class A>
  void serialize(A& a) {
    // control_period is not visited: a trial sets it from lidar.rate_hz.
    a.field("dt_ref", dt_ref, "s", "(0, inf)", "teb dt_ref, upstream 0.3");
    a.field("dt_hysteresis", dt_hysteresis, "s", "[0, inf)", "teb dt_hysteresis, upstream 0.1");
    a.field("min_samples", min_samples, "1", "[2, inf)", "teb min_samples, upstream 3");
    a.field("max_samples", max_samples, "1", "[2, inf)",
            "teb max_samples; CHANGED from 500: bounds per-cycle cost");
    a.field("max_global_plan_lookahead_dist", max_global_plan_lookahead_dist, "m", "(0, inf)",
            "teb, upstream cfg 1.0, common configs 3.0");
    a.field("global_plan_viapoint_sep", global_plan_viapoint_sep, "m", "[-1, inf)",
            "teb EdgeViaPoint spacing; -1 = off (upstream)");
    a.field("force_reinit_new_goal_dist", force_reinit_new_goal_dist, "m", "[0, inf)",
            "teb force_reinit_new_goal_dist, upstream 1.0");
    a.field("min_obstacle_dist", min_obstacle_dist, "m", "[0, inf)",
            "teb; CHANGED from 0.5 (point footprint): circular footprint");
    a.field("narrow_passage_min_dist", narrow_passage_min_dist, "", "",
            "ours: a passage asks only for the clearance its centre gives");
    a.field("inflation_dist", inflation_dist, "m", "[0, inf)", "teb inflation_dist, upstream 0.6");
    a.field("dynamic_obstacle_inflation_dist", dynamic_obstacle_inflation_dist, "m", "[0, inf)",
            "teb, upstream 0.6");
    a.field("include_dynamic_obstacles", include_dynamic_obstacles, "", "",
            "teb; CHANGED from false: the paper predicts circles at c + v t");
    a.field("dynamic_obstacle_uncertainty_growth", dynamic_obstacle_uncertainty_growth, "m/s", "[0, inf)",
            "ours: predicted radius grows r + this t; 0 = upstream");
    a.field("dynamic_obstacle_uncertainty_max", dynamic_obstacle_uncertainty_max, "m", "[0, inf)",
            "ours: the growth stops at this");
    a.field("obstacle_association_force_inclusion_factor", obstacle_association_force_inclusion_factor, "1",
            "[0, inf)",
            "teb, upstream 1.5");
    a.field("obstacle_association_cutoff_factor", obstacle_association_cutoff_factor, "1", "[0, inf)",
            "teb, upstream 5");
    a.field("no_inner_iterations", no_inner_iterations, "1", "[1, inf)",
            "teb, upstream 5 (LM iterations per outer loop)");
    a.field("no_outer_iterations", no_outer_iterations, "1", "[1, inf)", "teb, upstream 4");
    a.field("penalty_epsilon", penalty_epsilon, "-", "[0, inf)", "teb penalty_epsilon (anchors.md 0.05)");
    a.field("weight_max_vel_x", weight_max_vel_x, "1", "[0, inf)", "teb, upstream 2");
    a.field("weight_max_vel_theta", weight_max_vel_theta, "1", "[0, inf)", "teb, upstream 1");
    a.field("weight_acc_lim_x", weight_acc_lim_x, "1", "[0, inf)", "teb, upstream 1");
    a.field("weight_acc_lim_theta", weight_acc_lim_theta, "1", "[0, inf)", "teb, upstream 1");
    a.field("weight_kinematics_nh", weight_kinematics_nh, "1", "[0, inf)", "teb, upstream 1000");
    a.field("weight_kinematics_forward_drive", weight_kinematics_forward_drive, "1", "[0, inf)",
            "teb, upstream 1");
    a.field("weight_optimaltime", weight_optimaltime, "1", "[0, inf)", "teb, upstream 1");
    a.field("weight_obstacle", weight_obstacle, "1", "[0, inf)", "teb, upstream 50");
    a.field("weight_inflation", weight_inflation, "1", "[0, inf)", "teb, upstream 0.1");
    a.field("weight_dynamic_obstacle", weight_dynamic_obstacle, "1", "[0, inf)", "teb, upstream 50");
    a.field("weight_dynamic_obstacle_inflation", weight_dynamic_obstacle_inflation, "1", "[0, inf)",
            "teb, upstream 0.1");
    a.field("weight_viapoint", weight_viapoint, "1", "[0, inf)", "teb, upstream 1");
    a.field("weight_adapt_factor", weight_adapt_factor, "1", "[1, inf)",
            "teb: obstacle weights x this per outer loop, upstream 2");
    a.field("convergence_rel_tol", convergence_rel_tol, "1", "[0, 1)",
            "ours: inner loop stops when the cost falls by less");
    a.field("enable_homotopy_class_planning", enable_homotopy_class_planning, "", "", "teb, upstream true");
    a.field("max_number_classes", max_number_classes, "1", "[1, inf)", "teb, upstream 5");
    a.field("alternative_outer_iterations", alternative_outer_iterations, "1", "[0, inf)",
            "ours: outer loops for the other candidates (one thread)");
    a.field("selection_cost_hysteresis", selection_cost_hysteresis, "1", "(0, inf)",
            "teb; CHANGED from 1.0: issue 4 asks for hysteresis");
    a.field("selection_obst_cost_scale", selection_obst_cost_scale, "1", "[0, inf)", "teb, upstream 100");
    a.field("homotopy_obstacle_max_path_dist", homotopy_obstacle_max_path_dist, "m", "[0, inf)",
            "ours: obstacles this near the path spawn candidates");
    a.field("homotopy_max_obstacles", homotopy_max_obstacles, "1", "[0, inf)",
            "ours: nearest such obstacles considered");
    a.field("feasibility_check_no_poses", feasibility_check_no_poses, "1", "[0, inf)", "teb, upstream 5");
    a.field("control_look_ahead_poses", control_look_ahead_poses, "1", "[1, 1000]", "teb, upstream 1");
    a.field("reject_obstacle_crossing_bands", reject_obstacle_crossing_bands, "", "",
            "ours: drop bands whose edges cross a tracker segment");
    a.field("costmap_feasibility_check", costmap_feasibility_check, "", "",
            "teb_local_planner_ros isTrajectoryFeasible vs the local costmap; upstream always on");
    a.field("reject_static_map_crossing_bands", reject_static_map_crossing_bands, "", "",
            "ours: drop bands whose edges enter the known map");
    a.field("xy_goal_tolerance", xy_goal_tolerance, "m", "[0, inf)", "teb, upstream 0.2");
    a.field("recovery_omega_fraction", recovery_omega_fraction, "1", "[0, 1]",
            "ours: recovery rotates at this x max_omega (move_base)");
    a.field("mover_evasion", mover_evasion, "", "", "ours: a safety filter of held-command rollouts while a mover threatens");
    a.field("mover_evasion_horizon", mover_evasion_horizon, "s", "[0, inf)",
            "ours: movers reaching the robot later are no threat yet; rollout length");
  }
};

/// Rolling local costmap (costmap_2d ObstacleLayer, rolling_window true).
struct CostmapParams {
  double width = 6.0;        ///< [m] window side; costmap_2d local costmap common config 6 x 6 (issue 4)
  double height = 6.0;       ///< [m]
  double resolution = 0.05;  ///< [m] cell side, upstream local-costmap configs 0.05
  double obstacle_range = 2.5;   ///< [m] obstacle_range: hits farther are not marked, upstream 2.5
  double raytrace_range = 3.0;   ///< [m] raytrace_range: clearing ray length, upstream 3.0
  bool inf_is_valid = false;     ///< ObstacleLayer inf_is_valid, upstream false: beams without a return do
                                 ///< not clear (no_return_ray_ends ignored); true clears them to raytrace_range
  bool use_static_map = true;    ///< StaticLayer in the local costmap: known-map cells in the window stay
                                 ///< lethal, so the converter (and TEB) see the known walls, as in a ROS local
                                 ///< costmap with a static layer; false = obstacle layer only (scan only)

  template <class A>
  void serialize(A& a) {
    a.field("width", width, "m", "(0, inf)", "costmap_2d local costmap common config 6 x 6");
    a.field("height", height, "m", "(0, inf)", "costmap_2d local costmap common config 6 x 6");
    a.field("resolution", resolution, "m", "(0, inf)", "costmap_2d local-costmap configs 0.05");
    a.field("obstacle_range", obstacle_range, "m", "(0, inf)", "costmap_2d obstacle_range, upstream 2.5");
    a.field("raytrace_range", raytrace_range, "m", "(0, inf)", "costmap_2d raytrace_range, upstream 3.0");
    a.field("inf_is_valid", inf_is_valid, "", "", "costmap_2d ObstacleLayer inf_is_valid, upstream false");
    a.field("use_static_map", use_static_map, "", "", "costmap_2d StaticLayer in the local costmap");
  }
};

/// costmap_converter::CostmapToPolygonsDBSMCCH.
struct ConverterParams {
  double cluster_max_distance = 0.4;  ///< [m] DBSCAN eps, upstream 0.4
  int cluster_min_pts = 2;            ///< [1] DBSCAN: core point with >= this many neighbours (itself not
                                      ///< counted, as upstream regionQuery), upstream 2
  int cluster_max_pts = 30;           ///< [1] clusters are capped at this size, upstream 30
  double convex_hull_min_pt_separation = 0.1;  ///< [m] Douglas-Peucker epsilon of the hull simplification
                                               ///< (upstream simplifyPolygon), upstream 0.1

  template <class A>
  void serialize(A& a) {
    a.field("cluster_max_distance", cluster_max_distance, "m", "(0, inf)",
            "costmap_converter DBSCAN eps, upstream 0.4");
    a.field("cluster_min_pts", cluster_min_pts, "1", "[1, inf)",
            "costmap_converter DBSCAN min points, upstream 2");
    a.field("cluster_max_pts", cluster_max_pts, "1", "[1, inf)",
            "costmap_converter cluster cap, upstream 30");
    a.field("convex_hull_min_pt_separation", convex_hull_min_pt_separation, "m", "[0, inf)",
            "costmap_converter simplifyPolygon epsilon, upstream 0.1");
  }
};

/// Online actuation-delay estimate (ours, issue 12; bench/trial/latency_compensation.hpp): a
/// stack not told its delay measures it from its commands against its odometry and predicts
/// across it as with a known delay. Any stack.
struct DelayEstimateParams {
  bool enabled = false;    ///< off = the paper's stack, which plans from the measured state
  double max_s = 0.5;      ///< [s] largest candidate delay
  double step_s = 0.01;    ///< [s] candidate spacing (a 100 Hz wheel controller's tick)
  double memory_s = 10.0;  ///< [s] time constant of the errors' exponential forgetting
  double tolerance = 0.25; ///< [1] the smallest candidate within (1 + this) x the least cost wins

  template <class A>
  void serialize(A& a) {
    a.field("enabled", enabled, "", "", "ours: estimate the actuation delay online and predict across it");
    a.field("max_s", max_s, "s", "[0, 10]", "ours: the delays a wheel controller plausibly adds");
    a.field("step_s", step_s, "s", "[0.001, 10]", "ours: resolution of the estimate");
    a.field("memory_s", memory_s, "s", "(0, inf)", "ours: old evidence fades, so a changed delay is followed");
    a.field("tolerance", tolerance, "1", "[0, inf)", "ours: ties go to the shorter delay (less prediction)");
  }
};

/// The planner module's parameters.
struct PlannerParams {
  RobotLimits robot;
  GlobalPlannerParams global;
  TebParams teb;
  CostmapParams costmap;
  ConverterParams converter;
  DelayEstimateParams delay_estimate;

  /// `robot` is not visited: a trial takes the robot's limits from the scenario's robot block.
  template <class A>
  void serialize(A& a) {
    a.group("global", global);
    a.group("teb", teb);
    a.group("costmap", costmap);
    a.group("converter", converter);
    a.group("delay_estimate", delay_estimate);
  }
};

}  // namespace sidestep::planner
