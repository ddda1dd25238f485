#pragma once
/// The TEB's least-squares terms, one function per teb_local_planner edge type. Each adds
/// the rows of one edge instance to a TebRows sink; TebOptimizer calls them in a fixed
/// order (the order fixes the floating-point sums, so it is part of the contract).
/// Variables: dT_j at 4 j, pose i (1..n-2) x, y, theta at 4 i - 3 .. 4 i - 1; the fixed
/// first and last poses have index -1.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "core/geometry.hpp"
#include "planner/distance.hpp"
#include "planner/params.hpp"
#include "planner/teb_band.hpp"
#include "planner/types.hpp"

namespace sidestep::planner {

/// v, omega of one band segment with their partial derivatives.
struct TebSegmentVelocity {
  double v = 0.0, omega = 0.0;
  double dv_dx1 = 0.0, dv_dy1 = 0.0, dv_dx2 = 0.0, dv_dy2 = 0.0, dv_ddt = 0.0;
  double dw_dth1 = 0.0, dw_dth2 = 0.0, dw_ddt = 0.0;
};

/// Cost split used for candidate selection (teb computeCurrentCost).
struct TebCost {
  double time = 0.0;       ///< sum of dT^2 terms
  double obstacle = 0.0;   ///< static + dynamic obstacle terms (base weights)
  double other = 0.0;      ///< kinematics, limits, via-points (base weights)
  double total(double obst_cost_scale) const { return time + obstacle * obst_cost_scale + other; }
};

enum class TebTermCategory { time, obstacle, other };

/// Half-bandwidth of J^T J: acceleration terms span pose j .. pose j+2.
inline constexpr int kTebBandwidth = 10;

/// Where rows go: the cost always; the banded normal equations (hessian, gradient), the
/// cost split and the dense rows (r_out, j_out, for tests) when set.
struct TebRows {
  int n_vars = 0;
  double* hessian = nullptr;   ///< upper band storage, row i holds H(i, i .. i + kTebBandwidth)
  double* gradient = nullptr;
  double cost = 0.0;
  TebCost* split = nullptr;
  std::vector<double>* r_out = nullptr;
  std::vector<std::vector<double>>* j_out = nullptr;
  /// A cost-only pass (nothing else set) may stop once cost >= cost_limit: a sum of squares
  /// never decreases, so the full cost would not be below the limit either.
  double cost_limit = std::numeric_limits<double>::infinity();
  bool stopped() const { return hessian == nullptr && split == nullptr && r_out == nullptr && cost >= cost_limit; }

  /// Most Jacobian entries of one row (EdgeAcceleration: three poses and two dT).
  static constexpr int kMaxRowEntries = 11;
  static constexpr int kRowStride = kTebBandwidth + 1;  ///< doubles per row of `hessian`
  /// Adds residual r with Jacobian entries J[a] at variables idx[a] (idx < 0: fixed; the free
  /// ones ascending, as every edge lists them), n <= kMaxRowEntries.
  void row(TebTermCategory category, double r, const int* idx, const double* J, int n);
  /// The same with J = make_jacobian() (a std::array of N entries), called only when the
  /// normal equations or the dense rows are wanted: a cost-only pass skips the derivatives.
  template <std::size_t N, class MakeJacobian>
  void row(TebTermCategory category, double r, const int (&idx)[N], MakeJacobian make_jacobian) {
    if (hessian == nullptr && r_out == nullptr) {
      add_cost(category, r);
      return;
    }
    static_assert(N <= kMaxRowEntries);
    const std::array<double, N> J = make_jacobian();
    row(category, r, idx, J.data(), static_cast<int>(N));
  }
  /// The same for a row whose Jacobian is zero outside positions P (ascending): when those
  /// variables are all free and r and J finite, their products go straight into the normal
  /// equations without the gather (a zero J[P] then adds +-0, which leaves every entry as it
  /// is: the entries start at +0 and never become -0); otherwise the general row().
  template <int... P, std::size_t N, class MakeJacobian>
  void row_at(TebTermCategory category, double r, const int (&idx)[N], MakeJacobian make_jacobian) {
    if (hessian == nullptr || r_out != nullptr || ((idx[P] < 0) || ...)) {
      row(category, r, idx, make_jacobian);
      return;
    }
    const std::array<double, N> J = make_jacobian();
    if (!std::isfinite(r) || ((!std::isfinite(J[P])) || ...)) {
      row(category, r, idx, J.data(), static_cast<int>(N));
      return;
    }
    add_cost(category, r);
    constexpr int kP[] = {P...};
    constexpr int M = sizeof...(P);
#pragma GCC unroll 11
    for (int a = 0; a < M; ++a) {
      const int ia = idx[kP[a]];
      const double da = J[static_cast<std::size_t>(kP[a])];
      gradient[ia] += da * r;
      double* h = hessian + ia * kRowStride - ia;  // h[ib] = H(ia, ib)
#pragma GCC unroll 11
      for (int b = a; b < M; ++b) h[idx[kP[b]]] += da * J[static_cast<std::size_t>(kP[b])];
    }
  }
  /// r^2 into the cost and its category of the split.
  void add_cost(TebTermCategory category, double r);
};

/// The band with its per-pose cos/sin and per-segment velocities, computed once per
/// linearisation.
struct TebEdgeContext {
  const Band* band = nullptr;
  const TebParams* teb = nullptr;
  const RobotLimits* robot = nullptr;
  std::vector<double> cosines, sines;
  std::vector<TebSegmentVelocity> segments;
  double sw_time = 0.0, sw_v = 0.0, sw_w = 0.0, sw_a = 0.0, sw_al = 0.0, sw_nh = 0.0, sw_fd = 0.0, sw_via = 0.0;
  /// Obstacle rows: min distance (weights times the multiplier) and inflation, static and dynamic.
  double sw_obstacle = 0.0, sw_dynamic_obstacle = 0.0, sw_inflation = 0.0, sw_dynamic_inflation = 0.0;

  int n() const { return static_cast<int>(band->size()); }
  int pose_var(int i, int c) const { return (i <= 0 || i >= n() - 1) ? -1 : 4 * i - 3 + c; }
  static int dt_var(int j) { return 4 * j; }
  /// Sets the parameters and the square roots of their weights, the obstacle min-distance
  /// weights times `obstacle_multiplier` (the outer loop's weight_adapt_factor power).
  void set_params(const TebParams& t, const RobotLimits& r, double obstacle_multiplier = 1.0);
  /// Recomputes cosines, sines and segments for `b` (reuses their storage); nothing to do
  /// when b holds the same bits as the band prepared last (the LM's accepted trial step).
  void prepare(const Band& b);

 private:
  std::vector<BandPose> prepared_poses_;  ///< copy of the band the cached values belong to
  std::vector<double> prepared_dts_;
};

/// EdgeTimeOptimal of segment j: r = sqrt(w) dT_j.
void add_time_optimal_edge(const TebEdgeContext& c, int j, TebRows& rows);
/// EdgeVelocity of segment j: v and omega within their limits (penalty_epsilon inside).
void add_velocity_edge(const TebEdgeContext& c, int j, TebRows& rows);
/// EdgeKinematicsDiffDrive of segment j: non-holonomic constraint and forward drive.
void add_kinematics_edge(const TebEdgeContext& c, int j, TebRows& rows);
/// EdgeAcceleration over segments j and j+1.
void add_acceleration_edge(const TebEdgeContext& c, int j, TebRows& rows);
/// Every segment's EdgeTimeOptimal, EdgeVelocity and EdgeKinematicsDiffDrive, segment by
/// segment; false when it stopped early (rows.stopped() before a segment).
bool add_segment_edges(const TebEdgeContext& c, TebRows& rows);
/// EdgeAcceleration over every pair of consecutive segments; false when it stopped early.
bool add_acceleration_edges(const TebEdgeContext& c, TebRows& rows);
/// EdgeAccelerationStart (sign +1, from (v_from, w_from)) or EdgeAccelerationGoal (sign -1,
/// to rest) on segment j.
void add_acceleration_end_edge(const TebEdgeContext& c, int j, double v_from, double w_from, double sign,
                               TebRows& rows);

/// One pose-obstacle pairing of the current association.
struct TebObstacleLink {
  int pose;
  int obstacle;     ///< flat index: circles, then segments, then polygons
  double t;         ///< [s] time of the pose (dynamic obstacles are predicted to it)
  bool dynamic;
  double min_dist;  ///< [m] clearance asked for (min_obstacle_dist or the passage's)
};

/// [m] The clearance at and beyond which a link adds no row: max(min_dist + penalty_epsilon,
/// inflation distance), as add_obstacle_edge tests them.
double obstacle_row_reach(const TebParams& teb, const TebObstacleLink& link);

/// A circle obstacle at a link's time: centre and radius (dynamic ones moved and grown).
struct PredictedCircle {
  Vec2 center;
  double radius;
};
/// Dynamic: centre + velocity t, radius + min(growth t, max_growth); static: as it is.
inline PredictedCircle predicted_circle(const CircleObstacle& c, double t, bool dynamic, double growth,
                                        double max_growth) {
  if (!dynamic) return {c.center, c.radius};
  return {c.center + c.velocity * t, c.radius + std::min(growth * std::max(t, 0.0), max_growth)};
}

/// EdgeInflatedObstacle / EdgeDynamicObstacle: min distance (+eps) with the weight times the
/// context's multiplier, inflation with the base weight.
void add_obstacle_edge(const TebEdgeContext& c, const ObstacleSet& obstacles, const TebObstacleLink& link,
                       TebRows& rows);
/// add_obstacle_edge for a circle link whose circle is already predicted to the link's time.
void add_circle_obstacle_edge(const TebEdgeContext& c, const PredictedCircle& circle, const TebObstacleLink& link,
                              TebRows& rows);
/// EdgeViaPoint: r = sqrt(w) (p_pose - point), two rows.
void add_via_point_edge(const TebEdgeContext& c, int pose, const Vec2& point, TebRows& rows);

/// Number of obstacles in the flat index (circles, segments, polygons).
int flat_obstacle_count(const ObstacleSet& o);
/// Distance from p to flat obstacle k as it stands (a circle not predicted), the gradient on
/// demand: distance_to_circle, distance_to_segment or distance_to_polygon.
inline ObstacleOffset static_obstacle_offset(const ObstacleSet& o, int k, const Vec2& p) {
  const int nc = static_cast<int>(o.circles.size()), ns = static_cast<int>(o.segments.size());
  if (k < nc) {
    const CircleObstacle& c = o.circles[static_cast<std::size_t>(k)];
    return {offset_distance(p - c.center, c.radius), false};
  }
  if (k < nc + ns) {
    const SegmentObstacle& s = o.segments[static_cast<std::size_t>(k - nc)];
    return {offset_distance(p - closest_point_on_segment(p, s.first_point, s.last_point), 0.0), false};
  }
  return polygon_offset(p, o.polygons[static_cast<std::size_t>(k - nc - ns)].vertices);
}
}  // namespace sidestep::planner
