#include "planner/teb_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/geometry.hpp"
#include "planner/distance.hpp"

namespace sidestep::planner {

namespace {

constexpr int kBandwidth = kTebBandwidth;
constexpr int kStride = kBandwidth + 1;
constexpr double kLambdaTau = 1e-3;  // g2o uses 1e-5; 1e-3 halves the rejected first steps here
/// [m] slack of the pruning bounds (near_obstacles, link_margins): far above the rounding of
/// any distance computed here, far below any association distance.
constexpr double kPruneSlack = 1e-6;

bool is_dynamic_circle(const ObstacleSet& o, int idx, bool include_dynamic) {
  return include_dynamic && idx < static_cast<int>(o.circles.size()) && o.circles[static_cast<std::size_t>(idx)].dynamic;
}

struct Box {
  Vec2 lo, hi;
  void include(const Vec2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  /// Lower bound of the distance between any point of this box and any point of `o`.
  double gap(const Box& o) const {
    const double gx = std::max({0.0, o.lo.x() - hi.x(), lo.x() - o.hi.x()});
    const double gy = std::max({0.0, o.lo.y() - hi.y(), lo.y() - o.hi.y()});
    return std::sqrt(gx * gx + gy * gy);
  }
};

Box box_of(const Vec2& p) { return Box{p, p}; }

constexpr int kChunkPoses = 8;  ///< poses per chunk of build_links' candidate lists

/// False when flat obstacle k is provably beyond every association distance of build_links
/// from the poses in box `poses` at times in [t_lo, t_hi].
bool may_link(const TebParams& teb, double robot_radius, const ObstacleSet& o, int k, const Box& poses, double t_lo,
              double t_hi) {
  // build_links keeps a static obstacle only at clearance d < cutoff and a dynamic one at
  // d < max(cutoff, dynamic inflation) + 1; d >= (distance between boxes) - radius - robot.
  const double cutoff = teb.obstacle_association_cutoff_factor * teb.min_obstacle_dist;
  const int nc = static_cast<int>(o.circles.size()), ns = static_cast<int>(o.segments.size());
  double bound;  // a lower bound of (centre distance - obstacle radius) over the poses
  if (k < nc) {
    const CircleObstacle& c = o.circles[static_cast<std::size_t>(k)];
    if (is_dynamic_circle(o, k, teb.include_dynamic_obstacles)) {
      // Where it is predicted at t in [t_lo, t_hi] (rounding is monotone in t), grown by at most
      // the maximum growth.
      const double dynamic_reach = std::max(cutoff, teb.dynamic_obstacle_inflation_dist) + 1.0;
      const double growth = std::max(0.0, teb.dynamic_obstacle_uncertainty_max);
      Box swept = box_of(c.center + c.velocity * std::max(t_lo, 0.0));
      swept.include(c.center + c.velocity * std::max(t_hi, 0.0));
      bound = poses.gap(swept) - (c.radius + growth);
      return !(bound - robot_radius >= dynamic_reach + kPruneSlack);
    }
    bound = poses.gap(box_of(c.center)) - c.radius;
  } else if (k < nc + ns) {
    const SegmentObstacle& s = o.segments[static_cast<std::size_t>(k - nc)];
    Box b = box_of(s.first_point);
    b.include(s.last_point);
    bound = poses.gap(b);
  } else {
    const std::vector<Vec2>& v = o.polygons[static_cast<std::size_t>(k - nc - ns)].vertices;
    if (v.empty()) return true;  // distance_to_polygon: +inf, build_links drops it itself
    Box b = box_of(v.front());
    for (const Vec2& q : v) b.include(q);
    bound = poses.gap(b);
  }
  return !(bound - robot_radius >= cutoff + kPruneSlack);
}

/// The static distance from p to flat obstacle k, with the gradient left zero when
/// distance - radius >= cutoff (build_links drops those, by the same test).
PointDistance static_distance_within(const ObstacleSet& o, int k, const Vec2& p, double radius, double cutoff) {
  const ObstacleOffset od = static_obstacle_offset(o, k, p);
  const double d = od.distance();
  return {d, d - radius >= cutoff ? Vec2(Vec2::Zero()) : od.gradient()};
}

}  // namespace

void TebOptimizer::near_obstacles(const Band& band, const ObstacleSet& o) {
  near_.clear();
  const int n = static_cast<int>(band.size());
  if (n < 3) return;
  // Box of the poses build_links looks at (1 .. n-2) and the band's last pose time.
  Box poses = box_of(band.poses[1].position());
  for (int i = 2; i + 1 < n; ++i) poses.include(band.poses[static_cast<std::size_t>(i)].position());
  const double t_max = band.total_time();
  const int m = flat_obstacle_count(o);
  for (int k = 0; k < m; ++k)
    if (may_link(teb_, robot_.radius, o, k, poses, 0.0, t_max)) near_.push_back(k);
}

void TebOptimizer::near_obstacles_of_chunk(const Band& band, const ObstacleSet& o, int first, int last) {
  chunk_near_.clear();
  Box poses = box_of(band.poses[static_cast<std::size_t>(first)].position());
  for (int i = first + 1; i <= last; ++i) poses.include(band.poses[static_cast<std::size_t>(i)].position());
  const double t_lo = times_[static_cast<std::size_t>(first)], t_hi = times_[static_cast<std::size_t>(last)];
  for (const int k : near_)
    if (may_link(teb_, robot_.radius, o, k, poses, t_lo, t_hi)) chunk_near_.push_back(k);
}

void TebOptimizer::build_links(const Band& band, const TebProblem& problem) {
  links_.clear();
  vias_.clear();
  const int n = static_cast<int>(band.size());
  std::vector<double>& times = times_;
  times.assign(band.size(), 0.0);
  for (std::size_t k = 1; k < band.size(); ++k) times[k] = times[k - 1] + band.dts[k - 1];
  const double min_d = teb_.min_obstacle_dist;
  const double force_d = teb_.obstacle_association_force_inclusion_factor * min_d;
  const double cutoff_d = teb_.obstacle_association_cutoff_factor * min_d;
  if (problem.obstacles) {
    const ObstacleSet& o = *problem.obstacles;
    near_obstacles(band, o);
    for (int i = 1; i + 1 < n; ++i) {
      // The candidates of this pose's chunk of kChunkPoses: the others are provably beyond
      // every association distance from its poses at their times.
      if ((i - 1) % kChunkPoses == 0) near_obstacles_of_chunk(band, o, i, std::min(i + kChunkPoses - 1, n - 2));
      const BandPose& pose = band.poses[static_cast<std::size_t>(i)];
      const Vec2 p = pose.position();
      const Vec2 heading(std::cos(pose.theta), std::sin(pose.theta));
      int left = -1, right = -1;
      double left_d = std::numeric_limits<double>::infinity(), right_d = left_d;
      // Nearest static clearance on each side over every obstacle within the cutoff (the
      // passage this pose is in), for narrow_passage_min_dist.
      double near_left = left_d, near_right = left_d;
      const std::size_t first_static = links_.size();
      for (const int k : chunk_near_) {
        if (is_dynamic_circle(o, k, teb_.include_dynamic_obstacles)) {
          // EdgeDynamicObstacle: every pose against every dynamic obstacle at t_i
          // (skipped only when far beyond any penalty's reach).
          const double t = times[static_cast<std::size_t>(i)];
          const PredictedCircle c = predicted_circle(o.circles[static_cast<std::size_t>(k)], t, true,
                                                     teb_.dynamic_obstacle_uncertainty_growth,
                                                     teb_.dynamic_obstacle_uncertainty_max);
          const double d = offset_distance(p - c.center, c.radius).distance() - robot_.radius;
          if (d < std::max(cutoff_d, teb_.dynamic_obstacle_inflation_dist) + 1.0)
            links_.push_back({i, k, t, true, min_d});
          continue;
        }
        const PointDistance pd = static_distance_within(o, k, p, robot_.radius, cutoff_d);
        const double d = pd.distance - robot_.radius;
        if (d >= cutoff_d) continue;
        const Vec2 to_obstacle = -pd.gradient;
        const double side = heading.x() * to_obstacle.y() - heading.y() * to_obstacle.x();
        if (side >= 0.0) near_left = std::min(near_left, d); else near_right = std::min(near_right, d);
        if (d < force_d) {
          links_.push_back({i, k, 0.0, false, min_d});
        } else {
          // Nearest obstacle on each side of the heading (teb AddEdgesObstacles).
          if (side >= 0.0 && d < left_d) { left_d = d; left = k; }
          if (side < 0.0 && d < right_d) { right_d = d; right = k; }
        }
      }
      if (left >= 0) links_.push_back({i, left, 0.0, false, min_d});
      if (right >= 0) links_.push_back({i, right, 0.0, false, min_d});
      if (teb_.narrow_passage_min_dist && std::isfinite(near_left) && std::isfinite(near_right)) {
        // Between obstacles on both sides the best a pose can do is the passage's centre,
        // clearance h = (left + right) / 2 (invariant to sliding across the passage). When h
        // is below min_obstacle_dist + penalty_epsilon, asking for min_obstacle_dist on both
        // sides makes the passage a saddle that expels every pose along the band, which then
        // hops the gap with one long edge and stalls in front of it. Ask for what the centre
        // gives instead (never below 0: a passage narrower than the footprint stays penalised).
        const double h = 0.5 * (near_left + near_right);
        const double passage_d = std::clamp(h - teb_.penalty_epsilon, 0.0, min_d);
        for (std::size_t l = first_static; l < links_.size(); ++l)
          if (!links_[l].dynamic) links_[l].min_dist = passage_d;
      }
    }
  }
  // The circles of the links at their times, once per association (add_terms reuses them).
  link_circles_.clear();
  if (problem.obstacles) {
    const std::vector<CircleObstacle>& circles = problem.obstacles->circles;
    for (const TebObstacleLink& l : links_)
      link_circles_.push_back(l.obstacle < static_cast<int>(circles.size())
                                  ? predicted_circle(circles[static_cast<std::size_t>(l.obstacle)], l.t, l.dynamic,
                                                     teb_.dynamic_obstacle_uncertainty_growth,
                                                     teb_.dynamic_obstacle_uncertainty_max)
                                  : PredictedCircle{});
  }
  link_margins(band, problem);
  // Via-points: each to the closest pose at or after the previous one's (teb AddEdgesViaPoints).
  int from = 1;
  for (const Vec2& via : problem.via_points) {
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (int i = from; i + 1 < n; ++i) {
      const double d = (band.poses[static_cast<std::size_t>(i)].position() - via).squaredNorm();
      if (d < best_d) { best_d = d; best = i; }
    }
    if (best < 0) break;
    vias_.push_back({best, via});
    from = best;
  }
}

void TebOptimizer::link_margins(const Band& band, const TebProblem& problem) {
  // A circle's, segment's or convex polygon's distance is 1-Lipschitz in the pose: a pose that
  // moved by m from where its link's clearance was d0 is at least d0 - m away, and adds no
  // row while d0 - m >= obstacle_row_reach (kPruneSlack covers the rounding of d0, d and m).
  // Other polygons are always evaluated (their "inside" test may jump).
  link_margins_.clear();
  link_poses_.clear();
  any_margin_ = false;
  if (!problem.obstacles || links_.empty()) return;
  for (const BandPose& p : band.poses) link_poses_.push_back(p.position());
  const ObstacleSet& o = *problem.obstacles;
  const int first_polygon = static_cast<int>(o.circles.size() + o.segments.size());
  polygon_lipschitz_.assign(o.polygons.size(), -1);  // -1: not checked yet
  for (std::size_t k = 0; k < links_.size(); ++k) {
    const TebObstacleLink& l = links_[k];
    const Vec2& p = link_poses_[static_cast<std::size_t>(l.pose)];
    double d0 = -std::numeric_limits<double>::infinity();
    if (l.obstacle < static_cast<int>(o.circles.size())) {  // as add_circle_obstacle_edge computes it
      d0 = offset_distance(p - link_circles_[k].center, link_circles_[k].radius).distance() - robot_.radius;
    } else {  // as add_obstacle_edge computes it
      signed char lipschitz = 1;
      if (l.obstacle >= first_polygon) {
        signed char& known = polygon_lipschitz_[static_cast<std::size_t>(l.obstacle - first_polygon)];
        if (known < 0)
          known = polygon_distance_is_lipschitz(o.polygons[static_cast<std::size_t>(l.obstacle - first_polygon)].vertices,
                                                kPruneSlack)
                      ? 1
                      : 0;
        lipschitz = known;
      }
      if (lipschitz) d0 = static_obstacle_offset(o, l.obstacle, p).distance() - robot_.radius;
    }
    link_margins_.push_back(d0 - obstacle_row_reach(teb_, l) - kPruneSlack);
    any_margin_ = any_margin_ || link_margins_.back() >= 0.0;
  }
}

void TebOptimizer::add_terms(const Band& band, const TebProblem& problem, double multiplier, TebRows& rows) const {
  TebEdgeContext& c = context_;
  c.set_params(teb_, robot_);
  c.prepare(band);
  const int n = c.n();
  for (int j = 0; j + 1 < n; ++j) {
    if (rows.stopped()) return;
    add_time_optimal_edge(c, j, rows);
    add_velocity_edge(c, j, rows);
    add_kinematics_edge(c, j, rows);
  }
  for (int j = 0; j + 2 < n; ++j) {
    if (rows.stopped()) return;
    add_acceleration_edge(c, j, rows);
  }
  add_acceleration_end_edge(c, 0, problem.start_v, problem.start_omega, 1.0, rows);
  add_acceleration_end_edge(c, n - 2, 0.0, 0.0, -1.0, rows);
  if (problem.obstacles) {
    const int circles = static_cast<int>(problem.obstacles->circles.size());
    const bool skips = any_margin_;
    moves_.resize(static_cast<std::size_t>(n));
    for (int i = 0; skips && i < n; ++i)
      moves_[static_cast<std::size_t>(i)] =
          (band.poses[static_cast<std::size_t>(i)].position() - link_poses_[static_cast<std::size_t>(i)]).norm();
    for (std::size_t k = 0; k < links_.size(); ++k) {
      if (rows.stopped()) return;
      const TebObstacleLink& l = links_[k];
      if (skips && moves_[static_cast<std::size_t>(l.pose)] <= link_margins_[k]) continue;  // provably no row
      if (l.obstacle < circles)
        add_circle_obstacle_edge(c, link_circles_[k], l, multiplier, rows);
      else
        add_obstacle_edge(c, *problem.obstacles, l, multiplier, rows);
    }
  }
  for (const ViaLink& v : vias_) add_via_point_edge(c, v.pose, v.point, rows);
}

namespace {

void apply_step(Band& band, const std::vector<double>& dx) {
  const int n = static_cast<int>(band.size());
  for (int i = 1; i + 1 < n; ++i) {
    BandPose& p = band.poses[static_cast<std::size_t>(i)];
    p.x += dx[static_cast<std::size_t>(4 * i - 3)];
    p.y += dx[static_cast<std::size_t>(4 * i - 2)];
    p.theta = wrap_angle(p.theta + dx[static_cast<std::size_t>(4 * i - 1)]);
  }
  for (int j = 0; j + 1 < n; ++j) {
    double& dt = band.dts[static_cast<std::size_t>(j)];
    dt = std::max(dt + dx[static_cast<std::size_t>(4 * j)], 0.01);  // keep dT positive
  }
}

}  // namespace

TebOptimizeStats TebOptimizer::optimize(Band& band, const TebProblem& problem, int outer_iterations) {
  const int n_outer = outer_iterations < 0 ? teb_.no_outer_iterations : outer_iterations;
  TebOptimizeStats stats;
  double multiplier = 1.0;
  Band trial;
  std::vector<double> step;
  double lambda = -1.0, nu = 2.0;  // damping carries over the outer loops
  for (int outer = 0; outer < n_outer; ++outer) {
    auto_resize(band, teb_);
    build_links(band, problem);
    const int n_vars = 4 * static_cast<int>(band.size()) - 7;
    for (int inner = 0; inner < teb_.no_inner_iterations; ++inner) {
      hessian_.assign(static_cast<std::size_t>(n_vars * kStride), 0.0);
      gradient_.assign(static_cast<std::size_t>(n_vars), 0.0);
      TebRows lin;
      lin.n_vars = n_vars;
      lin.hessian = hessian_.data();
      lin.gradient = gradient_.data();
      add_terms(band, problem, multiplier, lin);
      ++stats.iterations;
      const double cost = lin.cost;
      stats.final_cost = cost;
      if (lambda < 0.0) {  // g2o: lambda0 = tau * max diag(H), tau = 1e-5
        double max_diag = 0.0;
        for (int i = 0; i < n_vars; ++i) max_diag = std::max(max_diag, hessian_[static_cast<std::size_t>(i * kStride)]);
        lambda = kLambdaTau * std::max(max_diag, 1e-9);
      }
      bool accepted = false;
      double new_cost = cost;
      for (int attempt = 0; attempt < 5 && !accepted; ++attempt) {
        damped_ = hessian_;
        std::vector<double>& H = damped_;
        for (int i = 0; i < n_vars; ++i) H[static_cast<std::size_t>(i * kStride)] += lambda;
        step.assign(gradient_.begin(), gradient_.end());
        for (double& s : step) s = -s;
        ++stats.solves;
        if (!banded_cholesky_solve(H, n_vars, step, row_ends_)) {
          lambda *= nu;
          nu *= 2.0;
          continue;
        }
        trial = band;
        apply_step(trial, step);
        TebRows ev;
        ev.n_vars = n_vars;
        ev.cost_limit = cost;  // a trial costing as much is rejected: its full cost is not needed
        add_terms(trial, problem, multiplier, ev);
        new_cost = ev.cost;
        double predicted = 0.0;  // step . (lambda step - g)
        for (int i = 0; i < n_vars; ++i)
          predicted += step[static_cast<std::size_t>(i)] *
                       (lambda * step[static_cast<std::size_t>(i)] - gradient_[static_cast<std::size_t>(i)]);
        const double rho = (cost - new_cost) / std::max(predicted, 1e-300);
        if (std::isfinite(new_cost) && new_cost < cost && rho > 0.0) {
          std::swap(band, trial);  // trial is overwritten before its next use
          const double t = 2.0 * rho - 1.0;
          lambda *= std::max(1.0 / 3.0, 1.0 - t * t * t);
          nu = 2.0;
          accepted = true;
        } else {
          lambda *= nu;
          nu *= 2.0;
        }
      }
      if (!accepted) break;
      stats.final_cost = new_cost;
      if (cost - new_cost < teb_.convergence_rel_tol * cost) break;  // converged
    }
    multiplier *= teb_.weight_adapt_factor;
  }
  return stats;
}

TebCost TebOptimizer::evaluate_cost(const Band& band, const TebProblem& problem) {
  build_links(band, problem);
  TebCost split;
  TebRows acc;
  acc.n_vars = 4 * static_cast<int>(band.size()) - 7;
  acc.split = &split;
  add_terms(band, problem, 1.0, acc);
  return split;
}

void TebOptimizer::residuals_and_jacobian(const Band& band, const TebProblem& problem, std::vector<double>& r,
                                          std::vector<std::vector<double>>& jac) {
  build_links(band, problem);
  r.clear();
  jac.clear();
  TebRows acc;
  acc.n_vars = 4 * static_cast<int>(band.size()) - 7;
  acc.r_out = &r;
  acc.j_out = &jac;
  add_terms(band, problem, 1.0, acc);
}

}  // namespace sidestep::planner
