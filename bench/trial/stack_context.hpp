#pragma once
/// A trial's StackContext from its scenario: the robot's limits from the `robot:` block (the
/// one copy), the parameters from the stack's preset then the scenario's `tracker:` and
/// `planner:` blocks (bench/params/param_set.hpp gives the precedence).
#include <string>

#include "bench/trial/stack.hpp"
#include "sim/scenario.hpp"

namespace sidestep::bench {

/// The limits the planner enforces: the scenario robot's.
planner::RobotLimits robot_limits(const sim::RobotSpec& robot);

/// Throws InputError naming the scenario file, line, key and value for a bad block value.
StackContext make_stack_context(const sim::Scenario& scenario, const std::string& preset,
                                const planner::OccupancyGrid* known_map, double control_period);

}  // namespace sidestep::bench
