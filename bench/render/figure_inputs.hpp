#pragma once
/// The Fig. 7 and Fig. 8 panels from a trial's ticks (bench/experiment/paper_figures.cpp
/// records them in memory). No file format is read here: the codecs live in bench/logs and
/// bench/experiment.
#include <cstdint>
#include <string>
#include <vector>

#include "bench/render/figures.hpp"
#include "planner/types.hpp"
#include "core/scan.hpp"

namespace sidestep::render {

/// One agent of a recorded tick.
struct RecordedAgent {
  std::int64_t id = -1;
  std::string kind;
  Vec2 position = Vec2::Zero();  ///< [m]
  Vec2 velocity = Vec2::Zero();  ///< [m/s]
  double radius = 0.0;           ///< [m]
};

/// One control tick of a recording (the scan is not kept: the figures do not need it).
struct RecordedTick {
  std::int64_t tick = 0;
  double t = 0.0;                     ///< [s]
  Pose2 robot;                        ///< ground truth
  double v = 0.0;                     ///< [m/s] robot linear velocity
  double omega = 0.0;                 ///< [rad/s] robot angular velocity
  planner::VelocityCommand command;
  std::vector<RecordedAgent> agents;
};

struct TrialRecording {
  std::string method;
  std::string scenario;
  std::vector<RecordedTick> ticks;   ///< in time order
};

/// Fig. 7 panel: the robot's footprint (radius `robot_radius`) and each agent's, at the
/// first tick at or after every multiple of `interval_s` (0.2 s in the paper).
TrajectoryPanel trajectory_panel(const TrialRecording& recording, const std::string& title,
                                 double robot_radius = 0.177,
                                 double interval_s = kFootprintInterval);

/// Fig. 8 panel: the robot's v and omega at every tick and its heading unwrapped to a
/// continuous curve (no jumps at +-pi).
MotionPanel motion_panel(const TrialRecording& recording, const std::string& title);

}  // namespace sidestep::render
