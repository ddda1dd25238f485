// Tracker benchmarks: the whole pipeline on one 751-beam scan (BM_TrackerScan: the experiments'
// tracker; BM_TrackerScanPaperForms: TrackerParams{}), one case per
// stage, and the replay throughput. Table-driven; every case reports the median of 5
// repetitions. Run: build/sidestep_bench --benchmark_filter=Tracker
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <functional>
#include <string>
#include <vector>

#include "bench/logs/replay.hpp"
#include "bench/trial/stack_proposed.hpp"
#include "bench/fixtures/synthetic_scan.hpp"
#include "tracker/association.hpp"
#include "tracker/classify.hpp"
#include "tracker/kalman.hpp"
#include "tracker/preprocess.hpp"
#include "tracker/segmentation.hpp"
#include "tracker/tracker.hpp"

namespace {

using namespace sidestep;
using sidestep::testing::Disc;
using sidestep::testing::Wall;

/// 10 obstacles: 3 walking people (two 0.06 m legs each, swinging), 4 static discs, 3 walls;
/// 751 beams over 270 deg at 10 Hz; sensor static at the origin. `frames` scans of motion.
std::vector<Scan> benchmark_scene(int frames) {
  std::vector<Scan> scans;
  for (int k = 0; k < frames; ++k) {
    const double t = 0.1 * k;
    std::vector<Disc> discs{{2.0, 2.0, 0.15}, {3.5, -1.0, 0.2}, {-1.5, 2.5, 0.1}, {4.0, 3.0, 0.25}};
    const double walk[3][4] = {{1.5, -3.0, 0.0, 1.0}, {5.0, 2.0, -0.8, -0.3}, {3.0, 0.5, 0.2, 0.9}};
    for (const auto& w : walk) {
      const double x = w[0] + w[2] * t, y = w[1] + w[3] * t;
      const double swing = 0.15 * std::sin(2 * M_PI * t / 1.2);
      const double n = std::hypot(w[2], w[3]);
      const double ux = w[2] / n, uy = w[3] / n;  // walking direction; legs 0.2 m apart across it
      discs.push_back({x + swing * ux - 0.1 * uy, y + swing * uy + 0.1 * ux, 0.06});
      discs.push_back({x - swing * ux + 0.1 * uy, y - swing * uy - 0.1 * ux, 0.06});
    }
    const std::vector<Wall> walls{{6, -6, 6, 6}, {-6, 4, 6, 4}, {-6, -5, 6, -5}};
    scans.push_back(testing::cast_scan(Pose2{}, discs, walls, t, 751, -2.35619449, 4.71238898 / 750));
  }
  return scans;
}

/// The crowd: n walkers (two 0.06 m legs each, swinging) in a 30 m x 24 m hall seen from its
/// middle left (sensor at (1, 0), heading +x, 270 deg); walkers start at seeded positions
/// and walk straight at 0.4 .. 1.0 m/s, bouncing off the walls. `beams` over 270 deg.
std::vector<Scan> crowd_scene(int n, int frames, int beams = 751) {
  struct Walker { double x, y, vx, vy; };
  std::mt19937_64 rng(static_cast<std::uint64_t>(n) + 17);
  std::uniform_real_distribution<double> ux(3.0, 28.0), uy(-11.0, 11.0), speed(0.4, 1.0), heading(-M_PI, M_PI);
  std::vector<Walker> walkers;
  for (int i = 0; i < n; ++i) {
    const double v = speed(rng), h = heading(rng);
    walkers.push_back({ux(rng), uy(rng), v * std::cos(h), v * std::sin(h)});
  }
  const std::vector<Wall> walls{{0, -12, 30, -12}, {30, -12, 30, 12}, {30, 12, 0, 12}, {0, 12, 0, -12}};
  std::vector<Scan> scans;
  for (int k = 0; k < frames; ++k) {
    const double t = 0.1 * k;
    std::vector<Disc> discs;
    for (Walker& w : walkers) {
      if (k > 0) {
        w.x += 0.1 * w.vx;
        w.y += 0.1 * w.vy;
        if (w.x < 2.5 || w.x > 29.5) w.vx = -w.vx;
        if (w.y < -11.5 || w.y > 11.5) w.vy = -w.vy;
      }
      const double swing = 0.15 * std::sin(2 * M_PI * t / 1.2);
      const double norm = std::hypot(w.vx, w.vy), ux_ = w.vx / norm, uy_ = w.vy / norm;
      discs.push_back({w.x + swing * ux_ - 0.1 * uy_, w.y + swing * uy_ + 0.1 * ux_, 0.06});
      discs.push_back({w.x - swing * ux_ + 0.1 * uy_, w.y - swing * uy_ - 0.1 * ux_, 0.06});
    }
    scans.push_back(testing::cast_scan(Pose2{1.0, 0.0, 0.0}, discs, walls, t, beams, -2.35619449,
                                       4.71238898 / (beams - 1), 20.0));
  }
  return scans;
}

/// Shared inputs for the per-stage cases: one scan's intermediate results.
struct StageInputs {
  std::vector<Scan> scans = benchmark_scene(100);
  tracker::TrackerParams params = bench::experiment_tracker_params();
  std::vector<double> r0, r1, r2, filtered;
  tracker::BeamTable beams;
  tracker::PointRuns segmented, merged;  // the pipeline's compact blocks
  tracker::PointRuns fused;              // segment_and_merge's reused output
  tracker::Classification classes;
  std::vector<tracker::Circle> circles;
  std::vector<tracker::Track> tracks;
  tracker::AssociationWorkspace association;  // the pipeline's reused storage
  tracker::CoarseAssociation coarse;
  tracker::FineAssociation fine;
  tracker::TrackingWorkspace tracking;

  StageInputs() {
    r0 = tracker::range_filter(scans[10]);
    r1 = tracker::range_filter(scans[11]);
    r2 = tracker::range_filter(scans[12]);
    filtered = tracker::median_filter(&r0, r1, &r2);
    beams = tracker::make_beam_table(scans[11].angle_min, scans[11].angle_increment, scans[11].size());
    segmented = tracker::find_segmented_runs(filtered, beams, scans[11].angle_increment, params.segmentation);
    merged = tracker::merge_runs(segmented, params.segmentation);
    classes = tracker::split_and_classify(tracker::to_blocks(merged), params.classification);
    for (const auto& b : classes.circle_blocks) circles.push_back(tracker::circle_from_block(b, params.classification));
    tracker::Tracker warm(params);
    for (int k = 0; k <= 11; ++k) warm.process(scans[static_cast<std::size_t>(k)]);
    tracks = warm.tracks();
  }
};

StageInputs& inputs() {
  static StageInputs in;  // benchmark fixture, built once outside the timed loops (not in the library)
  return in;
}

/// The whole pipeline with `params`: experiment_tracker_params() (what the trials run) or
/// the paper as printed (TrackerParams{}).
void tracker_scan(benchmark::State& state, const tracker::TrackerParams& params, std::vector<Scan> scans) {
  tracker::Tracker trk(params);
  std::size_t k = 0;
  for (int i = 0; i < 3; ++i, ++k) trk.process(scans[k]);  // fill the median history
  double stamp = scans[k - 1].stamp;  // the timed scans follow the warm-up's last
  std::size_t circles = 0, tracks = 0;
  for (auto _ : state) {
    Scan& s = scans[k % scans.size()];
    stamp += 0.1;
    s.stamp = stamp;  // stamps keep increasing when the 10 s scene loops
    const tracker::TrackerOutput out = trk.process(s);
    circles += out.circles.size();
    tracks += out.tracks.size();
    benchmark::DoNotOptimize(out);
    ++k;
  }
  state.counters["circles"] = static_cast<double>(circles) / static_cast<double>(state.iterations());
  state.counters["tracks"] = static_cast<double>(tracks) / static_cast<double>(state.iterations());
}

/// Tracker cost against the number of movers (range(0), beams 751) or beams (range(1), 25
/// movers): the experiments' tracker; complexity fitted over the family.
void tracker_crowd(benchmark::State& state) {
  const int movers = static_cast<int>(state.range(0)), beams = static_cast<int>(state.range(1));
  tracker_scan(state, bench::experiment_tracker_params(), crowd_scene(movers, 100, beams));
  state.SetComplexityN(state.range(2) == 0 ? movers + 4 : beams);  // obstacles: movers + 4 walls
}

struct StageCase {
  const char* name;
  std::function<void(StageInputs&)> run;
};

const std::vector<StageCase>& stage_cases() {
  static const std::vector<StageCase> cases{
      {"range_filter", [](StageInputs& in) { benchmark::DoNotOptimize(tracker::range_filter(in.scans[11])); }},
      {"median_filter", [](StageInputs& in) { benchmark::DoNotOptimize(tracker::median_filter(&in.r0, in.r1, &in.r2)); }},
      // The stages as the pipeline runs them (tracker.cpp detect_obstacles): blocks are runs.
      {"find_segmented_runs_eq3_4", [](StageInputs& in) {
         benchmark::DoNotOptimize(
             tracker::find_segmented_runs(in.filtered, in.beams, in.scans[11].angle_increment, in.params.segmentation));
       }},
      {"merge_runs_eq5", [](StageInputs& in) { benchmark::DoNotOptimize(tracker::merge_runs(in.segmented, in.params.segmentation)); }},
      {"segment_and_merge_eq3_5", [](StageInputs& in) {  // the two above in one pass, as detect_obstacles runs it
         tracker::segment_and_merge(in.filtered, in.beams, in.scans[11].angle_increment, in.params.segmentation, in.fused);
         benchmark::DoNotOptimize(in.fused);
       }},
      {"classify_runs_alg1", [](StageInputs& in) {
         benchmark::DoNotOptimize(tracker::classify_runs(in.merged, in.params.classification));
       }},
      {"circle_chord_midpoint", [](StageInputs& in) {
         for (const auto& b : in.classes.circle_blocks) benchmark::DoNotOptimize(tracker::circle_chord_midpoint(b, in.params.classification));
       }},
      {"circle_least_squares", [](StageInputs& in) {
         for (const auto& b : in.classes.circle_blocks) benchmark::DoNotOptimize(tracker::circle_least_squares(b, in.params.classification));
       }},
      {"detect_obstacles", [](StageInputs& in) {
         benchmark::DoNotOptimize(tracker::detect_obstacles(in.filtered, in.scans[11], in.beams, in.params, nullptr));
       }},
      {"coarse_fine_association", [](StageInputs& in) {  // as update_tracks runs them, storage reused
         tracker::coarse_association(in.tracks, in.circles, 1.2, in.params, in.coarse, in.association);
         tracker::fine_association(in.coarse, static_cast<int>(in.tracks.size()), static_cast<int>(in.circles.size()),
                                   in.fine, in.association);
         benchmark::DoNotOptimize(in.fine);
       }},
      {"kalman_predict_update_all_tracks", [](StageInputs& in) {
         std::vector<tracker::Track> t = in.tracks;
         for (auto& tr : t) {
           tracker::kalman_predict(tr.kf, 0.1, in.params.kalman);
           tracker::kalman_update(tr.kf, Eigen::Vector3d(tr.kf.x(0), tr.kf.x(2), tr.kf.x(4)), in.params.kalman);
         }
         benchmark::DoNotOptimize(t);
       }},
      {"update_tracks", [](StageInputs& in) {
         std::vector<tracker::Track> t = in.tracks;
         std::int64_t next_id = 1000;
         tracker::update_tracks(t, in.circles, 1.2, in.params, next_id, nullptr, in.tracking);
         benchmark::DoNotOptimize(t);
       }},
  };
  return cases;
}

void BM_TrackerReplay(benchmark::State& state) {
  // The annotated real sequence when ../shared is present, else 300 synthetic scans.
  namespace fs = std::filesystem;
  const fs::path seq = fs::path(SIDESTEP_SOURCE_DIR) / ".." / "shared" / "data" / "real" / "leg-tracker" /
                       "general_tracking_moving_1";
  bench::ReplayLog log;
  if (fs::is_directory(seq)) {
    bench::LegTrackerInputs in;
    in.input = seq;
    in.odom = seq / "odom.csv";
    in.gt = seq / "gt_people.csv";
    log = bench::read_leg_tracker(in);
    state.SetLabel("general_tracking_moving_1");
  } else {
    for (const Scan& s : benchmark_scene(300)) log.frames.push_back(bench::ReplayFrame{s, 0, false, {}, false});
    state.SetLabel("synthetic (../shared absent)");
  }
  bench::ReplayOptions opt;
  opt.params = bench::experiment_tracker_params();  // as `sidestep track` by default
  for (auto _ : state) benchmark::DoNotOptimize(bench::run_replay(log, opt, nullptr));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(log.frames.size()));
  state.counters["scans_per_s"] =
      benchmark::Counter(static_cast<double>(log.frames.size()), benchmark::Counter::kIsIterationInvariantRate);
}

int register_tracker_benchmarks() {
  const auto median_of_5 = [](benchmark::internal::Benchmark* b) {
    b->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);
  };
  median_of_5(benchmark::RegisterBenchmark("BM_TrackerScan", [](benchmark::State& st) {
    tracker_scan(st, bench::experiment_tracker_params(), benchmark_scene(100));
  }));
  median_of_5(benchmark::RegisterBenchmark("BM_TrackerScanPaperForms", [](benchmark::State& st) {
    tracker_scan(st, tracker::TrackerParams{}, benchmark_scene(100));
  }));
  // BM_TrackerCrowd/<movers>/751/0: against obstacles; BM_TrackerBeams/25/<beams>/1: against beams.
  auto* crowd = benchmark::RegisterBenchmark("BM_TrackerCrowd", tracker_crowd);
  for (int n : {0, 10, 25, 50, 100}) crowd->Args({n, 751, 0});
  median_of_5(crowd->Complexity(benchmark::oN));
  auto* beams = benchmark::RegisterBenchmark("BM_TrackerBeams", tracker_crowd);
  for (int b : {188, 376, 751, 1502, 3004}) beams->Args({25, b, 1});
  median_of_5(beams->Complexity(benchmark::oN));
  for (const StageCase& c : stage_cases())
    median_of_5(benchmark::RegisterBenchmark((std::string("BM_TrackerStage/") + c.name).c_str(),
                                             [&c](benchmark::State& st) {
                                               StageInputs& in = inputs();
                                               for (auto _ : st) c.run(in);
                                             }));
  benchmark::RegisterBenchmark("BM_TrackerReplay", BM_TrackerReplay)
      ->Repetitions(3)
      ->ReportAggregatesOnly(true)
      ->Unit(benchmark::kMillisecond);
  return 0;
}

const int tracker_benchmarks_registered = register_tracker_benchmarks();

}  // namespace
