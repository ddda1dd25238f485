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

#include "planner/banded_cholesky.hpp"
#include "planner/params.hpp"
#include "planner/teb_band.hpp"
#include "planner/teb_edges.hpp"
#include "planner/types.hpp"

namespace sidestep::planner {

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
  struct ViaLink { int pose; Vec2 point; };

  /// Re-associates obstacles and via-points with the band's poses (teb AddEdgesObstacles,
  /// AddEdgesDynamicObstacles, AddEdgesViaPoints).
  void build_links(const Band& band, const TebProblem& problem);
  /// Indices of the obstacles that can take part in build_links for this band: the others
  /// are provably beyond every association distance from every pose (exact pruning).
  void near_obstacles(const Band& band, const ObstacleSet& o);
  /// chunk_near_: the near_ obstacles that can take part for poses first .. last (exact pruning).
  void near_obstacles_of_chunk(const Band& band, const ObstacleSet& o, int first, int last);
  /// link_poses_ and link_margins_ for the links just built on `band`.
  void link_margins(const Band& band, const TebProblem& problem);
  /// Adds every edge's rows to `rows`, in the fixed order of teb_edges.hpp; a cost-only pass
  /// returns early once rows.stopped().
  void add_terms(const Band& band, const TebProblem& problem, double multiplier, TebRows& rows) const;

  TebParams teb_;
  RobotLimits robot_;
  std::vector<TebObstacleLink> links_;
  std::vector<PredictedCircle> link_circles_;  ///< per link: its circle at the link's time (circle links only)
  /// Per link: how far its pose may move from where it was at the association before the
  /// link can add a row (-inf: always evaluated); see link_margins.
  std::vector<double> link_margins_;
  std::vector<Vec2> link_poses_;        ///< the band's pose positions at the association
  bool any_margin_ = false;             ///< some link can be skipped (a margin >= 0)
  std::vector<signed char> polygon_lipschitz_;  ///< scratch of link_margins, per polygon
  mutable std::vector<double> moves_;   ///< scratch of add_terms: each pose's move since then
  std::vector<ViaLink> vias_;
  std::vector<int> near_;        ///< scratch of build_links: flat obstacle indices, ascending
  std::vector<int> chunk_near_;  ///< scratch of build_links: near_ for the current chunk of poses
  std::vector<double> times_;    ///< scratch of build_links: pose times
  std::vector<double> hessian_;  ///< band storage, N x (kTebBandwidth + 1)
  std::vector<double> gradient_;
  mutable TebEdgeContext context_;  ///< per-call scratch (no allocation per call)
  std::vector<double> damped_;   ///< scratch: hessian_ + lambda I, factorised in place
  std::vector<unsigned char> row_ends_;  ///< scratch of banded_cholesky_solve
};

}  // namespace sidestep::planner
