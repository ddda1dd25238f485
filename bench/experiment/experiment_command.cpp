#include "bench/experiment/experiment_command.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "bench/experiment/experiment_figures.hpp"
#include "bench/experiment/junit.hpp"
#include "bench/params/param_set.hpp"
#include "bench/experiment/summary_writer.hpp"
#include "sim/bounded_input.hpp"
#include "core/input_error.hpp"
#include "core/limits.hpp"
#include "core/output_error.hpp"
#include "sim/scenario.hpp"

namespace sidestep::bench {
namespace fs = std::filesystem;

namespace {

InputError flag_error(const std::string& flag, const std::string& message, const std::string& value) {
  return InputError(describe_input_error("<command line>", 0, flag, message, value));
}

bool looks_like_file(const std::string& target) {
  const auto ends_with = [&](const std::string& s) {
    return target.size() >= s.size() && target.compare(target.size() - s.size(), s.size(), s) == 0;
  };
  return ends_with(".yaml") || ends_with(".yml") || target.find('/') != std::string::npos;
}

/// The `experiment:` node straight from the file: the sim loader keeps a clone without
/// line marks, and the errors of the block must name its lines. A file whose block names
/// its scene (`experiment.scenario`) may hold nothing else: no scene key is silently ignored.
YAML::Node experiment_block_of(const fs::path& file) {
  YAML::Node root;
  try {
    root = YAML::Load(read_file_bounded(file, kMaxDocumentBytes));
    check_yaml_bounds(root, file.string());
  } catch (const YAML::Exception& e) {
    throw InputError(describe_input_error(file.string(), e.mark.line + 1, "experiment", e.msg));
  }
  const YAML::Node block = root["experiment"];
  if (block.IsMap() && block["scenario"])
    for (const auto& kv : root)
      if (kv.first.as<std::string>() != "experiment")
        throw InputError(describe_input_error(file.string(), kv.first.Mark().line + 1, kv.first.as<std::string>(),
                                              "a file whose experiment names its scenario holds only the "
                                              "experiment block (put scene keys in the scenario or use --set)"));
  return block;
}

/// Loads the scene with each axis value alone, so that a bad key or value is reported as
/// that axis' (the flag, or the block's line), before the grid's conditions load.
void check_axes_load(const ExperimentSpec& spec, const fs::path& scene) {
  for (const Sweep& axis : spec.sweeps) {
    for (const AxisValue& v : axis.values) {
      std::vector<std::string> overrides = spec.overrides;
      overrides.push_back(axis.key + "=" + v.text);
      try {
        (void)sim::load_scenario(scene, overrides);
      } catch (const InputError& e) {
        const std::string what = "the scenario with " + axis.key + "=" + v.text + " does not load: " + e.what();
        if (axis.from_flag) throw flag_error("--sweep " + axis.key, what, v.text);
        throw InputError(describe_input_error(spec.scenario_file.string(), axis.line, "experiment.sweep", what, v.text));
      }
    }
  }
}

}  // namespace

fs::path resolve_scenario_path(const std::string& target) {
  if (target.empty()) throw flag_error("NAME|FILE", "empty experiment name", target);
  if (looks_like_file(target) || fs::is_regular_file(target)) {
    if (!fs::is_regular_file(target)) throw flag_error("NAME|FILE", "no such scenario file", target);
    return target;
  }
  const fs::path local = fs::path("scenarios") / (target + ".yaml");
  if (fs::is_regular_file(local)) return local;
  const fs::path source = fs::path(SIDESTEP_SOURCE_DIR) / "scenarios" / (target + ".yaml");
  if (fs::is_regular_file(source)) return source;
  throw flag_error("NAME|FILE", "no scenario of that name in ./scenarios or " + (fs::path(SIDESTEP_SOURCE_DIR) / "scenarios").string(),
                   target);
}

PreparedExperiment prepare_experiment(const ExperimentArgs& args, const std::vector<std::string>& known_methods) {
  PreparedExperiment p;
  if (args.jobs < 0 || args.jobs > 4096) throw flag_error("--jobs", "must be in [1, 4096] (0 or absent: all cores)", std::to_string(args.jobs));
  if (args.trials && (*args.trials < 1 || *args.trials > 1000000))
    throw flag_error("--trials", "must be in [1, 1000000]", std::to_string(*args.trials));
  if (args.require_success && !(*args.require_success >= 0.0 && *args.require_success <= 1.0))
    throw flag_error("--require-success", "must be a fraction in [0, 1]", std::to_string(*args.require_success));
  if (args.stop_after < -1) throw flag_error("--stop-after", "must be >= 0", std::to_string(args.stop_after));
  p.shard = parse_shard(args.shard);

  const fs::path file = resolve_scenario_path(args.target);
  p.spec = parse_experiment_block(experiment_block_of(file), file, known_methods);
  const fs::path scene = p.spec.scene_file.empty() ? file : p.spec.scene_file;
  const sim::Scenario base = sim::load_scenario(scene, args.sets);  // the flags' validation before the sweep's
  resolve_params("paper", base.params, scene.string());  // and the tracker:/planner: blocks'
  p.spec.overrides = args.sets;
  if (args.trials) p.spec.trials = *args.trials;
  if (args.seed) p.spec.seed = *args.seed;
  if (args.methods) p.spec.methods = parse_method_list(*args.methods, "--methods", known_methods);
  apply_sweep_flags(p.spec, args.speeds, args.sweeps);
  check_axes_load(p.spec, scene);
  for (const Condition& c : conditions_of(p.spec)) {
    try {
      p.scenarios.push_back(sim::load_scenario(scene, c.overrides));
    } catch (const InputError& e) {
      throw InputError(describe_input_error(file.string(), 0, "experiment.sweep",
                                            "condition '" + c.label + "' does not load: " + e.what()));
    }
  }

  p.out_dir = args.out;
  if (p.out_dir.empty()) {
    p.out_dir = fs::path("out") / p.spec.name;
    if (p.shard.count > 1)
      p.out_dir += "-shard-" + std::to_string(p.shard.index) + "-of-" + std::to_string(p.shard.count);
  }
  return p;
}

std::vector<std::string> rows_below(const std::vector<SummaryRow>& rows, double rate) {
  std::vector<std::string> out;
  for (const SummaryRow& r : rows) {
    if (r.is_overall() || r.success_rate >= rate) continue;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4g < %.4g", r.success_rate, rate);
    out.push_back(r.experiment + " " + r.method + (r.condition.empty() ? "" : " " + r.condition) + ": success rate " + buf);
  }
  return out;
}

ExperimentOutcome run_prepared_experiment(const PreparedExperiment& prepared, const ExperimentArgs& args,
                                          const std::string& command_line, const TrialFunction& trial,
                                          ProgressSink* progress) {
  std::vector<const sim::Scenario*> scenarios;
  for (const auto& s : prepared.scenarios) scenarios.push_back(&s);
  RunOptions options;
  options.jobs = args.jobs;
  options.shard = prepared.shard;
  options.resume = args.resume;
  options.stop_after = args.stop_after;
  options.trial = trial;
  options.progress = progress;
  if (!args.junit.empty()) require_writable_file(args.junit, "--junit");  // before the first trial
  ExperimentOutcome outcome;
  outcome.report = run_experiment(prepared.spec, scenarios, prepared.out_dir, options);
  if (outcome.report.dropped_partial_line)
    std::cerr << "sidestep: --resume dropped the torn last line of " << (prepared.out_dir / "trials.jsonl").string()
              << " (" << outcome.report.dropped_partial_bytes << " bytes after the last newline, a write cut short)"
              << "; its trial runs again\n";

  SummaryHeader header{{"command", "`" + command_line + "`"}};
  if (prepared.shard.count > 1)
    header.emplace_back("shard", std::to_string(prepared.shard.index) + "/" + std::to_string(prepared.shard.count) +
                                     " (merge the shards with `sidestep merge`)");
  header.emplace_back("trials", std::to_string(outcome.report.records.size()) + " of " +
                                    std::to_string(outcome.report.planned) + " planned (" +
                                    std::to_string(outcome.report.resumed) + " resumed)");
  outcome.rows = write_summaries(prepared.out_dir, "sidestep experiment " + prepared.spec.name, header,
                                 {prepared.spec}, outcome.report.records);
  write_grid_figures(prepared.out_dir, {prepared.spec}, outcome.rows);
  if (!args.junit.empty()) write_junit(args.junit, outcome.report.records);
  if (args.require_success) outcome.below_gate = rows_below(outcome.rows, *args.require_success);
  return outcome;
}

}  // namespace sidestep::bench
