#pragma once
/// Track life cycle (III-B, III-B-1b, III-B-2): tentative -> confirmed after N consecutive
/// scans, coasting while unmatched, deletion, fusion and fission, the static/dynamic flag.
#include <cstdint>
#include <vector>

#include "tracker/params.hpp"
#include "tracker/types.hpp"

namespace sidestep::tracker {

/// A tentative track at circle c (world frame): one hit, zero rates.
Track start_track(const Circle& c, std::int64_t id, double stamp, const TrackerParams& p);

/// Fusion (end of III-B-2): "the average of states of old obstacles" (state and
/// covariance). Keeps the id, age and hits of the track with most hits (ties: lower id);
/// confirmed when any is; last_hit_stamp is the latest.
Track fuse_tracks(const std::vector<const Track*>& olds);

/// Kalman update with circle c (after the Kalman::maneuver_nis switch), then the bookkeeping
/// of a hit at `stamp`.
void record_hit(Track& t, const Circle& c, double stamp, const TrackerParams& p);

/// Bookkeeping of a scan without a match (the prediction stands: coasting).
void record_miss(Track& t);

/// Tentative tracks die at their first miss ("otherwise this track will be discarded",
/// III-B); confirmed ones after deletion_time [s] without a hit.
bool should_delete(const Track& t, double stamp, const TrackerParams::Management& p);

/// Speed gate with hysteresis: dynamic above dynamic_speed, static again below static_speed.
void update_motion_flag(Track& t, const TrackerParams::Management& p);

/// The public view of a track.
TrackedCircle to_tracked_circle(const Track& t, double safety_margin);

}  // namespace sidestep::tracker
