#include <catch2/catch.hpp>
#include <cmath>

#include "tracker/preprocess.hpp"
#include "bench/fixtures/synthetic_scan.hpp"
#include "tracker/segmentation.hpp"

using namespace sidestep::tracker;

namespace {
Block polar_block(const std::vector<double>& ranges, double increment, std::size_t first = 0) {
  const BeamTable t = make_beam_table(0.0, increment, first + ranges.size());
  std::vector<double> r(first, 0.0);
  r.insert(r.end(), ranges.begin(), ranges.end());
  return find_blocks(r, t).at(0);
}
}  // namespace

TEST_CASE("segment: beam_gap is eq. (3)") {
  // R = 3, 4 at 90 degrees: sqrt(9 + 16 - 0) = 5.
  CHECK(beam_gap(3.0, 4.0, M_PI / 2) == Approx(5.0));
  // Equal ranges: 2 R sin(da / 2).
  CHECK(beam_gap(2.0, 2.0, 0.01) == Approx(4.0 * std::sin(0.005)));
}

TEST_CASE("segment: amplification_factor, eq. (4) printed and growing variants") {
  TrackerParams::Segmentation p;  // W = 0.354, T_d = 10, k = 0.15
  // Within T_d both give 0.15.
  p.variant = SegmentationVariant::printed;
  CHECK(amplification_factor(5.0, 6.0, p) == Approx(0.15));
  // Printed at R = 20, 20: 0.354 * 400 / (100 * 40) = 0.0354 (smaller than 0.15).
  CHECK(amplification_factor(20.0, 20.0, p) == Approx(0.0354));
  p.variant = SegmentationVariant::growing;
  CHECK(amplification_factor(5.0, 6.0, p) == Approx(0.15));
  // Growing at R = 20, 20: 0.15 * 20 / 10 = 0.30; continuous at T_d: 0.15 * 10.2 / 10.
  CHECK(amplification_factor(20.0, 20.0, p) == Approx(0.30));
  CHECK(amplification_factor(10.2, 10.2, p) == Approx(0.153));
}

TEST_CASE("segment: splits where the gap exceeds k W") {
  TrackerParams::Segmentation p;
  // 0.01 rad apart: 1 -> 1 is 0.01 m (< 0.15 * 0.354 = 0.0531), 1 -> 2 is ~1.0 m: split there.
  const Block b = polar_block({1, 1, 1, 2, 2}, 0.01);
  const auto out = segment({b}, 0.01, p);
  REQUIRE(out.size() == 2);
  CHECK(out[0].points.size() == 3);
  CHECK(out[0].first_beam == 0);
  CHECK(out[0].last_beam == 2);
  CHECK(out[1].first_beam == 3);
  CHECK(out[1].last_beam == 4);
}

TEST_CASE("segment: the printed variant fragments a far wall, the growing one keeps it") {
  // 15 m, 0.004 rad apart: gap 2 * 15 * sin(0.002) = 0.060 m.
  // Printed: k = 0.354 * 225 / (100 * 30) = 0.02655, k W = 0.0094 < 0.060: every beam splits.
  // Growing: k = 0.15 * 15 / 10 = 0.225, k W = 0.0797 > 0.060: one block.
  const Block b = polar_block({15, 15, 15, 15}, 0.004);
  TrackerParams::Segmentation p;
  p.variant = SegmentationVariant::printed;
  CHECK(segment({b}, 0.004, p).size() == 4);
  p.variant = SegmentationVariant::growing;
  CHECK(segment({b}, 0.004, p).size() == 1);
}

TEST_CASE("segment: find_segmented_runs equals find_blocks then segment") {
  // A scene with every case: discs in front of walls (range jumps), a far wall beyond
  // T_d = 10 m (the printed and growing k differ there), open sky (invalid beams), and a
  // single-beam gap made by a NaN return.
  sidestep::Scan scan = sidestep::testing::cast_scan(
      sidestep::Pose2{}, {{2.0, 0.5, 0.15}, {3.0, -1.0, 0.1}, {6.0, 2.0, 0.3}},
      {{12.0, -8.0, 12.0, 8.0}, {-2.0, 3.0, 4.0, 3.0}}, 0.0);
  scan.ranges[400] = std::nan("");
  const std::vector<double> ranges = range_filter(scan);
  const BeamTable beams = make_beam_table(scan.angle_min, scan.angle_increment, ranges.size());
  for (auto variant : {SegmentationVariant::printed, SegmentationVariant::growing}) {
    TrackerParams::Segmentation p;
    p.variant = variant;
    const auto two_pass = segment(find_blocks(ranges, beams), scan.angle_increment, p);
    const auto one_pass = to_blocks(find_segmented_runs(ranges, beams, scan.angle_increment, p));
    REQUIRE(two_pass.size() > 5);  // the scene is not trivially one block
    REQUIRE(one_pass.size() == two_pass.size());
    for (std::size_t k = 0; k < one_pass.size(); ++k) {
      CHECK(one_pass[k].first_beam == two_pass[k].first_beam);
      CHECK(one_pass[k].last_beam == two_pass[k].last_beam);
      REQUIRE(one_pass[k].points.size() == two_pass[k].points.size());
      for (std::size_t i = 0; i < one_pass[k].points.size(); ++i) {
        CHECK(one_pass[k].points[i].p == two_pass[k].points[i].p);  // bit-equal
        CHECK(one_pass[k].points[i].range == two_pass[k].points[i].range);
        CHECK(one_pass[k].points[i].angle == two_pass[k].points[i].angle);
      }
    }
  }
  CHECK(find_segmented_runs({}, beams, scan.angle_increment, TrackerParams::Segmentation{}).runs.empty());
}
