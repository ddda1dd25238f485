#include "bench/logs/replay.hpp"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "core/input_error.hpp"
#include "core/limits.hpp"
#include "tracker/preprocess.hpp"
#include "tracker/tracker.hpp"

namespace sidestep::bench {

std::optional<tracker::MotObject> scored_hypothesis(const tracker::TrackedCircle& t, const ReplayOptions& o) {
  if (!t.confirmed) return std::nullopt;
  if (o.scored == ScoredTracks::dynamic && !t.dynamic) return std::nullopt;
  tracker::MotObject h;
  h.id = t.id;
  h.x = t.center.x();
  h.y = t.center.y();
  h.vx = t.velocity.x();
  h.vy = t.velocity.y();
  h.score_velocity = t.track_time >= o.velocity_settle_s;
  return h;
}

OccupancyGrid build_background_from_log(const ReplayLog& log, double resolution, int min_scans) {
  std::vector<tracker::Vec2> pts;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  std::vector<std::size_t> scan_end;
  for (const ReplayFrame& fr : log.frames) {
    const Pose2& p = fr.scan.sensor_pose;
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta)) {
      const std::vector<double> r = tracker::range_filter(fr.scan);
      const double c = std::cos(p.theta), s = std::sin(p.theta);
      for (std::size_t i = 0; i < r.size(); ++i) {
        if (r[i] <= 0.0) continue;
        const double a = fr.scan.angle(i);
        const double lx = r[i] * std::cos(a), ly = r[i] * std::sin(a);
        const tracker::Vec2 w(p.x + c * lx - s * ly, p.y + s * lx + c * ly);
        pts.push_back(w);
        x0 = std::min(x0, w.x()); y0 = std::min(y0, w.y());
        x1 = std::max(x1, w.x()); y1 = std::max(y1, w.y());
      }
    }
    scan_end.push_back(pts.size());
  }
  OccupancyGrid m;
  m.resolution = resolution;
  if (pts.empty()) return m;
  m.origin = tracker::Vec2(x0 - resolution, y0 - resolution);
  const double width = std::floor((x1 - x0) / resolution) + 3, height = std::floor((y1 - y0) / resolution) + 3;
  if (!(width * height <= kMaxGridCells))
    throw InputError(describe_input_error(
        "--background self", 0, "", "the log's scan points span more than the limit of " +
            std::to_string(static_cast<long>(kMaxGridCells)) + " background cells (is a sensor pose far off?)"));
  m.width = static_cast<int>(width);
  m.height = static_cast<int>(height);
  const std::size_t cells = static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height);
  std::vector<int> hits(cells, 0), last(cells, -1);
  std::size_t k = 0;
  for (std::size_t f = 0; f < scan_end.size(); ++f) {
    for (; k < scan_end[f]; ++k) {
      const int ix = static_cast<int>((pts[k].x() - m.origin.x()) / resolution);
      const int iy = static_cast<int>((pts[k].y() - m.origin.y()) / resolution);
      const std::size_t c = static_cast<std::size_t>(iy) * static_cast<std::size_t>(m.width) + static_cast<std::size_t>(ix);
      if (last[c] == static_cast<int>(f)) continue;
      last[c] = static_cast<int>(f);
      hits[c] += 1;
    }
  }
  m.occupied.assign(cells, 0);
  for (std::size_t c = 0; c < cells; ++c) m.occupied[c] = hits[c] >= min_scans ? 1 : 0;
  return m;
}

namespace {

nlohmann::json track_json(const tracker::TrackedCircle& t) {
  return {{"id", t.id},         {"x", t.center.x()},        {"y", t.center.y()},
          {"vx", t.velocity.x()}, {"vy", t.velocity.y()},   {"radius", t.radius},
          {"true_radius", t.true_radius}, {"confirmed", t.confirmed}, {"dynamic", t.dynamic},
          {"coasting", t.coasting}, {"age", t.age},          {"hits", t.hits}};
}

}  // namespace

ReplaySummary run_replay(const ReplayLog& log, const ReplayOptions& options, std::ostream* tracks_out) {
  tracker::Tracker trk(options.params, options.background);
  tracker::ClearMot mot(options.mot_gate);
  ReplaySummary s;
  std::map<double, std::size_t> frame_of_stamp;  // accepted frames, to pair delayed outputs
  std::set<std::int64_t> confirmed_ids, dynamic_ids;
  std::int64_t max_id = -1;
  double circles = 0, segments = 0, latency = 0;
  for (std::size_t k = 0; k < log.frames.size(); ++k) {
    const ReplayFrame& fr = log.frames[k];
    ++s.scans;
    const tracker::TrackerOutput out = trk.process(fr.scan);
    switch (out.status) {
      case tracker::ScanStatus::warming_up: ++s.warming_up; frame_of_stamp[fr.scan.stamp] = k; continue;
      case tracker::ScanStatus::processed: frame_of_stamp[fr.scan.stamp] = k; break;
      default: ++s.rejected; continue;
    }
    ++s.processed;
    circles += static_cast<double>(out.circles.size());
    segments += static_cast<double>(out.segments.size());
    latency += out.latency_s;
    for (const auto& t : out.tracks) {
      max_id = std::max(max_id, t.id);
      if (t.confirmed) confirmed_ids.insert(t.id);
      if (t.confirmed && t.dynamic) dynamic_ids.insert(t.id);
    }
    const auto described = frame_of_stamp.find(out.stamp);
    const ReplayFrame* target = described != frame_of_stamp.end() ? &log.frames[described->second] : nullptr;
    // Frames older than the described one are never needed again.
    frame_of_stamp.erase(frame_of_stamp.begin(), described);
    if (target != nullptr && target->annotated) {
      std::vector<tracker::MotObject> hyps;
      for (const auto& t : out.tracks)
        if (auto h = scored_hypothesis(t, options)) {
          if (!target->gt_has_velocity) h->score_velocity = false;
          hyps.push_back(*h);
        }
      mot.add_frame(target->ground_truth, hyps);
    }
    if (tracks_out != nullptr) {
      nlohmann::json circles_json = nlohmann::json::array();
      for (const auto& c : out.circles)
        circles_json.push_back({{"x", c.center.x()}, {"y", c.center.y()}, {"true_radius", c.true_radius},
                                {"points", c.num_points}, {"background", c.background}});
      nlohmann::json line = {{"index", target ? target->index : -1}, {"stamp", out.stamp},
                             {"segments", out.segments.size()}, {"circles", std::move(circles_json)}};
      nlohmann::json tracks = nlohmann::json::array();
      for (const auto& t : out.tracks) tracks.push_back(track_json(t));
      line["tracks"] = std::move(tracks);
      *tracks_out << line.dump() << '\n';
    }
  }
  s.tracks_started = max_id + 1;
  s.tracks_confirmed = static_cast<long>(confirmed_ids.size());
  s.tracks_dynamic = static_cast<long>(dynamic_ids.size());
  if (s.processed > 0) {
    s.mean_circles = circles / static_cast<double>(s.processed);
    s.mean_segments = segments / static_cast<double>(s.processed);
    s.mean_latency_s = latency / static_cast<double>(s.processed);
  }
  if (log.has_ground_truth) s.mot = mot.summary();
  return s;
}

}  // namespace sidestep::bench
