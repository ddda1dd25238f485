// `sidestep track INPUT`: replays a recorded laser log through the tracker, writes its
// tracks as JSON Lines and, with ground truth, prints CLEAR MOT.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "bench/cli/commands.hpp"
#include "bench/params/param_set.hpp"
#include "bench/logs/replay.hpp"
#include "bench/trial/stack_proposed.hpp"
#include "core/input_error.hpp"
#include "core/output_error.hpp"

namespace sidestep::cli {

namespace {

struct TrackArgs {
  std::string input;
  std::string format;
  std::string meta, odom, gt, out;
  std::string preset = "experiments";
  std::string circle, segmentation, median;  // empty: the preset's
  std::vector<std::string> sets;             // --set tracker.KEY=VALUE, after the flags above
  std::string score = "dynamic";
  std::string background = "none";
};

template <typename E>
E pick(const std::string& flag, const std::string& value, std::initializer_list<std::pair<const char*, E>> options) {
  std::string names;
  for (const auto& [name, e] : options) {
    if (value == name) return e;
    names += names.empty() ? name : std::string(", ") + name;
  }
  throw InputError(describe_input_error("<command line>", 0, flag, "expected one of " + names, value));
}

const char* median_name(tracker::MedianMode m) {
  switch (m) {
    case tracker::MedianMode::centered: return "centered";
    case tracker::MedianMode::causal: return "causal";
    case tracker::MedianMode::spatial: return "spatial";
    case tracker::MedianMode::off: return "off";
  }
  return "?";
}

int run_track(const TrackArgs& a) {
  namespace fs = std::filesystem;
  using bench::ReplayFormat;
  bench::ReplayOptions opt;
  opt.params = bench::preset_params(a.preset, "--preset").tracker;
  if (!a.circle.empty())
    opt.params.classification.circle_variant = pick<tracker::CircleVariant>(
        "--circle", a.circle, {{"chord", tracker::CircleVariant::chord_midpoint}, {"lsq", tracker::CircleVariant::least_squares}});
  if (!a.segmentation.empty())
    opt.params.segmentation.variant = pick<tracker::SegmentationVariant>(
        "--segmentation", a.segmentation,
        {{"printed", tracker::SegmentationVariant::printed}, {"growing", tracker::SegmentationVariant::growing}});
  if (!a.median.empty())
    opt.params.preprocess.median_mode = pick<tracker::MedianMode>(
        "--median", a.median,
        {{"centered", tracker::MedianMode::centered}, {"causal", tracker::MedianMode::causal},
         {"spatial", tracker::MedianMode::spatial}, {"off", tracker::MedianMode::off}});
  opt.params = bench::with_tracker_sets(opt.params, a.sets);
  opt.scored = pick<bench::ScoredTracks>("--score", a.score,
                                         {{"dynamic", bench::ScoredTracks::dynamic}, {"confirmed", bench::ScoredTracks::confirmed}});

  const fs::path input(a.input);
  if (!fs::exists(input)) throw InputError(describe_input_error(a.input, 0, "INPUT", "no such file or folder"));
  const ReplayFormat format = a.format.empty() ? bench::detect_replay_format(input) : bench::parse_replay_format(a.format);
  if (format != ReplayFormat::leg_tracker_csv && (!a.meta.empty() || !a.odom.empty() || !a.gt.empty()))
    throw InputError(describe_input_error("<command line>", 0, "--meta/--odom/--gt", "only apply to --format csv", a.format));

  bench::ReplayLog log;
  switch (format) {
    case ReplayFormat::leg_tracker_csv: {
      bench::LegTrackerInputs in;
      in.input = input;
      if (!a.meta.empty()) in.meta = a.meta;
      if (!a.odom.empty()) in.odom = a.odom;
      if (!a.gt.empty()) in.gt = a.gt;
      log = bench::read_leg_tracker(in);
      break;
    }
    case ReplayFormat::carmen: log = bench::read_carmen(input); break;
    case ReplayFormat::jsonl: log = bench::read_sidestep_jsonl(input); break;
  }

  const bool self_map = pick<bool>("--background", a.background, {{"none", false}, {"self", true}});
  if (self_map) opt.background = bench::build_background_from_log(log);

  std::unique_ptr<std::ofstream> out_file;
  if (!a.out.empty()) {
    out_file = std::make_unique<std::ofstream>(a.out);
    if (!*out_file) throw_output_error(a.out, "--out", "cannot write file");
  }
  const auto t0 = std::chrono::steady_clock::now();  // wall time of the replay, outside any sim loop
  const bench::ReplaySummary s = bench::run_replay(log, opt, out_file.get());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::printf("track: %s (%s, world frame: %s)\n", a.input.c_str(), bench::to_string(format), log.world_frame.c_str());
  const tracker::TrackerParams& tp = opt.params;
  std::printf("  preset=%s circle=%s segmentation=%s median=%s score=%s background=%s\n", a.preset.c_str(),
              tp.classification.circle_variant == tracker::CircleVariant::least_squares ? "lsq" : "chord",
              tp.segmentation.variant == tracker::SegmentationVariant::growing ? "growing" : "printed",
              median_name(tp.preprocess.median_mode), a.score.c_str(), a.background.c_str());
  std::printf("  scans %ld: processed %ld, warming up %ld, rejected %ld (non-increasing stamp / bad pose)\n", s.scans,
              s.processed, s.warming_up, s.rejected);
  std::printf("  per scan: %.1f circles, %.1f segments, latency %.3f s\n", s.mean_circles, s.mean_segments,
              s.mean_latency_s);
  std::printf("  tracks: %ld started, %ld confirmed, %ld dynamic\n", s.tracks_started, s.tracks_confirmed,
              s.tracks_dynamic);
  std::printf("  replay: %.3f s wall, %.0f scans/s\n", wall, wall > 0 ? static_cast<double>(s.scans) / wall : 0.0);
  if (s.mot) {
    const auto& m = *s.mot;
    std::printf("  CLEAR MOT (%s tracks, gate %.2f m, %ld annotated scans, %ld gt objects):\n", a.score.c_str(),
                opt.mot_gate, m.frames, m.gt_objects);
    std::printf("    MOTA %.3f  MOTP %.3f m  ID switches %ld  false positives %ld  misses %ld  matches %ld\n", m.mota,
                m.motp, m.id_switches, m.false_positives, m.misses, m.matches);
    if (m.velocity_samples > 0)
      std::printf("    velocity RMSE %.3f m/s (%ld samples)\n", m.velocity_rmse, m.velocity_samples);
    if (format == ReplayFormat::leg_tracker_csv)
      std::printf("    only scans with annotations are scored; scans without any are not (the annotation does\n"
                  "    not say whether they contain people)\n");
  }
  if (!a.out.empty()) std::printf("  tracks written to %s\n", a.out.c_str());
  return 0;
}

}  // namespace

void register_track_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<TrackArgs>();
  CLI::App* cmd = app.add_subcommand("track", "replay a recorded laser log through the tracker (CSV+meta.json, CARMEN, JSONL)");
  cmd->add_option("INPUT", args->input, "leg_tracker folder or scans CSV, CARMEN log, or sidestep JSONL record")->required();
  cmd->add_option("--format", args->format, "csv | carmen | jsonl (default: from the extension/contents)");
  cmd->add_option("--meta", args->meta, "leg_tracker meta.json (default: beside the scans)");
  cmd->add_option("--odom", args->odom, "leg_tracker odom.csv: track in the odom frame");
  cmd->add_option("--gt", args->gt, "leg_tracker gt_people.csv: score with CLEAR MOT");
  cmd->add_option("--out", args->out, "write tracks as JSON Lines");
  cmd->add_option("--preset", args->preset,
                  "experiments (default: the tracker of the `proposed` stack) | paper (every printed form)");
  cmd->add_option("--circle", args->circle, "chord (paper) | lsq (least-squares fit; experiments)");
  cmd->add_option("--segmentation", args->segmentation, "growing (experiments) | printed (eq. 4 as printed; paper)");
  cmd->add_option("--median", args->median, "centered (paper and experiments) | causal | spatial | off");
  cmd->add_option("--set", args->sets, "a tracker parameter, e.g. --set tracker.kalman.accel_std=0.8 (repeatable; "
                                       "sidestep params lists them)");
  cmd->add_option("--score", args->score, "dynamic (default) | confirmed: which tracks are hypotheses");
  cmd->add_option("--background", args->background,
                  "none (default) | self: background map built from the log (cells hit in >= 15 scans)");
  cmd->callback([args, &exit_code] { exit_code = run_track(*args); });
}

}  // namespace sidestep::cli
