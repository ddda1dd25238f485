// `sidestep params [--preset P] [--format md|yaml|json]`: every parameter with its value,
// default, unit, range and source. `sidestep schema`: the scenario format's JSON Schema.
#include <iostream>
#include <memory>
#include <string>

#include "bench/cli/commands.hpp"
#include "bench/params/param_listing.hpp"
#include "bench/params/scenario_schema.hpp"

namespace sidestep::cli {

void register_params_commands(CLI::App& app, int&) {
  struct Flags {
    std::string preset = "experiments";
    std::string format = "md";
  };
  auto flags = std::make_shared<Flags>();
  std::string presets;
  for (const auto& p : bench::preset_names()) presets += (presets.empty() ? "" : ", ") + p;
  CLI::App* params = app.add_subcommand(
      "params", "list every tracker, planner and robot parameter: value, default, unit, range, source");
  params->add_option("--preset", flags->preset, "parameter preset: " + presets)->capture_default_str();
  params->add_option("--format", flags->format, "md, yaml (a scenario fragment) or json")->capture_default_str();
  params->callback([flags] { std::cout << bench::params_listing(flags->preset, flags->format); });

  CLI::App* schema = app.add_subcommand("schema", "write the JSON Schema of the scenario YAML format");
  schema->callback([] { std::cout << bench::scenario_schema().dump(2) << "\n"; });
}

}  // namespace sidestep::cli
