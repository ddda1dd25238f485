#pragma once
/// Value types passed between the tracker's stages and handed to the user.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <limits>
#include <cstdint>
#include <vector>

#include "core/grid.hpp"
#include "core/pose.hpp"

namespace sidestep::tracker {

using sidestep::OccupancyGrid;
using sidestep::Vec2;

/// One laser return in the sensor frame (x forward, y left).
struct ScanPoint {
  Vec2 p = Vec2::Zero();     ///< [m] Cartesian position
  double range = 0.0;        ///< [m] R_i
  double angle = 0.0;        ///< [rad] theta_i
  bool compensated = false;  ///< inserted by merge_blocks, eq. (5)
};

/// A point-cloud block: consecutive returns, ordered by angle.
struct Block {
  std::size_t first_beam = 0;  ///< beam index of the first point
  std::size_t last_beam = 0;   ///< beam index of the last point
  std::vector<ScanPoint> points;
};

/// A list of blocks in the pipeline's compact form: every point in one array, each block a
/// run [begin, end) of it, so segmentation, merging and classification pass index ranges
/// instead of allocating and copying one vector per block (BM_TrackerScan). The Block-based
/// stage functions convert with to_point_runs / to_blocks around the same code.
struct PointRun {
  std::size_t begin = 0, end = 0;  ///< [begin, end) in PointRuns::points
  std::size_t first_beam = 0;      ///< beam index of the first point
  std::size_t last_beam = 0;       ///< beam index of the last point
  std::size_t size() const { return end - begin; }
};
struct PointRuns {
  std::vector<ScanPoint> points;
  std::vector<PointRun> runs;  ///< in angular order; points outside every run are unused
};

/// A line-segment obstacle (obstacle_detector SegmentObstacle).
struct Segment {
  Vec2 first_point = Vec2::Zero();  ///< [m]
  Vec2 last_point = Vec2::Zero();   ///< [m]
};

/// A few surface points of one detection, world frame: the free-space test's sample and the
/// planner's surface hull (StaticShape::surface_hull)
/// (tracker/motion_evidence.hpp).
struct SurfacePoints {
  static constexpr int kCapacity = 6;
  std::array<Vec2, kCapacity> p = [] {  // zeros: Eigen's default constructor leaves a Vec2 unset
    std::array<Vec2, kCapacity> zeros;
    zeros.fill(Vec2::Zero());
    return zeros;
  }();
  int n = 0;  ///< points in use
};

/// A circle detected in one scan.
struct Circle {
  Vec2 center = Vec2::Zero();  ///< [m]
  double radius = 0.0;         ///< [m] true_radius + safety margin
  double true_radius = 0.0;    ///< [m] as measured
  bool convex = false;         ///< Algorithm 2: block bulges toward the lidar
  bool background = false;     ///< lies on the known static map (not tracked)
  int num_points = 0;          ///< returns in the block (compensated ones included)
  SurfacePoints surface;       ///< [m] world: up to kCapacity of the block's returns, evenly spread
};

/// Kalman state [x, xd, y, yd, r, rd] (eq. 6) and its covariance.
struct KalmanState {
  Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 6> P = Eigen::Matrix<double, 6, 6>::Identity();
};

/// A track as the tracker keeps it.
struct Track {
  std::int64_t id = -1;      ///< persistent, never reused
  KalmanState kf;
  double stamp = 0.0;        ///< [s] time kf describes
  double period = 0.0;       ///< [s] span of the last prediction (Kalman::maneuver_nis redoes it)
  double first_stamp = 0.0;  ///< [s] first detection
  double last_hit_stamp = 0.0;  ///< [s] last matched detection
  int age = 0;               ///< [scans] since creation
  int hits = 0;              ///< [scans] matched
  int consecutive_hits = 0;  ///< [scans]
  bool confirmed = false;
  bool dynamic = false;
  bool matched = false;      ///< updated in the last scan
  /// Earlier surfaces, about one per MotionEvidence::surface_interval, newest last (free-space test).
  struct StampedSurface {
    double stamp = -std::numeric_limits<double>::infinity();  ///< [s]
    SurfacePoints surface;
  };
  std::array<StampedSurface, 4> past_surfaces{};
  double last_motion_evidence = -std::numeric_limits<double>::infinity();  ///< [s] last free-space violation
};

/// A track as handed out (mirrors obstacle_detector CircleObstacle, plus id and state).
struct TrackedCircle {
  std::int64_t id = -1;
  Vec2 center = Vec2::Zero();    ///< [m] world
  Vec2 velocity = Vec2::Zero();  ///< [m/s] world
  double radius = 0.0;           ///< [m] true_radius + safety margin
  double true_radius = 0.0;      ///< [m]
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();  ///< of [x, xd, y, yd, r, rd]
  bool confirmed = false;        ///< seen in confirmation_count consecutive scans
  bool dynamic = false;          ///< speed gate (TrackerParams::Management)
  bool coasting = false;         ///< not matched in this scan (predicted only)
  int age = 0;                   ///< [scans]
  int hits = 0;                  ///< [scans]
  double track_time = 0.0;       ///< [s] since the first detection
};

/// What a Tracker::process call did with its scan.
enum class ScanStatus {
  processed,         ///< output describes the scan at `stamp`
  warming_up,        ///< the centred median waits for the next scan; nothing to report yet
  rejected_pose,     ///< non-finite sensor pose: scan dropped, state unchanged
  rejected_stamp,    ///< stamp not finite or not increasing: scan dropped, state unchanged
  rejected_geometry, ///< non-finite angle_min/angle_increment/range limits: dropped
};
const char* to_string(ScanStatus s);

/// Everything from one processed scan, in the WORLD frame.
struct TrackerOutput {
  ScanStatus status = ScanStatus::warming_up;
  double stamp = 0.0;      ///< [s] stamp of the scan described (not the newest one)
  double latency_s = 0.0;  ///< [s] newest stamp - stamp (one scan period with the centred median)
  std::vector<Segment> segments;
  std::vector<Circle> circles;        ///< every circle of this scan, background ones flagged
  std::vector<TrackedCircle> tracks;  ///< all live tracks, tentative ones included
};

}  // namespace sidestep::tracker
