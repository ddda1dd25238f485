#include "planner/teb_edges.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstring>

namespace sidestep::planner {

namespace {

constexpr int kStride = kTebBandwidth + 1;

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

TebSegmentVelocity segment_velocity(const BandPose& a, const BandPose& b, double dt, double cos_a, double sin_a) {
  TebSegmentVelocity s;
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

/// An edge's variables, ascending (teb_edges.hpp's numbering).
template <int N>
struct EdgeVars {
  int idx[N];
};

/// Poses j .. j+P-1 with the dT between them (pose j+p at 4 p .. 4 p + 2, dT_{j+p} at 4 p + 3),
/// numbered by TebEdgeContext::pose_var and dt_var (the fixed first and last poses -1).
template <int P>
EdgeVars<4 * P - 1> consecutive_vars(const TebEdgeContext& c, int j) {
  EdgeVars<4 * P - 1> v;
  for (int p = 0; p < P; ++p) {
    for (int k = 0; k < 3; ++k) v.idx[4 * p + k] = c.pose_var(j + p, k);
    if (p + 1 < P) v.idx[4 * p + 3] = TebEdgeContext::dt_var(j + p);
  }
  return v;
}

/// An edge's variable list as a callable that builds it with `build` when first called: once
/// per edge and only when it adds a row (most penalties are inactive).
template <int N, class Build>
auto lazy_vars(Build build) {
  return [build, vars = EdgeVars<N>{}, built = false]() mutable -> const int(&)[N] {
    if (!built) vars = build();
    built = true;
    return vars.idx;
  };
}

/// Pose j, dT_j, pose j+1: EdgeVelocity and EdgeAcceleration(Start/Goal) (and EdgeKinematics,
/// whose rows do not depend on dT_j).
EdgeVars<7> segment_vars(const TebEdgeContext& c, int j) { return consecutive_vars<2>(c, j); }

/// Pose j, dT_j, pose j+1, dT_j+1, pose j+2: EdgeAcceleration.
EdgeVars<11> two_segment_vars(const TebEdgeContext& c, int j) { return consecutive_vars<3>(c, j); }

}  // namespace

void TebRows::add_cost(TebTermCategory category, double r) {
  cost += r * r;
  if (split)
    (category == TebTermCategory::time ? split->time
                                       : category == TebTermCategory::obstacle ? split->obstacle : split->other) +=
        r * r;
}

void TebRows::row(TebTermCategory category, double r, const int* idx, const double* J, int n) {
  add_cost(category, r);
  if (r_out) {
    r_out->push_back(r);
    std::vector<double> dense(static_cast<std::size_t>(n_vars), 0.0);
    for (int a = 0; a < n; ++a)
      if (idx[a] >= 0) dense[static_cast<std::size_t>(idx[a])] += J[a];
    j_out->push_back(std::move(dense));
  }
  if (!hessian) return;
  // Only free variables with a nonzero derivative take part: gathered once, so the pair loop
  // runs over them alone (each entry still gets the one product it got before).
  int vars[kMaxRowEntries];
  double d[kMaxRowEntries];
  int m = 0;
  for (int a = 0; a < n; ++a) {
    if (idx[a] < 0 || J[a] == 0.0) continue;
    assert(m == 0 || idx[a] > vars[m - 1]);
    vars[m] = idx[a];
    d[m++] = J[a];
  }
  for (int a = 0; a < m; ++a) {  // idx ascending: the upper triangle is b >= a
    const int ia = vars[a];
    gradient[ia] += d[a] * r;
    double* h = hessian + ia * kStride - ia;  // h[ib] = H(ia, ib)
    for (int b = a; b < m; ++b) h[vars[b]] += d[a] * d[b];
  }
}

void TebEdgeContext::set_params(const TebParams& t, const RobotLimits& r, double obstacle_multiplier) {
  teb = &t;
  robot = &r;
  sw_time = std::sqrt(t.weight_optimaltime);
  sw_v = std::sqrt(t.weight_max_vel_x);
  sw_w = std::sqrt(t.weight_max_vel_theta);
  sw_a = std::sqrt(t.weight_acc_lim_x);
  sw_al = std::sqrt(t.weight_acc_lim_theta);
  sw_nh = std::sqrt(t.weight_kinematics_nh);
  sw_fd = std::sqrt(t.weight_kinematics_forward_drive);
  sw_via = std::sqrt(t.weight_viapoint);
  sw_obstacle = std::sqrt(t.weight_obstacle * obstacle_multiplier);
  sw_dynamic_obstacle = std::sqrt(t.weight_dynamic_obstacle * obstacle_multiplier);
  sw_inflation = std::sqrt(t.weight_inflation);
  sw_dynamic_inflation = std::sqrt(t.weight_dynamic_obstacle_inflation);
}

namespace {
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
}  // namespace

void TebEdgeContext::prepare(const Band& b) {
  band = &b;
  if (same_bits(b.poses, prepared_poses_) && same_bits(b.dts, prepared_dts_)) return;
  prepared_poses_ = b.poses;
  prepared_dts_ = b.dts;
  const int count = n();
  cosines.resize(static_cast<std::size_t>(count));
  sines.resize(static_cast<std::size_t>(count));
  segments.resize(static_cast<std::size_t>(count - 1));
  for (int i = 0; i < count; ++i) {
    cosines[static_cast<std::size_t>(i)] = std::cos(b.poses[static_cast<std::size_t>(i)].theta);
    sines[static_cast<std::size_t>(i)] = std::sin(b.poses[static_cast<std::size_t>(i)].theta);
  }
  for (int j = 0; j + 1 < count; ++j)
    segments[static_cast<std::size_t>(j)] =
        segment_velocity(b.poses[static_cast<std::size_t>(j)], b.poses[static_cast<std::size_t>(j + 1)],
                         b.dts[static_cast<std::size_t>(j)], cosines[static_cast<std::size_t>(j)],
                         sines[static_cast<std::size_t>(j)]);
}

void add_time_optimal_edge(const TebEdgeContext& c, int j, TebRows& rows) {
  const double sw = c.sw_time;
  const int idx[1] = {TebEdgeContext::dt_var(j)};
  rows.row_at<0>(TebTermCategory::time, sw * c.band->dts[static_cast<std::size_t>(j)], idx,
                 [&] { return std::array<double, 1>{sw}; });
}

void add_velocity_edge(const TebEdgeContext& c, int j, TebRows& rows) {
  const TebSegmentVelocity& s = c.segments[static_cast<std::size_t>(j)];
  const double eps = c.teb->penalty_epsilon;
  const double sw_v = c.sw_v, sw_w = c.sw_w;
  auto idx = lazy_vars<7>([&] { return segment_vars(c, j); });
  double val, slope;
  penalty_interval(s.v, -c.robot->max_v_backwards, c.robot->max_v, eps, val, slope);
  if (val != 0.0) {
    const double k = sw_v * slope;
    rows.row_at<0, 1, 3, 4, 5>(TebTermCategory::other, sw_v * val, idx(), [&] {
      return std::array<double, 7>{k * s.dv_dx1, k * s.dv_dy1, 0.0, k * s.dv_ddt, k * s.dv_dx2, k * s.dv_dy2, 0.0};
    });
  }
  penalty_interval(s.omega, -c.robot->max_omega, c.robot->max_omega, eps, val, slope);
  if (val != 0.0) {
    const double k = sw_w * slope;
    rows.row_at<2, 3, 6>(TebTermCategory::other, sw_w * val, idx(), [&] {
      return std::array<double, 7>{0.0, 0.0, k * s.dw_dth1, k * s.dw_ddt, 0.0, 0.0, k * s.dw_dth2};
    });
  }
}

void add_kinematics_edge(const TebEdgeContext& c, int j, TebRows& rows) {
  const double sw_nh = c.sw_nh, sw_fd = c.sw_fd;
  const BandPose& a = c.band->poses[static_cast<std::size_t>(j)];
  const BandPose& b = c.band->poses[static_cast<std::size_t>(j + 1)];
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double c1 = c.cosines[static_cast<std::size_t>(j)], s1 = c.sines[static_cast<std::size_t>(j)];
  const double c2 = c.cosines[static_cast<std::size_t>(j + 1)], s2 = c.sines[static_cast<std::size_t>(j + 1)];
  const double cs = c1 + c2, ss = s1 + s2;
  const EdgeVars<7> vars = segment_vars(c, j);  // dT_j (position 3) has a zero derivative
  const auto& idx = vars.idx;
  const double e = cs * dy - ss * dx;  // upstream |e|; same squared cost
  rows.row_at<0, 1, 2, 4, 5, 6>(TebTermCategory::other, sw_nh * e, idx, [&] {
    return std::array<double, 7>{sw_nh * ss,  -sw_nh * cs, sw_nh * (-s1 * dy - c1 * dx), 0.0,
                                 -sw_nh * ss, sw_nh * cs,  sw_nh * (-s2 * dy - c2 * dx)};
  });
  const double proj = c1 * dx + s1 * dy;
  if (proj < 0.0) {  // penaltyBoundFromBelow(proj, 0, 0) = -proj
    rows.row_at<0, 1, 2, 4, 5>(TebTermCategory::other, -sw_fd * proj, idx, [&] {
      return std::array<double, 7>{sw_fd * c1,  sw_fd * s1,  -sw_fd * (-s1 * dx + c1 * dy), 0.0,
                                   -sw_fd * c1, -sw_fd * s1, 0.0};
    });
  }
}

void add_acceleration_edge(const TebEdgeContext& c, int j, TebRows& rows) {
  const TebSegmentVelocity& s1 = c.segments[static_cast<std::size_t>(j)];
  const TebSegmentVelocity& s2 = c.segments[static_cast<std::size_t>(j + 1)];
  const double eps = c.teb->penalty_epsilon;
  const double sw_a = c.sw_a, sw_al = c.sw_al;
  const double T = c.band->dts[static_cast<std::size_t>(j)] + c.band->dts[static_cast<std::size_t>(j + 1)];
  const double a = 2.0 * (s2.v - s1.v) / T;
  auto idx = lazy_vars<11>([&] { return two_segment_vars(c, j); });
  double val, slope;
  penalty_interval(a, -c.robot->acc_v, c.robot->acc_v, eps, val, slope);
  if (val != 0.0) {
    const double k = sw_a * slope, q = 2.0 / T;
    rows.row_at<0, 1, 3, 4, 5, 7, 8, 9>(TebTermCategory::other, sw_a * val, idx(), [&] {
      return std::array<double, 11>{k * -q * s1.dv_dx1, k * -q * s1.dv_dy1, 0.0, k * (-q * s1.dv_ddt - a / T),
                                    k * (-q * s1.dv_dx2 + q * s2.dv_dx1), k * (-q * s1.dv_dy2 + q * s2.dv_dy1), 0.0,
                                    k * (q * s2.dv_ddt - a / T), k * q * s2.dv_dx2, k * q * s2.dv_dy2, 0.0};
    });
  }
  const double al = 2.0 * (s2.omega - s1.omega) / T;
  penalty_interval(al, -c.robot->acc_omega, c.robot->acc_omega, eps, val, slope);
  if (val != 0.0) {
    const double k = sw_al * slope, q = 2.0 / T;
    rows.row_at<2, 3, 6, 7, 10>(TebTermCategory::other, sw_al * val, idx(), [&] {
      return std::array<double, 11>{0.0, 0.0, k * -q * s1.dw_dth1, k * (-q * s1.dw_ddt - al / T),
                                    0.0, 0.0, k * (-q * s1.dw_dth2 + q * s2.dw_dth1), k * (q * s2.dw_ddt - al / T),
                                    0.0, 0.0, k * q * s2.dw_dth2};
    });
  }
}

void add_acceleration_end_edge(const TebEdgeContext& c, int j, double v_from, double w_from, double sign,
                               TebRows& rows) {
  const TebSegmentVelocity& s = c.segments[static_cast<std::size_t>(j)];
  const double eps = c.teb->penalty_epsilon;
  const double sw_a = c.sw_a, sw_al = c.sw_al;
  const double dt = c.band->dts[static_cast<std::size_t>(j)];
  auto idx = lazy_vars<7>([&] { return segment_vars(c, j); });
  // start: a = (v - v0)/dt ; goal: a = (0 - v)/dt = sign * (v - 0)/dt with sign -1.
  const double a = sign * (s.v - v_from) / dt;
  double val, slope;
  penalty_interval(a, -c.robot->acc_v, c.robot->acc_v, eps, val, slope);
  if (val != 0.0) {
    const double k = sw_a * slope * sign / dt;
    rows.row_at<0, 1, 3, 4, 5>(TebTermCategory::other, sw_a * val, idx(), [&] {
      return std::array<double, 7>{k * s.dv_dx1, k * s.dv_dy1, 0.0, k * s.dv_ddt - sw_a * slope * a / dt,
                                   k * s.dv_dx2, k * s.dv_dy2, 0.0};
    });
  }
  const double al = sign * (s.omega - w_from) / dt;
  penalty_interval(al, -c.robot->acc_omega, c.robot->acc_omega, eps, val, slope);
  if (val != 0.0) {
    const double k = sw_al * slope * sign / dt;
    rows.row_at<2, 3, 6>(TebTermCategory::other, sw_al * val, idx(), [&] {
      return std::array<double, 7>{0.0, 0.0, k * s.dw_dth1, k * s.dw_ddt - sw_al * slope * al / dt,
                                   0.0, 0.0, k * s.dw_dth2};
    });
  }
}

// flatten: the edges are inlined into the loop (one call per band, not three per segment).
[[gnu::flatten]] bool add_segment_edges(const TebEdgeContext& c, TebRows& rows) {
  for (int j = 0; j + 1 < c.n(); ++j) {
    if (rows.stopped()) return false;
    add_time_optimal_edge(c, j, rows);
    add_velocity_edge(c, j, rows);
    add_kinematics_edge(c, j, rows);
  }
  return true;
}

[[gnu::flatten]] bool add_acceleration_edges(const TebEdgeContext& c, TebRows& rows) {
  for (int j = 0; j + 2 < c.n(); ++j) {
    if (rows.stopped()) return false;
    add_acceleration_edge(c, j, rows);
  }
  return true;
}

int flat_obstacle_count(const ObstacleSet& o) {
  return static_cast<int>(o.circles.size() + o.segments.size() + o.polygons.size());
}

namespace {
double link_inflation_dist(const TebParams& teb, const TebObstacleLink& l) {
  return l.dynamic ? teb.dynamic_obstacle_inflation_dist : teb.inflation_dist;
}
}  // namespace

double obstacle_row_reach(const TebParams& teb, const TebObstacleLink& l) {
  return std::max(l.min_dist + teb.penalty_epsilon, link_inflation_dist(teb, l));
}

namespace {
/// The rows of one link whose obstacle lies `distance` from the pose; gradient() gives
/// d(distance)/d(pose), asked for only when a row's Jacobian is wanted (once for both rows).
template <class Gradient>
void obstacle_rows(const TebEdgeContext& c, const TebObstacleLink& l, double distance, Gradient gradient,
                   TebRows& rows) {
  const TebParams& teb = *c.teb;
  const double d = distance - c.robot->radius;
  const double infl = link_inflation_dist(teb, l);
  const int idx[2] = {c.pose_var(l.pose, 0), c.pose_var(l.pose, 1)};
  const double eps = teb.penalty_epsilon;
  Vec2 g;
  bool have_g = false;
  auto g_once = [&]() -> const Vec2& {
    if (!have_g) g = gradient();
    have_g = true;
    return g;
  };
  if (d < l.min_dist + eps) {
    const double sw = l.dynamic ? c.sw_dynamic_obstacle : c.sw_obstacle;
    rows.row_at<0, 1>(TebTermCategory::obstacle, sw * (l.min_dist + eps - d), idx, [&] {
      return std::array<double, 2>{-sw * g_once().x(), -sw * g_once().y()};
    });
  }
  if (d < infl) {
    const double sw = l.dynamic ? c.sw_dynamic_inflation : c.sw_inflation;
    rows.row_at<0, 1>(TebTermCategory::obstacle, sw * (infl - d), idx, [&] {
      return std::array<double, 2>{-sw * g_once().x(), -sw * g_once().y()};
    });
  }
}
}  // namespace

void add_circle_obstacle_edge(const TebEdgeContext& c, const PredictedCircle& circle, const TebObstacleLink& l,
                              TebRows& rows) {
  // distance_to_circle, with the gradient built only when a row needs it.
  const OffsetDistance o =
      offset_distance(c.band->poses[static_cast<std::size_t>(l.pose)].position() - circle.center, circle.radius);
  obstacle_rows(c, l, o.distance(), [&] { return o.gradient(); }, rows);
}

void add_obstacle_edge(const TebEdgeContext& c, const ObstacleSet& obstacles, const TebObstacleLink& l,
                       TebRows& rows) {
  const TebParams& teb = *c.teb;
  if (l.obstacle < static_cast<int>(obstacles.circles.size())) {
    add_circle_obstacle_edge(c,
                             predicted_circle(obstacles.circles[static_cast<std::size_t>(l.obstacle)], l.t, l.dynamic,
                                              teb.dynamic_obstacle_uncertainty_growth,
                                              teb.dynamic_obstacle_uncertainty_max),
                             l, rows);
    return;
  }
  const ObstacleOffset o =
      static_obstacle_offset(obstacles, l.obstacle, c.band->poses[static_cast<std::size_t>(l.pose)].position());
  obstacle_rows(c, l, o.distance(), [&] { return o.gradient(); }, rows);
}

void add_via_point_edge(const TebEdgeContext& c, int pose, const Vec2& point, TebRows& rows) {
  const double sw = c.sw_via;
  const BandPose& p = c.band->poses[static_cast<std::size_t>(pose)];
  const int ix[1] = {c.pose_var(pose, 0)};
  const int iy[1] = {c.pose_var(pose, 1)};
  const double J[1] = {sw};
  rows.row(TebTermCategory::other, sw * (p.x - point.x()), ix, J, 1);
  rows.row(TebTermCategory::other, sw * (p.y - point.y()), iy, J, 1);
}

}  // namespace sidestep::planner
