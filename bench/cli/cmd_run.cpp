// `sidestep run SCENARIO.yaml [--method NAME] [--seed N] [--set key=value]... [--record FILE.jsonl]
//                [--timing] [--frames DIR] [--video FILE.mp4] [--every N] [--size WxH]`:
//   one trial, one JSON line on stdout. The wall time goes to stderr
// (and into the JSON only with --timing), so the same seed prints the same line.
#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "bench/cli/commands.hpp"
#include "bench/experiment/experiment_record.hpp"
#include "bench/experiment/frame_recorder.hpp"
#include "bench/logs/record.hpp"
#include "bench/trial/trial.hpp"
#include "core/input_error.hpp"
#include "sim/scenario.hpp"

namespace sidestep::cli {

namespace {

/// Everything `run` reads from the command line. To add options: a field here, a line in
/// add_run_options(), and its use in run_one().
struct RunOptions {
  std::string scenario;
  std::string method = "proposed";
  std::uint64_t seed = 1;
  std::vector<std::string> sets;
  std::string record;
  bool timing = false;
  std::string frames;             ///< --frames DIR: PNG frames (off by default: no rendering at all)
  int every = 1;                  ///< --every N: every N-th control tick
  std::string size = "800x600";   ///< --size WxH
  std::string video;              ///< --video FILE.mp4 through ffmpeg, when installed
  bool every_or_size_given = false;  ///< set from the parsed options: need --frames or --video
};

void add_run_options(CLI::App& cmd, RunOptions& o) {
  cmd.add_option("scenario", o.scenario, "scenario YAML file (scenarios/*.yaml)")->required();
  std::string names;
  for (const auto& n : bench::builtin_stacks().names()) names += (names.empty() ? "" : ", ") + n;
  cmd.add_option("--method", o.method, "navigation stack: " + names)->capture_default_str();
  cmd.add_option("--seed", o.seed, "seed of the trial's one std::mt19937_64")->capture_default_str();
  cmd.add_option("--set", o.sets,
                 "override a scenario key, e.g. --set obstacles.0.speed=1.2 or "
                 "--set planner.teb.min_obstacle_dist=0.3 (repeatable; see sidestep params)")
      ->take_all()
      ->allow_extra_args(false);
  cmd.add_option("--record", o.record, "write every control tick (pose, scan, ground truth) as JSON Lines");
  cmd.add_flag("--timing", o.timing, "include wall_time_s and the *_us_median timings in the JSON line");
  cmd.add_option("--frames", o.frames, "render PNG frames (OSMesa, off-screen) into DIR");
  cmd.add_option("--video", o.video, "render and encode FILE.mp4 with ffmpeg (apt-get install ffmpeg)");
  cmd.add_option("--every", o.every, "with --frames/--video: render every N-th control tick")->capture_default_str();
  cmd.add_option("--size", o.size, "with --frames/--video: frame size WxH in pixels")->capture_default_str();
}

int run_one(const RunOptions& o) {
  const sim::Scenario scenario = sim::load_scenario(o.scenario, o.sets);
  const bench::StackRegistry registry = bench::builtin_stacks();
  bench::TrialRequest request;
  request.scenario = &scenario;
  request.method = o.method;
  request.seed = o.seed;
  request.registry = &registry;
  if (!registry.contains(o.method)) {
    std::string known;
    for (const auto& n : registry.names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError(describe_input_error("command line", 0, "--method", "unknown method; known: " + known, o.method));
  }
  std::optional<bench::TrialRecorder> recorder;
  if (!o.record.empty()) {
    recorder.emplace(o.record, o.scenario, o.method, o.seed);
    request.observer = recorder->observer();
  }
  if (o.every_or_size_given && o.frames.empty() && o.video.empty()) {
    throw InputError(describe_input_error("command line", 0, "--every/--size",
                                          "needs --frames DIR or --video FILE.mp4",
                                          "--every " + std::to_string(o.every) + " --size " + o.size));
  }
  std::shared_ptr<render::FrameSink> frames;
  if (!o.frames.empty() || !o.video.empty()) {
    render::FrameSinkOptions fo;
    fo.frames_dir = o.frames;
    fo.every = o.every;
    std::tie(fo.render.width, fo.render.height) = render::parse_frame_size(o.size);
    fo.video_file = o.video;
    fo.video_fps = scenario.lidar.rate_hz / std::max(o.every, 1);  // real time at the control rate
    frames = std::make_shared<render::FrameSink>(fo, &std::cerr);
    request.observer = bench::combine_observers({request.observer, bench::frame_observer(frames)});
  }
  const bench::TrialResult result = bench::run_trial(request);
  if (frames) {
    frames->finish();
    if (!o.frames.empty()) {
      std::cerr << "frames: " << frames->stats().pngs_written << " PNG frames in " << o.frames << "\n";
    }
  }
  nlohmann::ordered_json line{{"method", result.method}, {"scenario", o.scenario}, {"seed", result.seed}};
  line.update(bench::trial_result_json(result, o.timing));
  std::cout << line.dump() << std::endl;
  std::cerr << "wall_time_s=" << result.wall_time_s << "\n";
  return 0;
}

}  // namespace

void register_run_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "run one trial and print its result as one JSON line");
  add_run_options(*cmd, *options);
  cmd->callback([cmd, options, &exit_code] {
    options->every_or_size_given = cmd->count("--every") > 0 || cmd->count("--size") > 0;
    exit_code = run_one(*options);
  });
}

}  // namespace sidestep::cli
