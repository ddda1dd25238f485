#include <catch2/catch.hpp>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

#include "tests/skip.hpp"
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

namespace {
/// Algorithm 1 written plainly (one point at a time, the Eigen forms): the reference for the
/// pipeline's chunked, vectorized farthest-point search.
void reference_classify(const std::vector<ScanPoint>& pts, std::size_t lo, std::size_t hi, const PointRun& parent,
                        const TrackerParams::Classification& p, RunClassification& out) {
  const bool short_chord = p.circle_rule == CircleRule::point_count_or_chord &&
                           (pts[hi].p - pts[lo].p).norm() < p.max_circle_chord;
  if (static_cast<int>(hi - lo + 1) < p.t_n || short_chord) {
    out.circle_runs.push_back(PointRun{lo, hi + 1, parent.first_beam, parent.last_beam});
    return;
  }
  const Vec2 a = pts[lo].p, b = pts[hi].p, ab = b - a;
  const double len2 = ab.squaredNorm();
  double d2_max = -1.0;
  std::size_t k = lo;
  for (std::size_t i = lo + 1; i < hi; ++i) {
    const Vec2& x = pts[i].p;
    double d2 = (x - a).squaredNorm();
    if (len2 > 0.0) d2 = (x - (a + std::clamp((x - a).dot(ab) / len2, 0.0, 1.0) * ab)).squaredNorm();
    if (d2 > d2_max) {
      d2_max = d2;
      k = i;
    }
  }
  const double d_max = d2_max < 0.0 ? -1.0 : std::sqrt(d2_max);
  const double tolerance = p.split_criterion == SplitCriterion::relative_chord
                               ? p.split_ratio * ab.norm()
                               : p.max_split_distance + p.distance_proportion * pts[k].range;
  if (d_max <= tolerance) {
    out.segments.push_back(Segment{a, b});
    return;
  }
  reference_classify(pts, lo, k, parent, p, out);
  reference_classify(pts, k, hi, parent, p, out);
}
}  // namespace

TEST_CASE("split_and_classify: classify_runs equals Algorithm 1 point by point, bit for bit, in every build") {
  // Random polylines of 1-400 points (corners, noise, repeated points: ties and zero-length
  // chords) in both split criteria; the chunked search (128 points a chunk, four interleaved
  // maxima) must pick the same first farthest point and give the same segments and runs.
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  std::vector<Isa> isas{Isa::baseline};
  if (cpu_supports(Isa::avx2)) isas.push_back(Isa::avx2);
  int splits = 0;
  for (int trial = 0; trial < 300; ++trial) {
    PointRuns runs;
    const std::size_t n = 1 + static_cast<std::size_t>(unit(rng) * 400);
    Vec2 q(1.0 + 5.0 * unit(rng), -3.0 + 6.0 * unit(rng));
    Vec2 step(0.02 * (unit(rng) - 0.5), 0.03 * unit(rng));
    for (std::size_t i = 0; i < n; ++i) {
      if (unit(rng) < 0.02) step = Vec2(0.05 * (unit(rng) - 0.5), 0.05 * (unit(rng) - 0.5));  // a corner
      if (unit(rng) > 0.1) q += step + Vec2(0.002 * unit(rng), 0.002 * unit(rng));          // else a repeat
      runs.points.push_back(ScanPoint{q, q.norm(), std::atan2(q.y(), q.x()), false});
    }
    runs.runs.push_back(PointRun{0, n, 0, n - 1});
    for (auto criterion : {SplitCriterion::relative_chord, SplitCriterion::absolute}) {
      TrackerParams::Classification p;
      p.split_criterion = criterion;
      p.max_split_distance = 0.02;
      RunClassification expected;
      reference_classify(runs.points, 0, n - 1, runs.runs[0], p, expected);
      splits += static_cast<int>(expected.segments.size() + expected.circle_runs.size()) - 1;
      for (Isa isa : isas) {
        RunClassification got;
        classify_runs(runs, p, got, isa);
        REQUIRE(got.segments.size() == expected.segments.size());
        REQUIRE(got.circle_runs.size() == expected.circle_runs.size());
        for (std::size_t s = 0; s < got.segments.size(); ++s)
          REQUIRE((bits(got.segments[s].first_point.x()) == bits(expected.segments[s].first_point.x()) &&
                   bits(got.segments[s].last_point.y()) == bits(expected.segments[s].last_point.y())));
        for (std::size_t c = 0; c < got.circle_runs.size(); ++c)
          REQUIRE((got.circle_runs[c].begin == expected.circle_runs[c].begin && got.circle_runs[c].end == expected.circle_runs[c].end));
      }
    }
  }
  CHECK(splits > 300);  // the blocks were split often: the farthest points were compared
  if (!cpu_supports(Isa::avx2)) SIDESTEP_SKIP("this CPU has no AVX2: only the baseline build was compared");
}
