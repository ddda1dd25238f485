#pragma once
/// `sidestep params`: every parameter with its value (under a preset), default, unit, range
/// and source, as a markdown table (docs/parameters.md is made from it), YAML (a valid
/// scenario fragment: `robot:`, `delays:`, `social_force:`, `tracker:` and `planner:`) or JSON.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "bench/params/field_list.hpp"
#include "bench/params/param_set.hpp"
#include "sim/scenario.hpp"

namespace sidestep::bench {

/// A scenario's own visited blocks: robot (but start), delays, social_force.
std::vector<FieldInfo> scenario_fields(const sim::Scenario& scenario);

/// The listed fields: the scenario's blocks (their defaults), then tracker, planner.
struct ListedField {
  FieldInfo field;           ///< value = under the preset
  nlohmann::ordered_json default_value;  ///< of a default-constructed struct
};
std::vector<ListedField> listed_fields(const std::string& preset);

/// `format`: "md", "yaml" or "json". Throws InputError for another format.
std::string params_listing(const std::string& preset, const std::string& format);

/// Values as nested objects ({"tracker": {"segmentation": {"t_d": 10, ...}}}), e.g. for the
/// parameters experiment.json records.
nlohmann::ordered_json params_to_json(const std::vector<FieldInfo>& fields);

}  // namespace sidestep::bench
