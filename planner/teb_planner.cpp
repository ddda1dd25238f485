#include "planner/teb_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "planner/distance.hpp"
#include "planner/mover_evasion.hpp"
#include "core/geometry.hpp"

namespace sidestep::planner {

namespace {

constexpr double kMaxHomotopyObstacleExtent = 1.0;  ///< [m] larger obstacles (walls) spawn no classes

/// Arc-length parametrised polyline helpers.
std::vector<double> arc_lengths(const std::vector<Vec2>& path) {
  std::vector<double> s(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) s[i] = s[i - 1] + (path[i] - path[i - 1]).norm();
  return s;
}

Vec2 point_at(const std::vector<Vec2>& path, const std::vector<double>& s, double at) {
  if (at <= 0.0) return path.front();
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (s[i] >= at) {
      const double seg = s[i] - s[i - 1];
      const double u = seg > 1e-12 ? (at - s[i - 1]) / seg : 0.0;
      return path[i - 1] + u * (path[i] - path[i - 1]);
    }
  }
  return path.back();
}

std::vector<Vec2> densify(const std::vector<Vec2>& path, double step) {
  std::vector<Vec2> out{path.front()};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1], b = path[i];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int k = 1; k <= n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  return out;
}

/// Closest point on the polyline: arc length and signed lateral offset (+ left).
void project(const std::vector<Vec2>& path, const std::vector<double>& s, const Vec2& q, double& s_out,
             double& lateral, double& dist) {
  dist = std::numeric_limits<double>::infinity();
  s_out = 0.0;
  lateral = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1], ab = path[i] - path[i - 1];
    const double u = segment_fraction(q, a, path[i]);
    const Vec2 c = a + u * ab;
    const double d = (q - c).norm();
    if (d < dist) {
      dist = d;
      s_out = s[i - 1] + u * (s[i] - s[i - 1]);
      const Vec2 rel = q - a;
      lateral = (ab.x() * rel.y() - ab.y() * rel.x()) >= 0.0 ? d : -d;
    }
  }
}

double cross2(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

/// Segments [a, b] and [c, d] share a point (orientation test; collinear overlap counts).
bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a);
  const double d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
  if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0)))
    return true;
  auto on = [](const Vec2& p, const Vec2& q, const Vec2& r, double o) {  // r on [p, q] given collinear
    return o == 0.0 && std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
  };
  return on(a, b, c, d1) || on(a, b, d, d2) || on(c, d, a, d3) || on(c, d, b, d4);
}

}  // namespace

namespace {
bool edge_crosses_polygon(const Vec2& a, const Vec2& b, const PolygonObstacle& poly) {
  const std::size_t n = poly.vertices.size();
  if (n < 2) return false;
  const std::size_t edges = n == 2 ? 1 : n;  // two vertices: one line; more: closed ring
  for (std::size_t i = 0; i < edges; ++i)
    if (segments_intersect(a, b, poly.vertices[i], poly.vertices[(i + 1) % n])) return true;
  return false;
}
}  // namespace

bool edge_crosses_obstacle(const Vec2& a, const Vec2& b, const ObstacleSet& obstacles) {
  for (const SegmentObstacle& seg : obstacles.segments)
    if (segments_intersect(a, b, seg.first_point, seg.last_point)) return true;
  for (const PolygonObstacle& poly : obstacles.polygons)
    if (edge_crosses_polygon(a, b, poly)) return true;
  return false;
}

bool band_crosses_obstacle(const Band& band, const ObstacleSet& obstacles, std::size_t edge_count) {
  const std::size_t last = std::min(edge_count, band.size() > 0 ? band.size() - 1 : 0);
  if (last == 0) return false;
  const Vec2 start = band.poses.front().position();
  for (std::size_t k = 0; k < last; ++k) {
    const Vec2 a = band.poses[k].position(), b = band.poses[k + 1].position();
    for (const SegmentObstacle& seg : obstacles.segments)
      if (segments_intersect(a, b, seg.first_point, seg.last_point)) return true;
  }
  for (const PolygonObstacle& poly : obstacles.polygons) {
    // A polygon holding the robot (a costmap hull over free space) may be left: not a crossing.
    if (poly.vertices.size() >= 3 && polygon_offset(start, poly.vertices).distance() < 0.0) continue;
    for (std::size_t k = 0; k < last; ++k)
      if (edge_crosses_polygon(band.poses[k].position(), band.poses[k + 1].position(), poly)) return true;
  }
  return false;
}

std::vector<Vec2> lookahead_path(const std::vector<Vec2>& path, const Vec2& position, double lookahead) {
  if (path.empty()) return {};
  if (path.size() == 1) return {position, path.front()};
  // Closest point on the polyline (segments, not just vertices).
  std::size_t seg = 0;
  Vec2 closest = path.front();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1], ab = path[i] - path[i - 1];
    const double u = segment_fraction(position, a, path[i]);
    const Vec2 c = a + u * ab;
    const double d = (c - position).squaredNorm();
    if (d < best) { best = d; closest = c; seg = i; }
  }
  std::vector<Vec2> out{closest};
  double length = 0.0;
  for (std::size_t i = seg; i < path.size(); ++i) {
    const Vec2 from = out.back();
    const double step = (path[i] - from).norm();
    if (length + step > lookahead) {
      const double u = step > 1e-12 ? (lookahead - length) / step : 0.0;
      out.push_back(from + u * (path[i] - from));
      break;
    }
    length += step;
    if (step > 1e-9) out.push_back(path[i]);
  }
  return out;
}

TebPlanner::TebPlanner(const PlannerParams& params) : TebPlanner(params, params.robot) {}

TebPlanner::TebPlanner(const PlannerParams& params, const RobotLimits& robot)
    : params_(params), optimizer_(params.teb, robot) {
  params_.robot = robot;
}

void TebPlanner::reset() {
  candidates_.clear();
  selected_ = -1;
}

void TebPlanner::set_static_map(const OccupancyGrid& map) {
  static_dist_ = capped_distance_field(map, params_.robot.radius + map.resolution);
  static_map_ = map;
  static_map_.occupied.clear();
}

double TebPlanner::static_distance(const Vec2& p) const {
  if (static_map_.width <= 0) return std::numeric_limits<double>::infinity();
  const double fx = (p.x() - static_map_.origin.x()) / static_map_.resolution;
  const double fy = (p.y() - static_map_.origin.y()) / static_map_.resolution;
  if (!(fx >= 0.0 && fy >= 0.0 && fx < static_map_.width && fy < static_map_.height)) return 0.0;
  const std::size_t i = static_cast<std::size_t>(std::floor(fy)) * static_cast<std::size_t>(static_map_.width) +
                        static_cast<std::size_t>(std::floor(fx));
  return static_dist_[i];
}

bool TebPlanner::enters_static_map(const Band& band) const {
  if (static_map_.width <= 0 || band.size() < 2) return false;
  const double limit =
      std::min(params_.robot.radius - static_map_.resolution, static_distance(band.poses.front().position()));
  const double step = 0.5 * static_map_.resolution;
  for (std::size_t k = 0; k + 1 < band.size(); ++k) {
    const Vec2 a = band.poses[k].position(), b = band.poses[k + 1].position();
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int j = 1; j <= n; ++j)
      if (static_distance(a + (b - a) * (static_cast<double>(j) / n)) < limit) return true;
  }
  return false;
}

std::vector<Band> TebPlanner::candidate_bands() const {
  std::vector<Band> out;
  for (const Candidate& c : candidates_) out.push_back(c.band);
  return out;
}

std::vector<TebPlanner::HomotopyPoint> TebPlanner::homotopy_points(const std::vector<Vec2>& path,
                                                                   const ObstacleSet& obstacles) const {
  const TebParams& teb = params_.teb;
  const std::vector<double> s = arc_lengths(path);
  struct Ranked { double s; HomotopyPoint hp; };
  std::vector<Ranked> ranked;
  // Obstacles whose possible points all lie farther from the path's box than the distance
  // cut-off (with a margin far above rounding) would fail the cut-off below: skipped unprojected.
  Vec2 path_lo = path.empty() ? Vec2::Zero() : path.front(), path_hi = path_lo;
  for (const Vec2& p : path) {
    path_lo = path_lo.cwiseMin(p);
    path_hi = path_hi.cwiseMax(p);
  }
  auto beyond_cutoff = [&](const Vec2& lo, const Vec2& hi, double radius) {
    const Vec2 gap = (path_lo - hi).cwiseMax(lo - path_hi).cwiseMax(0.0);
    return gap.norm() > radius + teb.homotopy_obstacle_max_path_dist + 1e-6;
  };
  auto consider = [&](const Vec2& point, double radius) {
    if (radius > kMaxHomotopyObstacleExtent) return;
    if (beyond_cutoff(point, point, radius)) return;
    double sp, lat, dist;
    project(path, s, point, sp, lat, dist);
    if (dist - radius > teb.homotopy_obstacle_max_path_dist) return;
    if (sp <= 1e-9 && path.size() >= 2 && (point - path.front()).dot(path[1] - path.front()) < 0.0) return;  // behind
    ranked.push_back({sp, {point, radius}});
  };
  const double total = s.empty() ? 0.0 : s.back();
  // The robot driving the path at max_v, sampled every 0.1 s (the same for every mover).
  struct Sample { double t; Vec2 robot; };
  std::vector<Sample> drive;
  for (const CircleObstacle& c : obstacles.circles) {
    Vec2 at = c.center;
    if (c.radius > kMaxHomotopyObstacleExtent) continue;  // consider() would drop it
    if (c.dynamic && teb.include_dynamic_obstacles && c.velocity.squaredNorm() > 0.0) {
      if (drive.empty()) {
        const double horizon = total / params_.robot.max_v + 1.0;
        for (double t = 0.0; t <= horizon; t += 0.1) drive.push_back({t, point_at(path, s, params_.robot.max_v * t)});
      }
      // Its predictions c + v t for t in [0, horizon] lie in the box of those two points.
      const Vec2 last = c.center + c.velocity * drive.back().t;
      if (beyond_cutoff(c.center.cwiseMin(last), c.center.cwiseMax(last), c.radius)) continue;
      // Where the robot comes closest to the moving obstacle.
      double best = std::numeric_limits<double>::infinity();
      for (const Sample& sample : drive) {
        const Vec2 o = c.center + c.velocity * sample.t;
        const double d = (sample.robot - o).norm();
        if (d < best) { best = d; at = o; }
      }
    }
    consider(at, c.radius);
  }
  for (const SegmentObstacle& seg : obstacles.segments)
    consider(0.5 * (seg.first_point + seg.last_point), 0.5 * (seg.last_point - seg.first_point).norm());
  for (const PolygonObstacle& poly : obstacles.polygons) {
    if (poly.vertices.empty()) continue;
    Vec2 c = Vec2::Zero();
    for (const Vec2& v : poly.vertices) c += v;
    c /= static_cast<double>(poly.vertices.size());
    double r = 0.0;
    for (const Vec2& v : poly.vertices) r = std::max(r, (v - c).norm());
    consider(c, r);
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const Ranked& a, const Ranked& b) { return a.s < b.s; });
  std::vector<HomotopyPoint> out;
  for (const Ranked& r : ranked) {
    if (static_cast<int>(out.size()) >= teb.homotopy_max_obstacles) break;
    out.push_back(r.hp);
  }
  return out;
}

std::vector<double> TebPlanner::signature(const Band& band, const std::vector<HomotopyPoint>& points) const {
  // Winding angle of the band around each point (an H-signature for point obstacles):
  // bands passing on opposite sides differ by about 2 pi.
  std::vector<double> sig;
  sig.reserve(points.size());
  for (const HomotopyPoint& hp : points) {
    double w = 0.0;
    double prev = std::atan2(band.poses.front().y - hp.point.y(), band.poses.front().x - hp.point.x());
    for (std::size_t k = 1; k < band.size(); ++k) {
      const double a = std::atan2(band.poses[k].y - hp.point.y(), band.poses[k].x - hp.point.x());
      w += wrap_angle(a - prev);
      prev = a;
    }
    sig.push_back(w);
  }
  return sig;
}

namespace {
bool same_class(const std::vector<double>& a, const std::vector<double>& b) {
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::abs(a[k] - b[k]) >= std::numbers::pi) return false;
  return true;
}
}  // namespace

bool TebPlanner::feasible(const Band& band, const ObstacleSet& obstacles) const {
  // Poses 1..K and the midpoints before them, dynamic obstacles at their times. A pose
  // inside an obstacle is accepted only when it is shallower than the robot is now
  // (moving out of an enlarged obstacle margin is allowed, moving deeper never).
  const bool dyn = params_.teb.include_dynamic_obstacles;
  const double r = params_.robot.radius;
  const double now = min_clearance(band.poses.front().position(), r, obstacles, 0.0, dyn);
  const std::size_t k_max = std::min(band.size(), static_cast<std::size_t>(params_.teb.feasibility_check_no_poses) + 1);
  if (params_.teb.reject_obstacle_crossing_bands && k_max >= 1 && !obstacles.segments.empty()) {
    ObstacleSet walls;  // segments only, see reject_obstacle_crossing_bands
    walls.segments = obstacles.segments;
    if (band_crosses_obstacle(band, walls, k_max - 1)) return false;  // an edge through a wall is never drivable
  }
  double t = 0.0;
  for (std::size_t k = 1; k < k_max; ++k) {
    const Vec2 a = band.poses[k - 1].position(), b = band.poses[k].position();
    const double dt = band.dts[k - 1];
    const double c_mid = min_clearance(0.5 * (a + b), r, obstacles, t + 0.5 * dt, dyn);
    t += dt;
    const double c_end = min_clearance(b, r, obstacles, t, dyn);
    for (double c : {c_mid, c_end})
      if (c < 0.0 && c < now) return false;
  }
  return true;
}

VelocityCommand TebPlanner::command_from(const Band& band) const {
  // Upstream getVelocityCommand: pose 0 to pose k, k = control_look_ahead_poses, cut where the
  // summed time reaches dt_ref x k.
  const TebParams& teb = params_.teb;
  std::size_t k = static_cast<std::size_t>(std::clamp<long>(teb.control_look_ahead_poses, 1, static_cast<long>(band.size()) - 1));
  double sum = 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    sum += band.dts[i];
    if (sum >= teb.dt_ref * static_cast<double>(k)) {
      k = i + 1;
      break;
    }
  }
  const BandPose& a = band.poses[0];
  const BandPose& b = band.poses[k];
  const double dt = std::max(sum, 1e-3);
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double sign = (dx * std::cos(a.theta) + dy * std::sin(a.theta)) >= 0.0 ? 1.0 : -1.0;
  VelocityCommand cmd;
  cmd.v = std::clamp(sign * std::hypot(dx, dy) / dt, -params_.robot.max_v_backwards, params_.robot.max_v);
  cmd.omega = std::clamp(wrap_angle(b.theta - a.theta) / dt, -params_.robot.max_omega, params_.robot.max_omega);
  return cmd;
}

namespace {
bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

/// Copy of the set without obstacles holding NaN/inf (never fed to the optimizer).
bool sanitize(const ObstacleSet& in, ObstacleSet& out) {
  bool bad = false;
  for (const CircleObstacle& c : in.circles) bad |= !finite(c.center) || !finite(c.velocity) || !std::isfinite(c.radius);
  for (const SegmentObstacle& g : in.segments) bad |= !finite(g.first_point) || !finite(g.last_point);
  for (const PolygonObstacle& p : in.polygons)
    for (const Vec2& v : p.vertices) bad |= !finite(v);
  if (!bad) return false;
  out = {};
  for (const CircleObstacle& c : in.circles)
    if (finite(c.center) && finite(c.velocity) && std::isfinite(c.radius)) out.circles.push_back(c);
  for (const SegmentObstacle& g : in.segments)
    if (finite(g.first_point) && finite(g.last_point)) out.segments.push_back(g);
  for (const PolygonObstacle& p : in.polygons) {
    bool ok = true;
    for (const Vec2& v : p.vertices) ok &= finite(v);
    if (ok) out.polygons.push_back(p);
  }
  return true;
}
}  // namespace

template <class Keep>
void TebPlanner::keep_candidates_if(Keep keep) {
  std::vector<Candidate> kept;
  int new_selected = -1;
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    if (!keep(i, candidates_[i])) continue;
    if (static_cast<int>(i) == selected_) new_selected = static_cast<int>(kept.size());
    kept.push_back(std::move(candidates_[i]));
  }
  candidates_ = std::move(kept);
  selected_ = new_selected;
}

void TebPlanner::prune_candidates(const BandPose& start, const BandPose& goal) {
  keep_candidates_if([&](std::size_t, Candidate& c) { return update_and_prune(c.band, start, goal, params_.teb); });
}

void TebPlanner::seed_candidates(const std::vector<Vec2>& local, const BandPose& start, const BandPose& goal,
                                 const std::vector<HomotopyPoint>& hps) {
  const TebParams& teb = params_.teb;
  const RobotLimits& robot = params_.robot;
  const int max_classes = teb.enable_homotopy_class_planning ? std::max(1, teb.max_number_classes) : 1;
  std::vector<std::vector<double>> sigs;
  for (const Candidate& c : candidates_) sigs.push_back(signature(c.band, hps));
  auto try_add = [&](Band band, bool from_global) {
    if (static_cast<int>(candidates_.size()) >= max_classes) return;
    std::vector<double> sig = signature(band, hps);
    for (const auto& other : sigs)
      if (same_class(sig, other)) return;
    candidates_.push_back({std::move(band), from_global, 0.0});
    sigs.push_back(std::move(sig));
  };
  try_add(init_band_along_path(local, start, goal, teb, robot), true);
  if (hps.empty()) return;
  const std::vector<Vec2> dense = densify(local, 0.1);
  const std::vector<double> s = arc_lengths(dense);
  for (const HomotopyPoint& hp : hps) {
    double sp, lat, dist;
    project(dense, s, hp.point, sp, lat, dist);
    const double needed = hp.radius + robot.radius + teb.min_obstacle_dist + 0.1;
    const double half_width = std::max(1.0, 2.0 * needed);
    for (double shift : {lat + needed, lat - needed}) {
      std::vector<Vec2> seed = dense;
      for (std::size_t i = 1; i + 1 < seed.size(); ++i) {
        const double u = (s[i] - sp) / half_width;
        if (std::abs(u) >= 1.0) continue;
        const Vec2 tangent = (dense[i + 1] - dense[i - 1]).normalized();
        const double bump = std::cos(0.5 * std::numbers::pi * u);
        seed[i] += Vec2(-tangent.y(), tangent.x()) * (shift * bump * bump);
      }
      try_add(init_band_along_path(seed, start, goal, teb, robot), false);
    }
  }
}

void TebPlanner::optimize_candidates(const TebProblem& problem) {
  const TebParams& teb = params_.teb;
  const bool have_choice = selected_ >= 0;
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    Candidate& c = candidates_[i];
    // Full budget for last cycle's choice (or for all when there is none yet).
    const bool full = !have_choice || static_cast<int>(i) == selected_;
    const TebOptimizeStats st =
        optimizer_.optimize(c.band, problem, full ? teb.no_outer_iterations : teb.alternative_outer_iterations);
    stats_.iterations += st.iterations;
    stats_.solves += st.solves;
    ++stats_.candidates;
    c.cost = optimizer_.evaluate_cost(c.band, problem).total(teb.selection_obst_cost_scale);
  }
}

void TebPlanner::drop_unusable_candidates(const std::vector<HomotopyPoint>& hps, const ObstacleSet& obstacles) {
  const TebParams& teb = params_.teb;
  {  // Duplicates that converged into one class: keep last cycle's choice, else the cheaper.
    std::vector<std::vector<double>> final_sigs;
    for (const Candidate& c : candidates_) final_sigs.push_back(signature(c.band, hps));
    std::vector<char> drop(candidates_.size(), 0);
    for (std::size_t i = 0; i < candidates_.size(); ++i) {
      for (std::size_t j = i + 1; j < candidates_.size(); ++j) {
        if (drop[i] || drop[j] || !same_class(final_sigs[i], final_sigs[j])) continue;
        const bool keep_i = static_cast<int>(i) == selected_ ||
                            (static_cast<int>(j) != selected_ && candidates_[i].cost <= candidates_[j].cost);
        drop[keep_i ? j : i] = 1;
      }
    }
    keep_candidates_if([&](std::size_t i, const Candidate&) { return drop[i] == 0; });
  }
  if (teb.reject_obstacle_crossing_bands && !obstacles.segments.empty()) {
    // A band through a detected wall segment is no topology the robot can take: drop it
    // (reseeded next cycle). Segments only: see reject_obstacle_crossing_bands for polygons.
    ObstacleSet walls;
    walls.segments = obstacles.segments;
    keep_candidates_if([&](std::size_t, const Candidate& c) { return !band_crosses_obstacle(c.band, walls, c.band.size()); });
  }
  if (teb.reject_static_map_crossing_bands && static_map_.width > 0 && !candidates_.empty()) {
    // Bands through the known walls (which the perception may not show: occluded or
    // beyond its range) are dropped, unless every candidate does that (then keep them all:
    // no new stall from this check alone).
    std::vector<char> enters(candidates_.size(), 0);
    bool any_clear = false;
    for (std::size_t i = 0; i < candidates_.size(); ++i) {
      enters[i] = enters_static_map(candidates_[i].band) ? 1 : 0;
      any_clear = any_clear || !enters[i];
    }
    if (any_clear) keep_candidates_if([&](std::size_t i, const Candidate&) { return enters[i] == 0; });
  }
}

std::vector<int> TebPlanner::selection_order() const {
  std::vector<int> order(candidates_.size());
  std::vector<double> score(candidates_.size());
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    order[i] = static_cast<int>(i);
    score[i] = candidates_[i].cost * (static_cast<int>(i) == selected_ ? params_.teb.selection_cost_hysteresis : 1.0);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return score[a] < score[b]; });
  return order;
}

int TebPlanner::first_feasible(const std::vector<int>& order, const ObstacleSet& obstacles) const {
  for (int i : order)
    if (feasible(candidates_[static_cast<std::size_t>(i)].band, obstacles)) return i;
  return -1;
}

VelocityCommand TebPlanner::saturated_command(const Band& band, const RobotState& state) const {
  const TebParams& teb = params_.teb;
  const RobotLimits& robot = params_.robot;
  VelocityCommand cmd = command_from(band);
  if (teb.control_period > 0.0) {  // acceleration saturation relative to the current state
    const double dv = robot.acc_v * teb.control_period, dw = robot.acc_omega * teb.control_period;
    cmd.v = std::clamp(cmd.v, state.v - dv, state.v + dv);
    cmd.omega = std::clamp(cmd.omega, state.omega - dw, state.omega + dw);
    cmd.v = std::clamp(cmd.v, -robot.max_v_backwards, robot.max_v);
    cmd.omega = std::clamp(cmd.omega, -robot.max_omega, robot.max_omega);
  }
  return cmd;
}

LocalPlan TebPlanner::stop_at_goal(const RobotState& state) {
  reset();  // goal reached: stop, decelerating at the limits
  stats_.feasible = true;
  const TebParams& teb = params_.teb;
  const RobotLimits& robot = params_.robot;
  LocalPlan out;
  out.trajectory.push_back({state.position, state.theta, 0.0});
  out.command = braking_command(state, robot, teb.control_period);
  return out;
}

VelocityCommand braking_command(const RobotState& state, const RobotLimits& robot, double control_period) {
  const double dv = control_period > 0.0 ? robot.acc_v * control_period : 1e9;
  const double dw = control_period > 0.0 ? robot.acc_omega * control_period : 1e9;
  VelocityCommand cmd;
  cmd.v = state.v > 0.0 ? std::max(0.0, state.v - dv) : std::min(0.0, state.v + dv);
  cmd.omega = state.omega > 0.0 ? std::max(0.0, state.omega - dw) : std::min(0.0, state.omega + dw);
  return cmd;
}

LocalPlan TebPlanner::recover(const RobotState& state, const Vec2& goal) {
  // Recovery: stop, rotate in place toward the path, start cold next cycle.
  LocalPlan out;
  out.trajectory.push_back({state.position, state.theta, 0.0});
  out.iterations = stats_.iterations;
  const double heading_error =
      wrap_angle(std::atan2(goal.y() - state.position.y(), goal.x() - state.position.x()) - state.theta);
  out.command.v = 0.0;
  out.command.omega = std::abs(heading_error) > 0.1
                          ? std::copysign(params_.teb.recovery_omega_fraction * params_.robot.max_omega, heading_error)
                          : 0.0;
  out.status = PlanStatus::recovering;
  reset();
  return out;
}

TebProblem TebPlanner::problem_for(const std::vector<Vec2>& local, const RobotState& state,
                                   const ObstacleSet& obstacles) const {
  TebProblem problem;
  problem.obstacles = &obstacles;
  problem.start_v = state.v;
  problem.start_omega = state.omega;
  const double sep = params_.teb.global_plan_viapoint_sep;
  if (sep > 0.0) {
    const std::vector<double> s = arc_lengths(local);
    for (double at = sep; at < s.back() - sep; at += sep) problem.via_points.push_back(point_at(local, s, at));
  }
  return problem;
}

LocalPlan TebPlanner::plan(const RobotState& state, const std::vector<Vec2>& global_path,
                           const ObstacleSet& raw_obstacles) {
  stats_ = {};
  if (!finite(state.position) || !std::isfinite(state.theta) || !std::isfinite(state.v) ||
      !std::isfinite(state.omega)) {
    reset();  // cannot plan from a broken state: stop
    LocalPlan out;
    out.status = PlanStatus::recovering;
    return out;
  }
  ObstacleSet cleaned;
  const ObstacleSet& obstacles = sanitize(raw_obstacles, cleaned) ? cleaned : raw_obstacles;
  std::vector<Vec2> finite_path;
  for (const Vec2& p : global_path)
    if (finite(p)) finite_path.push_back(p);
  if (finite_path.size() != global_path.size()) return plan(state, finite_path, obstacles);
  if (global_path.empty()) {
    LocalPlan out;
    out.trajectory.push_back({state.position, state.theta, 0.0});
    out.status = PlanStatus::no_global_path;
    return out;
  }
  const TebParams& teb = params_.teb;
  if ((global_path.back() - state.position).norm() < teb.xy_goal_tolerance) return stop_at_goal(state);

  // 1. The local goal: the global path cut at the lookahead.
  std::vector<Vec2> local = lookahead_path(global_path, state.position, teb.max_global_plan_lookahead_dist);
  if (local.size() < 2 || (local.back() - state.position).norm() < 1e-6) local = {state.position, global_path.back()};
  const BandPose start{state.position.x(), state.position.y(), state.theta};
  const Vec2 g = local.back();
  const Vec2 g_prev = local.size() >= 2 ? local[local.size() - 2] : state.position;
  const BandPose goal{g.x(), g.y(), std::atan2(g.y() - g_prev.y(), g.x() - g_prev.x())};
  if (!candidates_.empty() && (g - last_goal_).norm() > teb.force_reinit_new_goal_dist) reset();
  last_goal_ = g;
  const TebProblem problem = problem_for(local, state, obstacles);

  // 2. Prune: warm-start the kept bands. 3. Seed: new bands, one per topology class.
  prune_candidates(start, goal);
  const std::vector<HomotopyPoint> hps =
      teb.enable_homotopy_class_planning ? homotopy_points(local, obstacles) : std::vector<HomotopyPoint>{};
  seed_candidates(local, start, goal, hps);
  // 4. Optimize every band, drop duplicates and bands through walls.
  optimize_candidates(problem);
  drop_unusable_candidates(hps, obstacles);
  for (const Candidate& c : candidates_)
    if (c.from_global_path) stats_.single_band_cost = c.cost;
  // 5. Select with hysteresis; check feasibility in that order.
  const int chosen = first_feasible(selection_order(), obstacles);
  if (chosen < 0) {
    LocalPlan out = recover(state, g);
    evade_movers(state, obstacles, out);
    return out;
  }

  // 6. Command from the chosen band.
  selected_ = chosen;
  const Band& band = candidates_[static_cast<std::size_t>(chosen)].band;
  stats_.selected = chosen;
  stats_.selected_cost = candidates_[static_cast<std::size_t>(chosen)].cost;
  stats_.feasible = true;
  stats_.band_poses = static_cast<int>(band.size());
  LocalPlan out;
  out.iterations = stats_.iterations;
  out.command = saturated_command(band, state);
  out.status = PlanStatus::ok;
  const std::vector<double> times = band.pose_times();
  for (std::size_t k = 0; k < band.size(); ++k)
    out.trajectory.push_back({band.poses[k].position(), band.poses[k].theta, times[k]});
  evade_movers(state, obstacles, out);
  return out;
}

void TebPlanner::evade_movers(const RobotState& state, const ObstacleSet& obstacles, LocalPlan& out) {
  const TebParams& teb = params_.teb;
  if (!teb.mover_evasion || !teb.include_dynamic_obstacles) return;
  const std::optional<MoverThreat> threat = approaching_mover(state, obstacles, params_.robot, teb);
  // Waiting for the mover in its corridor: a command that stops, backs off, or brakes at more
  // than half the deceleration limit; or a plan that runs into a mover's prediction.
  const double brake = 0.5 * params_.robot.acc_v * teb.control_period;
  const bool waits = out.command.v <= 0.0 || out.command.v < state.v - brake;
  const bool plan_meets_mover = trajectory_meets_mover(out.trajectory, obstacles, params_.robot, teb);
  evading_ = plan_meets_mover || (threat && (evading_ || out.status == PlanStatus::recovering || waits));
  if (!evading_) return;
  const VelocityCommand escape = escape_command(state, threat, out.command, obstacles, params_.robot, teb);
  out.command = escape;
  if (teb.control_period > 0.0) {  // the same acceleration saturation as step 6
    const double dv = params_.robot.acc_v * teb.control_period, dw = params_.robot.acc_omega * teb.control_period;
    out.command.v = std::clamp(escape.v, state.v - dv, state.v + dv);
    out.command.omega = std::clamp(escape.omega, state.omega - dw, state.omega + dw);
  }
  if (escape.v != 0.0) out.status = PlanStatus::ok;
}

}  // namespace sidestep::planner
