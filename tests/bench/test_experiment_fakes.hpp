#pragma once
// Helpers shared by the experiment harness tests: a fake trial function whose result is a
// pure function of the seed (so any scheduling gives the same records), a small spec, and
// scratch directories under the build tree.
#include <algorithm>
#include <filesystem>
#include <random>
#include <string>

#include "bench/experiment/experiment_runner.hpp"
#include "bench/experiment/seed.hpp"

namespace sidestep::testing {

/// Outcome and metrics drawn from mt19937_64(seed): ~70 % success, ~15 % collision.
inline bench::TrialResult fake_trial(const bench::TrialRequest& request) {
  std::mt19937_64 rng(request.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  bench::TrialResult r;
  const double draw = u(rng);
  r.outcome = draw < 0.7 ? bench::Outcome::success : draw < 0.85 ? bench::Outcome::collision : bench::Outcome::timeout;
  r.sim_time_s = 5.0 + 25.0 * u(rng);
  r.time_to_goal_s = r.outcome == bench::Outcome::success ? r.sim_time_s : std::nan("");
  r.path_length_m = 10.0 * u(rng);
  r.min_clearance_m = u(rng);
  r.mean_abs_jerk = u(rng);
  r.angular_velocity_variation = u(rng);
  r.mot.gt_objects = 100;
  r.mot.misses = static_cast<long>(10 * u(rng));
  r.mot.mota = 1.0 - r.mot.misses / 100.0;
  return r;
}

/// Two methods x two speeds x `trials`, experiment "fake".
inline bench::ExperimentSpec fake_spec(long trials) {
  bench::ExperimentSpec s;
  s.name = "fake";
  s.scenario_file = "fake.yaml";
  s.trials = trials;
  s.methods = {"proposed", "baseline"};
  s.sweeps = {bench::Sweep{"obstacles.0.speed", "speed", "m/s", {0.4, 0.8}}};
  s.seed = 7;
  return s;
}

/// A grid of three axes, 2 x 2 x 2 = 8 conditions, x 2 methods x `trials`, experiment
/// "fakegrid": the block's speed axis and two --sweep axes (one of words).
inline bench::ExperimentSpec fake_grid_spec(long trials) {
  bench::ExperimentSpec s = fake_spec(trials);
  s.name = "fakegrid";
  bench::apply_sweep_flags(s, std::nullopt, {"people.0.behaviour=scripted,social_force", "delays.actuation_s=0,0.2"});
  return s;
}

/// A fresh, empty directory build-tree/test-scratch/<name>.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::path(SIDESTEP_BINARY_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// The records of DIR/trials.jsonl in record_order.
inline std::vector<bench::TrialRecord> records_in(const std::filesystem::path& dir) {
  std::vector<bench::TrialRecord> records = bench::read_trials_file(dir / "trials.jsonl").records;
  std::sort(records.begin(), records.end(), bench::record_order);
  return records;
}

/// Runs `spec` with the fake trial, null scenarios, the given options.
inline bench::RunReport run_fake(const bench::ExperimentSpec& spec, const std::filesystem::path& dir,
                                 bench::RunOptions options) {
  options.trial = fake_trial;
  const std::vector<const sim::Scenario*> scenarios(bench::condition_count(spec), nullptr);
  return bench::run_experiment(spec, scenarios, dir, options);
}

}  // namespace sidestep::testing
