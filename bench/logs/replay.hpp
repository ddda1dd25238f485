#pragma once
/// Replays a recorded log through the tracker, writes its tracks as JSON Lines and scores
/// them against the log's ground truth with CLEAR MOT (tracker/clear_mot.hpp).
#include <optional>
#include <ostream>

#include "bench/logs/replay_readers.hpp"
#include "tracker/clear_mot.hpp"
#include "tracker/params.hpp"
#include "tracker/types.hpp"

namespace sidestep::bench {

/// Which tracks are hypotheses for CLEAR MOT.
enum class ScoredTracks {
  dynamic,    ///< confirmed tracks flagged dynamic (the default: people are what moves)
  confirmed,  ///< every confirmed track
};

struct ReplayOptions {
  tracker::TrackerParams params;
  ScoredTracks scored = ScoredTracks::dynamic;
  double mot_gate = 0.75;  ///< [m] leg_tracker benchmark protocol
  /// [s] tracks younger than this are not in the velocity RMSE ("after the first second")
  double velocity_settle_s = 1.0;
  std::optional<OccupancyGrid> background;  ///< the known static map, if any
};

/// Ours, for logs without a known map: an occupancy map built from the log itself. A cell
/// (side `resolution` [m]) is occupied when valid returns hit it in at least `min_scans`
/// distinct scans, i.e. something stayed there for min_scans scan periods (2 s at 7.5 Hz
/// for 15); walking people pass through a cell in a few scans. A person standing that long
/// becomes background.
OccupancyGrid build_background_from_log(const ReplayLog& log, double resolution = 0.1, int min_scans = 15);

struct ReplaySummary {
  long scans = 0;
  long processed = 0;
  long warming_up = 0;
  long rejected = 0;           ///< non-increasing stamps, NaN poses, bad geometry
  long tracks_started = 0;     ///< ids handed out
  long tracks_confirmed = 0;   ///< distinct ids ever confirmed
  long tracks_dynamic = 0;     ///< distinct confirmed ids ever flagged dynamic
  double mean_circles = 0.0;   ///< per processed scan
  double mean_segments = 0.0;  ///< per processed scan
  double mean_latency_s = 0.0; ///< [s] per processed scan
  std::optional<tracker::MotSummary> mot;  ///< frames with ground truth only
};

/// The CLEAR MOT hypothesis of a track, or nullopt when it is not scored.
std::optional<tracker::MotObject> scored_hypothesis(const tracker::TrackedCircle& t, const ReplayOptions& o);

/// Runs every frame of `log` through one Tracker. Only frames that carry ground truth
/// (ReplayFrame::annotated) are scored, each against the tracker output that describes
/// that scan (with the centred median it arrives one scan later). Writes one JSON line per
/// processed scan to `tracks_out` when given.
ReplaySummary run_replay(const ReplayLog& log, const ReplayOptions& options, std::ostream* tracks_out);

}  // namespace sidestep::bench
