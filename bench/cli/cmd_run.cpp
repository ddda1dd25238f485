// `sidestep run SCENARIO.yaml [--method NAME] [--seed N] [--set key=value]... [--record FILE.jsonl]
//                [--timing]`: one trial, one JSON line on stdout. The wall time goes to stderr
// (and into the JSON only with --timing), so the same seed prints the same line.
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench/cli/commands.hpp"
#include "bench/record.hpp"
#include "bench/trial.hpp"
#include "sim/input_error.hpp"
#include "sim/scenario.hpp"

namespace sidestep::cli {

namespace {

/// Everything `run` reads from the command line. To add options: a field here, a line in
/// add_run_options(), and its use in run_one().
struct RunOptions {
  std::string scenario;
  std::string method = "direct";
  std::uint64_t seed = 1;
  std::vector<std::string> sets;
  std::string record;
  bool timing = false;
};

void add_run_options(CLI::App& cmd, RunOptions& o) {
  cmd.add_option("scenario", o.scenario, "scenario YAML file (scenarios/*.yaml)")->required();
  cmd.add_option("--method", o.method, "navigation stack: direct (more once registered)")->capture_default_str();
  cmd.add_option("--seed", o.seed, "seed of the trial's one std::mt19937_64")->capture_default_str();
  cmd.add_option("--set", o.sets, "override a scenario key, e.g. --set obstacles.0.speed=1.2 (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  cmd.add_option("--record", o.record, "write every control tick (pose, scan, ground truth) as JSON Lines");
  cmd.add_flag("--timing", o.timing, "include wall_time_s and the *_us_median timings in the JSON line");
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
    throw InputError(describe_input_error("", 0, "--method", "unknown method; known: " + known, o.method));
  }
  std::optional<bench::TrialRecorder> recorder;
  if (!o.record.empty()) {
    recorder.emplace(o.record, o.scenario, o.method, o.seed);
    request.observer = recorder->observer();
  }
  const bench::TrialResult result = bench::run_trial(request);
  std::cout << bench::trial_result_json(result, o.scenario, o.timing).dump() << std::endl;
  std::cerr << "wall_time_s=" << result.wall_time_s << "\n";
  return 0;
}

}  // namespace

void register_run_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "run one trial and print its result as one JSON line");
  add_run_options(*cmd, *options);
  cmd->callback([options, &exit_code] { exit_code = run_one(*options); });
}

}  // namespace sidestep::cli
