#pragma once
/// Runs an experiment's trials on a std::thread pool, appending one record per finished
/// trial to DIR/trials.jsonl (flushed at once, so a killed run loses no finished trial).
/// Which trials, their seeds and their records do not depend on --jobs or on the order in
/// which workers finish; --shard K/N takes every N-th trial of the full list, starting at
/// the K-th; --resume skips trials already in the file (after dropping a partial last line).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "bench/experiment/experiment_grid.hpp"
#include "bench/experiment/experiment_record.hpp"
#include "bench/experiment/experiment_spec.hpp"
#include "bench/experiment/progress.hpp"
#include "bench/experiment/trial_rows.hpp"
#include "bench/trial/trial.hpp"

namespace sidestep::bench {

/// The trial function the runner calls; run_trial in production, a fake in tests.
using TrialFunction = std::function<TrialResult(const TrialRequest&)>;

/// Shard K of N (1-based): trial j of the full ordered list belongs to it iff j % N == K-1.
struct Shard {
  int index = 1;
  int count = 1;
};
/// "K/N" with 1 <= K <= N. Throws InputError naming --shard and the value.
Shard parse_shard(const std::string& text);

/// One trial to run: its key, its seed and its condition's scenario.
struct TrialJob {
  TrialRecord identity;                      ///< key, condition, seed filled; result empty
  const sim::Scenario* scenario = nullptr;
};

/// Every trial of the spec in canonical order (condition, then method, then trial index),
/// restricted to `shard`. `scenarios[c]` is condition c's scenario (may be null in tests).
std::vector<TrialJob> plan_trials(const ExperimentSpec& spec,
                                  const std::vector<const sim::Scenario*>& scenarios, Shard shard);

struct RunOptions {
  int jobs = 0;                 ///< worker threads; 0 = std::thread::hardware_concurrency()
  Shard shard;
  bool resume = false;          ///< keep DIR/trials.jsonl and skip its trials; else start it over
  long stop_after = -1;         ///< >= 0: start no more than this many new trials (tests, kill drills)
  TrialFunction trial;          ///< empty: run_trial
  ProgressSink* progress = nullptr;  ///< optional
  const StackRegistry* registry = nullptr;  ///< passed into each TrialRequest
};

struct RunReport {
  std::vector<TrialRow> records;     ///< this shard's records (resumed + new) as rows, record_order
  long resumed = 0;                  ///< records found in the file and kept
  long ran = 0;                      ///< trials run now
  long planned = 0;                  ///< trials of this shard
  bool dropped_partial_line = false;
  std::size_t dropped_partial_bytes = 0;  ///< --resume: length of the torn last line dropped
};

/// Runs the planned trials of `spec` into `out_dir` (created). Throws InputError when an
/// existing record disagrees with the spec (another --seed), or when a trial throws it.
RunReport run_experiment(const ExperimentSpec& spec, const std::vector<const sim::Scenario*>& scenarios,
                         const std::filesystem::path& out_dir, const RunOptions& options);

}  // namespace sidestep::bench
