#include "planner/teb_band.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sidestep::planner {

double Band::total_time() const {
  double t = 0.0;
  for (double dt : dts) t += dt;
  return t;
}

std::vector<double> Band::pose_times() const {
  std::vector<double> t(poses.size(), 0.0);
  for (std::size_t k = 1; k < poses.size(); ++k) t[k] = t[k - 1] + dts[k - 1];
  return t;
}

namespace {
double estimate_dt(const BandPose& a, const BandPose& b, const RobotLimits& robot) {
  const double dist = std::hypot(b.x - a.x, b.y - a.y);
  const double turn = std::abs(wrap_angle(b.theta - a.theta));
  return std::max({dist / robot.max_v, turn / robot.max_omega, 0.01});
}
}  // namespace

Band init_band_along_path(const std::vector<Vec2>& path, const BandPose& start, const BandPose& goal,
                          const TebParams& teb, const RobotLimits& robot) {
  Band band;
  band.poses.push_back(start);
  const double ds = robot.max_v * teb.dt_ref;
  // Walk the polyline (start position first, then the path, then the goal) by arc length.
  std::vector<Vec2> pts;
  pts.push_back(start.position());
  for (const Vec2& p : path) pts.push_back(p);
  pts.push_back(goal.position());
  double carried = 0.0;
  Vec2 last = start.position();
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Vec2 a = pts[i - 1], b = pts[i];
    const double len = (b - a).norm();
    double s = ds - carried;
    while (s < len) {
      const Vec2 p = a + (b - a) * (s / len);
      if ((goal.position() - p).norm() > 0.5 * ds) {
        const double heading = std::atan2(p.y() - last.y(), p.x() - last.x());
        band.poses.push_back({p.x(), p.y(), heading});
        last = p;
      }
      s += ds;
    }
    carried = len - (s - ds);
  }
  band.poses.push_back(goal);
  while (band.poses.size() < static_cast<std::size_t>(std::max(teb.min_samples, 3))) {
    // Too short: insert a midpoint before the goal.
    const BandPose& a = band.poses[band.poses.size() - 2];
    const BandPose& b = band.poses.back();
    band.poses.insert(band.poses.end() - 1,
                      {0.5 * (a.x + b.x), 0.5 * (a.y + b.y), a.theta + 0.5 * wrap_angle(b.theta - a.theta)});
  }
  band.dts.resize(band.poses.size() - 1);
  for (std::size_t k = 0; k + 1 < band.poses.size(); ++k)
    band.dts[k] = estimate_dt(band.poses[k], band.poses[k + 1], robot);
  return band;
}

void auto_resize(Band& band, const TebParams& teb) {
  const std::size_t min_n = static_cast<std::size_t>(std::max(teb.min_samples, 3));
  const std::size_t max_n = static_cast<std::size_t>(std::max(teb.max_samples, teb.min_samples));
  for (int pass = 0; pass < 100; ++pass) {
    bool changed = false;
    for (std::size_t k = 0; k < band.dts.size(); ++k) {
      if (band.dts[k] > teb.dt_ref + teb.dt_hysteresis && band.poses.size() < max_n) {
        const BandPose& a = band.poses[k];
        const BandPose& b = band.poses[k + 1];
        const BandPose mid{0.5 * (a.x + b.x), 0.5 * (a.y + b.y), wrap_angle(a.theta + 0.5 * wrap_angle(b.theta - a.theta))};
        const double half = 0.5 * band.dts[k];
        band.poses.insert(band.poses.begin() + static_cast<long>(k) + 1, mid);
        band.dts[k] = half;
        band.dts.insert(band.dts.begin() + static_cast<long>(k) + 1, half);
        changed = true;
      } else if (band.dts[k] < teb.dt_ref - teb.dt_hysteresis && band.poses.size() > min_n) {
        // Merge interval k into its successor by deleting pose k+1 (never the goal).
        if (k + 1 < band.dts.size()) {
          band.dts[k + 1] += band.dts[k];
          band.dts.erase(band.dts.begin() + static_cast<long>(k));
          band.poses.erase(band.poses.begin() + static_cast<long>(k) + 1);
          changed = true;
        }
      }
    }
    if (!changed) break;
  }
}

bool update_and_prune(Band& band, const BandPose& start, const BandPose& goal, const TebParams& teb) {
  if (band.poses.size() < 2) return false;
  // Closest pose to the new start among the poses before the goal; stop at the first
  // increase of the distance (the band is ordered along the motion).
  std::size_t best = 0;
  double best_d = (band.poses[0].position() - start.position()).squaredNorm();
  for (std::size_t k = 1; k + 1 < band.poses.size(); ++k) {
    const double d = (band.poses[k].position() - start.position()).squaredNorm();
    if (d > best_d) break;
    best_d = d;
    best = k;
  }
  if (best > 0) {
    band.poses.erase(band.poses.begin(), band.poses.begin() + static_cast<long>(best));
    band.dts.erase(band.dts.begin(), band.dts.begin() + static_cast<long>(best));
  }
  if (band.poses.size() < static_cast<std::size_t>(std::max(teb.min_samples, 3))) return false;
  band.poses.front() = start;
  band.poses.back() = goal;
  return true;
}

}  // namespace sidestep::planner
