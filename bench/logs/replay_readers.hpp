#pragma once
/// Readers for recorded laser logs that `sidestep track` replays through the tracker:
///  - leg_tracker CSV + meta.json (+ odom.csv, + gt_people.csv), ../shared/data/real/leg-tracker
///  - CARMEN FLASER text logs, ../shared/data/real/intel-carmen
///  - sidestep JSONL records written by `sidestep run --record`
/// Every malformed line or key throws sidestep::InputError naming file, line and value.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tracker/clear_mot.hpp"
#include "core/scan.hpp"

namespace sidestep::bench {

enum class ReplayFormat { leg_tracker_csv, carmen, jsonl };
const char* to_string(ReplayFormat f);
/// "csv" | "carmen" | "jsonl"; throws InputError otherwise.
ReplayFormat parse_replay_format(const std::string& name);
/// A directory or *.csv: leg_tracker; *.jsonl/*.json: jsonl; *.log/*.clf/*.carmen: carmen;
/// else sniffed from the first non-empty line ('{' jsonl, "scan_index" csv, else carmen).
ReplayFormat detect_replay_format(const std::filesystem::path& input);

/// One scan of a log, with the ground truth annotated for it (world frame).
struct ReplayFrame {
  Scan scan;                                   ///< sensor_pose in the log's world frame
  long index = 0;                              ///< scan_index (csv), FLASER count (carmen), tick (jsonl)
  bool annotated = false;                      ///< ground truth exists for this scan
  std::vector<tracker::MotObject> ground_truth;  ///< world frame; velocities 0 unless the log has them
  bool gt_has_velocity = false;
};

struct ReplayLog {
  ReplayFormat format = ReplayFormat::leg_tracker_csv;
  std::string source;   ///< files read, for the summary
  std::string world_frame;  ///< "laser", "odom", "map", "world"
  std::vector<ReplayFrame> frames;
  bool has_ground_truth = false;
};

/// meta.json of a leg_tracker sequence.
struct LegTrackerMeta {
  std::size_t beams = 0;
  double angle_min = 0.0, angle_increment = 0.0, range_min = 0.0, range_max = 0.0;  ///< rad, m
  std::vector<std::string> scan_files;
  Pose2 laser_in_base;  ///< static_tf base_link -> laser (x, y, yaw); identity when absent
};
LegTrackerMeta read_leg_tracker_meta(const std::filesystem::path& meta_json);

/// One odom.csv row: base_link in odom at `stamp`.
struct OdomSample {
  double stamp = 0.0;
  Pose2 pose;
};
std::vector<OdomSample> read_odom_csv(const std::filesystem::path& odom_csv);
/// Linear interpolation (shortest-arc yaw) at t, clamped to the first/last sample.
Pose2 interpolate_odom(const std::vector<OdomSample>& odom, double t);
/// a o b: b expressed in a's frame, composed.
Pose2 compose(const Pose2& a, const Pose2& b);

struct LegTrackerInputs {
  std::filesystem::path input;                 ///< sequence folder or one scans_NNN.csv
  std::optional<std::filesystem::path> meta;   ///< default: meta.json beside the scans
  std::optional<std::filesystem::path> odom;   ///< odom.csv: world = odom frame
  std::optional<std::filesystem::path> gt;     ///< gt_people.csv (laser frame at its scan)
};
/// Ranges: integer mm, 0 = invalid (NaN), -1 = no return (+inf). Without odom the world frame
/// is the laser frame. Ground truth is transformed with its scan's sensor pose.
ReplayLog read_leg_tracker(const LegTrackerInputs& in);

/// FLASER n r_0..r_{n-1} x y theta odom_x odom_y odom_theta ipc_time host logger_time.
/// Beam i at -pi/2 + i * pi/180 for n = 180 (CARMEN), else -pi/2 + i * pi/(n-1); r >= 80 m
/// is no return (+inf). stamp = ipc_time, sensor pose = (x, y, theta). Other messages skipped.
ReplayLog read_carmen(const std::filesystem::path& log);

/// `sidestep run --record` JSONL: a header line, then tick lines with scan and agents.
/// Ranges -1 = no return (+inf), 0 = invalid (NaN). Agents become the ground truth.
ReplayLog read_sidestep_jsonl(const std::filesystem::path& jsonl);

}  // namespace sidestep::bench
