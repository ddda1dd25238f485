#include "bench/experiment/experiment_parameters.hpp"

#include "bench/experiment/experiment_grid.hpp"
#include "bench/params/field_list.hpp"
#include "bench/params/param_listing.hpp"
#include "bench/params/param_set.hpp"

namespace sidestep::bench {

nlohmann::ordered_json parameters_in_effect(const ExperimentSpec& spec, const std::vector<const sim::Scenario*>& scenarios,
                                            const StackRegistry& registry) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const std::string& method : spec.methods) {
    if (!registry.contains(method)) continue;
    for (const Condition& c : conditions_of(spec)) {
      const auto index = static_cast<std::size_t>(c.index);
      if (index >= scenarios.size() || scenarios[index] == nullptr) continue;
      const sim::Scenario& s = *scenarios[index];
      std::vector<FieldInfo> fields = scenario_fields(s);
      for (FieldInfo& f : field_list(resolve_params(registry.preset(method), s.params, s.file.string())))
        fields.push_back(std::move(f));
      out.push_back({{"method", method},
                     {"preset", registry.preset(method)},
                     {"condition", c.label},
                     {"values", params_to_json(fields)}});
    }
  }
  return out;
}

}  // namespace sidestep::bench
