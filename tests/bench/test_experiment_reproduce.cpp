// reproduce's sizes come from the scenario files' experiment blocks: the paper's 3,800
// trials in full, exactly 380 with --quick.
#include <catch2/catch.hpp>

#include "bench/experiment_command.hpp"
#include "bench/experiment_reproduce.hpp"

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
