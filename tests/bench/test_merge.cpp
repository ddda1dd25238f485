// `merge`: shards 1/2 and 2/2 of a sweep, merged, equal the unsharded run; identical
// duplicates are dropped, conflicting ones are an error.
#include <catch2/catch.hpp>

#include <fstream>

#include "bench/experiment/experiment_merge.hpp"
#include "core/input_error.hpp"
#include "tests/bench/test_experiment_fakes.hpp"

using namespace sidestep::bench;
using sidestep::testing::fake_spec;
using sidestep::testing::run_fake;
using sidestep::testing::scratch_dir;
using Catch::Matchers::Contains;

namespace {
std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
}  // namespace

TEST_CASE("merge: shards 1/2 and 2/2 merged equal the unsharded run") {
  const ExperimentSpec spec = fake_spec(5);  // 2 speeds x 2 methods x 5 = 20 trials
  const auto whole = scratch_dir("merge-whole"), s1 = scratch_dir("merge-s1"), s2 = scratch_dir("merge-s2");
  RunOptions o;
  o.jobs = 2;
  const RunReport all = run_fake(spec, whole, o);
  o.shard = Shard{1, 2};
  const RunReport first = run_fake(spec, s1, o);
  o.shard = Shard{2, 2};
  const RunReport second = run_fake(spec, s2, o);
  CHECK(all.records.size() == 20);
  CHECK(first.records.size() == 10);   // round robin over the 20 in canonical order
  CHECK(second.records.size() == 10);

  const MergeResult merged = merge_outputs({s1, s2});
  const MergeResult alone = merge_outputs({whole});
  REQUIRE(merged.records.size() == 20);
  for (std::size_t i = 0; i < 20; ++i) CHECK(same_deterministic_fields(merged.records[i], alone.records[i]));
  REQUIRE(merged.specs.size() == 1);
  CHECK(merged.specs[0].trials == 5);

  // The summaries that merge writes equal those of the unsharded run, except the wall-clock
  // columns; compare the deterministic success columns of summary.csv row by row.
  const auto out_merged = scratch_dir("merge-out"), out_whole = scratch_dir("merge-out-whole");
  write_merged(merged, out_merged, "test");
  write_merged(alone, out_whole, "test");
  auto success_columns = [](const std::string& csv) {
    std::vector<std::string> out;
    std::istringstream in(csv);
    for (std::string line; std::getline(in, line);) {
      std::vector<std::string> cells;
      std::istringstream row(line);
      for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
      out.push_back(cells.at(0) + cells.at(1) + cells.at(2) + cells.at(4) + cells.at(5) + cells.at(9) + cells.at(10));
    }
    return out;
  };
  CHECK(success_columns(file_text(out_merged / "summary.csv")) == success_columns(file_text(out_whole / "summary.csv")));
  CHECK(read_trials_file(out_merged / "trials.jsonl").records.size() == 20);
}

TEST_CASE("merge: identical duplicates are dropped, conflicting ones rejected") {
  const ExperimentSpec spec = fake_spec(2);
  const auto a = scratch_dir("merge-dup-a"), b = scratch_dir("merge-dup-b");
  run_fake(spec, a, RunOptions{});
  run_fake(spec, b, RunOptions{});
  const MergeResult twice = merge_outputs({a, b});
  CHECK(twice.records.size() == 8);
  CHECK(twice.duplicates == 8);

  // Tamper with one record of b: same key, another outcome.
  auto records = read_trials_file(b / "trials.jsonl").records;
  records[0].result.outcome =
      records[0].result.outcome == Outcome::success ? Outcome::collision : Outcome::success;
  {
    std::ofstream out(b / "trials.jsonl", std::ios::trunc);
    for (const auto& r : records) out << record_line(r);
  }
  CHECK_THROWS_WITH(merge_outputs({a, b}), Contains("conflicts") && Contains("trials.jsonl"));
}

TEST_CASE("merge: shards of different specs or a directory without trials are errors") {
  ExperimentSpec spec = fake_spec(2);
  const auto a = scratch_dir("merge-spec-a"), b = scratch_dir("merge-spec-b"), empty = scratch_dir("merge-empty");
  run_fake(spec, a, RunOptions{});
  spec.trials = 3;
  run_fake(spec, b, RunOptions{});
  CHECK_THROWS_WITH(merge_outputs({a, b}), Contains("disagrees"));
  CHECK_THROWS_WITH(merge_outputs({empty}), Contains("no trials.jsonl"));
  CHECK_THROWS_AS(merge_outputs({}), sidestep::InputError);
}

TEST_CASE("merge: shards 1/3..3/3 of a grid merged equal the unsharded grid, spec and figures included") {
  const ExperimentSpec spec = sidestep::testing::fake_grid_spec(3);  // 8 conditions x 2 methods x 3 = 48
  const auto whole = scratch_dir("merge-grid-whole");
  RunOptions o;
  const RunReport all = run_fake(spec, whole, o);
  std::vector<std::filesystem::path> shards;
  long sharded = 0;
  for (int k = 1; k <= 3; ++k) {
    shards.push_back(scratch_dir("merge-grid-s" + std::to_string(k)));
    o.shard = Shard{k, 3};
    sharded += static_cast<long>(run_fake(spec, shards.back(), o).records.size());
  }
  CHECK(sharded == 48);  // 16 each, round robin
  const MergeResult merged = merge_outputs(shards);
  const auto unsharded = sidestep::testing::records_in(whole);
  REQUIRE(merged.records.size() == all.records.size());
  REQUIRE(merged.records.size() == unsharded.size());
  for (std::size_t i = 0; i < merged.records.size(); ++i) {
    CHECK(same_deterministic_fields(merged.records[i], unsharded[i]));
    CHECK(merged.records[i].axes == unsharded[i].axes);
  }
  // The spec's three axes survive experiment.json.
  REQUIRE(merged.specs.size() == 1);
  REQUIRE(merged.specs[0].sweeps.size() == 3);
  CHECK(merged.specs[0].sweeps[2].values[1].text == "social_force");
  CHECK_FALSE(merged.specs[0].sweeps[2].values[1].number);
  const auto out = scratch_dir("merge-grid-out");
  write_merged(merged, out, "test");
  CHECK(std::filesystem::is_regular_file(out / "fakegrid_heatmap_speed_delays.actuation_s.svg"));
  // A shard of another grid (one axis' values differ) is refused.
  ExperimentSpec other = spec;
  other.sweeps[1].values = {0.0, 0.3};
  const auto odd = scratch_dir("merge-grid-odd");
  run_fake(other, odd, RunOptions{});
  CHECK_THROWS_WITH(merge_outputs({shards[0], odd}), Contains("disagrees"));
}
