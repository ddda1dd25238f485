#include <catch2/catch.hpp>

#include "bench/logs/replay.hpp"
#include "bench/trial/stack_proposed.hpp"
#include "tests/shared_data.hpp"
#include "tests/skip.hpp"

using namespace sidestep;

TEST_CASE("replay_moving1: general_tracking_moving_1 replays with sane CLEAR MOT for both circle variants") {
  const auto shared = sidestep::testing::shared_dir();
  if (!shared) {
    SIDESTEP_SKIP("../shared absent (set SIDESTEP_SHARED_DIR to the shared data)");
  }
  const auto seq = *shared / "data" / "real" / "leg-tracker" / "general_tracking_moving_1";
  bench::LegTrackerInputs in;
  in.input = seq;
  in.odom = seq / "odom.csv";
  in.gt = seq / "gt_people.csv";
  const auto log = bench::read_leg_tracker(in);
  REQUIRE(log.frames.size() == 873);  // README: 873 scans
  for (auto variant : {tracker::CircleVariant::chord_midpoint, tracker::CircleVariant::least_squares}) {
    bench::ReplayOptions opt;
    opt.params = bench::experiment_tracker_params();  // what `sidestep track` runs by default
    opt.params.classification.circle_variant = variant;
    const auto s = bench::run_replay(log, opt, nullptr);
    CHECK(s.processed == 873);  // the spatial median (experiments preset) needs no warm-up scan
    CHECK(s.rejected == 0);
    REQUIRE(s.mot.has_value());
    // 153 annotations in 123 scans (README); only annotated scans are scored.
    CHECK(s.mot->frames == 123);
    CHECK(s.mot->gt_objects == 153);
    // Sane, not tuned: some people are tracked, matches are within the gate, bookkeeping adds up.
    // With motion evidence (free_space) 13-14 of the 153 match, against 31-39 with the speed gate
    // alone, which also had twice the false positives: results/tracking_moving1.txt.
    CHECK(s.mot->matches >= 10);
    CHECK(s.mot->motp > 0.0);
    CHECK(s.mot->motp < 0.75);
    CHECK(s.mot->matches + s.mot->misses == s.mot->gt_objects);
    CHECK(s.mot->mota <= 1.0);
    CHECK(s.tracks_dynamic > 0);
  }
}
