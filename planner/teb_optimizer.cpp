#include "planner/teb_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/distance.hpp"

namespace sidestep::planner {

namespace {

constexpr int kBandwidth = 10;  // acceleration terms span pose j .. pose j+2
constexpr int kStride = kBandwidth + 1;
constexpr double kLambdaTau = 1e-3;  // g2o uses 1e-5; 1e-3 halves the rejected first steps here
enum Category { kTime = 0, kObstacle = 1, kOther = 2 };

/// teb penaltyBoundToInterval(var, a, b, eps) and its derivative d/dvar.
inline void penalty_interval(double var, double lo, double hi, double eps, double& value, double& slope) {
  if (var < lo + eps) {
    value = lo + eps - var;
    slope = -1.0;
  } else if (var > hi - eps) {
    value = var - (hi - eps);
    slope = 1.0;
  } else {
    value = 0.0;
    slope = 0.0;
  }
}

using SegmentVelocity = TebSegmentVelocity;

SegmentVelocity segment_velocity(const BandPose& a, const BandPose& b, double dt, double cos_a, double sin_a) {
  SegmentVelocity s;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double dist = std::sqrt(dx * dx + dy * dy);
  // Direction sign: forward when the displacement projects positively on a's heading
  // (upstream uses a steep sigmoid of the same projection).
  const double sign = (dx * cos_a + dy * sin_a) >= 0.0 ? 1.0 : -1.0;
  s.v = sign * dist / dt;
  if (dist > 1e-9) {
    const double k = sign / (dist * dt);
    s.dv_dx2 = k * dx;
    s.dv_dy2 = k * dy;
    s.dv_dx1 = -s.dv_dx2;
    s.dv_dy1 = -s.dv_dy2;
  }
  s.dv_ddt = -s.v / dt;
  s.omega = wrap_angle(b.theta - a.theta) / dt;
  s.dw_dth2 = 1.0 / dt;
  s.dw_dth1 = -1.0 / dt;
  s.dw_ddt = -s.omega / dt;
  return s;
}

int flat_obstacle_count(const ObstacleSet& o) {
  return static_cast<int>(o.circles.size() + o.segments.size() + o.polygons.size());
}

bool is_dynamic_circle(const ObstacleSet& o, int idx, bool include_dynamic) {
  return include_dynamic && idx < static_cast<int>(o.circles.size()) && o.circles[idx].dynamic;
}

/// Distance from the robot centre p to flat obstacle idx at time t (dynamic circles moved).
/// growth: [m/s] a dynamic circle's radius grows by growth * t, at most by max_growth [m]
/// (dynamic_obstacle_uncertainty_growth, dynamic_obstacle_uncertainty_max).
PointDistance flat_obstacle_distance(const ObstacleSet& o, int idx, const Vec2& p, double t, bool dynamic,
                                     double growth = 0.0, double max_growth = 0.0) {
  const int nc = static_cast<int>(o.circles.size());
  const int ns = static_cast<int>(o.segments.size());
  if (idx < nc) {
    const CircleObstacle& c = o.circles[idx];
    if (!dynamic) return distance_to_circle(p, c.center, c.radius);
    return distance_to_circle(p, c.center + c.velocity * t, c.radius + std::min(growth * std::max(t, 0.0), max_growth));
  }
  if (idx < nc + ns) {
    const SegmentObstacle& s = o.segments[idx - nc];
    return distance_to_segment(p, s.first_point, s.last_point);
  }
  return distance_to_polygon(p, o.polygons[idx - nc - ns].vertices);
}

}  // namespace

struct TebOptimizer::Accum {
  int n_vars = 0;
  double* hessian = nullptr;   // null: cost only
  double* gradient = nullptr;
  double cost = 0.0;
  TebCost* split = nullptr;
  std::vector<double>* r_out = nullptr;
  std::vector<std::vector<double>>* j_out = nullptr;

  void row(int category, double r, const int* idx, const double* J, int n) {
    cost += r * r;
    if (split) (category == kTime ? split->time : category == kObstacle ? split->obstacle : split->other) += r * r;
    if (r_out) {
      r_out->push_back(r);
      std::vector<double> dense(static_cast<std::size_t>(n_vars), 0.0);
      for (int a = 0; a < n; ++a)
        if (idx[a] >= 0) dense[static_cast<std::size_t>(idx[a])] += J[a];
      j_out->push_back(std::move(dense));
    }
    if (!hessian) return;
    for (int a = 0; a < n; ++a) {
      const int ia = idx[a];
      if (ia < 0 || J[a] == 0.0) continue;
      gradient[ia] += J[a] * r;
      for (int b = 0; b < n; ++b) {
        const int ib = idx[b];
        if (ib < ia || J[b] == 0.0) continue;
        hessian[ia * kStride + (ib - ia)] += J[a] * J[b];
      }
    }
  }
};

void TebOptimizer::build_links(const Band& band, const TebProblem& problem) {
  links_.clear();
  vias_.clear();
  const int n = static_cast<int>(band.size());
  const std::vector<double> times = band.pose_times();
  const double min_d = teb_.min_obstacle_dist;
  const double force_d = teb_.obstacle_association_force_inclusion_factor * min_d;
  const double cutoff_d = teb_.obstacle_association_cutoff_factor * min_d;
  if (problem.obstacles) {
    const ObstacleSet& o = *problem.obstacles;
    const int m = flat_obstacle_count(o);
    for (int i = 1; i + 1 < n; ++i) {
      const BandPose& pose = band.poses[static_cast<std::size_t>(i)];
      const Vec2 p = pose.position();
      const Vec2 heading(std::cos(pose.theta), std::sin(pose.theta));
      int left = -1, right = -1;
      double left_d = std::numeric_limits<double>::infinity(), right_d = left_d;
      // Nearest static clearance on each side over every obstacle within the cutoff (the
      // passage this pose is in), for narrow_passage_min_dist.
      double near_left = left_d, near_right = left_d;
      const std::size_t first_static = links_.size();
      for (int k = 0; k < m; ++k) {
        if (is_dynamic_circle(o, k, teb_.include_dynamic_obstacles)) {
          // EdgeDynamicObstacle: every pose against every dynamic obstacle at t_i
          // (skipped only when far beyond any penalty's reach).
          const double t = times[static_cast<std::size_t>(i)];
          const double d = flat_obstacle_distance(o, k, p, t, true, teb_.dynamic_obstacle_uncertainty_growth,
                                                      teb_.dynamic_obstacle_uncertainty_max).distance -
                           robot_.radius;
          if (d < std::max(cutoff_d, teb_.dynamic_obstacle_inflation_dist) + 1.0)
            links_.push_back({i, k, t, true, min_d});
          continue;
        }
        const PointDistance pd = flat_obstacle_distance(o, k, p, 0.0, false);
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

void TebOptimizer::add_terms(const Band& band, const TebProblem& problem, double multiplier, Accum& acc) const {
  const int n = static_cast<int>(band.size());
  auto pose_var = [n](int i, int c) { return (i <= 0 || i >= n - 1) ? -1 : 4 * i - 3 + c; };
  auto dt_var = [](int j) { return 4 * j; };
  const double eps = teb_.penalty_epsilon;
  const double sw_time = std::sqrt(teb_.weight_optimaltime);
  const double sw_v = std::sqrt(teb_.weight_max_vel_x), sw_w = std::sqrt(teb_.weight_max_vel_theta);
  const double sw_a = std::sqrt(teb_.weight_acc_lim_x), sw_al = std::sqrt(teb_.weight_acc_lim_theta);
  const double sw_nh = std::sqrt(teb_.weight_kinematics_nh);
  const double sw_fd = std::sqrt(teb_.weight_kinematics_forward_drive);

  std::vector<SegmentVelocity>& seg = seg_scratch_;
  std::vector<double>& cosines = cos_scratch_;
  std::vector<double>& sines = sin_scratch_;
  seg.resize(static_cast<std::size_t>(n - 1));
  cosines.resize(static_cast<std::size_t>(n));
  sines.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    cosines[static_cast<std::size_t>(i)] = std::cos(band.poses[static_cast<std::size_t>(i)].theta);
    sines[static_cast<std::size_t>(i)] = std::sin(band.poses[static_cast<std::size_t>(i)].theta);
  }
  for (int j = 0; j + 1 < n; ++j)
    seg[static_cast<std::size_t>(j)] =
        segment_velocity(band.poses[static_cast<std::size_t>(j)], band.poses[static_cast<std::size_t>(j + 1)],
                         band.dts[static_cast<std::size_t>(j)], cosines[static_cast<std::size_t>(j)],
                         sines[static_cast<std::size_t>(j)]);
  for (int j = 0; j + 1 < n; ++j) {
    const SegmentVelocity& s = seg[static_cast<std::size_t>(j)];
    const double dt = band.dts[static_cast<std::size_t>(j)];
    // EdgeTimeOptimal: r = dT.
    {
      const int idx[1] = {dt_var(j)};
      const double J[1] = {sw_time};
      acc.row(kTime, sw_time * dt, idx, J, 1);
    }
    // EdgeVelocity.
    {
      const int idx[7] = {pose_var(j, 0), pose_var(j, 1), pose_var(j, 2), dt_var(j),
                          pose_var(j + 1, 0), pose_var(j + 1, 1), pose_var(j + 1, 2)};
      double val, slope;
      penalty_interval(s.v, -robot_.max_v_backwards, robot_.max_v, eps, val, slope);
      if (val != 0.0) {
        const double k = sw_v * slope;
        const double J[7] = {k * s.dv_dx1, k * s.dv_dy1, 0.0, k * s.dv_ddt, k * s.dv_dx2, k * s.dv_dy2, 0.0};
        acc.row(kOther, sw_v * val, idx, J, 7);
      }
      penalty_interval(s.omega, -robot_.max_omega, robot_.max_omega, eps, val, slope);
      if (val != 0.0) {
        const double k = sw_w * slope;
        const double J[7] = {0.0, 0.0, k * s.dw_dth1, k * s.dw_ddt, 0.0, 0.0, k * s.dw_dth2};
        acc.row(kOther, sw_w * val, idx, J, 7);
      }
    }
    // EdgeKinematicsDiffDrive: non-holonomic constraint and forward-drive preference.
    {
      const BandPose& a = band.poses[static_cast<std::size_t>(j)];
      const BandPose& b = band.poses[static_cast<std::size_t>(j + 1)];
      const double dx = b.x - a.x, dy = b.y - a.y;
      const double c1 = cosines[static_cast<std::size_t>(j)], s1 = sines[static_cast<std::size_t>(j)];
      const double c2 = cosines[static_cast<std::size_t>(j + 1)], s2 = sines[static_cast<std::size_t>(j + 1)];
      const double cs = c1 + c2, ss = s1 + s2;
      const int idx[6] = {pose_var(j, 0), pose_var(j, 1), pose_var(j, 2),
                          pose_var(j + 1, 0), pose_var(j + 1, 1), pose_var(j + 1, 2)};
      const double e = cs * dy - ss * dx;  // upstream |e|; same squared cost
      const double J[6] = {sw_nh * ss, -sw_nh * cs, sw_nh * (-s1 * dy - c1 * dx),
                           -sw_nh * ss, sw_nh * cs, sw_nh * (-s2 * dy - c2 * dx)};
      acc.row(kOther, sw_nh * e, idx, J, 6);
      const double proj = c1 * dx + s1 * dy;
      if (proj < 0.0) {  // penaltyBoundFromBelow(proj, 0, 0) = -proj
        const double Jf[6] = {sw_fd * c1, sw_fd * s1, -sw_fd * (-s1 * dx + c1 * dy), -sw_fd * c1, -sw_fd * s1, 0.0};
        acc.row(kOther, -sw_fd * proj, idx, Jf, 6);
      }
    }
  }
  // EdgeAcceleration between consecutive segments, plus start and goal variants.
  for (int j = 0; j + 2 < n; ++j) {
    const SegmentVelocity& s1 = seg[static_cast<std::size_t>(j)];
    const SegmentVelocity& s2 = seg[static_cast<std::size_t>(j + 1)];
    const double T = band.dts[static_cast<std::size_t>(j)] + band.dts[static_cast<std::size_t>(j + 1)];
    const int idx[11] = {pose_var(j, 0),     pose_var(j, 1),     pose_var(j, 2),     dt_var(j),
                         pose_var(j + 1, 0), pose_var(j + 1, 1), pose_var(j + 1, 2), dt_var(j + 1),
                         pose_var(j + 2, 0), pose_var(j + 2, 1), pose_var(j + 2, 2)};
    const double a = 2.0 * (s2.v - s1.v) / T;
    double val, slope;
    penalty_interval(a, -robot_.acc_v, robot_.acc_v, eps, val, slope);
    if (val != 0.0) {
      const double k = sw_a * slope, q = 2.0 / T;
      const double J[11] = {k * -q * s1.dv_dx1, k * -q * s1.dv_dy1, 0.0, k * (-q * s1.dv_ddt - a / T),
                            k * (-q * s1.dv_dx2 + q * s2.dv_dx1), k * (-q * s1.dv_dy2 + q * s2.dv_dy1), 0.0,
                            k * (q * s2.dv_ddt - a / T), k * q * s2.dv_dx2, k * q * s2.dv_dy2, 0.0};
      acc.row(kOther, sw_a * val, idx, J, 11);
    }
    const double al = 2.0 * (s2.omega - s1.omega) / T;
    penalty_interval(al, -robot_.acc_omega, robot_.acc_omega, eps, val, slope);
    if (val != 0.0) {
      const double k = sw_al * slope, q = 2.0 / T;
      const double J[11] = {0.0, 0.0, k * -q * s1.dw_dth1, k * (-q * s1.dw_ddt - al / T),
                            0.0, 0.0, k * (-q * s1.dw_dth2 + q * s2.dw_dth1), k * (q * s2.dw_ddt - al / T),
                            0.0, 0.0, k * q * s2.dw_dth2};
      acc.row(kOther, sw_al * val, idx, J, 11);
    }
  }
  {  // EdgeAccelerationStart: from the robot's current (v, omega); EdgeAccelerationGoal: to rest.
    struct End { int j; double v_from; double w_from; double sign; };
    const End ends[2] = {{0, problem.start_v, problem.start_omega, 1.0}, {n - 2, 0.0, 0.0, -1.0}};
    for (const End& e : ends) {
      const SegmentVelocity& s = seg[static_cast<std::size_t>(e.j)];
      const double dt = band.dts[static_cast<std::size_t>(e.j)];
      const int idx[7] = {pose_var(e.j, 0), pose_var(e.j, 1), pose_var(e.j, 2), dt_var(e.j),
                          pose_var(e.j + 1, 0), pose_var(e.j + 1, 1), pose_var(e.j + 1, 2)};
      // start: a = (v - v0)/dt ; goal: a = (0 - v)/dt = sign * (v - 0)/dt with sign -1.
      const double a = e.sign * (s.v - e.v_from) / dt;
      double val, slope;
      penalty_interval(a, -robot_.acc_v, robot_.acc_v, eps, val, slope);
      if (val != 0.0) {
        const double k = sw_a * slope * e.sign / dt;
        const double J[7] = {k * s.dv_dx1, k * s.dv_dy1, 0.0, k * s.dv_ddt - sw_a * slope * a / dt,
                             k * s.dv_dx2, k * s.dv_dy2, 0.0};
        acc.row(kOther, sw_a * val, idx, J, 7);
      }
      const double al = e.sign * (s.omega - e.w_from) / dt;
      penalty_interval(al, -robot_.acc_omega, robot_.acc_omega, eps, val, slope);
      if (val != 0.0) {
        const double k = sw_al * slope * e.sign / dt;
        const double J[7] = {0.0, 0.0, k * s.dw_dth1, k * s.dw_ddt - sw_al * slope * al / dt, 0.0, 0.0, k * s.dw_dth2};
        acc.row(kOther, sw_al * val, idx, J, 7);
      }
    }
  }
  // Obstacles (EdgeInflatedObstacle / EdgeDynamicObstacle): clearance of the circular
  // footprint; min distance (+eps) with the adapted weight, inflation with the base weight.
  if (problem.obstacles) {
    const ObstacleSet& o = *problem.obstacles;
    for (const ObstacleLink& l : links_) {
      const BandPose& pose = band.poses[static_cast<std::size_t>(l.pose)];
      const PointDistance pd = flat_obstacle_distance(o, l.obstacle, pose.position(), l.t, l.dynamic,
                                                      teb_.dynamic_obstacle_uncertainty_growth,
                                                      teb_.dynamic_obstacle_uncertainty_max);
      const double d = pd.distance - robot_.radius;
      const double w_min = (l.dynamic ? teb_.weight_dynamic_obstacle : teb_.weight_obstacle) * multiplier;
      const double w_infl = l.dynamic ? teb_.weight_dynamic_obstacle_inflation : teb_.weight_inflation;
      const double infl = l.dynamic ? teb_.dynamic_obstacle_inflation_dist : teb_.inflation_dist;
      const int idx[2] = {pose_var(l.pose, 0), pose_var(l.pose, 1)};
      if (d < l.min_dist + eps) {
        const double sw = std::sqrt(w_min);
        const double J[2] = {-sw * pd.gradient.x(), -sw * pd.gradient.y()};
        acc.row(kObstacle, sw * (l.min_dist + eps - d), idx, J, 2);
      }
      if (d < infl) {
        const double sw = std::sqrt(w_infl);
        const double J[2] = {-sw * pd.gradient.x(), -sw * pd.gradient.y()};
        acc.row(kObstacle, sw * (infl - d), idx, J, 2);
      }
    }
  }
  // EdgeViaPoint: r = p_i - via.
  {
    const double sw = std::sqrt(teb_.weight_viapoint);
    for (const ViaLink& v : vias_) {
      const BandPose& pose = band.poses[static_cast<std::size_t>(v.pose)];
      const int ix[1] = {pose_var(v.pose, 0)};
      const int iy[1] = {pose_var(v.pose, 1)};
      const double J[1] = {sw};
      acc.row(kOther, sw * (pose.x - v.point.x()), ix, J, 1);
      acc.row(kOther, sw * (pose.y - v.point.y()), iy, J, 1);
    }
  }
}

namespace {

/// In-place banded Cholesky H = R^T R (upper band storage, row i holds H(i, i..i+BW)),
/// right-looking so every inner loop runs over contiguous memory, then solves H x = rhs.
bool banded_cholesky_solve(std::vector<double>& H, int n, std::vector<double>& x) {
  double* a = H.data();
  for (int i = 0; i < n; ++i) {
    double* row = a + static_cast<std::ptrdiff_t>(i) * kStride;
    if (!(row[0] > 0.0)) return false;
    const double d = std::sqrt(row[0]);
    row[0] = d;
    const int w = std::min(kBandwidth, n - 1 - i);
    for (int k = 1; k <= w; ++k) row[k] /= d;
    for (int k = 1; k <= w; ++k) {  // H(i+k, i+l) -= R(i, i+k) R(i, i+l), l >= k
      double* target = a + static_cast<std::ptrdiff_t>(i + k) * kStride - k;
      const double rk = row[k];
      for (int l = k; l <= w; ++l) target[l] -= rk * row[l];
    }
  }
  double* y = x.data();
  for (int i = 0; i < n; ++i) {  // R^T y = rhs
    const double* row = a + static_cast<std::ptrdiff_t>(i) * kStride;
    y[i] /= row[0];
    const int w = std::min(kBandwidth, n - 1 - i);
    for (int k = 1; k <= w; ++k) y[i + k] -= row[k] * y[i];
  }
  for (int i = n - 1; i >= 0; --i) {  // R x = y
    const double* row = a + static_cast<std::ptrdiff_t>(i) * kStride;
    const int w = std::min(kBandwidth, n - 1 - i);
    double sum = y[i];
    for (int k = 1; k <= w; ++k) sum -= row[k] * y[i + k];
    y[i] = sum / row[0];
  }
  return true;
}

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
      Accum lin;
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
        if (!banded_cholesky_solve(H, n_vars, step)) {
          lambda *= nu;
          nu *= 2.0;
          continue;
        }
        trial = band;
        apply_step(trial, step);
        Accum ev;
        ev.n_vars = n_vars;
        add_terms(trial, problem, multiplier, ev);
        new_cost = ev.cost;
        double predicted = 0.0;  // step . (lambda step - g)
        for (int i = 0; i < n_vars; ++i)
          predicted += step[static_cast<std::size_t>(i)] *
                       (lambda * step[static_cast<std::size_t>(i)] - gradient_[static_cast<std::size_t>(i)]);
        const double rho = (cost - new_cost) / std::max(predicted, 1e-300);
        if (std::isfinite(new_cost) && new_cost < cost && rho > 0.0) {
          band = trial;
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
  Accum acc;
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
  Accum acc;
  acc.n_vars = 4 * static_cast<int>(band.size()) - 7;
  acc.r_out = &r;
  acc.j_out = &jac;
  add_terms(band, problem, 1.0, acc);
}

}  // namespace sidestep::planner
