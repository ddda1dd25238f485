#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "tracker/classify.hpp"

using namespace sidestep::tracker;

namespace {
/// n points on the circle (cx, cy, r) between angles a0 and a1 (circle parameter).
Block arc(double cx, double cy, double r, double a0, double a1, int n) {
  Block b;
  for (int i = 0; i < n; ++i) {
    const double a = a0 + (a1 - a0) * i / (n - 1);
    const Vec2 p(cx + r * std::cos(a), cy + r * std::sin(a));
    b.points.push_back(ScanPoint{p, p.norm(), std::atan2(p.y(), p.x()), false});
  }
  return b;
}
}  // namespace

TEST_CASE("circle_from_block: is_convex, Algorithm 2") {
  // Near side of a disc at (2, 0): the arc bulges toward the lidar, inner points fall inside
  // the triangle (o, p_1, p_N): convex.
  CHECK(is_convex(arc(2, 0, 0.3, M_PI * 5 / 6, M_PI * 7 / 6, 7).points, Vec2::Zero(), 1.0));
  // The inside of a ring around (1.7, 0) seen from the origin (a concave corner): the arc
  // bulges away, inner points are outside the triangle: concave.
  CHECK_FALSE(is_convex(arc(1.7, 0, 0.3, -M_PI / 6, M_PI / 6, 7).points, Vec2::Zero(), 1.0));
  // Collinear points are on the chord, never strictly inside: concave (false). Two points: false.
  CHECK_FALSE(is_convex(arc(2, 0, 0.3, -0.1, 0.1, 2).points, Vec2::Zero(), 1.0));
}

TEST_CASE("circle_from_block: the paper's chord-midpoint circle") {
  // p1 = (2, -0.1), p2 = (1.9, 0), p3 = (2, 0.1): centre (2, 0), farthest point 0.1 away;
  // radius 0.1 + safety margin 0.25 = 0.35; p2 is inside (o, p1, p3): convex.
  Block b;
  for (const Vec2& p : {Vec2(2, -0.1), Vec2(1.9, 0), Vec2(2, 0.1)}) b.points.push_back(ScanPoint{p, p.norm(), 0, false});
  TrackerParams::Classification p;
  const Circle c = circle_chord_midpoint(b, p);
  CHECK(c.center.isApprox(Vec2(2, 0)));
  CHECK(c.true_radius == Approx(0.1));
  CHECK(c.radius == Approx(0.35));
  CHECK(c.convex);
  CHECK(c.num_points == 3);
}

TEST_CASE("circle_from_block: least-squares fit recovers the centre the chord midpoint misses") {
  // 9 exact points on the near half-arc (+-60 deg) of a 0.2 m disc at (3, 0).
  const Block b = arc(3, 0, 0.2, M_PI * 2 / 3, M_PI * 4 / 3, 9);
  TrackerParams::Classification p;
  const Circle fit = circle_least_squares(b, p);
  CHECK(fit.center.x() == Approx(3.0).margin(1e-9));
  CHECK(fit.center.y() == Approx(0.0).margin(1e-9));
  CHECK(fit.true_radius == Approx(0.2).margin(1e-9));
  // Chord midpoint: x = 3 + 0.2 cos(120 deg) = 2.9, i.e. 0.1 m toward the lidar.
  const Circle mid = circle_chord_midpoint(b, p);
  CHECK(mid.center.x() == Approx(2.9));
  p.circle_variant = CircleVariant::least_squares;
  CHECK(circle_from_block(b, p).center.isApprox(fit.center));
  p.circle_variant = CircleVariant::chord_midpoint;
  CHECK(circle_from_block(b, p).center.isApprox(mid.center));
}

TEST_CASE("circle_from_block: least squares falls back to the chord midpoint when ill-posed") {
  TrackerParams::Classification p;
  // Collinear: the fit is singular or huge (> max_fit_radius 0.6).
  Block line;
  for (int i = 0; i < 5; ++i) {
    const Vec2 q(2, -0.1 + 0.05 * i);
    line.points.push_back(ScanPoint{q, q.norm(), 0, false});
  }
  CHECK(circle_least_squares(line, p).center.isApprox(circle_chord_midpoint(line, p).center));
  // Two points: no fit.
  Block two;
  two.points = {line.points[0], line.points[4]};
  CHECK(circle_least_squares(two, p).center.isApprox(Vec2(2, 0)));
  // A concave arc: the fitted centre (1.7, 0) is nearer the lidar than the returns: fall back.
  const Block concave = arc(1.7, 0, 0.3, -M_PI / 6, M_PI / 6, 7);
  CHECK(circle_least_squares(concave, p).center.isApprox(circle_chord_midpoint(concave, p).center));
}

TEST_CASE("circle_from_block: merge_close_circles joins a person's two leg circles") {
  TrackerParams::Classification p;  // safety margin 0.25
  p.circle_merge_distance = 0.45;    // the experiments' value (the paper does not merge)
  Circle a, b, far, wall;
  a.center = Vec2(2.0, 0.0);
  a.true_radius = 0.06;
  a.num_points = 3;
  b.center = Vec2(2.0, 0.4);  // 0.4 < 0.45: same person
  b.true_radius = 0.06;
  b.num_points = 1;
  far.center = Vec2(4.0, 0.0);
  wall = b;
  wall.background = true;  // never merged with a non-background circle
  const auto out = merge_close_circles({a, b, far, wall}, p);
  REQUIRE(out.size() == 3);
  // Weighted centre (3 * 0 + 1 * 0.4) / 4 = 0.1; radius max(0.1 + 0.06, 0.3 + 0.06) = 0.36.
  CHECK(out[0].center.isApprox(Vec2(2.0, 0.1)));
  CHECK(out[0].true_radius == Approx(0.36));
  CHECK(out[0].radius == Approx(0.61));
  CHECK(out[0].num_points == 4);
  CHECK(out[1].center.isApprox(Vec2(4.0, 0.0)));
  CHECK(out[2].background);
  p.circle_merge_distance = 0.0;  // off
  CHECK(merge_close_circles({a, b}, p).size() == 2);
}

TEST_CASE("circle_from_block: merge_close_circles always merges the first close pair, as a restart from the first circle does") {
  TrackerParams::Classification p;
  p.circle_merge_distance = 0.45;
  // The rule as a restart: find the first close pair (i < j) in (i, j) order, merge j into i
  // (merge_close_circles of the pair alone), start again from the first circle; stop when no
  // pair is close.
  const auto by_restart = [&](std::vector<Circle> cs) {
    for (bool merged = true; merged;) {
      merged = false;
      for (std::size_t i = 0; i < cs.size() && !merged; ++i)
        for (std::size_t j = i + 1; j < cs.size() && !merged; ++j) {
          const std::vector<Circle> pair = merge_close_circles({cs[i], cs[j]}, p);
          if (pair.size() != 1) continue;
          cs[i] = pair.front();
          cs.erase(cs.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
        }
    }
    return cs;
  };
  // Seeded random scenes dense enough for chains of merges (30 circles in 2 m x 2 m).
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(0.0, 2.0), r(0.02, 0.2);
  std::uniform_int_distribution<int> points(1, 12), count(0, 30);
  int merges = 0;
  for (int scene = 0; scene < 300; ++scene) {
    std::vector<Circle> cs(static_cast<std::size_t>(count(rng)));
    for (Circle& c : cs) {
      c.center = Vec2(u(rng), u(rng));
      c.true_radius = r(rng);
      c.radius = c.true_radius + p.safety_margin;
      c.num_points = points(rng);
      c.background = points(rng) > 10;
      c.convex = points(rng) > 6;
    }
    const std::vector<Circle> want = by_restart(cs), got = merge_close_circles(cs, p);
    CAPTURE(scene);
    REQUIRE(got.size() == want.size());
    merges += static_cast<int>(cs.size() - got.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      CHECK(got[k].center == want[k].center);  // bit for bit
      CHECK(got[k].true_radius == want[k].true_radius);
      CHECK(got[k].num_points == want[k].num_points);
      CHECK(got[k].convex == want[k].convex);
    }
  }
  CHECK(merges > 1000);  // many scenes had chains of merges
}
