#pragma once
/// The paper's Section III as one stateful object that only sequences the stage functions:
/// range_filter -> median_filter -> find_blocks -> segment -> merge_blocks ->
/// split_and_classify -> circle_from_block -> (to world) -> is_background -> merge_close_circles ->
/// kalman_predict -> coarse_association -> fine_association -> kalman_update / track
/// management.
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "tracker/association.hpp"
#include "tracker/classify.hpp"
#include "tracker/motion_evidence.hpp"
#include "tracker/params.hpp"
#include "tracker/preprocess.hpp"
#include "core/scan.hpp"
#include "tracker/types.hpp"

namespace sidestep::tracker {

/// Segments and circles of one (filtered) scan, WORLD frame.
struct Detections {
  std::vector<Segment> segments;
  std::vector<Circle> circles;  ///< background ones flagged
};

/// Detection (III-A) of one range-filtered, median-filtered scan whose geometry and sensor
/// pose are in `scan` (its ranges are not read). `beams` must match the scan geometry.
/// `unfiltered_ranges` (the same scan before the median; may be null) give each circle its
/// surface sample for the free-space test: the median mixes scans taken from other poses.
Detections detect_obstacles(const std::vector<double>& filtered_ranges, const Scan& scan, const BeamTable& beams,
                            const TrackerParams& p, const OccupancyGrid* background,
                            const std::vector<double>* unfiltered_ranges = nullptr);

/// detect_obstacles' intermediate results, kept between scans so that their storage is reused.
struct DetectionWorkspace {
  PointRuns segmented;
  PointRuns merged;
  RunClassification classes;
  std::vector<Vec2> world_points;
};
/// detect_obstacles with its intermediate results in `ws` (the Tracker's path).
Detections detect_obstacles(const std::vector<double>& filtered_ranges, const Scan& scan, const BeamTable& beams,
                            const TrackerParams& p, const OccupancyGrid* background,
                            const std::vector<double>* unfiltered_ranges, DetectionWorkspace& ws);

/// Tracking (III-B) of one scan's detections at `stamp`: predicts every track, associates,
/// updates, starts and deletes tracks. Background circles are not associated. `next_id`
/// hands out persistent ids. Tracks stay ordered by id.
/// `free_space` holds the recent scans for MotionEvidenceVariant::free_space (null: speed gate only).
void update_tracks(std::vector<Track>& tracks, const std::vector<Circle>& detections, double stamp,
                   const TrackerParams& p, std::int64_t& next_id, const FreeSpaceHistory* free_space = nullptr);

/// update_tracks' intermediate results, kept between scans so that their storage is reused.
struct TrackingWorkspace {
  AssociationWorkspace association;
  CoarseAssociation coarse;
  FineAssociation fine;
  std::vector<Circle> news;  ///< the detections that are not background, when some are
  std::vector<bool> keep;
  std::vector<Track> added;
};
/// update_tracks with its intermediate results in `ws` (the Tracker's path).
void update_tracks(std::vector<Track>& tracks, const std::vector<Circle>& detections, double stamp,
                   const TrackerParams& p, std::int64_t& next_id, const FreeSpaceHistory* free_space,
                   TrackingWorkspace& ws);

class Tracker {
 public:
  explicit Tracker(TrackerParams params = {}, std::optional<OccupancyGrid> background = std::nullopt);

  /// One scan in (its sensor_pose in the world frame). With the centred median the output
  /// describes the PREVIOUS scan (status warming_up for the first one). Bad scans (NaN pose,
  /// non-increasing stamp, non-finite geometry) give an empty output with a rejected_* status
  /// and leave the state unchanged. A beam count change restarts the median history.
  TrackerOutput process(const Scan& scan);

  const TrackerParams& params() const { return params_; }
  const std::vector<Track>& tracks() const { return tracks_; }

 private:
  struct FilteredRow {
    Scan geometry;               ///< stamp, angles, limits, pose; ranges left empty
    std::vector<double> ranges;  ///< after range_filter
  };

  TrackerParams params_;
  std::optional<OccupancyGrid> background_;
  std::deque<FilteredRow> history_;  ///< at most 3, oldest first
  std::vector<double> filtered_;     ///< the median's output (storage reused between scans)
  std::vector<double> median_columns_;
  DetectionWorkspace detection_;
  TrackingWorkspace tracking_;
  FreeSpaceHistory free_space_;      ///< raw scans for the free-space test (free_space variant only)
  BeamTable beams_;
  std::vector<Track> tracks_;
  std::int64_t next_id_ = 0;
  std::optional<double> last_stamp_;
};

}  // namespace sidestep::tracker
