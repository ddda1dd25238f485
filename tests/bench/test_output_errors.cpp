// Stage: output errors through build/sidestep. An output that cannot be written exits 4
// (I/O error), names the path, says so once, and is found before the first trial runs;
// --resume says what it dropped.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "bench/experiment/experiment_record.hpp"
#include "tests/bench/cli_runner.hpp"
#include "tests/bench/test_experiment_fakes.hpp"

using sidestep::bench::read_trials_file;
using sidestep::testing::read_text;
using sidestep::testing::run_cli;
using sidestep::testing::scratch_dir;
namespace fs = std::filesystem;

namespace {

long count_of(const std::string& text, const std::string& needle) {
  long n = 0;
  for (auto p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1)) ++n;
  return n;
}

const std::string kShort = "experiment headon --methods direct --speeds 0.4";

}  // namespace

TEST_CASE("output_errors: unwritable --frames, --record, --junit and --out exit 4 once, naming the path") {
  const auto dir = scratch_dir("out-errors");
  // Below a regular file nothing can be created, not even by root (chmod would not stop root).
  std::ofstream(dir / "file") << "x";
  const fs::path blocked = dir / "file" / "sub";
  const std::vector<std::string> cases{
      "run scenarios/headon.yaml --frames '" + blocked.string() + "'",
      "run scenarios/headon.yaml --record '" + (blocked / "r.jsonl").string() + "'",
      kShort + " --trials 1 --out '" + (dir / "o1").string() + "' --junit '" + (blocked / "j.xml").string() + "'",
      kShort + " --trials 1 --out '" + blocked.string() + "'",
  };
  for (const auto& args : cases) {
    INFO(args);
    CHECK(run_cli(args, dir, 60) == 4);
    const std::string log = read_text(dir / "log.txt");
    INFO(log);
    CHECK(count_of(log, "sidestep: I/O error: ") == 1);
    CHECK(count_of(log, blocked.string()) == 1);
    CHECK(count_of(log, "\"outcome\"") == 0);  // no trial result was printed
  }
  // The --junit case stopped before its first trial: no record was written.
  CHECK(read_trials_file(dir / "o1" / "trials.jsonl").records.empty());
}

TEST_CASE("output_errors: --resume reports the torn last line it drops") {
  const auto dir = scratch_dir("out-resume");
  const std::string out = " --out '" + dir.string() + "/o'";
  REQUIRE(run_cli(kShort + " --trials 1" + out, dir, 60) == 0);
  std::ofstream(dir / "o" / "trials.jsonl", std::ios::app) << R"({"experiment":"head)";  // a killed write
  REQUIRE(run_cli(kShort + " --trials 2 --resume" + out, dir, 60) == 0);
  const std::string log = read_text(dir / "log.txt");
  INFO(log);
  CHECK_THAT(log, Catch::Matchers::Contains("--resume dropped the torn last line of") &&
                      Catch::Matchers::Contains("(19 bytes after the last newline"));
  CHECK(read_trials_file(dir / "o" / "trials.jsonl").records.size() == 2);
}
