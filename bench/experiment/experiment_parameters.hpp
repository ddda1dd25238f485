#pragma once
/// The parameters in effect for each method and condition of an experiment, as
/// experiment.json records them: [{"method", "preset", "condition", "values": {"robot": ..,
/// "delays": .., "social_force": .., "tracker": .., "planner": ..}}]. Methods the registry does not hold, and conditions
/// without a scenario (tests), are left out.
#include <nlohmann/json.hpp>

#include <vector>

#include "bench/experiment/experiment_spec.hpp"
#include "bench/trial/stack.hpp"
#include "sim/scenario.hpp"

namespace sidestep::bench {

nlohmann::ordered_json parameters_in_effect(const ExperimentSpec& spec, const std::vector<const sim::Scenario*>& scenarios,
                                            const StackRegistry& registry);

}  // namespace sidestep::bench
