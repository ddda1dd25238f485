// Algorithm 1's stop test: the paper's relative D_max < 0.2 |S| against obstacle_detector's
// absolute D_max < 0.2 m + 0.00628 r, on an L-shaped wall corner.
#include <catch2/catch.hpp>
#include <cmath>

#include "tracker/classify.hpp"

using namespace sidestep::tracker;

namespace {

/// An L of wall seen from the origin: (0, 2) -> (1, 2) (1.0 m arm), then (1, 2) -> (1, 8.5)
/// (6.5 m arm), one point every 0.05 m: 21 + 130 = 151 points.
Block l_shaped_corner() {
  Block b;
  auto add = [&](double x, double y) {
    ScanPoint p;
    p.p = Vec2(x, y);
    p.range = std::hypot(x, y);
    p.angle = std::atan2(y, x);
    b.points.push_back(p);
  };
  for (int i = 0; i <= 20; ++i) add(0.05 * i, 2.0);
  for (int i = 1; i <= 130; ++i) add(1.0, 2.0 + 0.05 * i);
  b.first_beam = 0;
  b.last_beam = b.points.size() - 1;
  return b;
}

}  // namespace

TEST_CASE("split_and_classify: the paper's relative test keeps an L-shaped corner as one line") {
  // Chord S = (0,2)->(1,8.5), |S| = sqrt(1 + 42.25) = 6.576 m. The corner (1,2) is
  // |cross(S, (1,0))| / |S| = 6.5 / 6.576 = 0.988 m from it: less than 0.2 |S| = 1.315 m,
  // so Algorithm 1 stops: one segment that cuts 0.99 m into free space at the corner.
  TrackerParams::Classification p;
  p.split_criterion = SplitCriterion::relative_chord;
  const Classification out = split_and_classify({l_shaped_corner()}, p);
  REQUIRE(out.segments.size() == 1);
  CHECK(out.segments[0].first_point.isApprox(Vec2(0.0, 2.0)));
  CHECK(out.segments[0].last_point.isApprox(Vec2(1.0, 8.5)));
  CHECK(out.circle_blocks.empty());
}

TEST_CASE("split_and_classify: obstacle_detector's absolute test splits the corner into its two walls") {
  // Tolerance 0.2 + 0.00628 * |(1,2)| = 0.214 m < 0.988 m: split at the corner. Each arm is
  // straight (D_max = 0), has >= T_N = 10 points and a chord >= 0.7 m: two lines.
  TrackerParams::Classification p;
  p.split_criterion = SplitCriterion::absolute;
  const Classification out = split_and_classify({l_shaped_corner()}, p);
  REQUIRE(out.segments.size() == 2);
  CHECK(out.segments[0].first_point.isApprox(Vec2(0.0, 2.0)));
  CHECK(out.segments[0].last_point.isApprox(Vec2(1.0, 2.0)));
  CHECK(out.segments[1].first_point.isApprox(Vec2(1.0, 2.0)));
  CHECK(out.segments[1].last_point.isApprox(Vec2(1.0, 8.5)));
}
