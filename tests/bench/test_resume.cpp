// --resume after a killed run: the finished trials are kept, a partial last line (the
// write the kill interrupted) is dropped, and the rest is run: no duplicate, no gap.
#include <catch2/catch.hpp>

#include <fstream>
#include <functional>
#include <set>

#include "core/input_error.hpp"
#include "tests/bench/test_experiment_fakes.hpp"

using namespace sidestep::bench;
using sidestep::testing::fake_spec;
using sidestep::testing::run_fake;
using sidestep::testing::scratch_dir;

namespace {
/// Every planned key appears exactly once in the file.
void require_complete_and_unique(const std::filesystem::path& file, const ExperimentSpec& spec) {
  const TrialsFile f = read_trials_file(file);
  CHECK_FALSE(f.partial_tail);
  std::set<TrialKey> keys;
  for (const auto& r : f.records) CHECK(keys.insert(r.key).second);  // no duplicate
  const auto plan = plan_trials(spec, {}, Shard{});
  CHECK(keys.size() == plan.size());  // no gap
  for (const auto& job : plan) CHECK(keys.count(job.identity.key) == 1);
}

/// Stops `spec` after `stop_after` trials (jobs 2), resumes it: the rest run, no duplicate,
/// no gap, and the same bits as a run never interrupted.
void stop_resume_and_compare(const ExperimentSpec& spec, const std::string& name, long stop_after) {
  const auto dir = scratch_dir(name), reference = scratch_dir(name + "-ref");
  RunOptions o;
  o.jobs = 2;
  o.stop_after = stop_after;
  CHECK(run_fake(spec, dir, o).ran == stop_after);
  CHECK(static_cast<long>(read_trials_file(dir / "trials.jsonl").records.size()) == stop_after);
  o.stop_after = -1;
  o.resume = true;
  const RunReport second = run_fake(spec, dir, o);
  const long planned = static_cast<long>(plan_trials(spec, {}, Shard{}).size());
  CHECK(second.resumed == stop_after);
  CHECK(second.ran == planned - stop_after);
  require_complete_and_unique(dir / "trials.jsonl", spec);
  CHECK(run_fake(spec, reference, RunOptions{}).records.size() == second.records.size());
  const auto whole = sidestep::testing::records_in(reference), resumed = sidestep::testing::records_in(dir);
  REQUIRE(whole.size() == resumed.size());
  for (std::size_t i = 0; i < whole.size(); ++i) CHECK(same_deterministic_fields(whole[i], resumed[i]));
}
}  // namespace

TEST_CASE("resume: a run stopped after K trials completes without duplicates") {
  stop_resume_and_compare(fake_spec(4), "resume-stop", 5);  // 16 trials: 5, then 11
}

TEST_CASE("resume: a partial last line from a kill is dropped and re-run") {
  const ExperimentSpec spec = fake_spec(3);  // 12 trials
  const auto dir = scratch_dir("resume-truncate");
  RunOptions o;
  o.stop_after = 7;
  run_fake(spec, dir, o);
  // Simulate the kill mid-write: cut the file in the middle of its 7th line.
  const auto file = dir / "trials.jsonl";
  const auto size = std::filesystem::file_size(file);
  std::string text;
  {
    std::ifstream in(file, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const auto sixth_end = text.rfind('\n', text.size() - 2) + 1;  // end of line 6
  const auto cut = sixth_end + (size - sixth_end) / 2;
  std::filesystem::resize_file(file, cut);
  const TrialsFile damaged = read_trials_file(file);
  CHECK(damaged.partial_tail);
  CHECK(damaged.records.size() == 6);

  o.stop_after = -1;
  o.resume = true;
  const RunReport r = run_fake(spec, dir, o);
  CHECK(r.dropped_partial_line);
  CHECK(r.resumed == 6);
  CHECK(r.ran == 6);
  require_complete_and_unique(file, spec);
}

TEST_CASE("resume: records written with another seed are refused") {
  ExperimentSpec spec = fake_spec(2);
  const auto dir = scratch_dir("resume-seed");
  run_fake(spec, dir, RunOptions{});
  spec.seed = 8;
  RunOptions o;
  o.resume = true;
  CHECK_THROWS_WITH(run_fake(spec, dir, o), Catch::Matchers::Contains("another seed"));
}

TEST_CASE("resume: a malformed complete line is an error naming the line") {
  const auto dir = scratch_dir("resume-malformed");
  run_fake(fake_spec(1), dir, RunOptions{});
  {
    std::ofstream out(dir / "trials.jsonl", std::ios::app);
    out << "{\"experiment\": oops}\n";
  }
  CHECK_THROWS_WITH(read_trials_file(dir / "trials.jsonl"), Catch::Matchers::Contains("trials.jsonl:5"));
}

TEST_CASE("resume: a grid run stopped after K trials completes with the uninterrupted run's bits") {
  stop_resume_and_compare(sidestep::testing::fake_grid_spec(2), "resume-grid", 13);  // 8 x 2 x 2 = 32: 13, then 19
}

namespace {
/// Appends line `n` (1-based) of `file` to it again, with `edit` applied.
void append_copy_of_line(const std::filesystem::path& file, int n, const std::function<void(TrialRecord&)>& edit) {
  TrialRecord copy = read_trials_file(file).records.at(static_cast<std::size_t>(n - 1));
  edit(copy);
  std::ofstream(file, std::ios::binary | std::ios::app) << record_line(copy);
}
}  // namespace

TEST_CASE("resume: an identical duplicate record counts once, in the summaries' rows too") {
  const ExperimentSpec spec = fake_spec(2);  // 8 trials
  const auto dir = scratch_dir("resume-duplicate");
  run_fake(spec, dir, RunOptions{});
  // Only the wall-clock field differs: the same trial, measured again.
  append_copy_of_line(dir / "trials.jsonl", 3, [](TrialRecord& r) { r.result.wall_time_s += 1.0; });
  append_copy_of_line(dir / "trials.jsonl", 1, [](TrialRecord&) {});
  RunOptions o;
  o.resume = true;
  const RunReport r = run_fake(spec, dir, o);
  CHECK(r.resumed == 8);
  CHECK(r.ran == 0);
  REQUIRE(r.records.size() == 8);
  for (std::size_t i = 1; i < r.records.size(); ++i) CHECK(r.records[i - 1].key() < r.records[i].key());
  // The first of the duplicates in the file is kept: line 3's wall time, not the copy's.
  const auto original = read_trials_file(dir / "trials.jsonl").records.at(2);
  for (const TrialRow& row : r.records)
    if (row.key() == original.key) CHECK(row.wall_time_s == original.result.wall_time_s);
}

TEST_CASE("resume: two records of one trial that differ in a deterministic field are refused") {
  const ExperimentSpec spec = fake_spec(2);
  const auto dir = scratch_dir("resume-conflict");
  run_fake(spec, dir, RunOptions{});
  append_copy_of_line(dir / "trials.jsonl", 2, [](TrialRecord& r) { r.result.path_length_m += 1.0; });
  RunOptions o;
  o.resume = true;
  CHECK_THROWS_WITH(run_fake(spec, dir, o), Catch::Matchers::Contains("conflicting duplicate records for trial"));
}
