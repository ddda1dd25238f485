// The harness's other outputs: JUnit XML, the 10 % progress lines for CI logs, and where
// summary.md puts the paper's figure and the two readings of the head-on margin.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

#include "bench/experiment/junit.hpp"
#include "bench/experiment/progress.hpp"
#include "bench/experiment/summary_writer.hpp"
#include "tests/bench/test_experiment_fakes.hpp"

using namespace sidestep::bench;
using sidestep::testing::fake_spec;
using sidestep::testing::run_fake;
using sidestep::testing::scratch_dir;
using Catch::Matchers::Contains;

namespace {
long count_of(const std::string& text, const std::string& needle) {
  long n = 0;
  for (auto p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1)) ++n;
  return n;
}
std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
/// A record with the given key fields and outcome; other metrics zero.
TrialRecord record(const std::string& method, int cond, long trial, Outcome o) {
  TrialRecord r;
  r.key = TrialKey{"headon", method, "speed=" + std::to_string(cond), trial};
  r.condition_index = cond;
  r.condition_value = cond;
  r.result.outcome = o;
  r.result.sim_time_s = 10.0;
  r.result.wall_time_s = 0.5;
  r.result.time_to_goal_s = o == Outcome::success ? 10.0 : std::nan("");
  return r;
}
}  // namespace

TEST_CASE("junit: one testcase per trial, a failure per collision or timeout") {
  const auto dir = scratch_dir("junit");
  const RunReport r = run_fake(fake_spec(5), dir, RunOptions{});  // 20 trials
  long failures = 0;
  for (const auto& row : r.records) failures += row.outcome != Outcome::success;
  const std::string xml = junit_xml(r.records);
  CHECK(count_of(xml, "<testcase ") == 20);
  CHECK(count_of(xml, "<failure ") == failures);
  CHECK(count_of(xml, "<testsuite ") == 4);  // 2 methods x 2 speeds
  CHECK_THAT(xml, Contains("<testsuites name=\"sidestep\" tests=\"20\" failures=\"" + std::to_string(failures) + "\""));
  CHECK_THAT(xml, Contains("classname=\"fake.baseline.speed=0.4\""));
}

TEST_CASE("progress: without a terminal, one line per 10 %") {
  std::FILE* f = std::tmpfile();
  REQUIRE(f);
  StreamProgress p(f, false);
  p.start("t", 20, 0, 0);
  for (long done = 1; done <= 20; ++done) p.update(done, done / 2);
  p.finish();
  std::rewind(f);
  std::string text;
  char buf[256];
  while (std::fgets(buf, sizeof buf, f)) text += buf;
  std::fclose(f);
  // One start line and ten decile lines (10 %, 20 %, ... 100 %).
  CHECK(count_of(text, "\n") == 11);
  CHECK_THAT(text, Contains("t:  10%  2/20  successes 1"));
  CHECK_THAT(text, Contains("t: 100%  20/20  successes 10"));
}

TEST_CASE("summary: the paper stands beside the overall row, the margin read two ways") {
  // proposed 9 of 10 at each of 2 speeds (90 %), baseline 6 of 10 (60 %):
  // points margin 90 - 60 = 30.0 pp; relative (0.9 - 0.6) / 0.6 = 50.0 %.
  std::vector<TrialRecord> records;
  for (int c = 0; c < 2; ++c)
    for (long t = 0; t < 10; ++t) {
      records.push_back(record("proposed", c, t, t < 9 ? Outcome::success : Outcome::collision));
      records.push_back(record("baseline", c, t, t < 6 ? Outcome::success : Outcome::timeout));
    }
  ExperimentSpec spec;
  spec.name = "headon";
  spec.trials = 10;
  spec.methods = {"proposed", "baseline"};
  spec.sweeps = {Sweep{"obstacles.0.speed", "speed", "m/s", {0.0, 1.0}}};
  spec.paper.success_rate = 0.9112;
  spec.paper.margin = 0.405;
  const auto dir = scratch_dir("summary-paper");
  const auto rows = write_summaries(dir, "t", {}, {spec}, rows_of(records));
  REQUIRE(rows.size() == 6);
  const std::string md = read_text(dir / "summary.md");
  CHECK_THAT(md, Contains("| proposed | **all** | 20 | 18 | 90.0 % ["));
  CHECK_THAT(md, Contains("| 91.1 % |"));
  CHECK(count_of(md, "91.1 %") == 1);  // only beside the overall row
  CHECK_THAT(md, Contains("| percentage points (p - b) | 50.6 % | 40.5 pp | 60.0 % | 30.0 pp |"));
  CHECK_THAT(md, Contains("| relative ((p - b) / b) | 64.9 % | 40.5 % | 60.0 % | 50.0 % |"));
  CHECK_THAT(md, Contains("real-time factor"));
  const std::string csv = read_text(dir / "summary.csv");
  CHECK_THAT(csv, Contains("headon,proposed,all,,20,18,0.9,"));
  CHECK(count_of(csv, ",0.9112,") == 1);  // paper_success_rate, then the medians
}
