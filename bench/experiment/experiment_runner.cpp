#include "bench/experiment/experiment_runner.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <tuple>

#include "bench/experiment/experiment_parameters.hpp"
#include "bench/experiment/seed.hpp"
#include "bench/io/work_queue.hpp"
#include "bench/trial/global_path.hpp"
#include "core/input_error.hpp"
#include "core/output_error.hpp"

namespace sidestep::bench {
namespace fs = std::filesystem;

Shard parse_shard(const std::string& text) {
  auto fail = [&](const std::string& msg) {
    throw InputError(describe_input_error("<command line>", 0, "--shard", msg, text));
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos) fail("expected K/N");
  Shard s;
  try {
    std::size_t used_k = 0, used_n = 0;
    const std::string k = text.substr(0, slash), n = text.substr(slash + 1);
    s.index = std::stoi(k, &used_k);
    s.count = std::stoi(n, &used_n);
    if (used_k != k.size() || used_n != n.size()) fail("expected K/N with integers");
  } catch (const std::logic_error&) {
    fail("expected K/N with integers");
  }
  if (s.count < 1 || s.index < 1 || s.index > s.count) fail("need 1 <= K <= N");
  return s;
}

std::vector<TrialJob> plan_trials(const ExperimentSpec& spec,
                                  const std::vector<const sim::Scenario*>& scenarios, Shard shard) {
  std::vector<TrialJob> jobs;
  long global = 0;
  for (const Condition& c : conditions_of(spec)) {
    for (const std::string& method : spec.methods) {
      for (long t = 0; t < spec.trials; ++t, ++global) {
        if (global % shard.count != shard.index - 1) continue;
        TrialJob job;
        job.identity.key = TrialKey{spec.name, method, c.label, t};
        job.identity.condition_index = c.index;
        job.identity.condition_value = c.value;
        job.identity.axes = c.axes;
        job.identity.seed = derive_trial_seed(spec.seed, spec.name, c.label, static_cast<std::uint64_t>(t));
        job.scenario = static_cast<std::size_t>(c.index) < scenarios.size() ? scenarios[c.index] : nullptr;
        jobs.push_back(std::move(job));
      }
    }
  }
  return jobs;
}

namespace {

std::string seed_mismatch(const TrialKey& k) {
  return "record " + k.experiment + "/" + k.method + "/" + k.condition + "/" + std::to_string(k.trial) +
         " has another seed than this run derives (was it written with another --seed?)";
}

/// Throws InputError when two of the records on `lines` of `file` are of one trial and
/// differ in a deterministic field. Reads the file again: duplicates are rare and only their
/// full records are held.
void check_duplicates_agree(const fs::path& file, const std::set<long>& lines) {
  std::map<TrialKey, TrialRecord> first;
  for_each_record(file, [&](const TrialRecord& r, long line) {
    if (!lines.count(line)) return;
    const auto [it, inserted] = first.emplace(r.key, r);
    if (!inserted && !same_deterministic_fields(it->second, r))
      throw InputError(describe_input_error(file.string(), 0, "trial",
                                            "conflicting duplicate records for trial " + std::to_string(r.key.trial)));
  });
}

struct PlannedRows {
  std::vector<TrialRow> rows;  ///< record_order, one per trial
  TrialsFileExtent extent;
};

/// The planned trials in `file` as rows, one per trial (the first in the file of identical
/// duplicates). Streams the file: a batch of any size is read back in the memory of its rows.
/// Throws InputError for a record with another seed than the plan's, or conflicting duplicates.
PlannedRows planned_rows_in_file(const fs::path& file, const std::map<TrialKey, const TrialJob*>& plan) {
  TrialRowMaker make;
  PlannedRows out;
  std::vector<TrialRow>& rows = out.rows;
  rows.reserve(plan.size());
  out.extent = for_each_record(file, [&](const TrialRecord& r, long line) {
    const auto p = plan.find(r.key);
    if (p == plan.end()) return;
    if (r.seed != p->second->identity.seed)
      throw InputError(describe_input_error(file.string(), 0, "seed", seed_mismatch(r.key), std::to_string(r.seed)));
    rows.push_back(make(r, line));
  });
  const auto by_key_then_line = [](const TrialRow& a, const TrialRow& b) {
    const TrialGroup &x = *a.group, &y = *b.group;
    return std::tie(x.experiment, x.method, x.condition, a.trial, a.line) <
           std::tie(y.experiment, y.method, y.condition, b.trial, b.line);
  };
  const auto same_key = [](const TrialRow& a, const TrialRow& b) { return a.key() == b.key(); };
  std::sort(rows.begin(), rows.end(), by_key_then_line);
  std::set<long> duplicate_lines;
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (same_key(rows[i - 1], rows[i])) duplicate_lines.insert({rows[i - 1].line, rows[i].line});
  if (!duplicate_lines.empty()) check_duplicates_agree(file, duplicate_lines);
  rows.erase(std::unique(rows.begin(), rows.end(), same_key), rows.end());
  std::sort(rows.begin(), rows.end(), row_order);
  return out;
}

}  // namespace

RunReport run_experiment(const ExperimentSpec& spec, const std::vector<const sim::Scenario*>& scenarios,
                         const fs::path& out_dir, const RunOptions& options) {
  if (options.jobs < 0)
    throw InputError(describe_input_error("<command line>", 0, "--jobs", "must be >= 1", std::to_string(options.jobs)));
  require_writable_dir(out_dir, "--out");
  ExperimentSpec recorded = spec;
  if (recorded.parameters.is_null())
    recorded.parameters = parameters_in_effect(spec, scenarios, options.registry ? *options.registry : builtin_stacks());
  write_specs_file(out_dir / "experiment.json", {recorded});

  const std::vector<TrialJob> plan = plan_trials(spec, scenarios, options.shard);
  std::map<TrialKey, const TrialJob*> by_key;
  for (const TrialJob& j : plan) by_key.emplace(j.identity.key, &j);

  const fs::path file = out_dir / "trials.jsonl";
  RunReport report;
  report.planned = static_cast<long>(plan.size());
  if (options.resume) {
    PlannedRows existing = planned_rows_in_file(file, by_key);
    report.dropped_partial_line = existing.extent.partial_tail;
    report.dropped_partial_bytes = existing.extent.partial_tail ? fs::file_size(file) - existing.extent.complete_bytes : 0;
    if (existing.extent.partial_tail) fs::resize_file(file, existing.extent.complete_bytes);
    report.records = std::move(existing.rows);
  } else {
    std::ofstream(file, std::ios::binary | std::ios::trunc);
  }
  report.resumed = static_cast<long>(report.records.size());

  std::vector<const TrialJob*> pending;
  {
    std::map<TrialKey, bool> done;
    for (const TrialRow& r : report.records) done[r.key()] = true;
    for (const TrialJob& j : plan)
      if (!done.count(j.identity.key)) pending.push_back(&j);
  }

  std::ofstream out(file, std::ios::binary | std::ios::app);
  if (!out) throw_output_error(file, "--out", "cannot open for appending");
  const TrialFunction trial = options.trial ? options.trial : TrialFunction(run_trial);
  long successes = 0;
  for (const TrialRow& r : report.records) successes += r.outcome == Outcome::success ? 1 : 0;
  if (options.progress)
    options.progress->start(spec.name, report.planned, report.resumed, successes);
  // While trials run, records live on disk only, so memory stays flat over any batch size;
  // they are read back once at the end, as rows.
  report.records.clear();
  report.records.shrink_to_fit();
  long finished = report.resumed;

  std::mutex mutex;  // guards out, successes and report
  KnownMapCache known_maps;  // the trials' known-map planners and goal fields (same bits, built once)
  auto run_one = [&](const TrialJob& job) {
    TrialRecord record = job.identity;
    TrialRequest request;
    request.scenario = job.scenario;
    request.method = record.key.method;
    request.seed = record.seed;
    request.registry = options.registry;
    request.known_maps = &known_maps;
    const auto t0 = std::chrono::steady_clock::now();
    record.result = trial(request);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!(record.result.wall_time_s > 0.0)) record.result.wall_time_s = wall;
    record.result.seed = record.seed;
    record.result.method = record.key.method;
    std::lock_guard lock(mutex);
    out << record_line(record);  // each finished trial is on disk before the next is counted
    out.flush();
    if (record.result.outcome == Outcome::success) ++successes;
    ++finished;
    ++report.ran;
    if (options.progress) options.progress->update(finished, successes);
  };

  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t wanted = options.jobs > 0 ? static_cast<std::size_t>(options.jobs) : hw;
  const std::size_t workers = std::max<std::size_t>(1, std::min(wanted, pending.size()));
  std::size_t to_run = pending.size();
  if (options.stop_after >= 0) to_run = std::min(to_run, static_cast<std::size_t>(options.stop_after));
  std::exception_ptr error;
  {
    WorkQueue queue(static_cast<int>(workers), static_cast<int>(workers));
    try {
      for (std::size_t i = 0; i < to_run; ++i) queue.submit([&run_one, job = pending[i]] { run_one(*job); });
      queue.wait();
    } catch (...) {  // the first failed trial; those queued behind it are dropped
      error = std::current_exception();
    }
  }
  if (options.progress) options.progress->finish();
  if (error) std::rethrow_exception(error);
  if (!out) throw_output_error(file, "--out", "write failed");
  out.close();
  report.records = planned_rows_in_file(file, by_key).rows;
  return report;
}

}  // namespace sidestep::bench
