#pragma once
/// `sidestep schema`: a JSON Schema (draft 2020-12) of the scenario YAML format, so editors
/// validate and complete scenario files. The `robot:` (but `start`), `delays:`,
/// `social_force:`, `motion:`, `tracker:` and `planner:` blocks are generated from the params
/// visitors; the other blocks, which sim/ still reads by hand, are described from one table
/// in scenario_schema.cpp.
#include <nlohmann/json.hpp>

namespace sidestep::bench {

nlohmann::ordered_json scenario_schema();

}  // namespace sidestep::bench
