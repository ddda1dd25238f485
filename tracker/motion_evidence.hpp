#pragma once
/// Motion from evidence, not from a fitted centre: free-space violation (Wang, Thorpe, Thrun
/// et al., "Simultaneous localization, mapping and moving object tracking", IJRR 26(9) 2007,
/// DATMO). A track may turn dynamic only when part of its surface now lies where an earlier
/// scan saw free space (it came), or part of its earlier surface lies where this scan sees
/// free space (it left). A static post, a box, a wall seen at a grazing angle or a corner
/// never violates free space, however its fitted centre slides with the viewpoint.
#include <array>
#include <deque>
#include <span>
#include <vector>

#include "tracker/params.hpp"
#include "tracker/preprocess.hpp"
#include "core/scan.hpp"
#include "tracker/types.hpp"

namespace sidestep::tracker {

/// How far each beam of one scan reached, for the free-space test.
struct FreeSpaceScan {
  double stamp = 0.0;            ///< [s]
  Pose2 sensor_pose;             ///< world frame
  double angle_min = 0.0;        ///< [rad]
  double angle_increment = 0.0;  ///< [rad]
  double range_max = 0.0;        ///< [m] a no-return (+inf) beam saw free space this far
  std::vector<double> ranges;    ///< [m] raw; NaN, 0 or below range_min: unknown
};

/// atan2(y, x) [rad] within 2e-5 (tested), cheaper than std::atan2: seen_free's first look at a
/// point's beam. (x, y) must not be (0, 0).
double approx_atan2(double y, double x);

/// True when every beam whose ray passes within `lateral_clearance` [m] of world point `p` (at
/// least the nearest beam and one neighbour on each side) reached beyond p by more than
/// `margin` [m]: the scan saw p, and the space beside it, free. A beam that is invalid, or
/// that ended before p, gives no evidence.
bool seen_free(const Vec2& p, const FreeSpaceScan& scan, double margin, double lateral_clearance);

/// True when `scan` saw at least min_free_points of `surface` free.
bool seen_free_enough(const SurfacePoints& surface, const FreeSpaceScan& scan, const TrackerParams::MotionEvidence& p);

/// Up to SurfacePoints::kCapacity of a block's measured points, evenly spread with both ends
/// included, moved to the world frame by scan.sensor_pose. Only points whose range before the
/// median (`unfiltered_ranges`, range-filtered; 0 = invalid) is within `max_median_change` of
/// the filtered one count: elsewhere the median mixed scans taken from other poses. `beams`
/// (the scan's geometry) gives the cos/sin of a point at a beam angle.
SurfacePoints sample_surface(std::span<const ScanPoint> points, const Scan& scan, const BeamTable& beams,
                             const std::vector<double>& unfiltered_ranges, double max_median_change);
/// sample_surface given cos and sin of scan.sensor_pose.theta (a caller's, computed once per scan).
SurfacePoints sample_surface(std::span<const ScanPoint> points, const Scan& scan, const BeamTable& beams,
                             const std::vector<double>& unfiltered_ranges, double max_median_change, double cos_theta,
                             double sin_theta);

/// The surface of two merged detections: their points taken in turn, up to capacity.
SurfacePoints combine_surfaces(const SurfacePoints& a, const SurfacePoints& b);

/// The last max_age seconds of scans, newest last.
class FreeSpaceHistory {
 public:
  void push(FreeSpaceScan scan, double max_age);
  /// Storage for the next push: the scan push last dropped (its ranges' capacity reused), or empty.
  FreeSpaceScan recycled() { return std::move(spare_); }
  /// Scans whose age relative to `stamp` lies in [min_age, max_age], at most `max_scans`,
  /// spread evenly over that window (oldest first).
  std::vector<const FreeSpaceScan*> window(double stamp, const TrackerParams::MotionEvidence& p) const;
  /// The scan taken at `stamp` exactly, or null.
  const FreeSpaceScan* at(double stamp) const;

 private:
  std::deque<FreeSpaceScan> scans_;
  FreeSpaceScan spare_;
};

/// The scans the free-space test reads at one stamp, looked up once per scan.
struct FreeSpaceScans {
  std::vector<const FreeSpaceScan*> earlier;  ///< FreeSpaceHistory::window(stamp, p)
  const FreeSpaceScan* now = nullptr;         ///< FreeSpaceHistory::at(stamp)
};
FreeSpaceScans scans_at(const FreeSpaceHistory& history, double stamp, const TrackerParams::MotionEvidence& p);

/// Whether track `t`, matched to detection `c` at `stamp`, shows free-space violation:
/// c's surface seen free by an earlier scan in the window, or one of t's earlier surfaces
/// seen free by the scan at `stamp` (`scans` = scans_at(history, stamp, p)).
bool violates_free_space(const Track& t, const Circle& c, double stamp, const FreeSpaceScans& scans,
                         const TrackerParams::MotionEvidence& p);

/// Keeps one surface of the track about every surface_interval seconds (for the "it left" test).
void remember_surface(Track& t, const Circle& c, double stamp, const TrackerParams::MotionEvidence& p);

}  // namespace sidestep::tracker
