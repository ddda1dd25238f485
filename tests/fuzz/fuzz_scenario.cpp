// Fuzz target: the scenario YAML reader with --set overrides (sim::parse_scenario).
// Input: the YAML text, then after a line "#--" one --set assignment per line.
#include <sstream>

#include "core/input_error.hpp"
#include "sim/scenario.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto p = sidestep::fuzz::parts(data, size, 2);
  std::vector<std::string> sets;
  std::istringstream lines(p[1]);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) sets.push_back(line);
  try {
    const sidestep::sim::Scenario s = sidestep::sim::parse_scenario(p[0], "fuzz.yaml", sets);
    volatile int used = s.lidar.beam_count() + s.ticks_per_control();  // the derived counts stay defined
    (void)used;
  } catch (const sidestep::InputError&) {
  }
  return 0;
}
