// Trial rows: the summary fields of a record, its condition shared with the records of the
// same experiment x method x condition; and the streaming reader they are read back with.
#include <catch2/catch.hpp>

#include <fstream>

#include "bench/experiment/trial_rows.hpp"
#include "tests/bench/test_experiment_fakes.hpp"

using namespace sidestep::bench;
using sidestep::testing::fake_spec;
using sidestep::testing::run_fake;
using sidestep::testing::scratch_dir;

namespace {
TrialRecord record(const std::string& method, const std::string& condition, long trial) {
  TrialRecord r;
  r.key = {"e", method, condition, trial};
  r.seed = 100 + static_cast<std::uint64_t>(trial);
  r.result.outcome = Outcome::collision;
  r.result.collision_kind = "passive";
  r.result.mot.gt_objects = 3;
  r.result.mot.mota = 0.25;
  r.result.min_clearance_m = 0.5 * static_cast<double>(trial);
  return r;
}
}  // namespace

TEST_CASE("trial_rows: a row holds its record's summary fields, one group per method and condition") {
  const std::vector<TrialRecord> records{record("proposed", "speed=0.4", 0), record("proposed", "speed=0.4", 1),
                                         record("baseline", "speed=0.4", 0), record("proposed", "speed=0.4", 2)};
  const std::vector<TrialRow> rows = rows_of(records);
  REQUIRE(rows.size() == 4);
  CHECK(rows[0].group == rows[1].group);  // the same object, not a copy per trial
  CHECK(rows[0].group == rows[3].group);
  CHECK(rows[0].group != rows[2].group);
  CHECK(rows[2].group->method == "baseline");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    CHECK(rows[i].key() == records[i].key);
    CHECK(rows[i].seed == records[i].seed);
    CHECK(rows[i].outcome == Outcome::collision);
    CHECK(rows[i].passive_collision);
    CHECK(rows[i].has_ground_truth);  // gt_objects 3 > 0
    CHECK(rows[i].mota == 0.25);
    CHECK(rows[i].min_clearance_m == records[i].result.min_clearance_m);
  }
  // record_order: baseline before proposed, then by trial.
  CHECK(row_order(rows[2], rows[0]));
  CHECK(row_order(rows[0], rows[1]));
  CHECK_FALSE(row_order(rows[1], rows[0]));
}

TEST_CASE("trial_rows: the reader visits complete records in file order with their line numbers") {
  const auto dir = scratch_dir("rows-reader");
  run_fake(fake_spec(1), dir, RunOptions{});  // 2 methods x 2 speeds x 1 = 4 lines
  const auto file = dir / "trials.jsonl";
  std::string text;
  {
    std::ifstream in(file, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::size_t second_end = text.find('\n', text.find('\n') + 1) + 1;
  {
    // A blank line after line 2 and a torn copy of line 1 at the end: lines 1, 2, 4 and 5 hold
    // the four records; the tail is dropped and flagged.
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text.substr(0, second_end) << "  \n" << text.substr(second_end) << text.substr(0, 20);
  }
  std::vector<long> lines;
  const TrialsFileExtent extent = for_each_record(file, [&](const TrialRecord&, long line) { lines.push_back(line); });
  CHECK(lines == std::vector<long>{1, 2, 4, 5});
  CHECK(extent.partial_tail);
  CHECK(extent.complete_bytes == text.size() + 3);  // the records and the blank line "  \n"
}
