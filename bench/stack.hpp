#pragma once
/// Pluggable navigation stacks: a Perception (scan in, obstacles out) and a LocalPlanner
/// (state, global path, obstacles in; command and predicted trajectory out). The trial
/// loop owns the global planner and hands its path to the local planner.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "planner/types.hpp"
#include "tracker/scan.hpp"

namespace sidestep::bench {

/// What a stack knows when it is built: the known map and the robot.
struct StackContext {
  const planner::OccupancyGrid* known_map = nullptr;  ///< the map the global planner uses
  double robot_radius = 0.177;   ///< [m] Turtlebot-2 footprint
  double max_v = 0.7;            ///< [m/s]
  double max_omega = 3.14159;    ///< [rad/s]
  double max_acc_v = 1.0;        ///< [m/s^2]
  double max_acc_omega = 2.0;    ///< [rad/s^2]
  double control_period = 0.1;   ///< [s]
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
};

struct Stack {
  std::unique_ptr<Perception> perception;      ///< may be null: the planner then gets no obstacles
  std::unique_ptr<LocalPlanner> local_planner;
};

using StackFactory = std::function<Stack(const StackContext&)>;

/// Named stacks. No global state: builtin_stacks() returns a fresh registry holding
/// `proposed`, `baseline` and `direct`; a user adds theirs with add().
class StackRegistry {
 public:
  void add(const std::string& name, StackFactory factory) { factories_[name] = std::move(factory); }
  bool contains(const std::string& name) const { return factories_.count(name) != 0; }
  Stack make(const std::string& name, const StackContext& ctx) const { return factories_.at(name)(ctx); }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : factories_) out.push_back(k);
    return out;
  }

 private:
  std::map<std::string, StackFactory> factories_;
};

StackRegistry builtin_stacks();

}  // namespace sidestep::bench
