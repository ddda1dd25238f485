#pragma once
/// Pluggable navigation stacks: a Perception (scan in, obstacles out) and a LocalPlanner
/// (state, global path, obstacles in; command and predicted trajectory out). The trial
/// loop owns the global planner and hands its path to the local planner.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "planner/params.hpp"
#include "planner/types.hpp"
#include "tracker/params.hpp"
#include "core/scan.hpp"

namespace sidestep::bench {

/// What a stack knows when it is built: the known map, the robot, and its parameters
/// (resolved by make_stack_context: the stack's preset, then the scenario's blocks).
struct StackContext {
  const planner::OccupancyGrid* known_map = nullptr;  ///< the map the global planner uses
  planner::RobotLimits robot;    ///< from the scenario's robot block (sim::RobotSpec)
  double control_period = 0.1;   ///< [s]
  tracker::TrackerParams tracker;
  planner::PlannerParams planner;  ///< its robot and teb.control_period are the two above
};

class Perception {
 public:
  virtual ~Perception() = default;
  /// One scan (with its sensor pose) in, the obstacles for the planner out.
  virtual planner::ObstacleSet perceive(const Scan& scan) = 0;
  /// True when perceive() hands out tracked dynamic circles (id >= 0) worth scoring with
  /// CLEAR MOT against ground truth.
  virtual bool tracks_obstacles() const { return false; }
};

class LocalPlanner {
 public:
  virtual ~LocalPlanner() = default;
  /// global_path runs from near the robot to the current goal (its last point).
  virtual planner::LocalPlan plan(const planner::RobotState& state,
                                  const std::vector<planner::Vec2>& global_path,
                                  const planner::ObstacleSet& obstacles) = 0;
  /// Forgets any plan kept between cycles (upstream TEB's clearPlanner after an infeasible plan).
  virtual void clear() {}
};

struct Stack {
  std::unique_ptr<Perception> perception;      ///< may be null: the planner then gets no obstacles
  std::unique_ptr<LocalPlanner> local_planner;
};

using StackFactory = std::function<Stack(const StackContext&)>;

/// Named stacks, each with the parameter preset it is built with (bench/params/param_set.hpp).
/// No global state: builtin_stacks() returns a fresh registry holding `proposed`,
/// `proposed-paper` (proposed with the paper preset), `baseline` and `direct`; a user adds
/// theirs with add().
class StackRegistry {
 public:
  void add(const std::string& name, StackFactory factory, std::string preset = "experiments") {
    factories_[name] = {std::move(factory), std::move(preset)};
  }
  bool contains(const std::string& name) const { return factories_.count(name) != 0; }
  Stack make(const std::string& name, const StackContext& ctx) const { return factories_.at(name).factory(ctx); }
  const std::string& preset(const std::string& name) const { return factories_.at(name).preset; }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : factories_) out.push_back(k);
    return out;
  }

 private:
  struct Entry {
    StackFactory factory;
    std::string preset;
  };
  std::map<std::string, Entry> factories_;
};

StackRegistry builtin_stacks();

}  // namespace sidestep::bench
