#include "bench/trial/stack_context.hpp"

#include "bench/params/param_set.hpp"

namespace sidestep::bench {

planner::RobotLimits robot_limits(const sim::RobotSpec& robot) {
  planner::RobotLimits r;
  r.radius = robot.radius;
  r.max_v = robot.max_v;
  r.max_v_backwards = robot.max_v_backwards;
  r.max_omega = robot.max_omega;
  r.acc_v = robot.max_acc_v;
  r.acc_omega = robot.max_acc_omega;
  return r;
}

StackContext make_stack_context(const sim::Scenario& scenario, const std::string& preset,
                                const planner::OccupancyGrid* known_map, double control_period) {
  const ParamSet params = resolve_params(preset, scenario.params, scenario.file.string());
  StackContext ctx;
  ctx.known_map = known_map;
  ctx.robot = robot_limits(scenario.robot);
  ctx.control_period = control_period;
  ctx.tracker = params.tracker;
  ctx.planner = params.planner;
  ctx.planner.robot = ctx.robot;
  ctx.planner.teb.control_period = control_period;
  ctx.planner.global.inflation_radius = scenario.robot.radius;
  return ctx;
}

}  // namespace sidestep::bench
