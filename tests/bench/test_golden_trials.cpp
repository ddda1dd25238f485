// Golden trial hashes: one trial per paper study and method, hashed tick by tick (robot
// truth, command, scan, agents, what the planner received, the chosen band) plus the result
// metrics. The expected hashes in tests/bench/golden_trials.txt were made before the
// architecture, realism and scale refactors; any change to a trial's bits fails here.
// Regenerate (only for an intended behaviour change, said in the commit):
//   SIDESTEP_WRITE_GOLDEN=1 build/tests/test_bench "[.write-golden]"
// (the variable too, so a name pattern such as "*golden*" cannot rewrite the file by accident)
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "bench/experiment/seed.hpp"
#include "bench/trial/global_path.hpp"
#include "bench/trial/trial.hpp"
#include "sim/scenario.hpp"
#include "tests/skip.hpp"

using namespace sidestep;

namespace {

const std::filesystem::path kGoldenFile = std::filesystem::path(SIDESTEP_SOURCE_DIR) / "tests/bench/golden_trials.txt";

/// FNV-1a over the bytes of each value added.
struct BitHash {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  }
  void add(double x) { bytes(&x, sizeof x); }
  void add(std::int64_t x) { bytes(&x, sizeof x); }
  void add(const planner::Vec2& v) { add(v.x()), add(v.y()); }
};

void hash_frame(BitHash& hash, const bench::FrameSnapshot& f) {
  hash.add(f.tick);
  for (double x : {f.time_s, f.robot_pose.x, f.robot_pose.y, f.robot_pose.theta, f.robot_v, f.robot_omega,
                   f.command.v, f.command.omega})
    hash.add(x);
  if (f.scan != nullptr) {
    hash.add(f.scan->stamp);
    for (double x : {f.scan->sensor_pose.x, f.scan->sensor_pose.y, f.scan->sensor_pose.theta}) hash.add(x);
    for (double r : f.scan->ranges) hash.add(r);
  }
  for (const auto& a : f.agents) hash.add(a.position), hash.add(a.velocity);
  for (const auto& c : f.perceived.circles) {
    hash.add(c.center), hash.add(c.velocity), hash.add(c.radius), hash.add(c.id);
    hash.add(static_cast<std::int64_t>(c.dynamic));
  }
  for (const auto& s : f.perceived.segments) hash.add(s.first_point), hash.add(s.last_point);
  for (const auto& p : f.perceived.polygons)
    for (const auto& v : p.vertices) hash.add(v);
  for (const auto& p : f.local_plan) hash.add(p.position), hash.add(p.theta), hash.add(p.t);
}

void hash_result(BitHash& hash, const bench::TrialResult& r) {
  hash.add(static_cast<std::int64_t>(r.outcome));
  for (double x : {r.time_to_goal_s, r.path_length_m, r.min_clearance_m, r.sim_time_s, r.mean_abs_jerk,
                   r.angular_velocity_variation, r.time_intimate_s, r.time_personal_s, r.mot.mota, r.mot.motp,
                   r.mot.velocity_rmse})
    hash.add(x);
  for (long x : {r.mot.gt_objects, r.mot.misses, r.mot.false_positives, r.mot.id_switches, r.mot.matches})
    hash.add(static_cast<std::int64_t>(x));
}

/// Trial 0 of the study's experiment (its base seed, no sweep condition), as `experiment` seeds it.
/// With `known_maps`, the trial takes its known-map planner and goal fields from it, as an
/// experiment's trials do.
std::uint64_t golden_trial_hash(const std::string& study, const std::string& method,
                                bench::KnownMapCache* known_maps = nullptr) {
  const sim::Scenario s = sim::load_scenario(std::filesystem::path(SIDESTEP_SOURCE_DIR) / "scenarios" / (study + ".yaml"));
  bench::TrialRequest req;
  req.scenario = &s;
  req.method = method;
  req.known_maps = known_maps;
  req.seed = bench::derive_trial_seed(1, study, "", 0);
  BitHash hash;
  req.observer = [&](const bench::FrameSnapshot& f) { hash_frame(hash, f); };
  hash_result(hash, bench::run_trial(req));
  return hash.h;
}

std::map<std::string, std::uint64_t> read_golden() {
  std::map<std::string, std::uint64_t> out;
  std::ifstream in(kGoldenFile);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string study, method, hex;
    fields >> study >> method >> hex;
    out[study + " " + method] = std::stoull(hex, nullptr, 16);
  }
  return out;
}

const char* const kStudies[] = {"zshape3", "zshape6", "forest", "person", "headon"};
const char* const kMethods[] = {"proposed", "proposed-paper", "baseline", "direct"};

void write_golden_file() {
  std::ofstream out(kGoldenFile);
  out << "# study method hash: trial 0 of each paper study (base seed 1), see test_golden_trials.cpp\n";
  for (const char* study : kStudies)
    for (const char* method : kMethods) {
      char hex[17];
      std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(golden_trial_hash(study, method)));
      out << study << ' ' << method << ' ' << hex << '\n';
    }
}

void check_study(const std::string& study) {
  const auto golden = read_golden();
  REQUIRE(golden.size() == std::size(kStudies) * std::size(kMethods));
  for (const char* method : kMethods) {
    INFO(study << ' ' << method);
    CHECK(golden_trial_hash(study, method) == golden.at(study + ' ' + method));
  }
}

}  // namespace

// Hidden ([.]): CTest never runs it; it rewrites the golden file when named explicitly.
TEST_CASE("golden trial hashes rewrite", "[.write-golden]") {
  if (std::getenv("SIDESTEP_WRITE_GOLDEN") == nullptr)
    SIDESTEP_SKIP("golden hashes not rewritten: set SIDESTEP_WRITE_GOLDEN=1 to rewrite " << kGoldenFile);
  write_golden_file();
  WARN("golden hashes rewritten: " << kGoldenFile);
}

TEST_CASE("golden trial hashes zshape3") { check_study("zshape3"); }
TEST_CASE("golden trial hashes zshape6") { check_study("zshape6"); }
TEST_CASE("golden trial hashes forest") { check_study("forest"); }
TEST_CASE("golden trial hashes person") { check_study("person"); }
TEST_CASE("golden trial hashes headon") { check_study("headon"); }

TEST_CASE("golden trial hashes with a known-map cache shared by the trials") {
  // The first trial of each study fills the cache, the other methods' trials take its
  // planner and goal field: every hash is still the golden one.
  const auto golden = read_golden();
  bench::KnownMapCache cache;
  for (const char* study : {"zshape6", "headon"})
    for (const char* method : kMethods) {
      INFO(study << ' ' << method);
      CHECK(golden_trial_hash(study, method, &cache) == golden.at(std::string(study) + ' ' + method));
    }
}

TEST_CASE("golden trial hash changes when the trial's bits change") {
  // A different seed moves the start jitter and obstacle offsets, so every tick differs.
  const sim::Scenario s = sim::load_scenario(std::filesystem::path(SIDESTEP_SOURCE_DIR) / "scenarios/headon.yaml");
  auto hash_with_seed = [&](std::uint64_t seed) {
    bench::TrialRequest req;
    req.scenario = &s;
    req.method = "proposed";
    req.seed = seed;
    BitHash hash;
    req.observer = [&](const bench::FrameSnapshot& f) { hash_frame(hash, f); };
    hash_result(hash, bench::run_trial(req));
    return hash.h;
  };
  CHECK(hash_with_seed(5) == hash_with_seed(5));
  CHECK(hash_with_seed(5) != hash_with_seed(6));
}
