#include <catch2/catch.hpp>

#include "tracker/classify.hpp"

using namespace sidestep::tracker;

namespace {
Block line_block(Vec2 a, Vec2 b, int n) {
  Block blk;
  for (int i = 0; i < n; ++i) {
    const Vec2 p = a + (b - a) * (static_cast<double>(i) / (n - 1));
    blk.points.push_back(ScanPoint{p, p.norm(), std::atan2(p.y(), p.x()), false});
  }
  return blk;
}
}  // namespace

TEST_CASE("split_and_classify: a straight block with >= T_N points is one line p-q") {
  // 20 points on x = 2 from y = -0.5 to 0.5: D_max = 0 < 0.2 * 1.0.
  const auto out = split_and_classify({line_block({2, -0.5}, {2, 0.5}, 20)}, TrackerParams::Classification{});
  REQUIRE(out.segments.size() == 1);
  REQUIRE(out.circle_blocks.empty());
  CHECK(out.segments[0].first_point.isApprox(Vec2(2, -0.5)));
  CHECK(out.segments[0].last_point.isApprox(Vec2(2, 0.5)));
}

TEST_CASE("split_and_classify: a corner is split at its farthest point into two lines") {
  // (3,-1) -> (2,0) -> (3,1), 21 points per leg sharing (2,0). Chord (3,-1)-(3,1): |S| = 2,
  // D_max = 1 at (2,0) > 0.4: split there; each half is straight (D_max = 0): two lines.
  Block b = line_block({3, -1}, {2, 0}, 21);
  Block b2 = line_block({2, 0}, {3, 1}, 21);
  b.points.insert(b.points.end(), b2.points.begin() + 1, b2.points.end());
  const auto out = split_and_classify({b}, TrackerParams::Classification{});
  REQUIRE(out.segments.size() == 2);
  CHECK(out.segments[0].first_point.isApprox(Vec2(3, -1)));
  CHECK(out.segments[0].last_point.isApprox(Vec2(2, 0)));
  CHECK(out.segments[1].last_point.isApprox(Vec2(3, 1)));
}

TEST_CASE("split_and_classify: fewer than T_N points is a circle block") {
  const auto out = split_and_classify({line_block({2, -0.05}, {2, 0.05}, 5)}, TrackerParams::Classification{});
  CHECK(out.segments.empty());
  REQUIRE(out.circle_blocks.size() == 1);
  CHECK(out.circle_blocks[0].points.size() == 5);
}

TEST_CASE("split_and_classify: circle rule, paper point count vs short chord") {
  // 15 collinear points, chord 0.5 m: the paper's rule (>= T_N = 10 points) makes a line;
  // point_count_or_chord (0.5 < 0.7 m) makes a circle.
  const Block b = line_block({2, -0.25}, {2, 0.25}, 15);
  TrackerParams::Classification p;
  p.circle_rule = CircleRule::point_count;
  auto out = split_and_classify({b}, p);
  CHECK(out.segments.size() == 1);
  CHECK(out.circle_blocks.empty());
  p.circle_rule = CircleRule::point_count_or_chord;
  out = split_and_classify({b}, p);
  CHECK(out.segments.empty());
  CHECK(out.circle_blocks.size() == 1);
}
