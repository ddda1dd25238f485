#pragma once
/// Builds the figures' plain-data inputs from files: a recorded trial (`sidestep run
/// --record FILE.jsonl`, format in bench/logs/record.hpp) for Fig. 7 and Fig. 8, and
/// trials.jsonl (bench/experiment/experiment_record.hpp) for the success-rate figure.
/// Bad input throws sidestep::InputError naming the file, the line and the key.
#include <cstdint>
#include <filesystem>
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
  std::string method;                ///< from the header ("" if absent)
  std::string scenario;              ///< from the header
  std::vector<RecordedTick> ticks;   ///< in file order
};

/// Reads a sidestep-record JSONL file. Line 1 must be the header; "tick" lines are kept,
/// other types skipped. A partial (unterminated, unparsable) last line is an error too.
TrialRecording read_trial_recording(const std::filesystem::path& file);

/// Fig. 7 panel: the robot's footprint (radius `robot_radius`) and each agent's, at the
/// first tick at or after every multiple of `interval_s` (0.2 s in the paper).
TrajectoryPanel trajectory_panel(const TrialRecording& recording, const std::string& title,
                                 double robot_radius = 0.177,
                                 double interval_s = kFootprintInterval);

/// Fig. 8 panel: the robot's v and omega at every tick and its heading unwrapped to a
/// continuous curve (no jumps at +-pi).
MotionPanel motion_panel(const TrialRecording& recording, const std::string& title);

/// Success counts per method and speed from trials.jsonl, with 95 % Wilson intervals.
/// Only records of `experiment` (all when empty) that carry a speed: the "speed" field,
/// else "condition_value". Methods in order of first appearance, speeds ascending.
std::vector<SpeedSeries> speed_series_from_trials(const std::filesystem::path& trials_jsonl,
                                                  const std::string& experiment = {});

}  // namespace sidestep::render
