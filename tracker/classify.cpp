#include "tracker/classify.hpp"

#include "tracker/motion_evidence.hpp"
#include "tracker/segmentation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace sidestep::tracker {

namespace {

/// out[j] = squared distance from (x[j], y[j]) to the segment from a along ab (len2 = |ab|^2, not
/// <= 0), in the scalar form of Eigen's (x - (a + t ab)).squaredNorm() with t = clamp((x - a).ab
/// / len2, 0, 1): the same bits. Branch-free over plain arrays, so that GCC vectorizes it.
[[gnu::always_inline]] inline void squared_distances_to_segment(const double* __restrict x, const double* __restrict y,
                                                                std::size_t m, const Vec2& a, const Vec2& ab,
                                                                double len2, double* __restrict out) {
  const double ax = a.x(), ay = a.y(), abx = ab.x(), aby = ab.y();
  for (std::size_t j = 0; j < m; ++j) {
    const double u = ((x[j] - ax) * abx + (y[j] - ay) * aby) / len2;
    const double t0 = u < 0.0 ? 0.0 : u;  // std::clamp(u, 0, 1) as selects of values
    const double t = 1.0 < t0 ? 1.0 : t0;
    const double dx = x[j] - (ax + t * abx), dy = y[j] - (ay + t * aby);
    out[j] = dx * dx + dy * dy;
  }
}
// Without PRE, which would move t ab into the clamp's branches where if-conversion cannot undo it.
[[gnu::noinline, gnu::optimize("no-tree-pre")]] void squared_distances_to_segment_baseline(
    const double* x, const double* y, std::size_t m, const Vec2& a, const Vec2& ab, double len2, double* out) {
  squared_distances_to_segment(x, y, m, a, ab, len2, out);
}
[[gnu::noinline, gnu::optimize("no-tree-pre")]] SIDESTEP_TARGET_AVX2 void squared_distances_to_segment_avx2(
    const double* x, const double* y, std::size_t m, const Vec2& a, const Vec2& ab, double len2, double* out) {
  squared_distances_to_segment(x, y, m, a, ab, len2, out);
}

/// The first of pts[lo + 1 .. hi - 1] farthest from the segment a-b (ab = b - a, len2 = |ab|^2) by
/// squared distance (NaN never), with that squared distance; (lo, -1) when there is none. A chunk
/// at a time: the coordinates copied out, the distances computed vectorized, then four running
/// maxima over interleaved points (independent chains), merged first index first.
std::pair<std::size_t, double> farthest_from_segment(const std::vector<ScanPoint>& pts, std::size_t lo, std::size_t hi,
                                                     const Vec2& a, const Vec2& ab, double len2, Isa isa) {
  constexpr std::size_t kChunk = 128, kLanes = 4;
  std::array<double, kChunk> x, y, d2;
  const auto distances = isa == Isa::avx2 ? squared_distances_to_segment_avx2 : squared_distances_to_segment_baseline;
  double d2_max = -1.0;
  std::size_t k = lo;
  for (std::size_t base = lo + 1; base < hi; base += kChunk) {
    const std::size_t m = std::min(kChunk, hi - base);
    if (len2 <= 0.0) {
      for (std::size_t j = 0; j < m; ++j) d2[j] = (pts[base + j].p - a).squaredNorm();
    } else {
      for (std::size_t j = 0; j < m; ++j) {
        x[j] = pts[base + j].p.x();
        y[j] = pts[base + j].p.y();
      }
      distances(x.data(), y.data(), m, a, ab, len2, d2.data());
    }
    std::array<double, kLanes> best{-1.0, -1.0, -1.0, -1.0};
    std::array<std::size_t, kLanes> at{};
    std::size_t j = 0;
    for (; j + kLanes <= m; j += kLanes)
      for (std::size_t l = 0; l < kLanes; ++l)
        if (d2[j + l] > best[l]) {
          best[l] = d2[j + l];
          at[l] = j + l;
        }
    for (; j < m; ++j)
      if (d2[j] > best[j % kLanes]) {
        best[j % kLanes] = d2[j];
        at[j % kLanes] = j;
      }
    for (std::size_t l = 0; l < kLanes; ++l)  // the chunk's first maximum, after every earlier chunk's
      if (best[l] > d2_max || (best[l] == d2_max && best[l] >= 0.0 && base + at[l] < k)) {
        d2_max = best[l];
        k = base + at[l];
      }
  }
  return {k, d2_max};
}

double cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

void classify_recursive(const std::vector<ScanPoint>& pts, std::size_t lo, std::size_t hi, const PointRun& parent,
                        const TrackerParams::Classification& p, Isa isa, RunClassification& out) {
  const std::size_t n = hi - lo + 1;
  const bool short_chord = p.circle_rule == CircleRule::point_count_or_chord &&
                           (pts[hi].p - pts[lo].p).norm() < p.max_circle_chord;
  if (static_cast<int>(n) < p.t_n || short_chord) {
    out.circle_runs.push_back(PointRun{lo, hi + 1, parent.first_beam, parent.last_beam});
    return;
  }
  const Vec2& a = pts[lo].p;
  const Vec2& b = pts[hi].p;
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  // The farthest point by squared distance (one sqrt per block, not per point).
  const auto [k, d2_max] = farthest_from_segment(pts, lo, hi, a, ab, len2, isa);
  const double d_max = d2_max < 0.0 ? -1.0 : std::sqrt(d2_max);
  const double tolerance = p.split_criterion == SplitCriterion::relative_chord
                               ? p.split_ratio * (b - a).norm()
                               : p.max_split_distance + p.distance_proportion * pts[k].range;
  if (d_max <= tolerance) {
    out.segments.push_back(Segment{a, b});
    return;
  }
  classify_recursive(pts, lo, k, parent, p, isa, out);
  classify_recursive(pts, k, hi, parent, p, isa, out);
}

}  // namespace

RunClassification classify_runs(const PointRuns& blocks, const TrackerParams::Classification& p) {
  RunClassification out;
  classify_runs(blocks, p, out);
  return out;
}

void classify_runs(const PointRuns& blocks, const TrackerParams::Classification& p, RunClassification& out, Isa isa) {
  out.segments.clear();
  out.circle_runs.clear();
  for (const PointRun& r : blocks.runs) {
    if (r.size() == 0) continue;
    classify_recursive(blocks.points, r.begin, r.end - 1, r, p, isa, out);
  }
}

Classification split_and_classify(const std::vector<Block>& blocks, const TrackerParams::Classification& p) {
  const PointRuns runs = to_point_runs(blocks);
  RunClassification rc = classify_runs(runs, p);
  Classification out;
  out.segments = std::move(rc.segments);
  PointRuns circles{runs.points, std::move(rc.circle_runs)};
  out.circle_blocks = to_blocks(circles);
  return out;
}

bool is_convex(std::span<const ScanPoint> points, const Vec2& lidar_origin, double t_io) {
  if (points.size() < 3) return false;
  const Vec2& p1 = points.front().p;
  const Vec2& pn = points.back().p;
  int inside = 0;
  int outside = 0;
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const Vec2& pi = points[i].p;
    const double t1 = cross(lidar_origin - pi, p1 - pi);
    const double t2 = cross(p1 - pi, pn - pi);
    const double t3 = cross(pn - pi, lidar_origin - pi);
    const bool in = (t1 > 0 && t2 > 0 && t3 > 0) || (t1 < 0 && t2 < 0 && t3 < 0);
    (in ? inside : outside)++;
  }
  return inside > 0 && static_cast<double>(inside) > t_io * static_cast<double>(outside);
}

Circle circle_chord_midpoint(std::span<const ScanPoint> points, const TrackerParams::Classification& p) {
  Circle c;
  if (points.empty()) return c;
  c.center = 0.5 * (points.front().p + points.back().p);
  double r = 0.0;
  for (const ScanPoint& q : points) r = std::max(r, (q.p - c.center).norm());
  c.true_radius = r;
  c.radius = r + p.safety_margin;
  c.convex = is_convex(points, Vec2::Zero(), p.t_io);
  c.num_points = static_cast<int>(points.size());
  return c;
}

Circle circle_least_squares(std::span<const ScanPoint> points, const TrackerParams::Classification& p) {
  const std::size_t n = points.size();
  if (n < 3) return circle_chord_midpoint(points, p);
  // Centre the points for conditioning: fit in coordinates relative to their mean.
  Vec2 mean = Vec2::Zero();
  for (const ScanPoint& q : points) mean += q.p;
  mean /= static_cast<double>(n);
  // The normal equations of the rows (dx, dy, 1) and right-hand sides -(dx^2 + dy^2): the sums
  // of row * row^T and row * rhs, each distinct entry once (x y = y x and x 1 = x exactly, so
  // the mirrored entries and the sums of 1 are the same values).
  double sxx = 0.0, sxy = 0.0, sx = 0.0, syy = 0.0, sy = 0.0, bx = 0.0, by = 0.0, b1 = 0.0;
  double nearest2 = std::numeric_limits<double>::infinity();  // squared: sqrt is monotonic, so sqrt(min) = min(sqrt)
  for (const ScanPoint& q : points) {
    const double dx = q.p.x() - mean.x(), dy = q.p.y() - mean.y();
    const double rhs = -(dx * dx + dy * dy);
    sxx += dx * dx;
    sxy += dx * dy;
    sx += dx;
    syy += dy * dy;
    sy += dy;
    bx += dx * rhs;
    by += dy * rhs;
    b1 += rhs;
    nearest2 = std::min(nearest2, q.p.squaredNorm());
  }
  Eigen::Matrix3d ata;
  ata << sxx, sxy, sx, sxy, syy, sy, sx, sy, static_cast<double>(n);  // n ones summed: exact below 2^53
  const Eigen::Vector3d atb(bx, by, b1);
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || std::abs(ata.determinant()) < 1e-18)
    return circle_chord_midpoint(points, p);
  const Eigen::Vector3d def = ldlt.solve(atb);
  const Vec2 center = mean + Vec2(-0.5 * def(0), -0.5 * def(1));
  const double r2 = 0.25 * (def(0) * def(0) + def(1) * def(1)) - def(2);
  if (!(r2 > 0.0) || !center.allFinite()) return circle_chord_midpoint(points, p);
  const double r = std::sqrt(r2);
  if (r > p.max_fit_radius || center.norm() < std::sqrt(nearest2)) return circle_chord_midpoint(points, p);
  Circle c;  // the fallback's convexity and count, the fit's centre and radius
  c.center = center;
  c.true_radius = r;
  c.radius = r + p.safety_margin;
  c.convex = is_convex(points, Vec2::Zero(), p.t_io);
  c.num_points = static_cast<int>(n);
  return c;
}

std::vector<Circle> merge_close_circles(std::vector<Circle> circles, const TrackerParams::Classification& p) {
  if (!(p.circle_merge_distance > 0.0)) return circles;
  // A centre offset of at least far_axis on one axis puts the norm (rounded, >= |offset| (1 -
  // 2 ulps)) at circle_merge_distance or beyond: not close, decided without the sqrt.
  const double far_axis = p.circle_merge_distance * (1.0 + 1e-12);
  const auto close = [&](std::size_t i, std::size_t j) {
    const Circle& a = circles[i];
    const Circle& b = circles[j];
    if (a.background != b.background) return false;
    const Vec2 d = a.center - b.center;
    if (std::abs(d.x()) >= far_axis || std::abs(d.y()) >= far_axis) return false;
    return !(d.norm() >= p.circle_merge_distance);
  };
  const auto merge = [&](std::size_t i, std::size_t j) {  // i < j: i takes j in, j goes
    Circle& a = circles[i];
    const Circle& b = circles[j];
    const double wa = std::max(1, a.num_points), wb = std::max(1, b.num_points);
    const Vec2 c = (wa * a.center + wb * b.center) / (wa + wb);
    const double r = std::max((a.center - c).norm() + a.true_radius, (b.center - c).norm() + b.true_radius);
    a.convex = a.num_points >= b.num_points ? a.convex : b.convex;
    a.center = c;
    a.true_radius = r;
    a.radius = r + p.safety_margin;
    a.num_points += b.num_points;
    a.surface = combine_surfaces(a.surface, b.surface);
    circles.erase(circles.begin() + static_cast<std::ptrdiff_t>(j));
  };
  // Always merges the first close pair in (i, j) order, until none is left. Invariant: no
  // pair (k, .) with k < i is close, except (k, i) after circle i changed (`changed`).
  std::size_t i = 0;
  bool changed = false;
  while (i < circles.size()) {
    if (changed) {
      std::size_t k = 0;
      while (k < i && !close(k, i)) ++k;
      changed = false;
      if (k < i) {
        merge(k, i);
        i = k;
        changed = true;
        continue;
      }
    }
    std::size_t j = i + 1;
    while (j < circles.size() && !close(i, j)) ++j;
    if (j < circles.size()) {
      merge(i, j);
      changed = true;
      continue;
    }
    ++i;
  }
  return circles;
}

Circle circle_from_points(std::span<const ScanPoint> points, const TrackerParams::Classification& p) {
  return p.circle_variant == CircleVariant::least_squares ? circle_least_squares(points, p)
                                                          : circle_chord_midpoint(points, p);
}

}  // namespace sidestep::tracker
