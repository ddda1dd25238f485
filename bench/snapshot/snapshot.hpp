#pragma once
/// A const, self-contained picture of one trial instant: what the renderer and the
/// recorder read. Filled by the trial loop; sim, tracker and planner never see it.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "planner/types.hpp"
#include "core/scan.hpp"

namespace sidestep::bench {

using planner::Vec2;

/// A ground-truth disc in the world (robot, leg, body, moving obstacle, static circle).
struct DiscView {
  Vec2 center = Vec2::Zero();  ///< [m]
  double radius = 0.0;         ///< [m]
};

/// One agent's ground truth: people, moving cylinders and boxes.
struct AgentView {
  std::int64_t id = -1;
  std::string kind;                ///< "person", "cylinder", "box"
  Vec2 position = Vec2::Zero();    ///< [m] centre
  Vec2 velocity = Vec2::Zero();    ///< [m/s]
  double radius = 0.0;             ///< [m] bounding radius used for metrics
  std::vector<DiscView> legs;      ///< person: the two legs the lidar sees
  std::vector<Vec2> polygon;       ///< box: its corners, CCW
};

/// The static map's geometry (for drawing; the grid is for planning).
struct MapView {
  std::vector<std::vector<Vec2>> wall_polylines;  ///< [m]
  std::vector<std::vector<Vec2>> boxes;           ///< [m] corners, CCW
  std::vector<DiscView> circles;
  Vec2 bounds_min = Vec2::Zero();  ///< [m] drawing extent
  Vec2 bounds_max = Vec2::Zero();  ///< [m]
};

struct FrameSnapshot {
  std::int64_t tick = 0;             ///< control ticks since start
  double time_s = 0.0;               ///< [s] sim time
  Pose2 robot_pose;                  ///< ground truth
  double robot_v = 0.0;              ///< [m/s] ground-truth linear velocity (for the recorder)
  double robot_omega = 0.0;          ///< [rad/s] ground-truth angular velocity
  double robot_radius = 0.177;       ///< [m]
  planner::VelocityCommand command;  ///< last command sent
  const MapView* map = nullptr;      ///< static, owned by the trial
  std::vector<AgentView> agents;     ///< ground truth of every moving thing
  const Scan* scan = nullptr;        ///< this tick's scan, or null
  planner::ObstacleSet perceived;    ///< what the local planner received
  std::vector<Vec2> global_path;     ///< [m]
  std::vector<planner::TimedPose> local_plan;  ///< the chosen band, with times
  std::span<const Vec2> robot_trail; ///< [m] past robot positions, owned by the trial (copy to keep)
  std::vector<Vec2> goals;           ///< [m]
};

}  // namespace sidestep::bench
