#include "tracker/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "tracker/association.hpp"
#include "tracker/background.hpp"
#include "tracker/classify.hpp"
#include "tracker/kalman.hpp"
#include "tracker/segmentation.hpp"
#include "tracker/track_management.hpp"

namespace sidestep::tracker {

const char* to_string(ScanStatus s) {
  switch (s) {
    case ScanStatus::processed: return "processed";
    case ScanStatus::warming_up: return "warming_up";
    case ScanStatus::rejected_pose: return "rejected_pose";
    case ScanStatus::rejected_stamp: return "rejected_stamp";
    case ScanStatus::rejected_geometry: return "rejected_geometry";
  }
  return "unknown";
}

namespace {

/// [s] the free-space history keeps max_age plus this: the detections describe an older scan
/// than the newest (the centred median's one period), at any scan rate down to 2 Hz.
constexpr double kFreeSpaceLatencyAllowance = 0.5;

struct Rigid {
  double c, s, x, y;
  explicit Rigid(const Pose2& pose) : c(std::cos(pose.theta)), s(std::sin(pose.theta)), x(pose.x), y(pose.y) {}
  Vec2 operator()(const Vec2& p) const { return Vec2(c * p.x() - s * p.y() + x, s * p.x() + c * p.y() + y); }
};

/// With the free_space variant the speed gate's dynamic flag holds only while the track
/// violated free space within hold_time; its surface is kept for later tests.
void apply_motion_evidence(Track& t, const Circle& c, double stamp, const FreeSpaceScans* history,
                           const TrackerParams& p) {
  if (p.motion_evidence.variant != MotionEvidenceVariant::free_space || history == nullptr) return;
  if (t.dynamic) {
    if (violates_free_space(t, c, stamp, *history, p.motion_evidence)) t.last_motion_evidence = stamp;
    if (stamp - t.last_motion_evidence > p.motion_evidence.hold_time + 1e-9) t.dynamic = false;
  }
  remember_surface(t, c, stamp, p.motion_evidence);
}

/// With end_coasting_seen_free, true when the scan at `stamp` saw unmatched track t's predicted
/// disc free (beams reach past its centre by its radius plus the margin): whatever t followed
/// is not where t predicts it (it turned, stopped or left).
bool coasting_seen_free(const Track& t, const FreeSpaceScans* history, const TrackerParams& p) {
  if (!p.motion_evidence.end_coasting_seen_free || history == nullptr) return false;
  const FreeSpaceScan* now = history->now;
  return now != nullptr &&
         seen_free(Vec2(t.kf.x(0), t.kf.x(2)), *now, std::max(0.0, t.kf.x(4)) + p.motion_evidence.margin,
                   p.motion_evidence.lateral_clearance);
}

/// Association::maneuver_recovery: pairs confirmed tracks in fine.unmatched_old with detections
/// in fine.unmatched_new inside the motion gate around the track's position at its last hit, nearest first, and moves the pairs to
/// one_to_one; each paired track's velocity variance restarts (its maneuver broke the model).
void recover_maneuvers(std::vector<Track>& tracks, const std::vector<Circle>& news, double stamp,
                       const TrackerParams& p, FineAssociation& fine) {
  if (!p.association.maneuver_recovery) return;
  std::vector<Correspondence> candidates;
  for (int i : fine.unmatched_old) {
    const Track& t = tracks[static_cast<std::size_t>(i)];
    if (!t.confirmed) continue;
    const double since_hit = std::max(0.0, stamp - t.last_hit_stamp);
    const double gate = p.association.max_speed * since_hit + p.association.gate_slack;
    // Where the track stood at its last hit (the prediction undone): a person's reach starts there.
    const Vec2 at_hit(t.kf.x(0) - since_hit * t.kf.x(1), t.kf.x(2) - since_hit * t.kf.x(3));
    for (int j : fine.unmatched_new) {
      const double d = (news[static_cast<std::size_t>(j)].center - at_hit).norm();
      if (d <= gate) candidates.push_back(Correspondence{i, j, d});
    }
  }
  if (candidates.empty()) return;
  std::sort(candidates.begin(), candidates.end(), [](const Correspondence& a, const Correspondence& b) {
    return a.distance != b.distance ? a.distance < b.distance
                                    : (a.old_index != b.old_index ? a.old_index < b.old_index : a.new_index < b.new_index);
  });
  auto take = [](std::vector<int>& v, int x) {  // removes x from v; false when it was not there
    const auto it = std::find(v.begin(), v.end(), x);
    if (it == v.end()) return false;
    v.erase(it);
    return true;
  };
  for (const Correspondence& c : candidates) {
    if (std::find(fine.unmatched_new.begin(), fine.unmatched_new.end(), c.new_index) == fine.unmatched_new.end() ||
        !take(fine.unmatched_old, c.old_index))
      continue;
    take(fine.unmatched_new, c.new_index);
    KalmanState& kf = tracks[static_cast<std::size_t>(c.old_index)].kf;
    const double v2 = p.kalman.initial_speed_std * p.kalman.initial_speed_std;
    for (int k : {1, 3}) {
      kf.P.row(k).setZero();
      kf.P.col(k).setZero();
      kf.P(k, k) = v2;
    }
    fine.one_to_one.push_back(c);
  }
}

/// Keeps tracks[i] where keep[i], adds `added` and orders them all by id (unique), sorting
/// indices (a Track is large to swap); already ordered (the common case: old ids first, new ones
/// ascending after them), nothing moves.
void replace_tracks(std::vector<Track>& tracks, const std::vector<bool>& keep, std::vector<Track>& added) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < tracks.size(); ++i)
    if (keep[i]) {
      if (kept != i) tracks[kept] = std::move(tracks[i]);
      ++kept;
    }
  tracks.erase(tracks.begin() + static_cast<std::ptrdiff_t>(kept), tracks.end());
  for (Track& t : added) tracks.push_back(std::move(t));
  const auto by_id = [](const Track& a, const Track& b) { return a.id < b.id; };
  if (std::is_sorted(tracks.begin(), tracks.end(), by_id)) return;
  std::vector<std::size_t> order(tracks.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return tracks[a].id < tracks[b].id; });
  std::vector<Track> sorted;
  sorted.reserve(tracks.size());
  for (std::size_t k : order) sorted.push_back(std::move(tracks[k]));
  tracks = std::move(sorted);
}

/// record_hit, then the motion evidence.
void hit(Track& t, const Circle& c, double stamp, const TrackerParams& p, const FreeSpaceScans* history) {
  record_hit(t, c, stamp, p);
  apply_motion_evidence(t, c, stamp, history, p);
}

}  // namespace

Detections detect_obstacles(const std::vector<double>& filtered_ranges, const Scan& scan, const BeamTable& beams,
                            const TrackerParams& p, const OccupancyGrid* background,
                            const std::vector<double>* unfiltered_ranges) {
  DetectionWorkspace ws;
  return detect_obstacles(filtered_ranges, scan, beams, p, background, unfiltered_ranges, ws);
}

Detections detect_obstacles(const std::vector<double>& filtered_ranges, const Scan& scan, const BeamTable& beams,
                            const TrackerParams& p, const OccupancyGrid* background,
                            const std::vector<double>* unfiltered_ranges, DetectionWorkspace& ws) {
  segment_and_merge(filtered_ranges, beams, scan.angle_increment, p.segmentation, ws.merged);
  classify_runs(ws.merged, p.classification, ws.classes);
  const PointRuns& merged = ws.merged;
  const RunClassification& classes = ws.classes;

  Detections out;
  const Rigid to_world(scan.sensor_pose);
  out.segments.reserve(classes.segments.size());
  for (const Segment& s : classes.segments) out.segments.push_back(Segment{to_world(s.first_point), to_world(s.last_point)});
  out.circles.reserve(classes.circle_runs.size());
  std::vector<Vec2>& world_points = ws.world_points;
  for (const PointRun& r : classes.circle_runs) {
    const std::span<const ScanPoint> points(merged.points.data() + r.begin, r.size());
    Circle c = circle_from_points(points, p.classification);
    c.center = to_world(c.center);
    const bool wants_surface = p.motion_evidence.variant == MotionEvidenceVariant::free_space ||
                               p.classification.static_shape == StaticShape::surface_hull;
    if (wants_surface && unfiltered_ranges != nullptr)
      c.surface = sample_surface(points, scan, beams, *unfiltered_ranges, p.motion_evidence.margin, to_world.c, to_world.s);
    if (background != nullptr) {
      world_points.clear();
      for (const ScanPoint& q : points) world_points.push_back(to_world(q.p));
      c.background = is_background(*background, world_points, p.background);
    }
    out.circles.push_back(c);
  }
  out.circles = merge_close_circles(std::move(out.circles), p.classification);
  return out;
}

void update_tracks(std::vector<Track>& tracks, const std::vector<Circle>& detections, double stamp,
                   const TrackerParams& p, std::int64_t& next_id, const FreeSpaceHistory* free_space) {
  TrackingWorkspace ws;
  update_tracks(tracks, detections, stamp, p, next_id, free_space, ws);
}

void update_tracks(std::vector<Track>& tracks, const std::vector<Circle>& detections, double stamp,
                   const TrackerParams& p, std::int64_t& next_id, const FreeSpaceHistory* free_space,
                   TrackingWorkspace& ws) {
  for (Track& t : tracks) {
    t.period = stamp - t.stamp;
    kalman_predict(t.kf, t.period, p.kalman);
    t.stamp = stamp;
    t.age += 1;
  }
  // The detections that are not background (all of them, uncopied, when none is).
  const bool any_background = std::any_of(detections.begin(), detections.end(), [](const Circle& c) { return c.background; });
  if (any_background) {
    ws.news.clear();
    for (const Circle& c : detections)
      if (!c.background) ws.news.push_back(c);
  }
  const std::vector<Circle>& news = any_background ? ws.news : detections;

  coarse_association(tracks, news, stamp, p, ws.coarse, ws.association);
  FineAssociation& fine = ws.fine;
  fine_association(ws.coarse, static_cast<int>(tracks.size()), static_cast<int>(news.size()), fine, ws.association);

  recover_maneuvers(tracks, news, stamp, p, fine);

  std::optional<FreeSpaceScans> scans;  // the same for every track of this scan
  if (free_space != nullptr) scans = scans_at(*free_space, stamp, p.motion_evidence);
  const FreeSpaceScans* history = scans ? &*scans : nullptr;
  // Tracks matched one to one and coasting ones are updated in place; the rest (fused, split,
  // started) are built in `added` from the olds as they were, and their olds leave.
  std::vector<bool>& keep = ws.keep;
  keep.assign(tracks.size(), true);
  std::vector<Track>& added = ws.added;
  added.clear();
  std::size_t n_added = fine.fusions.size() + fine.unmatched_new.size();  // one allocation, no regrowth
  for (const Fission& f : fine.fissions) n_added += f.news.size();
  added.reserve(n_added);
  for (const Correspondence& c : fine.one_to_one)
    hit(tracks[static_cast<std::size_t>(c.old_index)], news[static_cast<std::size_t>(c.new_index)], stamp, p, history);
  for (const Fusion& f : fine.fusions) {
    std::vector<const Track*> olds;
    for (int i : f.olds) olds.push_back(&tracks[static_cast<std::size_t>(i)]);
    Track t = fuse_tracks(olds);
    hit(t, news[static_cast<std::size_t>(f.new_index)], stamp, p, history);
    added.push_back(std::move(t));
    for (int i : f.olds) keep[static_cast<std::size_t>(i)] = false;
  }
  for (const Fission& f : fine.fissions) {
    for (std::size_t k = 0; k < f.news.size(); ++k) {
      Track t = tracks[static_cast<std::size_t>(f.old_index)];
      if (k > 0) {  // a copy: the old state, a fresh id and a fresh confirmation
        t.id = next_id++;
        t.first_stamp = stamp;
        t.age = 1;
        t.hits = 0;
        t.consecutive_hits = 0;
        t.confirmed = false;
        for (Track::StampedSurface& past : t.past_surfaces) {  // none yet (points past n are never read)
          past.stamp = -std::numeric_limits<double>::infinity();
          past.surface.n = 0;
        }
        t.last_motion_evidence = -std::numeric_limits<double>::infinity();
      }
      hit(t, news[static_cast<std::size_t>(f.news[k])], stamp, p, history);
      added.push_back(std::move(t));
    }
    keep[static_cast<std::size_t>(f.old_index)] = false;
  }
  for (int i : fine.unmatched_old) {
    Track& t = tracks[static_cast<std::size_t>(i)];
    record_miss(t);
    if (should_delete(t, stamp, p.management) || coasting_seen_free(t, history, p)) keep[static_cast<std::size_t>(i)] = false;
  }
  for (int j : fine.unmatched_new) {
    const Circle& c = news[static_cast<std::size_t>(j)];
    added.push_back(start_track(c, next_id++, stamp, p));
    if (free_space != nullptr) remember_surface(added.back(), c, stamp, p.motion_evidence);
  }
  replace_tracks(tracks, keep, added);
}

Tracker::Tracker(TrackerParams params, std::optional<OccupancyGrid> background)
    : params_(params), background_(std::move(background)) {}

TrackerOutput Tracker::process(const Scan& scan) {
  TrackerOutput out;
  out.stamp = scan.stamp;
  const Pose2& pose = scan.sensor_pose;
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta)) {
    out.status = ScanStatus::rejected_pose;
    return out;
  }
  if (!std::isfinite(scan.stamp) || (last_stamp_ && !(scan.stamp > *last_stamp_))) {
    out.status = ScanStatus::rejected_stamp;
    return out;
  }
  if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_increment) || std::isnan(scan.range_min) ||
      std::isnan(scan.range_max)) {
    out.status = ScanStatus::rejected_geometry;
    return out;
  }
  last_stamp_ = scan.stamp;

  FilteredRow row;
  if (history_.size() == 3) {  // the oldest row leaves below: reuse its storage
    row = std::move(history_.front());
    history_.pop_front();
  }
  row.geometry = Scan{scan.stamp, scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max, {},
                      scan.sensor_pose};
  range_filter(scan, row.ranges);
  if (params_.motion_evidence.variant == MotionEvidenceVariant::free_space) {  // the median's latency on top
    FreeSpaceScan f = free_space_.recycled();
    f.stamp = scan.stamp;
    f.sensor_pose = scan.sensor_pose;
    f.angle_min = scan.angle_min;
    f.angle_increment = scan.angle_increment;
    f.range_max = scan.range_max;
    f.ranges.assign(scan.ranges.begin(), scan.ranges.end());
    free_space_.push(std::move(f), params_.motion_evidence.max_age + kFreeSpaceLatencyAllowance);
  }
  if (!history_.empty() && history_.back().ranges.size() != row.ranges.size()) history_.clear();
  history_.push_back(std::move(row));
  while (history_.size() > 3) history_.pop_front();

  const std::size_t n = history_.size();
  const FilteredRow* target = &history_.back();
  std::vector<double>& filtered = filtered_;
  switch (params_.preprocess.median_mode) {
    case MedianMode::centered:
      if (n < 2) {
        out.status = ScanStatus::warming_up;
        return out;
      }
      target = &history_[n - 2];
      median_filter(n == 3 ? &history_[0].ranges : nullptr, target->ranges, &history_[n - 1].ranges, filtered,
                    median_columns_);
      break;
    case MedianMode::causal:
      median_filter(n >= 3 ? &history_[n - 3].ranges : nullptr, n >= 2 ? history_[n - 2].ranges : target->ranges,
                    n >= 2 ? &target->ranges : nullptr, filtered, median_columns_);
      break;
    case MedianMode::spatial:
      median_filter(nullptr, target->ranges, nullptr, filtered, median_columns_);
      break;
    case MedianMode::off:
      filtered = target->ranges;
      break;
  }
  const Scan& geometry = target->geometry;
  if (!beams_.matches(geometry.angle_min, geometry.angle_increment, filtered.size()))
    beams_ = make_beam_table(geometry.angle_min, geometry.angle_increment, filtered.size());

  Detections d = detect_obstacles(filtered, geometry, beams_, params_, background_ ? &*background_ : nullptr,
                                  &target->ranges, detection_);
  const bool free_space = params_.motion_evidence.variant == MotionEvidenceVariant::free_space;
  update_tracks(tracks_, d.circles, geometry.stamp, params_, next_id_, free_space ? &free_space_ : nullptr, tracking_);

  out.status = ScanStatus::processed;
  out.stamp = geometry.stamp;
  out.latency_s = scan.stamp - geometry.stamp;
  out.segments = std::move(d.segments);
  out.circles = std::move(d.circles);
  out.tracks.reserve(tracks_.size());
  for (const Track& t : tracks_) out.tracks.push_back(to_tracked_circle(t, params_.classification.safety_margin));
  return out;
}

}  // namespace sidestep::tracker
