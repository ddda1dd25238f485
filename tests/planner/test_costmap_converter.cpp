// Tests of the baseline perception: rolling costmap (mark / clear / roll) and
// CostmapToPolygonsDBSMCCH (DBSCAN + convex hull).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <utility>

#include "planner/costmap_to_polygons.hpp"
#include "planner/rolling_costmap.hpp"

using namespace sidestep::planner;

namespace {
int lethal_count(const RollingCostmap& c) {
  int n = 0;
  for (int ix = 0; ix < c.size_x(); ++ix)
    for (int iy = 0; iy < c.size_y(); ++iy) n += c.lethal(ix, iy) ? 1 : 0;
  return n;
}
bool lethal_at(const RollingCostmap& c, const Vec2& p) {
  const int ix = static_cast<int>(std::floor((p.x() - c.origin().x()) / c.resolution()));
  const int iy = static_cast<int>(std::floor((p.y() - c.origin().y()) / c.resolution()));
  return c.lethal(ix, iy);
}
}  // namespace

TEST_CASE("rolling_costmap marks hits, clears them by ray tracing and rolls with the robot") {
  // 6 m x 6 m at 0.05 m = 120 x 120 cells centred on the sensor.
  CostmapParams p;
  RollingCostmap map(p);
  map.update({0.0, 0.0}, {{1.02, 0.02}, {-2.0, 1.0}, {2.9, 0.0}});
  CHECK(map.size_x() == 120);
  CHECK(map.size_y() == 120);
  // (2.9, 0) is beyond obstacle_range 2.5: not marked.
  CHECK(lethal_count(map) == 2);
  CHECK(lethal_at(map, {1.02, 0.02}));
  CHECK(lethal_at(map, {-2.0, 1.0}));
  // The obstacle at (1.02, 0.02) moved away: a beam along the same ray now hits at 2.0 m,
  // so the old cell lies on the cleared ray; (-2, 1) is not re-observed and stays.
  map.update({0.0, 0.0}, {{2.0, 0.04}});
  CHECK_FALSE(lethal_at(map, {1.02, 0.02}));
  CHECK(lethal_at(map, {2.0, 0.04}));
  CHECK(lethal_at(map, {-2.0, 1.0}));
  // Beams without a return do not clear (inf_is_valid false upstream).
  map.update({0.0, 0.0}, {}, {{-4.0, 2.0}});
  CHECK(lethal_at(map, {-2.0, 1.0}));
  // Rolling 1.5 m to +x: the world cell (2, 0.04) keeps its mark; (-2, 1) is now outside
  // the window [-1.5, 4.5] and is forgotten.
  map.update({1.5, 0.0}, {});
  CHECK(lethal_at(map, {2.0, 0.04}));
  CHECK(lethal_count(map) == 1);
}

TEST_CASE("rolling_costmap static layer keeps the known walls lethal") {
  // Known map: a wall column at x in [1.0, 1.05), 0.05 m cells, 4 m x 4 m from (-2, -2).
  OccupancyGrid known;
  known.origin = {-2.0, -2.0};
  known.width = known.height = 80;
  known.occupied.assign(80 * 80, 0);
  for (int iy = 0; iy < 80; ++iy) known.occupied[static_cast<std::size_t>(iy) * 80 + 60] = 1;
  RollingCostmap map({}, &known);
  map.update({0.0, 0.0}, {{2.5, 0.0}});  // a ray through the wall cannot clear the static layer
  CHECK(lethal_at(map, {1.02, 0.0}));
  CHECK(lethal_at(map, {1.02, 1.9}));
  CHECK_FALSE(lethal_at(map, {1.02, 2.1}));  // beyond the known map: unknown, not lethal
}

TEST_CASE("rolling_costmap static layer rolled with the window equals one built at each origin") {
  // Known maps 12 m x 10 m with random occupied cells, one on the window's cell grid and
  // one off it (origin off the window grid, 0.04 m cells: several window cells per map cell).
  // The sensor walks 0.07 m steps with jumps of 2.9 m and 8 m, and off the map: after each
  // update every cell must read as in a costmap built fresh at that position.
  for (const double res : {0.05, 0.04}) {
    OccupancyGrid known;
    known.origin = res == 0.05 ? Vec2(-1.0, -2.0) : Vec2(-1.013, -1.987);
    known.resolution = res;
    known.width = static_cast<int>(12.0 / res);
    known.height = static_cast<int>(10.0 / res);
    known.occupied.assign(static_cast<std::size_t>(known.width) * known.height, 0);
    std::srand(11);
    for (auto& v : known.occupied) v = std::rand() % 7 == 0 ? 1 : 0;
    RollingCostmap rolled({}, &known);
    Vec2 sensor(0.3, 0.2);
    int mismatched_updates = 0;
    for (int step = 0; step < 400; ++step) {
      sensor += step % 97 == 50 ? Vec2(2.9, -1.0) : (step % 131 == 70 ? Vec2(-8.0, 3.0) : Vec2(0.07, 0.03));
      if (sensor.x() > 14.0) sensor.x() -= 16.0;
      if (sensor.y() > 11.0) sensor.y() -= 13.0;
      rolled.update(sensor, {});
      RollingCostmap fresh({}, &known);
      fresh.update(sensor, {});
      bool same = rolled.origin() == fresh.origin();
      for (int ix = 0; ix < fresh.size_x() && same; ++ix)
        for (int iy = 0; iy < fresh.size_y(); ++iy) same = same && rolled.lethal(ix, iy) == fresh.lethal(ix, iy);
      if (!same) ++mismatched_updates;
    }
    CHECK(mismatched_updates == 0);
  }
}

TEST_CASE("rolling_costmap lethal cell centres come ix-major, rows ascending, as a scan of lethal()") {
  // Random hits and a known map with a wall and scattered cells: the list must equal the
  // (for ix, for iy) scan of lethal() with cell_center, element for element.
  OccupancyGrid known;
  known.origin = {-3.0, -3.0};
  known.width = known.height = 120;
  known.occupied.assign(120 * 120, 0);
  std::srand(5);
  for (int iy = 0; iy < 120; ++iy) known.occupied[static_cast<std::size_t>(iy) * 120 + 90] = 1;
  for (auto& v : known.occupied) v = v != 0 || std::rand() % 60 == 0 ? 1 : 0;
  RollingCostmap map({}, &known);
  std::vector<Vec2> hits;
  for (int k = 0; k < 300; ++k)
    hits.emplace_back(-2.4 + 4.8 * (std::rand() % 1000) / 1000.0, -2.4 + 4.8 * (std::rand() % 1000) / 1000.0);
  map.update({0.1, 0.2}, hits);
  std::vector<Vec2> want;
  for (int ix = 0; ix < map.size_x(); ++ix)
    for (int iy = 0; iy < map.size_y(); ++iy)
      if (map.lethal(ix, iy)) want.push_back(map.cell_center(ix, iy));
  CHECK(want.size() > 300);
  CHECK(map.lethal_cell_centers() == want);
}

TEST_CASE("costmap_to_polygons clusters a synthetic costmap into the expected polygons") {
  // Cell centres at 0.05 m: (a) a 5 x 5 block at [0, 0.2]^2 -> 25 points, one cluster
  // (< 30), hull = the 4 corners (0,0), (0.2,0), (0.2,0.2), (0,0.2), CCW;
  // (b) a row of 8 cells y = 2, x = 2.0 .. 2.35 -> a collinear cluster, hull = its two ends
  // (a line); (c) an isolated cell at (-2, -2): noise -> a single point;
  // (d) a 50-cell row y = -1, x = 0 .. 2.45: cluster_max_pts 30 splits it into 30 + 20.
  std::vector<Vec2> pts;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) pts.push_back({0.05 * i, 0.05 * j});
  for (int i = 0; i < 8; ++i) pts.push_back({2.0 + 0.05 * i, 2.0});
  pts.push_back({-2.0, -2.0});
  for (int i = 0; i < 50; ++i) pts.push_back({0.05 * i, -1.0});
  ConverterParams p;
  const std::vector<PolygonObstacle> polys = points_to_polygons(pts, p);
  REQUIRE(polys.size() == 5);  // block, short row, two pieces of the long row, one point
  const std::vector<Vec2>& block = polys[0].vertices;
  REQUIRE(block.size() == 4);
  CHECK(block[0].isApprox(Vec2(0.0, 0.0)));
  CHECK(block[1].isApprox(Vec2(0.2, 0.0)));
  CHECK(block[2].isApprox(Vec2(0.2, 0.2)));
  CHECK(block[3].isApprox(Vec2(0.0, 0.2)));
  const std::vector<Vec2>& row = polys[1].vertices;
  REQUIRE(row.size() == 2);
  CHECK(row[0].isApprox(Vec2(2.0, 2.0)));
  CHECK(row[1].isApprox(Vec2(2.35, 2.0)));
  REQUIRE(polys[2].vertices.size() == 2);
  REQUIRE(polys[3].vertices.size() == 2);
  const double len_a = (polys[2].vertices[1] - polys[2].vertices[0]).norm();
  const double len_b = (polys[3].vertices[1] - polys[3].vertices[0]).norm();
  CHECK(len_a + len_b == Approx(0.05 * 48).margin(1e-9));  // 30 + 20 points, one gap between
  REQUIRE(polys[4].vertices.size() == 1);
  CHECK(polys[4].vertices[0].isApprox(Vec2(-2.0, -2.0)));
}

namespace {
/// DBSCAN as dbscan_clusters documents it, with brute-force neighbour lists: every other
/// point within eps, ordered by the eps-sized bucket (anchored at the points' minimum corner)
/// row, then column, then point index.
std::vector<std::vector<int>> reference_dbscan(const std::vector<Vec2>& pts, const ConverterParams& p) {
  const double eps = p.cluster_max_distance;
  Vec2 lo = pts.front();
  for (const Vec2& q : pts) lo = lo.cwiseMin(q);
  auto bucket = [&](int i) {
    return std::pair{static_cast<int>((pts[i].y() - lo.y()) / eps), static_cast<int>((pts[i].x() - lo.x()) / eps)};
  };
  auto neighbours_of = [&](int i) {
    std::vector<int> out;
    for (int j = 0; j < static_cast<int>(pts.size()); ++j)
      if (j != i && (pts[j] - pts[i]).squaredNorm() <= eps * eps) out.push_back(j);
    std::stable_sort(out.begin(), out.end(), [&](int a, int b) { return bucket(a) < bucket(b); });
    return out;
  };
  std::vector<std::vector<int>> clusters(1);
  std::vector<char> visited(pts.size(), 0);
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
    if (visited[i]) continue;
    visited[i] = 1;
    std::vector<int> queue = neighbours_of(i);
    if (static_cast<int>(queue.size()) < p.cluster_min_pts) {
      clusters[0].push_back(i);
      continue;
    }
    std::vector<int> cluster{i};
    for (std::size_t k = 0; k < queue.size() && static_cast<int>(cluster.size()) < p.cluster_max_pts; ++k) {
      const int j = queue[k];
      if (visited[j]) continue;
      visited[j] = 1;
      const std::vector<int> further = neighbours_of(j);
      if (static_cast<int>(further.size()) >= p.cluster_min_pts) {
        queue.insert(queue.end(), further.begin(), further.end());
        cluster.push_back(j);
      }
    }
    clusters.push_back(cluster);
  }
  return clusters;
}
}  // namespace

TEST_CASE("costmap_to_polygons dbscan_clusters equals a brute-force DBSCAN, visiting order included") {
  // 30 random layouts (std::mt19937_64 seed 11) of 150 .. 400 cell centres at 0.05 m in a
  // 4 m x 4 m window: walls, blobs and scattered cells, so clusters hit cluster_max_pts (30)
  // and which cells join which cluster depends on the order neighbours are visited in.
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> cell(0, 79), count(150, 400), kind(0, 2);
  const ConverterParams p;
  int capped = 0;
  for (int layout = 0; layout < 30; ++layout) {
    std::vector<Vec2> pts;
    const int n = count(rng);
    while (static_cast<int>(pts.size()) < n) {
      const int x = cell(rng), y = cell(rng), k = kind(rng);
      const int len = k == 2 ? 1 : 12;  // a wall piece (row or column) or one cell
      for (int d = 0; d < len && static_cast<int>(pts.size()) < n; ++d)
        pts.push_back({0.05 * (k == 0 ? std::min(79, x + d) : x), 0.05 * (k == 1 ? std::min(79, y + d) : y)});
    }
    const auto expected = reference_dbscan(pts, p);
    CHECK(dbscan_clusters(pts, p) == expected);
    for (std::size_t c = 1; c < expected.size(); ++c) capped += static_cast<int>(expected[c].size()) == p.cluster_max_pts;
  }
  CHECK(capped > 10);  // the cap binds, so the order is tested
}

TEST_CASE("costmap_to_polygons hull simplification drops vertices within 0.1 m of a chord") {
  // A disc of cells of radius 0.5 m: its raw hull has many vertices 0.05 m apart;
  // Douglas-Peucker with 0.1 m keeps fewer, and every raw point stays within 0.1 m of
  // the simplified polygon (it can only cut corners by < epsilon).
  std::vector<Vec2> pts;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j)
      if (i * i + j * j <= 100) pts.push_back({0.05 * i, 0.05 * j});
  const std::vector<Vec2> raw = convex_hull(pts, 0.0);
  const std::vector<Vec2> simple = convex_hull(pts, 0.1);
  CHECK(raw.size() > 12);
  CHECK(simple.size() < raw.size());
  CHECK(simple.size() >= 4);
  for (const Vec2& v : raw) {
    double best = 1e9;
    for (std::size_t k = 0; k < simple.size(); ++k) {
      const Vec2 a = simple[k], b = simple[(k + 1) % simple.size()];
      const double u = std::clamp((v - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (v - (a + u * (b - a))).norm());
    }
    CHECK(best < 0.1);
  }
}

TEST_CASE("costmap_to_polygons on a costmap returns one polygon per blob") {
  // Two 0.3 m blobs 2 m apart marked from hits: two polygons, each within its blob.
  RollingCostmap map;
  std::vector<Vec2> hits;
  for (int i = 0; i < 6; ++i) {
    hits.push_back({1.0 + 0.05 * i, 1.0});
    hits.push_back({1.0 + 0.05 * i, -1.0});
  }
  map.update({0.0, 0.0}, hits);
  const std::vector<PolygonObstacle> polys = costmap_to_polygons(map, ConverterParams{});
  REQUIRE(polys.size() == 2);
  for (const PolygonObstacle& poly : polys) {
    REQUIRE_FALSE(poly.vertices.empty());
    for (const Vec2& v : poly.vertices) CHECK(std::abs(std::abs(v.y()) - 1.0) < 0.05);
  }
}

TEST_CASE("rolling_costmap scan_end_points converts ranges like costmap_2d's projection") {
  // Sensor at (1, 2) heading pi/2; beams at -pi/2, 0, +pi/2 relative: ranges 1 (hit at
  // (2, 2)), +inf (no return, end at range_max 5 -> (1, 7)), NaN (dropped), 0.01 < range_min
  // (dropped), 6 > range_max (no return, end (-4, 2)).
  std::vector<Vec2> hits, ends;
  const double h = M_PI / 2;
  scan_end_points({1.0, 2.0}, h, -M_PI / 2, M_PI / 2,
                  {1.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}, 0.05, 5.0,
                  hits, ends);
  REQUIRE(hits.size() == 1);
  CHECK(hits[0].isApprox(Vec2(2.0, 2.0)));
  REQUIRE(ends.size() == 1);
  CHECK(ends[0].isApprox(Vec2(1.0, 7.0)));
  scan_end_points({1.0, 2.0}, h, 0.0, M_PI / 2, {0.01, 6.0}, 0.05, 5.0, hits, ends);
  CHECK(hits.empty());
  REQUIRE(ends.size() == 1);
  CHECK(ends[0].isApprox(Vec2(-4.0, 2.0)));
}
