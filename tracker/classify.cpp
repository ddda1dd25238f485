#include "tracker/classify.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace sidestep::tracker {

namespace {

/// Distance from x to the segment a-b.
double distance_to_segment(const Vec2& x, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return (x - a).norm();
  const double t = std::clamp((x - a).dot(ab) / len2, 0.0, 1.0);
  return (x - (a + t * ab)).norm();
}

double cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

void classify_recursive(const std::vector<ScanPoint>& pts, std::size_t lo, std::size_t hi,
                        std::size_t first_beam, const TrackerParams::Classification& p, Classification& out) {
  const std::size_t n = hi - lo + 1;
  const bool short_chord = p.circle_rule == CircleRule::point_count_or_chord &&
                           (pts[hi].p - pts[lo].p).norm() < p.max_circle_chord;
  if (static_cast<int>(n) < p.t_n || short_chord) {
    Block b;
    b.first_beam = first_beam;
    b.last_beam = first_beam;
    b.points.assign(pts.begin() + static_cast<std::ptrdiff_t>(lo), pts.begin() + static_cast<std::ptrdiff_t>(hi) + 1);
    out.circle_blocks.push_back(std::move(b));
    return;
  }
  const Vec2& a = pts[lo].p;
  const Vec2& b = pts[hi].p;
  double d_max = -1.0;
  std::size_t k = lo;
  for (std::size_t i = lo + 1; i < hi; ++i) {
    const double d = distance_to_segment(pts[i].p, a, b);
    if (d > d_max) {
      d_max = d;
      k = i;
    }
  }
  const double tolerance = p.split_criterion == SplitCriterion::relative_chord
                               ? p.split_ratio * (b - a).norm()
                               : p.max_split_distance + p.distance_proportion * pts[k].range;
  if (d_max <= tolerance) {
    out.segments.push_back(Segment{a, b});
    return;
  }
  classify_recursive(pts, lo, k, first_beam, p, out);
  classify_recursive(pts, k, hi, first_beam, p, out);
}

}  // namespace

Classification split_and_classify(const std::vector<Block>& blocks, const TrackerParams::Classification& p) {
  Classification out;
  for (const Block& b : blocks) {
    if (b.points.empty()) continue;
    const std::size_t before = out.circle_blocks.size();
    classify_recursive(b.points, 0, b.points.size() - 1, b.first_beam, p, out);
    for (std::size_t i = before; i < out.circle_blocks.size(); ++i) {
      out.circle_blocks[i].first_beam = b.first_beam;
      out.circle_blocks[i].last_beam = b.last_beam;
    }
  }
  return out;
}

bool is_convex(const std::vector<ScanPoint>& points, const Vec2& lidar_origin, double t_io) {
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

Circle circle_chord_midpoint(const Block& block, const TrackerParams::Classification& p) {
  Circle c;
  if (block.points.empty()) return c;
  c.center = 0.5 * (block.points.front().p + block.points.back().p);
  double r = 0.0;
  for (const ScanPoint& q : block.points) r = std::max(r, (q.p - c.center).norm());
  c.true_radius = r;
  c.radius = r + p.safety_margin;
  c.convex = is_convex(block.points, Vec2::Zero(), p.t_io);
  c.num_points = static_cast<int>(block.points.size());
  return c;
}

Circle circle_least_squares(const Block& block, const TrackerParams::Classification& p) {
  const Circle fallback = circle_chord_midpoint(block, p);
  const std::size_t n = block.points.size();
  if (n < 3) return fallback;
  // Centre the points for conditioning: fit in coordinates relative to their mean.
  Vec2 mean = Vec2::Zero();
  for (const ScanPoint& q : block.points) mean += q.p;
  mean /= static_cast<double>(n);
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  double nearest = std::numeric_limits<double>::infinity();
  for (const ScanPoint& q : block.points) {
    const Vec2 d = q.p - mean;
    const Eigen::Vector3d row(d.x(), d.y(), 1.0);
    const double rhs = -(d.x() * d.x() + d.y() * d.y());
    ata += row * row.transpose();
    atb += row * rhs;
    nearest = std::min(nearest, q.p.norm());
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || std::abs(ata.determinant()) < 1e-18) return fallback;
  const Eigen::Vector3d def = ldlt.solve(atb);
  const Vec2 center = mean + Vec2(-0.5 * def(0), -0.5 * def(1));
  const double r2 = 0.25 * (def(0) * def(0) + def(1) * def(1)) - def(2);
  if (!(r2 > 0.0) || !center.allFinite()) return fallback;
  const double r = std::sqrt(r2);
  if (r > p.max_fit_radius || center.norm() < nearest) return fallback;
  Circle c = fallback;
  c.center = center;
  c.true_radius = r;
  c.radius = r + p.safety_margin;
  return c;
}

std::vector<Circle> merge_close_circles(std::vector<Circle> circles, const TrackerParams::Classification& p) {
  if (!(p.circle_merge_distance > 0.0)) return circles;
  bool merged_any = true;
  while (merged_any) {
    merged_any = false;
    for (std::size_t i = 0; i < circles.size() && !merged_any; ++i) {
      for (std::size_t j = i + 1; j < circles.size(); ++j) {
        Circle& a = circles[i];
        const Circle& b = circles[j];
        if (a.background != b.background || (a.center - b.center).norm() >= p.circle_merge_distance) continue;
        const double wa = std::max(1, a.num_points), wb = std::max(1, b.num_points);
        const Vec2 c = (wa * a.center + wb * b.center) / (wa + wb);
        const double r = std::max((a.center - c).norm() + a.true_radius, (b.center - c).norm() + b.true_radius);
        a.convex = a.num_points >= b.num_points ? a.convex : b.convex;
        a.center = c;
        a.true_radius = r;
        a.radius = r + p.safety_margin;
        a.num_points += b.num_points;
        circles.erase(circles.begin() + static_cast<std::ptrdiff_t>(j));
        merged_any = true;
        break;
      }
    }
  }
  return circles;
}

Circle circle_from_block(const Block& block, const TrackerParams::Classification& p) {
  return p.circle_variant == CircleVariant::least_squares ? circle_least_squares(block, p)
                                                          : circle_chord_midpoint(block, p);
}

}  // namespace sidestep::tracker
