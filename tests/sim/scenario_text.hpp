#pragma once
/// A tiny scenario for sim tests, as numbered lines so a test can replace one line and
/// know the line number an error must name.
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "sim/scenario.hpp"

namespace sidestep::testing {

/// Line i+1 of the file is lines[i]. A wall at x = 3 from y = -5 to 5, the robot at the
/// origin facing +x, lidar noise off, no people.
inline std::vector<std::string> base_scenario_lines() {
  return {
      "map:",                                            // 1
      "  bounds: {min: [-10, -10], max: [10, 10]}",      // 2
      "  walls:",                                        // 3
      "    - [[3, -5], [3, 5]]",                         // 4
      "robot:",                                          // 5
      "  start: [0, 0, 0]",                              // 6
      "  radius: 0.177",                                 // 7
      "goals:",                                          // 8
      "  points: [[-5, 0]]",                             // 9
      "time_limit_s: 20",                                // 10
      "lidar:",                                          // 11
      "  noise_sigma: 0.0",                              // 12
  };
}

inline std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

inline sim::Scenario scenario_from(const std::vector<std::string>& lines, const std::vector<std::string>& sets = {}) {
  return sim::parse_scenario(join_lines(lines), "test.yaml", sets);
}

/// The InputError message for `lines` (with `sets`), or "" if it loaded.
inline std::string error_of(const std::vector<std::string>& lines, const std::vector<std::string>& sets = {}) {
  try {
    scenario_from(lines, sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace sidestep::testing
