#include "bench/experiment_command.hpp"

#include <cmath>
#include <cstdio>

#include "bench/junit.hpp"
#include "bench/params/param_set.hpp"
#include "bench/summary_writer.hpp"
#include "sim/input_error.hpp"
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
/// line marks, and the errors of the block must name its lines.
YAML::Node experiment_block_of(const fs::path& file) {
  try {
    return YAML::LoadFile(file.string())["experiment"];
  } catch (const YAML::Exception& e) {
    throw InputError(describe_input_error(file.string(), e.mark.line + 1, "experiment", e.msg));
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
  const sim::Scenario base = sim::load_scenario(file, args.sets);
  resolve_params("paper", base.params, file.string());  // the tracker:/planner: blocks' validation
  // `base` is loaded for its validation; the experiment block is re-read below for its line numbers
  p.spec = parse_experiment_block(experiment_block_of(file), file, known_methods);
  p.spec.overrides = args.sets;
  if (args.trials) p.spec.trials = *args.trials;
  if (args.seed) p.spec.seed = *args.seed;
  if (args.methods) p.spec.methods = parse_method_list(*args.methods, "--methods", known_methods);
  if (args.speeds) {
    if (!p.spec.sweep)
      throw flag_error("--speeds", "experiment '" + p.spec.name + "' (" + file.string() + ") has no sweep", *args.speeds);
    p.spec.sweep->values = parse_value_list(*args.speeds, "--speeds");
  }
  for (const Condition& c : conditions_of(p.spec)) {
    try {
      p.scenarios.push_back(sim::load_scenario(file, c.overrides));
    } catch (const InputError& e) {
      // Name the sweep's line: the override it applies is the experiment block's.
      throw InputError(describe_input_error(file.string(), p.spec.sweep ? p.spec.sweep->line : 0,
                                            "experiment.sweep", std::string("condition '") + c.label +
                                                "' does not load: " + e.what()));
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
  ExperimentOutcome outcome;
  outcome.report = run_experiment(prepared.spec, scenarios, prepared.out_dir, options);

  SummaryHeader header{{"command", "`" + command_line + "`"}};
  if (prepared.shard.count > 1)
    header.emplace_back("shard", std::to_string(prepared.shard.index) + "/" + std::to_string(prepared.shard.count) +
                                     " (merge the shards with `sidestep merge`)");
  header.emplace_back("trials", std::to_string(outcome.report.records.size()) + " of " +
                                    std::to_string(outcome.report.planned) + " planned (" +
                                    std::to_string(outcome.report.resumed) + " resumed)");
  outcome.rows = write_summaries(prepared.out_dir, "sidestep experiment " + prepared.spec.name, header,
                                 {prepared.spec}, outcome.report.records);
  if (!args.junit.empty()) write_junit(args.junit, outcome.report.records);
  if (args.require_success) outcome.below_gate = rows_below(outcome.rows, *args.require_success);
  return outcome;
}

}  // namespace sidestep::bench
