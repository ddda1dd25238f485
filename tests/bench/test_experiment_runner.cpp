// The runner: the same trials with --jobs 1 and --jobs 2 give the same records, every
// record is in trials.jsonl, and the summaries count them right.
#include <catch2/catch.hpp>

#include <fstream>

#include "bench/experiment/experiment_command.hpp"
#include "bench/experiment/summary_stats.hpp"
#include "bench/experiment/summary_writer.hpp"
#include "core/input_error.hpp"
#include "tests/bench/test_experiment_fakes.hpp"

using namespace sidestep::bench;
using sidestep::testing::fake_spec;
using sidestep::testing::records_in;
using sidestep::testing::run_fake;
using sidestep::testing::scratch_dir;

namespace {
void require_same_records(std::vector<TrialRecord> a, std::vector<TrialRecord> b) {
  std::sort(a.begin(), a.end(), record_order);
  std::sort(b.begin(), b.end(), record_order);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(same_deterministic_fields(a[i], b[i]));
}

/// The runner's rows are the file's records, in record_order, with their summary fields.
void require_rows_of(const std::vector<TrialRow>& rows, const std::vector<TrialRecord>& records) {
  REQUIRE(rows.size() == records.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    CHECK(rows[i].key() == records[i].key);
    CHECK(rows[i].seed == records[i].seed);
    CHECK(rows[i].outcome == records[i].result.outcome);
    CHECK(rows[i].sim_time_s == records[i].result.sim_time_s);
    CHECK(rows[i].wall_time_s == records[i].result.wall_time_s);
  }
}
}  // namespace

TEST_CASE("experiment_runner: 6 trials with jobs 1 and jobs 2 give identical records") {
  ExperimentSpec spec = fake_spec(3);  // 2 speeds x 2 methods x 3 trials = 12; take speed 0.4 only
  spec.sweeps.front().values = {0.4};  // -> 2 methods x 3 trials = 6
  const auto dir1 = scratch_dir("runner-jobs1"), dir2 = scratch_dir("runner-jobs2");
  RunOptions one;
  one.jobs = 1;
  RunOptions two;
  two.jobs = 2;
  const RunReport r1 = run_fake(spec, dir1, one);
  const RunReport r2 = run_fake(spec, dir2, two);
  CHECK(r1.ran == 6);
  CHECK(r2.ran == 6);
  require_same_records(records_in(dir1), records_in(dir2));
  // And what the runs returned are the files' records.
  require_rows_of(r1.records, records_in(dir1));
  require_rows_of(r2.records, records_in(dir2));
  // Seeds are the documented derivation, shared by both methods (paired trials).
  for (const auto& row : r1.records)
    CHECK(row.seed == derive_trial_seed(7, "fake", "speed=0.4", static_cast<std::uint64_t>(row.trial)));
}

TEST_CASE("experiment_runner: records round-trip through JSON, NaN as null") {
  const auto dir = scratch_dir("runner-json");
  REQUIRE(run_fake(fake_spec(4), dir, RunOptions{}).records.size() == 16);
  for (const auto& rec : records_in(dir)) {
    const auto back = record_from_json(nlohmann::json::parse(record_line(rec)), "mem", 1);
    CHECK(same_deterministic_fields(rec, back));
    CHECK(back.result.wall_time_s == rec.result.wall_time_s);
  }
}

TEST_CASE("experiment_runner: summary counts match the records") {
  const auto dir = scratch_dir("runner-summary");
  const RunReport r = run_fake(fake_spec(10), dir, RunOptions{});
  const auto rows = summarize(r.records);
  // 2 methods x (2 speeds + 1 overall) = 6 rows.
  REQUIRE(rows.size() == 6);
  for (const auto& row : rows) {
    long s = 0, c = 0, t = 0, n = 0;
    for (const auto& rec : records_in(dir)) {
      if (rec.key.method != row.method || (!row.is_overall() && rec.key.condition != row.condition)) continue;
      ++n;
      s += rec.result.outcome == Outcome::success;
      c += rec.result.outcome == Outcome::collision;
      t += rec.result.outcome == Outcome::timeout;
    }
    CHECK(row.trials == n);
    CHECK(row.successes == s);
    CHECK(row.collisions == c);
    CHECK(row.timeouts == t);
    CHECK(row.trials == (row.is_overall() ? 20 : 10));
    CHECK(row.wilson.low <= row.success_rate);
    CHECK(row.wilson.high >= row.success_rate);
  }
  write_summaries(dir, "t", {}, {fake_spec(10)}, r.records);
  std::ifstream csv(dir / "summary.csv");
  long lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  CHECK(lines == 7);  // header + 6 rows
}

TEST_CASE("experiment_runner: the paper's margin has two readings") {
  // 91.12 % with a 40.5 % margin: points -> baseline 50.62 %; relative -> 91.12 / 1.405 = 64.85 %.
  const MarginReadings m = paper_margin_readings(0.9112, 0.405);
  CHECK(m.baseline_if_points == Approx(0.5062));
  CHECK(m.baseline_if_relative == Approx(0.648541).margin(1e-6));
}

TEST_CASE("experiment_runner: a throwing trial stops the run and propagates") {
  const auto dir = scratch_dir("runner-throw");
  RunOptions o;
  o.jobs = 2;
  o.trial = [](const TrialRequest& rq) -> TrialResult {
    if (rq.method == "baseline") throw sidestep::InputError("unknown method 'baseline'");
    return sidestep::testing::fake_trial(rq);
  };
  const std::vector<const sidestep::sim::Scenario*> sc(2, nullptr);
  CHECK_THROWS_AS(run_experiment(fake_spec(2), sc, dir, o), sidestep::InputError);
}

TEST_CASE("experiment_runner: 6 real trials with jobs 1 and jobs 2 give identical records") {
  // Real run_trial: the `direct` stack on the head-on scenario, 2 speeds x 3 trials.
  ExperimentArgs args;
  args.target = "headon";
  args.methods = "direct";
  args.trials = 3;
  args.speeds = "0.4,0.8";
  const std::vector<std::string> known{"baseline", "direct", "proposed"};
  const auto dir1 = scratch_dir("runner-real-1"), dir2 = scratch_dir("runner-real-2");
  args.jobs = 1;
  args.out = dir1;
  const auto one = run_prepared_experiment(prepare_experiment(args, known), args, "test");
  args.jobs = 2;
  args.out = dir2;
  const auto two = run_prepared_experiment(prepare_experiment(args, known), args, "test");
  REQUIRE(one.report.records.size() == 6);
  CHECK(two.report.records.size() == 6);
  require_same_records(records_in(dir1), records_in(dir2));
  for (const auto& r : one.report.records) CHECK(r.sim_time_s > 0.0);
}
