#include "tracker/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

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
void apply_motion_evidence(Track& t, const Circle& c, double stamp, const FreeSpaceHistory* history,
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
bool coasting_seen_free(const Track& t, double stamp, const FreeSpaceHistory* history, const TrackerParams& p) {
  if (!p.motion_evidence.end_coasting_seen_free || history == nullptr) return false;
  const FreeSpaceScan* now = history->at(stamp);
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

/// record_hit, then the motion evidence.
void hit(Track& t, const Circle& c, double stamp, const TrackerParams& p, const FreeSpaceHistory* history) {
  record_hit(t, c, stamp, p);
  apply_motion_evidence(t, c, stamp, history, p);
}

}  // namespace

Detections detect_obstacles(const std::vector<double>& filtered_ranges, const Scan& scan, const BeamTable& beams,
                            const TrackerParams& p, const OccupancyGrid* background,
                            const std::vector<double>* unfiltered_ranges) {
  const PointRuns segmented = find_segmented_runs(filtered_ranges, beams, scan.angle_increment, p.segmentation);
  const PointRuns merged = merge_runs(segmented, p.segmentation);
  const RunClassification classes = classify_runs(merged, p.classification);

  Detections out;
  const Rigid to_world(scan.sensor_pose);
  out.segments.reserve(classes.segments.size());
  for (const Segment& s : classes.segments) out.segments.push_back(Segment{to_world(s.first_point), to_world(s.last_point)});
  out.circles.reserve(classes.circle_runs.size());
  std::vector<Vec2> world_points;
  for (const PointRun& r : classes.circle_runs) {
    const std::span<const ScanPoint> points(merged.points.data() + r.begin, r.size());
    Circle c = circle_from_points(points, p.classification);
    c.center = to_world(c.center);
    if (p.motion_evidence.variant == MotionEvidenceVariant::free_space && unfiltered_ranges != nullptr)
      c.surface = sample_surface(points, scan, *unfiltered_ranges, p.motion_evidence.margin);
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
  for (Track& t : tracks) {
    t.period = stamp - t.stamp;
    kalman_predict(t.kf, t.period, p.kalman);
    t.stamp = stamp;
    t.age += 1;
  }
  std::vector<Circle> news;
  news.reserve(detections.size());
  for (const Circle& c : detections)
    if (!c.background) news.push_back(c);

  const CoarseAssociation coarse = coarse_association(tracks, news, stamp, p);
  FineAssociation fine = fine_association(coarse, static_cast<int>(tracks.size()), static_cast<int>(news.size()));

  recover_maneuvers(tracks, news, stamp, p, fine);

  std::vector<Track> next;
  next.reserve(tracks.size() + news.size());
  for (const Correspondence& c : fine.one_to_one) {
    Track t = tracks[static_cast<std::size_t>(c.old_index)];
    hit(t, news[static_cast<std::size_t>(c.new_index)], stamp, p, free_space);
    next.push_back(std::move(t));
  }
  for (const Fusion& f : fine.fusions) {
    std::vector<const Track*> olds;
    for (int i : f.olds) olds.push_back(&tracks[static_cast<std::size_t>(i)]);
    Track t = fuse_tracks(olds);
    hit(t, news[static_cast<std::size_t>(f.new_index)], stamp, p, free_space);
    next.push_back(std::move(t));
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
        t.past_surfaces = {};
        t.last_motion_evidence = -std::numeric_limits<double>::infinity();
      }
      hit(t, news[static_cast<std::size_t>(f.news[k])], stamp, p, free_space);
      next.push_back(std::move(t));
    }
  }
  for (int i : fine.unmatched_old) {
    Track& t = tracks[static_cast<std::size_t>(i)];  // each old is used once: updated in place
    record_miss(t);
    if (!should_delete(t, stamp, p.management) && !coasting_seen_free(t, stamp, free_space, p))
      next.push_back(std::move(t));
  }
  for (int j : fine.unmatched_new) {
    const Circle& c = news[static_cast<std::size_t>(j)];
    next.push_back(start_track(c, next_id++, stamp, p));
    if (free_space != nullptr) remember_surface(next.back(), c, stamp, p.motion_evidence);
  }
  // By id (unique), sorting indices: a Track is large to swap.
  std::vector<std::size_t> by_id(next.size());
  std::iota(by_id.begin(), by_id.end(), std::size_t{0});
  std::sort(by_id.begin(), by_id.end(), [&](std::size_t a, std::size_t b) { return next[a].id < next[b].id; });
  tracks.clear();
  for (std::size_t k : by_id) tracks.push_back(std::move(next[k]));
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
  row.geometry = Scan{scan.stamp, scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max, {},
                      scan.sensor_pose};
  row.ranges = range_filter(scan);
  if (params_.motion_evidence.variant == MotionEvidenceVariant::free_space)  // the median's latency on top
    free_space_.push(FreeSpaceScan{scan.stamp, scan.sensor_pose, scan.angle_min, scan.angle_increment, scan.range_max,
                                   scan.ranges},
                     params_.motion_evidence.max_age + kFreeSpaceLatencyAllowance);
  if (!history_.empty() && history_.back().ranges.size() != row.ranges.size()) history_.clear();
  history_.push_back(std::move(row));
  while (history_.size() > 3) history_.pop_front();

  const std::size_t n = history_.size();
  const FilteredRow* target = &history_.back();
  std::vector<double> filtered;
  switch (params_.preprocess.median_mode) {
    case MedianMode::centered:
      if (n < 2) {
        out.status = ScanStatus::warming_up;
        return out;
      }
      target = &history_[n - 2];
      filtered = median_filter(n == 3 ? &history_[0].ranges : nullptr, target->ranges, &history_[n - 1].ranges);
      break;
    case MedianMode::causal:
      filtered = median_filter(n >= 3 ? &history_[n - 3].ranges : nullptr, n >= 2 ? history_[n - 2].ranges : target->ranges,
                               n >= 2 ? &target->ranges : nullptr);
      break;
    case MedianMode::spatial:
      filtered = median_filter(nullptr, target->ranges, nullptr);
      break;
    case MedianMode::off:
      filtered = target->ranges;
      break;
  }
  const Scan& geometry = target->geometry;
  if (!beams_.matches(geometry.angle_min, geometry.angle_increment, filtered.size()))
    beams_ = make_beam_table(geometry.angle_min, geometry.angle_increment, filtered.size());

  Detections d = detect_obstacles(filtered, geometry, beams_, params_, background_ ? &*background_ : nullptr,
                                  &target->ranges);
  const bool free_space = params_.motion_evidence.variant == MotionEvidenceVariant::free_space;
  update_tracks(tracks_, d.circles, geometry.stamp, params_, next_id_, free_space ? &free_space_ : nullptr);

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
