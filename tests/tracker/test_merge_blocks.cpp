#include <catch2/catch.hpp>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

#include "tests/skip.hpp"
#include "tracker/preprocess.hpp"
#include "tracker/rounding.hpp"
#include "tracker/segmentation.hpp"

using namespace sidestep::tracker;

namespace {
std::vector<Block> blocks_of(const std::vector<double>& r, double increment) {
  return find_blocks(r, make_beam_table(0.0, increment, r.size()));
}
}  // namespace

TEST_CASE("merge_blocks: a gap below W is merged with compensated points, eq. (5)") {
  // Beams 0.02 rad apart at 2 m; blocks 0-4 and 8-12. L = 2 * 2 * sin(0.04) = 0.160 m < W = 0.354.
  // d_aver = 2 * 2 * sin(0.01) = 0.0400; N = round(0.160 / 0.040) = 4: 3 compensated points at
  // the missing beams' angles 0.10, 0.12, 0.14 rad with R = 2 + i (2 - 2) / 4 = 2.
  std::vector<double> r(13, 2.0);
  r[5] = r[6] = r[7] = 0.0;
  const auto merged = merge_blocks(blocks_of(r, 0.02), TrackerParams::Segmentation{});
  REQUIRE(merged.size() == 1);
  REQUIRE(merged[0].points.size() == 13);
  CHECK(merged[0].first_beam == 0);
  CHECK(merged[0].last_beam == 12);
  int compensated = 0;
  for (const auto& q : merged[0].points) compensated += q.compensated ? 1 : 0;
  CHECK(compensated == 3);
  CHECK(merged[0].points[5].compensated);
  CHECK(merged[0].points[5].angle == Approx(0.10));
  CHECK(merged[0].points[6].range == Approx(2.0));
  CHECK(merged[0].points[7].angle == Approx(0.14));
}

TEST_CASE("merge_blocks: compensated ranges interpolate between R_p and R_q") {
  // R_p = 2 at beam 3, R_q = 2.2 at beam 6 (0.02 rad apart). L = sqrt(4 + 4.84 - 8.8 cos 0.06) = 0.2363;
  // d_aver over both blocks (3 spacings of 0.0400 and 3 of 0.0440) = 0.0420, N = round(5.63) = 6:
  // points i = 1..5 at R = 2 + i * 0.2 / 6 = 2.0333, 2.0667, 2.1, 2.1333, 2.1667.
  std::vector<double> r{2, 2, 2, 2, 0, 0, 2.2, 2.2, 2.2, 2.2};
  const auto merged = merge_blocks(blocks_of(r, 0.02), TrackerParams::Segmentation{});
  REQUIRE(merged.size() == 1);
  REQUIRE(merged[0].points.size() == 13);
  CHECK(merged[0].points[4].range == Approx(2.0 + 0.2 / 6));
  CHECK(merged[0].points[8].range == Approx(2.0 + 1.0 / 6));
  CHECK(merged[0].points[9].range == Approx(2.2));
}

TEST_CASE("merge_blocks: a gap of W or more is kept, tiny blocks are dropped") {
  // 2 m, beams 0.02 rad apart, blocks 0-4 and 20-24: L = 4 sin(0.16) = 0.637 m >= W.
  std::vector<double> r(25, 0.0);
  for (int i : {0, 1, 2, 3, 4, 20, 21, 22, 23, 24}) r[static_cast<std::size_t>(i)] = 2.0;
  r[12] = r[13] = 5.0;  // a 2-point block between them, 3 m behind: below min_block_points (3)
  const auto merged = merge_blocks(blocks_of(r, 0.02), TrackerParams::Segmentation{});
  REQUIRE(merged.size() == 2);
  CHECK(merged[0].last_beam == 4);
  CHECK(merged[1].first_beam == 20);
}

TEST_CASE("merge_blocks: round_to_long (eq. (5)'s N, the beam index) rounds as std::lround") {
  // Halves go away from zero; 0.49999999999999994 (the double below 0.5) rounds to 0, where
  // floor(x + 0.5) would give 1; from 2^52 on every double is an integer.
  for (const double x : {0.0, -0.0, 0.5, -0.5, 1.5, -1.5, 2.5, -2.5, 0.49999999999999994, -0.49999999999999994,
                         0x1p52 - 0.5, -(0x1p52 - 0.5), 0x1p52, 0x1p53 + 2.0, 1e18, -1e18, 4.5e15 + 0.5})
    CHECK(round_to_long(x) == std::lround(x));
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(-2000.0, 2000.0);
  for (int k = 0; k < 100000; ++k) {
    const double x = u(rng), half = std::floor(x) + 0.5;  // random values and exact halves
    REQUIRE(round_to_long(x) == std::lround(x));
    REQUIRE(round_to_long(half) == std::lround(half));
  }
}

TEST_CASE("merge_blocks: segment_and_merge equals merge_runs of find_segmented_runs, bit for bit") {
  // Random walls at 1-12 m (both sides of T_d) with range jumps and gaps of 1-3 invalid beams,
  // so that runs split, merge across gaps with compensated points (eq. 5) and are dropped as too
  // small. One output reused for every scan (its storage carries over).
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::size_t n = 900;
  const double increment = 2.0 * M_PI / static_cast<double>(n);
  const BeamTable beams = make_beam_table(-M_PI, increment, n);
  PointRuns fused;
  int compensated = 0;
  for (int scan = 0; scan < 20; ++scan) {
    std::vector<double> r(n);
    double wall = 1.0 + 11.0 * unit(rng);
    for (std::size_t i = 0; i < n; ++i) {
      const double u = unit(rng);
      if (u < 0.02) wall = 1.0 + 11.0 * unit(rng);  // a jump: a new block
      r[i] = u > 0.97 ? 0.0 : wall + 0.01 * unit(rng);
    }
    for (auto variant : {SegmentationVariant::printed, SegmentationVariant::growing}) {
      TrackerParams::Segmentation p;
      p.variant = variant;
      const PointRuns two_pass = merge_runs(find_segmented_runs(r, beams, increment, p), p);
      segment_and_merge(r, beams, increment, p, fused);
      REQUIRE(fused.runs.size() == two_pass.runs.size());
      for (std::size_t k = 0; k < fused.runs.size(); ++k) {
        const PointRun& f = fused.runs[k];
        const PointRun& t = two_pass.runs[k];
        REQUIRE(f.begin == t.begin);
        REQUIRE(f.end == t.end);
        CHECK(f.first_beam == t.first_beam);
        CHECK(f.last_beam == t.last_beam);
        for (std::size_t i = f.begin; i < f.end; ++i) {  // the points past every run are unused storage
          CHECK(fused.points[i].p == two_pass.points[i].p);
          CHECK(fused.points[i].range == two_pass.points[i].range);
          CHECK(fused.points[i].angle == two_pass.points[i].angle);
          CHECK(fused.points[i].compensated == two_pass.points[i].compensated);
          compensated += two_pass.points[i].compensated ? 1 : 0;
        }
      }
    }
  }
  CHECK(compensated > 100);  // merges with compensated points were compared
}

TEST_CASE("merge_blocks: segment_and_merge and find_segmented_runs, the AVX2 build gives the baseline build's bits") {
  // Random walls at 1-25 m (both sides of T_d, so both eq. (4) factors decide) with range jumps
  // and invalid beams, every scan length from 1 to 600 in steps of 37 (chunk and vector tails),
  // both variants: the same runs and the same bits of every point.
  if (!cpu_supports(Isa::avx2)) SIDESTEP_SKIP("this CPU has no AVX2");
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  const auto same = [&](const PointRuns& a, const PointRuns& b) {
    REQUIRE(a.runs.size() == b.runs.size());
    for (std::size_t k = 0; k < a.runs.size(); ++k) {
      const PointRun& f = a.runs[k];
      const PointRun& t = b.runs[k];
      REQUIRE((f.begin == t.begin && f.end == t.end && f.first_beam == t.first_beam && f.last_beam == t.last_beam));
      for (std::size_t i = f.begin; i < f.end; ++i) {
        const ScanPoint& x = a.points[i];
        const ScanPoint& y = b.points[i];
        REQUIRE((bits(x.p.x()) == bits(y.p.x()) && bits(x.p.y()) == bits(y.p.y()) && bits(x.range) == bits(y.range) &&
                 bits(x.angle) == bits(y.angle) && x.compensated == y.compensated));
      }
    }
  };
  PointRuns baseline, avx2;
  std::size_t compared = 0;
  for (std::size_t n = 1; n <= 600; n += 37) {
    const double increment = 1.5 * M_PI / static_cast<double>(n);
    const BeamTable beams = make_beam_table(-0.75 * M_PI, increment, n);
    std::vector<double> r(n);
    double wall = 1.0 + 24.0 * unit(rng);
    for (std::size_t i = 0; i < n; ++i) {
      const double u = unit(rng);
      if (u < 0.03) wall = 1.0 + 24.0 * unit(rng);
      r[i] = u > 0.95 ? 0.0 : wall + 0.02 * unit(rng);
    }
    for (auto variant : {SegmentationVariant::printed, SegmentationVariant::growing}) {
      TrackerParams::Segmentation p;
      p.variant = variant;
      find_segmented_runs(r, beams, increment, p, baseline, Isa::baseline);
      find_segmented_runs(r, beams, increment, p, avx2, Isa::avx2);
      same(avx2, baseline);
      segment_and_merge(r, beams, increment, p, baseline, Isa::baseline);
      segment_and_merge(r, beams, increment, p, avx2, Isa::avx2);
      same(avx2, baseline);
      compared += baseline.runs.size();
    }
  }
  CHECK(compared > 100);  // many runs were compared
}
