#include "tracker/clear_mot.hpp"

#include <algorithm>
#include <cmath>

#include "tracker/hungarian.hpp"

namespace sidestep::tracker {

double rms_norm(const std::vector<double>& ex, const std::vector<double>& ey) {
  const std::size_t n = std::min(ex.size(), ey.size());
  if (n == 0) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += ex[i] * ex[i] + ey[i] * ey[i];
  return std::sqrt(sum / static_cast<double>(n));
}

void ClearMot::add_frame(const std::vector<MotObject>& gt, const std::vector<MotObject>& hyp) {
  const std::size_t ng = gt.size();
  const std::size_t nh = hyp.size();
  std::vector<int> gt_to_hyp(ng, -1);
  std::vector<bool> hyp_used(nh, false);
  const auto dist = [&](std::size_t g, std::size_t h) { return std::hypot(gt[g].x - hyp[h].x, gt[g].y - hyp[h].y); };

  // 1. Keep last frame's correspondences that are still within the gate.
  for (std::size_t g = 0; g < ng; ++g) {
    const auto it = last_frame_match_.find(gt[g].id);
    if (it == last_frame_match_.end()) continue;
    for (std::size_t h = 0; h < nh; ++h) {
      if (hyp_used[h] || hyp[h].id != it->second) continue;
      if (dist(g, h) <= gate_) {
        gt_to_hyp[g] = static_cast<int>(h);
        hyp_used[h] = true;
      }
      break;
    }
  }
  // 2. Hungarian on the rest; pairs beyond the gate are forbidden (large cost, dropped).
  std::vector<std::size_t> free_g, free_h;
  for (std::size_t g = 0; g < ng; ++g)
    if (gt_to_hyp[g] < 0) free_g.push_back(g);
  for (std::size_t h = 0; h < nh; ++h)
    if (!hyp_used[h]) free_h.push_back(h);
  if (!free_g.empty() && !free_h.empty()) {
    const double forbidden = 1e6;
    const int rows = static_cast<int>(free_g.size());
    const int cols = static_cast<int>(free_h.size());
    std::vector<double> cost(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) {
        const double d = dist(free_g[static_cast<std::size_t>(i)], free_h[static_cast<std::size_t>(j)]);
        cost[static_cast<std::size_t>(i) * cols + j] = d <= gate_ ? d : forbidden;
      }
    const std::vector<int> a = gated_assign(cost, rows, cols, forbidden);  // per gated cluster
    for (int i = 0; i < rows; ++i) {
      const int j = a[static_cast<std::size_t>(i)];
      if (j < 0) continue;
      gt_to_hyp[free_g[static_cast<std::size_t>(i)]] = static_cast<int>(free_h[static_cast<std::size_t>(j)]);
      hyp_used[free_h[static_cast<std::size_t>(j)]] = true;
    }
  }
  // 3. Count.
  last_frame_match_.clear();
  s_.frames += 1;
  s_.gt_objects += static_cast<long>(ng);
  s_.hypotheses += static_cast<long>(nh);
  for (std::size_t g = 0; g < ng; ++g) {
    const int h = gt_to_hyp[g];
    if (h < 0) {
      s_.misses += 1;
      continue;
    }
    const MotObject& o = hyp[static_cast<std::size_t>(h)];
    s_.matches += 1;
    distance_sum_ += dist(g, static_cast<std::size_t>(h));
    const auto prev = last_ever_match_.find(gt[g].id);
    if (prev != last_ever_match_.end() && prev->second != o.id) s_.id_switches += 1;
    last_ever_match_[gt[g].id] = o.id;
    last_frame_match_[gt[g].id] = o.id;
    if (o.score_velocity) {
      const double ex = o.vx - gt[g].vx;
      const double ey = o.vy - gt[g].vy;
      vel_sq_sum_ += ex * ex + ey * ey;
      s_.velocity_samples += 1;
    }
  }
  for (std::size_t h = 0; h < nh; ++h)
    if (!hyp_used[h]) s_.false_positives += 1;
}

MotSummary ClearMot::summary() const {
  MotSummary s = s_;
  s.mota = s.gt_objects > 0
               ? 1.0 - static_cast<double>(s.misses + s.false_positives + s.id_switches) / static_cast<double>(s.gt_objects)
               : 0.0;
  s.motp = s.matches > 0 ? distance_sum_ / static_cast<double>(s.matches) : 0.0;
  s.velocity_rmse = s.velocity_samples > 0 ? std::sqrt(vel_sq_sum_ / static_cast<double>(s.velocity_samples)) : 0.0;
  return s;
}

}  // namespace sidestep::tracker
