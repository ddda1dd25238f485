// reproduce's sizes come from the scenario files' experiment blocks: the paper's 3,800
// trials in full, exactly 380 with --quick; --extended adds the baseline to every paper study
// and the stress grids.
#include <catch2/catch.hpp>

#include <set>

#include "bench/experiment/experiment_command.hpp"
#include "bench/experiment/experiment_reproduce.hpp"
#include "tests/bench/test_experiment_fakes.hpp"

using namespace sidestep::bench;

TEST_CASE("experiment_reproduce: the studies add up to the paper's 3,800 trials, 380 quick") {
  // Full: 50 + 50 + 50 + 50 + 9 speeds x 200 x 2 methods = 200 + 3,600 = 3,800.
  // Quick: round(50/10) = 5 per Z study, round(200/10) = 20 per speed and method:
  //        4 x 5 + 9 x 20 x 2 = 20 + 360 = 380.
  CHECK(quick_trials(50) == 5);
  CHECK(quick_trials(200) == 20);
  CHECK(quick_trials(4) == 1);  // never zero
  long full = 0, quick = 0;
  for (const std::string& study : reproduce_studies()) {
    ExperimentArgs args;
    args.target = study;
    const PreparedExperiment p = prepare_experiment(args, {"baseline", "direct", "proposed"});
    const long per_trial = static_cast<long>(p.spec.methods.size() * conditions_of(p.spec).size());
    full += p.spec.trials * per_trial;
    quick += quick_trials(p.spec.trials) * per_trial;
    if (study == "headon") {
      CHECK(conditions_of(p.spec).size() == 9);
      CHECK(p.spec.methods == std::vector<std::string>{"proposed", "baseline"});
      CHECK(p.scenarios.at(8).obstacles.at(0).route.speed == Approx(1.2));
    }
  }
  CHECK(full == 3800);
  CHECK(quick == 380);
}

TEST_CASE("experiment_reproduce: --extended adds the stress grids and the generalization suite at 50 trials per cell") {
  // headon_stress: 3 speeds x 4 actuation delays x 3 lidar ranges = 36 cells x 2 methods x 50 = 3,600;
  // headon_stress_predict: its delayed cells, 3 speeds x 3 delays x 3 ranges = 27 x 2 x 50 = 2,700;
  // headon_compute: 3 speeds x 3 compute scales = 9 cells x 2 methods x 50 = 900;
  // the suite: crossing 6 speeds (0.4:1.4:0.2) x 2 x 50 = 600; five one-cell scenes x 2 x 50 = 100
  // each; headon_range3 3 speeds x 2 x 50 = 300; headon_delay 3 speeds x 2 compensations x 2 x 50 = 600.
  const std::vector<std::pair<std::string, std::size_t>> expected{
      {"headon_stress", 3600}, {"headon_stress_predict", 2700}, {"headon_compute", 900}, {"crossing", 600},
      {"overtaking", 100},
      {"doorway", 100},        {"crowd", 100},          {"crowd_social", 100},  {"stopgo", 100},
      {"headon_range3", 300},  {"headon_delay", 600}};
  const std::vector<ExtendedStudy> studies = extended_studies();
  REQUIRE(studies.size() == expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const ExtendedStudy& study = studies[i];
    CHECK(study.scenario == expected[i].first);
    ExperimentArgs args;
    args.target = study.scenario;
    const PreparedExperiment p = prepare_experiment(args, {"baseline", "direct", "proposed"});
    CHECK(p.spec.trials == 50);
    CHECK(p.spec.methods == std::vector<std::string>{"proposed", "baseline"});
    CHECK(plan_trials(p.spec, {}, Shard{}).size() == expected[i].second);
    CHECK(p.scenarios.size() == condition_count(p.spec));
  }
  ExperimentArgs stress;
  stress.target = "headon_stress";
  const PreparedExperiment p = prepare_experiment(stress, {"baseline", "proposed"});
  CHECK(conditions_of(p.spec)[0].label == "speed=0.4,delays.actuation_s=0,lidar.range_max=3");
  CHECK(conditions_of(p.spec)[35].label == "speed=1.2,delays.actuation_s=0.3,lidar.range_max=20");
  CHECK(p.scenarios[35].lidar.range_max == 20.0);
}

TEST_CASE("experiment_reproduce: --quick --extended writes each extended study, --quick alone none") {
  const std::vector<std::string> known{"baseline", "direct", "proposed"};
  ReproduceArgs args;
  args.quick = true;
  args.extended = true;
  args.out = sidestep::testing::scratch_dir("reproduce-extended");
  const auto rows = run_reproduce(args, "test", known, sidestep::testing::fake_trial);
  for (const ExtendedStudy& study : extended_studies())
    CHECK(std::filesystem::is_regular_file(args.out / study.scenario / "summary.csv"));
  for (const std::string grid : {"headon_stress", "headon_compute"})
    CHECK(std::filesystem::is_regular_file(args.out / grid / (grid + "_heatmap_speed_" +
                                                              (grid == "headon_stress" ? "delays.actuation_s.svg"
                                                                                       : "delays.compute_scale.svg"))));
  long stress_rows = 0;
  for (const auto& r : rows) stress_rows += r.experiment == "headon_stress";
  CHECK(stress_rows == 72);  // 36 cells x 2 methods, no pooled row
  auto methods_of = [](const std::vector<SummaryRow>& rs, const std::string& study) {
    std::set<std::string> m;
    for (const auto& r : rs)
      if (r.experiment == study) m.insert(r.method);
    return m;
  };
  // --extended compares the stacks on the paper's proposed-only studies too.
  for (const std::string paper_study : {"zshape3", "zshape6", "forest", "person"})
    CHECK(methods_of(rows, paper_study) == std::set<std::string>{"baseline", "proposed"});
  args.extended = false;
  args.out = sidestep::testing::scratch_dir("reproduce-quick-only");
  const auto quick_rows = run_reproduce(args, "test", known, sidestep::testing::fake_trial);
  CHECK_FALSE(std::filesystem::exists(args.out / "headon_stress"));
  CHECK(methods_of(quick_rows, "zshape6") == std::set<std::string>{"proposed"});
}
