#include "planner/costmap_to_polygons.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry.hpp"

namespace sidestep::planner {

namespace {

/// Uniform buckets of side eps for neighbour queries (costmap_converter's neighbour grid),
/// stored flat: bucket b holds entries start_[b] .. start_[b + 1] - 1, by point index, as
/// coordinate and index arrays (one pass over contiguous memory per bucket).
class NeighbourGrid {
 public:
  NeighbourGrid(const std::vector<Vec2>& pts, double eps) : pts_(pts), eps_(eps) {
    if (pts.empty()) return;
    min_ = pts.front();
    Vec2 max = pts.front();
    for (const Vec2& p : pts) {
      min_ = min_.cwiseMin(p);
      max = max.cwiseMax(p);
    }
    nx_ = static_cast<int>((max.x() - min_.x()) / eps_) + 1;
    ny_ = static_cast<int>((max.y() - min_.y()) / eps_) + 1;
    // Counting sort by bucket: within a bucket the points stay in index order.
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    std::vector<std::size_t> bucket_of(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) ++start_[(bucket_of[i] = bucket(pts[i])) + 1];
    for (std::size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    xs_.resize(pts.size());
    ys_.resize(pts.size());
    indices_.resize(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const std::size_t e = fill[bucket_of[i]]++;
      xs_[e] = pts[i].x();
      ys_[e] = pts[i].y();
      indices_[e] = static_cast<int>(i);
    }
  }
  /// The points within eps of point i, other than i, in bucket order (rows, then columns,
  /// then index): the order DBSCAN expands them in.
  void query(int i, std::vector<int>& out) const {
    const Vec2& p = pts_[static_cast<std::size_t>(i)];
    const int bx = static_cast<int>((p.x() - min_.x()) / eps_), by = static_cast<int>((p.y() - min_.y()) / eps_);
    const int y0 = std::max(0, by - 1), y1 = std::min(ny_ - 1, by + 1);
    std::size_t first[3], last[3], candidates = 0;
    for (int y = y0; y <= y1; ++y) {  // a row's three buckets are adjacent
      const std::size_t row = static_cast<std::size_t>(y) * nx_;
      first[y - y0] = start_[row + static_cast<std::size_t>(std::max(0, bx - 1))];
      last[y - y0] = start_[row + static_cast<std::size_t>(std::min(nx_ - 1, bx + 1)) + 1];
      candidates += last[y - y0] - first[y - y0];
    }
    out.resize(candidates);
    // Every candidate is written; the slot advances past the ones that pass (no branch).
    const double px = p.x(), py = p.y(), eps2 = eps_ * eps_;
    const double* __restrict xs = xs_.data();
    const double* __restrict ys = ys_.data();
    const int* __restrict indices = indices_.data();
    int* __restrict slot = out.data();
    for (int r = 0; r <= y1 - y0; ++r)
      for (std::size_t e = first[r]; e < last[r]; ++e) {
        const double dx = xs[e] - px, dy = ys[e] - py;  // (point - p).squaredNorm(), term by term
        *slot = indices[e];
        slot += static_cast<int>(indices[e] != i) & static_cast<int>(dx * dx + dy * dy <= eps2);
      }
    out.resize(static_cast<std::size_t>(slot - out.data()));
  }

 private:
  std::size_t bucket(const Vec2& p) const {
    const int bx = static_cast<int>((p.x() - min_.x()) / eps_), by = static_cast<int>((p.y() - min_.y()) / eps_);
    return static_cast<std::size_t>(by) * nx_ + bx;
  }
  const std::vector<Vec2>& pts_;
  double eps_;
  Vec2 min_ = Vec2::Zero();
  int nx_ = 0, ny_ = 0;
  std::vector<std::size_t> start_;
  std::vector<double> xs_, ys_;
  std::vector<int> indices_;
};

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Douglas-Peucker on an open chain [first, last], keeps both ends.
void douglas_peucker(const std::vector<Vec2>& pts, std::size_t first, std::size_t last, double eps,
                     std::vector<char>& keep) {
  if (last <= first + 1) return;
  double dmax = -1.0;
  std::size_t at = first;
  for (std::size_t i = first + 1; i < last; ++i) {
    const double d = sidestep::distance_to_segment(pts[i], pts[first], pts[last]);
    if (d > dmax) { dmax = d; at = i; }
  }
  if (dmax < eps) return;
  keep[at] = 1;
  douglas_peucker(pts, first, at, eps, keep);
  douglas_peucker(pts, at, last, eps, keep);
}

}  // namespace

std::vector<std::vector<int>> dbscan_clusters(const std::vector<Vec2>& points, const ConverterParams& params) {
  std::vector<std::vector<int>> clusters(1);  // [0] = noise
  const NeighbourGrid grid(points, params.cluster_max_distance);
  std::vector<char> visited(points.size(), 0);
  std::vector<int> neighbours, further;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (visited[static_cast<std::size_t>(i)]) continue;
    visited[static_cast<std::size_t>(i)] = 1;
    grid.query(i, neighbours);
    if (static_cast<int>(neighbours.size()) < params.cluster_min_pts) {
      clusters[0].push_back(i);
      continue;
    }
    clusters.emplace_back();
    std::vector<int>& cluster = clusters.back();
    cluster.push_back(i);
    // Expand through core points until the cluster holds cluster_max_pts (upstream: the
    // size cap breaks the expansion; unvisited cells seed later clusters).
    for (std::size_t k = 0; k < neighbours.size(); ++k) {
      if (static_cast<int>(cluster.size()) >= params.cluster_max_pts) break;
      const int j = neighbours[k];
      if (visited[static_cast<std::size_t>(j)]) continue;
      visited[static_cast<std::size_t>(j)] = 1;
      grid.query(j, further);
      if (static_cast<int>(further.size()) >= params.cluster_min_pts) {
        neighbours.insert(neighbours.end(), further.begin(), further.end());
        cluster.push_back(j);
      }
    }
  }
  return clusters;
}

std::vector<Vec2> convex_hull(std::vector<Vec2> pts, double min_pt_separation) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() <= 2) return pts;
  std::vector<Vec2> hull(2 * pts.size());
  std::size_t k = 0;
  for (const Vec2& p : pts) {  // lower
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {  // upper
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);  // last == first
  if (hull.size() <= 3 || min_pt_separation <= 0.0) return hull;
  // Simplify the closed chain hull[0] .. hull[0] (costmap_converter simplifyPolygon).
  std::vector<Vec2> closed = hull;
  closed.push_back(hull.front());
  std::vector<char> keep(closed.size(), 0);
  keep.front() = keep.back() = 1;
  douglas_peucker(closed, 0, closed.size() - 1, min_pt_separation, keep);
  std::vector<Vec2> out;
  for (std::size_t i = 0; i + 1 < closed.size(); ++i)
    if (keep[i]) out.push_back(closed[i]);
  return out;
}

std::vector<PolygonObstacle> points_to_polygons(const std::vector<Vec2>& points, const ConverterParams& params) {
  std::vector<PolygonObstacle> out;
  const std::vector<std::vector<int>> clusters = dbscan_clusters(points, params);
  for (std::size_t c = 1; c < clusters.size(); ++c) {
    std::vector<Vec2> pts;
    pts.reserve(clusters[c].size());
    for (int i : clusters[c]) pts.push_back(points[static_cast<std::size_t>(i)]);
    out.push_back({convex_hull(std::move(pts), params.convex_hull_min_pt_separation)});
  }
  for (int i : clusters[0]) out.push_back({{points[static_cast<std::size_t>(i)]}});
  return out;
}

std::vector<PolygonObstacle> costmap_to_polygons(const RollingCostmap& costmap, const ConverterParams& params) {
  return points_to_polygons(costmap.lethal_cell_centers(), params);
}

}  // namespace sidestep::planner
