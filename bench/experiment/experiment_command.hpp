#pragma once
/// `sidestep experiment NAME|FILE ...` as a library call: resolve the scenario, parse its
/// experiment block, narrow it with the flags, load one scenario per condition, run, write
/// DIR/summary.csv, DIR/summary.md (a grid also its figures) and optionally JUnit, and
/// evaluate --require-success.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench/experiment/experiment_runner.hpp"
#include "bench/experiment/summary_stats.hpp"

namespace sidestep::bench {

/// The flags of `sidestep experiment`, as typed (validated by prepare_experiment).
struct ExperimentArgs {
  std::string target;                  ///< NAME (scenarios/NAME.yaml) or a FILE path
  std::optional<long> trials;          ///< --trials
  std::optional<std::string> speeds;   ///< --speeds LIST|A:B:STEP (the values of the axis labelled "speed")
  std::vector<std::string> sweeps;     ///< --sweep KEY=VALUES, repeatable (a grid)
  std::optional<std::string> methods;  ///< --methods a,b
  int jobs = 0;                        ///< --jobs; 0 = all cores
  std::optional<std::uint64_t> seed;   ///< --seed
  std::filesystem::path out;           ///< --out; empty = out/<name> (+ -shard-K-of-N)
  std::string shard = "1/1";           ///< --shard K/N
  bool resume = false;                 ///< --resume
  std::optional<double> require_success;  ///< --require-success RATE in [0, 1]
  std::filesystem::path junit;         ///< --junit FILE; empty = none
  std::vector<std::string> sets;       ///< --set KEY=VALUE, applied to every condition
  long stop_after = -1;                ///< hidden --stop-after K (kill drills)
};

/// NAME -> ./scenarios/NAME.yaml, else SIDESTEP_SOURCE_DIR/scenarios/NAME.yaml; an existing
/// path or anything ending in .yaml/.yml is a FILE. Throws InputError when nothing exists.
std::filesystem::path resolve_scenario_path(const std::string& target);

/// The spec after the flags, and each condition's loaded scenario.
struct PreparedExperiment {
  ExperimentSpec spec;
  std::vector<sim::Scenario> scenarios;  ///< one per condition
  std::filesystem::path out_dir;
  Shard shard;
};

/// Validates every flag (InputError naming flag and value) and loads the scenarios.
PreparedExperiment prepare_experiment(const ExperimentArgs& args, const std::vector<std::string>& known_methods);

struct ExperimentOutcome {
  RunReport report;
  std::vector<SummaryRow> rows;
  std::vector<std::string> below_gate;  ///< "method condition: rate < RATE" per failing row
};

/// Runs a prepared experiment and writes its outputs. `trial` empty = run_trial.
ExperimentOutcome run_prepared_experiment(const PreparedExperiment& prepared, const ExperimentArgs& args,
                                          const std::string& command_line, const TrialFunction& trial = {},
                                          ProgressSink* progress = nullptr);

/// Per-condition rows (not the overall ones) whose success rate is below `rate`.
std::vector<std::string> rows_below(const std::vector<SummaryRow>& rows, double rate);

}  // namespace sidestep::bench
