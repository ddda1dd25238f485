#pragma once
/// TEB optimization: a sparse least-squares problem over the band, solved by
/// Levenberg-Marquardt on banded normal equations (the band couples at most three
/// consecutive poses, so J^T J has half-bandwidth 10 in the ordering dT0, p1, dT1, p2, ...).
/// Terms follow teb_local_planner's edges: EdgeTimeOptimal, EdgeVelocity,
/// EdgeAcceleration(+Start/Goal), EdgeKinematicsDiffDrive, EdgeInflatedObstacle,
/// EdgeDynamicObstacle, EdgeViaPoint. Outer loop (no_outer_iterations): auto-resize,
/// re-associate obstacles, then up to no_inner_iterations LM steps; obstacle weights are
/// multiplied by weight_adapt_factor after each outer loop.
#include <vector>

#include "planner/params.hpp"
#include "planner/teb_band.hpp"
#include "planner/types.hpp"

namespace sidestep::planner {

/// Internal: v, omega of one band segment with their partial derivatives.
struct TebSegmentVelocity {
  double v = 0.0, omega = 0.0;
  double dv_dx1 = 0.0, dv_dy1 = 0.0, dv_dx2 = 0.0, dv_dy2 = 0.0, dv_ddt = 0.0;
  double dw_dth1 = 0.0, dw_dth2 = 0.0, dw_ddt = 0.0;
};

/// What the band is optimized against in one cycle.
struct TebProblem {
  const ObstacleSet* obstacles = nullptr;
  std::vector<Vec2> via_points;   ///< [m] along the global path, in order
  double start_v = 0.0;           ///< [m/s] robot's current velocity (EdgeAccelerationStart)
  double start_omega = 0.0;       ///< [rad/s]
};

struct TebOptimizeStats {
  int iterations = 0;        ///< LM iterations (linearisations) spent
  int solves = 0;            ///< banded Cholesky solves (>= iterations; rejected steps re-solve)
  double final_cost = 0.0;   ///< sum of squared weighted residuals, last weight multiplier
};

/// Cost split used for candidate selection (teb computeCurrentCost).
struct TebCost {
  double time = 0.0;       ///< sum of dT^2 terms
  double obstacle = 0.0;   ///< static + dynamic obstacle terms (base weights)
  double other = 0.0;      ///< kinematics, limits, via-points (base weights)
  double total(double obst_cost_scale) const { return time + obstacle * obst_cost_scale + other; }
};

class TebOptimizer {
 public:
  TebOptimizer(const TebParams& teb, const RobotLimits& robot) : teb_(teb), robot_(robot) {}

  /// Runs the outer/inner loops on `band` in place; outer_iterations < 0: no_outer_iterations.
  TebOptimizeStats optimize(Band& band, const TebProblem& problem, int outer_iterations = -1);
  /// Cost of `band` with base weights (multiplier 1), obstacles re-associated.
  TebCost evaluate_cost(const Band& band, const TebProblem& problem);

  /// Test hook: residual vector and dense Jacobian at the band (current association,
  /// multiplier 1), to check the analytic derivatives against finite differences.
  void residuals_and_jacobian(const Band& band, const TebProblem& problem, std::vector<double>& r,
                              std::vector<std::vector<double>>& jac);

 private:
  /// min_dist: [m] the clearance this link's penalty asks for (min_obstacle_dist, or less in a
  /// passage narrower than the band can clear at min_obstacle_dist, see narrow_passage_min_dist).
  struct ObstacleLink { int pose; int obstacle; double t; bool dynamic; double min_dist; };
  struct ViaLink { int pose; Vec2 point; };
  struct Accum;

  void build_links(const Band& band, const TebProblem& problem);
  /// Adds every residual to `acc` (cost always; Jacobian rows when acc wants them).
  void add_terms(const Band& band, const TebProblem& problem, double multiplier, Accum& acc) const;

  TebParams teb_;
  RobotLimits robot_;
  std::vector<ObstacleLink> links_;
  std::vector<ViaLink> vias_;
  std::vector<double> hessian_;  ///< band storage, N x (kBandwidth + 1)
  std::vector<double> gradient_;
  mutable std::vector<TebSegmentVelocity> seg_scratch_;  ///< per-call scratch (no allocation per call)
  mutable std::vector<double> cos_scratch_, sin_scratch_;
  std::vector<double> damped_;   ///< scratch: hessian_ + lambda I, factorised in place
};

}  // namespace sidestep::planner
