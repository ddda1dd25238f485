#include "tracker/motion_evidence.hpp"
#include "core/angle.hpp"

#include "tracker/rounding.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sidestep::tracker {

namespace {

/// How far beam i reached [m]; a no-return reached range_max; NaN when the reading is invalid.
double reach(const FreeSpaceScan& scan, long i) {
  const double r = scan.ranges[static_cast<std::size_t>(i)];
  if (r == std::numeric_limits<double>::infinity()) return scan.range_max;
  if (!std::isfinite(r) || r <= 0.0) return std::numeric_limits<double>::quiet_NaN();
  return r;
}

/// (cos a, sin a): the beam table's entry when a is a beam's angle, else computed.
Vec2 unit_vector(double a, const BeamTable& beams) {
  const long beam = round_to_long((a - beams.angle_min) / beams.angle_increment);
  if (beam >= 0 && beam < static_cast<long>(beams.cos.size())) {
    const auto i = static_cast<std::size_t>(beam);
    if (beams.angle[i] == a) return Vec2(beams.cos[i], beams.sin[i]);
  }
  return Vec2(std::cos(a), std::sin(a));
}

constexpr double kBearingError = 1e-4;  // [rad] > approx_atan2's error + the roundings below (< 1e-12)

/// A beam inside seen_free's window (nearest +- beam_window, beam_window >= 1), found from
/// approx_atan2's bearing without std::atan2, or -1. Its bearing is within kBearingError of the
/// exact one, so away from the wrap at 0 = 2 pi and with beams wider than 4 kBearingError its
/// nearest beam is within one of the exact nearest, and is the exact nearest when `position`
/// (the bearing over the beam spacing, set with a beam) is farther than kBearingError / inc
/// from a half beam. Outside the guards (tiny or huge distance, |theta| + |angle_min| >= 1000 rad
/// where the subtractions round by more, finer beams): -1.
long beam_in_window(double dx, double dy, double distance, const FreeSpaceScan& scan, double& position) {
  constexpr double kTurn = 2.0 * std::numbers::pi;
  const double inc = scan.angle_increment;
  if (!(distance > 1e-20 && distance < 1e20) || !(inc > 4.0 * kBearingError) ||
      !(std::abs(scan.sensor_pose.theta) + std::abs(scan.angle_min) < 1e3))
    return -1;
  const double a = approx_atan2(dy, dx) - scan.sensor_pose.theta - scan.angle_min;
  // a - 2 pi floor(a / 2 pi), in [0, 2 pi] up to rounding; inside the guard's range below,
  // floor(a / 2 pi) is 0 for a in [0, 2 pi) and -1 for a in [-2 pi, 0), found without floor
  // (where a / 2 pi rounds to an integer instead, both bearings fail the guard).
  const double turns = a >= 0.0 && a < kTurn ? 0.0 : a < 0.0 && a >= -kTurn ? -1.0 : std::floor(a / kTurn);
  const double bearing = a - kTurn * turns;
  if (!(bearing >= 2.0 * kBearingError && bearing <= kTurn - 2.0 * kBearingError)) return -1;
  position = bearing / inc;
  const long beam = round_to_long(position);
  return beam >= 0 && beam < static_cast<long>(scan.ranges.size()) ? beam : -1;
}

/// True when the beam nearest to `position` (beam_in_window's) is the exact nearest: position
/// lies farther than the bearing error, plus a margin for the roundings, from a half beam.
bool nearest_is_exact(double position, double inc) {
  // position >= 0 (a bearing in [0, 2 pi] over inc > 4e-4), so truncation is floor.
  const double from_half = std::abs(position - static_cast<double>(static_cast<long>(position)) - 0.5);
  return from_half > kBearingError / inc + 1e-6;
}

}  // namespace

double approx_atan2(double y, double x) {
  // atan on [0, 1] by an odd polynomial of degree 9 (least-squares minimax fit, ours).
  const double ax = std::abs(x), ay = std::abs(y);
  const double t = std::min(ax, ay) / std::max(ax, ay), t2 = t * t;
  double a = t * (0.99986683 + t2 * (-0.33031307 + t2 * (0.18019445 + t2 * (-0.085209878 + t2 * 0.020871696))));
  if (ay > ax) a = 0.5 * std::numbers::pi - a;
  if (x < 0.0) a = std::numbers::pi - a;
  return y < 0.0 ? -a : a;
}

bool seen_free(const Vec2& p, const FreeSpaceScan& scan, double margin, double lateral_clearance) {
  const double dx = p.x() - scan.sensor_pose.x, dy = p.y() - scan.sensor_pose.y;
  if (scan.ranges.empty() || !(scan.angle_increment > 0.0)) return false;
  // Most points are not free: one beam of the window that ends before p decides without atan2,
  // and mostly without hypot. `rough` is within 4 ulps of hypot(dx, dy) where
  // beam_in_window's guards hold (no overflow or underflow in the squares), so a reach below
  // (rough + margin)(1 - 1e-12), margin >= 0, is not beyond hypot + margin however it rounds.
  const double rough = std::sqrt(dx * dx + dy * dy);
  double position = 0.0;
  const long probe = beam_in_window(dx, dy, rough, scan, position);
  if (probe >= 0 && margin >= 0.0 && reach(scan, probe) < (rough + margin) * (1.0 - 1e-12)) return false;
  const double distance = std::hypot(dx, dy);
  if (probe >= 0 && !(reach(scan, probe) > distance + margin)) return false;
  long nearest = probe;  // the exact nearest beam, from atan2 unless the probe is sure to be it
  if (probe < 0 || !nearest_is_exact(position, scan.angle_increment)) {
    const double bearing = wrap_angle(std::atan2(dy, dx) - scan.sensor_pose.theta - scan.angle_min);
    nearest = round_to_long((bearing < 0.0 ? bearing + 2.0 * std::numbers::pi : bearing) / scan.angle_increment);
  }
  const long n = static_cast<long>(scan.ranges.size());
  // Beams whose rays pass within lateral_clearance of p: at least the nearest one's neighbours.
  const long beam_window = std::max(1L, round_to_long(std::ceil(lateral_clearance / (distance * scan.angle_increment))));
  if (nearest - beam_window < 0 || nearest + beam_window >= n) return false;  // outside the field of view
  for (long i = nearest - beam_window; i <= nearest + beam_window; ++i) {
    const double r = reach(scan, i);
    if (!(r > distance + margin)) return false;  // ended before p, or invalid: no evidence
  }
  return true;
}

bool seen_free_enough(const SurfacePoints& surface, const FreeSpaceScan& scan, const TrackerParams::MotionEvidence& p) {
  int count = 0;
  for (int k = 0; k < surface.n; ++k) {
    if (count + (surface.n - k) < p.min_free_points) return false;  // too few left to be enough
    if (seen_free(surface.p[static_cast<std::size_t>(k)], scan, p.margin, p.lateral_clearance) &&
        ++count >= p.min_free_points)
      return true;  // enough: the rest need not be cast
  }
  return false;
}

SurfacePoints sample_surface(std::span<const ScanPoint> points, const Scan& scan, const BeamTable& beams,
                             const std::vector<double>& unfiltered_ranges, double max_median_change) {
  return sample_surface(points, scan, beams, unfiltered_ranges, max_median_change, std::cos(scan.sensor_pose.theta),
                        std::sin(scan.sensor_pose.theta));
}

SurfacePoints sample_surface(std::span<const ScanPoint> points, const Scan& scan, const BeamTable& beams,
                             const std::vector<double>& unfiltered_ranges, double max_median_change, double cos_theta,
                             double sin_theta) {
  // eq. (5)'s compensated points are interpolated and the median mixes scans from other poses,
  // so both may lie in free space: the sample is the scan's own returns at the block's beams.
  auto measured_range = [&](const ScanPoint& q) {  // 0 when the point is not a measured return
    if (q.compensated) return 0.0;
    const long beam = round_to_long((q.angle - scan.angle_min) / scan.angle_increment);
    if (beam < 0 || beam >= static_cast<long>(unfiltered_ranges.size())) return 0.0;
    const double r = unfiltered_ranges[static_cast<std::size_t>(beam)];
    return r > 0.0 && std::abs(r - q.range) <= max_median_change ? r : 0.0;  // else the median made it up
  };
  // The first pass counts the measured points and keeps the place and range of the first
  // kKept; the samples are then read from there (or found by a second pass past kKept).
  constexpr std::size_t kKept = 128;
  std::array<std::size_t, kKept> place;
  std::array<double, kKept> range;
  std::size_t n = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double r = measured_range(points[i]);
    if (!(r > 0.0)) continue;
    if (n < kKept) {
      place[n] = i;
      range[n] = r;
    }
    ++n;
  }
  SurfacePoints s;
  const std::size_t take = std::min<std::size_t>(n, SurfacePoints::kCapacity);
  const double c = cos_theta, sn = sin_theta;
  const auto to_world = [&](const ScanPoint& q, double r) {
    const Vec2 u = unit_vector(q.angle, beams);
    const Vec2 local(r * u.x(), r * u.y());
    return Vec2(c * local.x() - sn * local.y() + scan.sensor_pose.x, sn * local.x() + c * local.y() + scan.sensor_pose.y);
  };
  // Sample k is measured point k (n-1) / (take-1): evenly spread, both ends.
  const auto measured_index = [&](std::size_t k) { return take == 1 ? 0 : k * (n - 1) / (take - 1); };
  if (n <= kKept) {
    for (std::size_t k = 0; k < take; ++k) s.p[k] = to_world(points[place[measured_index(k)]], range[measured_index(k)]);
  } else {
    std::size_t k = 0, index = 0;
    for (const ScanPoint& q : points) {
      if (k == take) break;
      const double r = measured_range(q);
      if (!(r > 0.0)) continue;
      if (index++ == measured_index(k)) s.p[k++] = to_world(q, r);
    }
  }
  s.n = static_cast<int>(take);
  return s;
}

SurfacePoints combine_surfaces(const SurfacePoints& a, const SurfacePoints& b) {
  SurfacePoints out;
  for (int k = 0; out.n < SurfacePoints::kCapacity && (k < a.n || k < b.n); ++k) {
    if (k < a.n) out.p[static_cast<std::size_t>(out.n++)] = a.p[static_cast<std::size_t>(k)];
    if (k < b.n && out.n < SurfacePoints::kCapacity) out.p[static_cast<std::size_t>(out.n++)] = b.p[static_cast<std::size_t>(k)];
  }
  return out;
}

void FreeSpaceHistory::push(FreeSpaceScan scan, double max_age) {
  const double stamp = scan.stamp;
  scans_.push_back(std::move(scan));
  while (!scans_.empty() && stamp - scans_.front().stamp > max_age + 1e-9) {
    spare_ = std::move(scans_.front());
    scans_.pop_front();
  }
}

std::vector<const FreeSpaceScan*> FreeSpaceHistory::window(double stamp, const TrackerParams::MotionEvidence& p) const {
  std::vector<const FreeSpaceScan*> in_window;
  in_window.reserve(scans_.size());
  for (const FreeSpaceScan& s : scans_) {
    const double age = stamp - s.stamp;
    if (age >= p.min_age - 1e-9 && age <= p.max_age + 1e-9) in_window.push_back(&s);
  }
  if (static_cast<int>(in_window.size()) <= p.max_scans) return in_window;
  // Spread in place: sample k reads entry k (n-1)/(m-1) >= k, which is not yet overwritten.
  const std::size_t n = in_window.size(), m = static_cast<std::size_t>(std::max(1, p.max_scans));
  for (std::size_t k = 0; k < m; ++k) in_window[k] = in_window[m == 1 ? 0 : k * (n - 1) / (m - 1)];
  in_window.resize(m);
  return in_window;
}

const FreeSpaceScan* FreeSpaceHistory::at(double stamp) const {
  for (auto it = scans_.rbegin(); it != scans_.rend(); ++it)
    if (it->stamp == stamp) return &*it;
  return nullptr;
}

FreeSpaceScans scans_at(const FreeSpaceHistory& history, double stamp, const TrackerParams::MotionEvidence& p) {
  return FreeSpaceScans{history.window(stamp, p), history.at(stamp)};
}

bool violates_free_space(const Track& t, const Circle& c, double stamp, const FreeSpaceScans& scans,
                         const TrackerParams::MotionEvidence& p) {
  for (const FreeSpaceScan* earlier : scans.earlier)  // it came: now where it was free
    if (seen_free_enough(c.surface, *earlier, p)) return true;
  const FreeSpaceScan* now = scans.now;
  if (now == nullptr) return false;
  for (const Track::StampedSurface& past : t.past_surfaces) {  // it left: was where it is free now
    const double age = stamp - past.stamp;
    if (age < p.min_age - 1e-9 || age > p.max_age + 1e-9) continue;
    if (seen_free_enough(past.surface, *now, p)) return true;
  }
  return false;
}

void remember_surface(Track& t, const Circle& c, double stamp, const TrackerParams::MotionEvidence& p) {
  if (c.surface.n == 0) return;
  if (stamp - t.past_surfaces.back().stamp < p.surface_interval - 1e-9) return;
  std::rotate(t.past_surfaces.begin(), t.past_surfaces.begin() + 1, t.past_surfaces.end());
  t.past_surfaces.back() = Track::StampedSurface{stamp, c.surface};
}

}  // namespace sidestep::tracker
