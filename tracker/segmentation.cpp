#include "tracker/segmentation.hpp"

#include <algorithm>
#include <cmath>

namespace sidestep::tracker {

double beam_gap(double r_i, double r_next, double d_alpha) {
  const double d2 = r_i * r_i + r_next * r_next - 2.0 * r_i * r_next * std::cos(d_alpha);
  return std::sqrt(std::max(0.0, d2));
}

double amplification_factor(double r_i, double r_next, const TrackerParams::Segmentation& p) {
  const double mean = 0.5 * (r_i + r_next);
  if (mean <= p.t_d) return p.k_near;
  if (p.variant == SegmentationVariant::printed)
    return p.robot_width * r_i * r_next / (100.0 * (r_i + r_next));
  return p.k_near * mean / p.t_d;
}

std::vector<Block> segment(std::vector<Block> blocks, double angle_increment,
                           const TrackerParams::Segmentation& p) {
  std::vector<Block> out;
  out.reserve(blocks.size() * 2);
  const double cos_da = std::cos(angle_increment);
  std::vector<std::size_t> cuts;  // split after these point indices
  for (Block& b : blocks) {
    cuts.clear();
    for (std::size_t i = 0; i + 1 < b.points.size(); ++i) {
      const double ri = b.points[i].range;
      const double rn = b.points[i + 1].range;
      const double d2 = ri * ri + rn * rn - 2.0 * ri * rn * cos_da;  // eq. (3), squared
      const double threshold = amplification_factor(ri, rn, p) * p.robot_width;
      if (d2 > threshold * threshold) cuts.push_back(i);
    }
    if (cuts.empty()) {
      out.push_back(std::move(b));
      continue;
    }
    std::size_t lo = 0;
    cuts.push_back(b.points.size() - 1);
    for (std::size_t c : cuts) {
      Block part;
      part.first_beam = b.first_beam + lo;
      part.last_beam = b.first_beam + c;
      part.points.assign(b.points.begin() + static_cast<std::ptrdiff_t>(lo),
                         b.points.begin() + static_cast<std::ptrdiff_t>(c) + 1);
      out.push_back(std::move(part));
      lo = c + 1;
    }
  }
  return out;
}

namespace {

/// Sum of adjacent-point distances and their count.
void add_spacing(const Block& b, double& sum, int& count) {
  for (std::size_t i = 1; i < b.points.size(); ++i) {
    sum += (b.points[i].p - b.points[i - 1].p).norm();
    ++count;
  }
}

}  // namespace

std::vector<Block> merge_blocks(std::vector<Block> blocks, const TrackerParams::Segmentation& p) {
  std::vector<Block> merged;
  merged.reserve(blocks.size());
  // Running sum and count of adjacent-point spacings of merged.back(), so a long wall made of
  // many merges stays O(points) (compensated spacings count as the gap L over N of them).
  double back_sum = 0.0;
  int back_count = 0;
  for (Block& next : blocks) {
    if (next.points.empty()) continue;
    double next_sum = 0.0;
    int next_count = 0;
    add_spacing(next, next_sum, next_count);
    if (merged.empty()) {
      merged.push_back(std::move(next));
      back_sum = next_sum;
      back_count = next_count;
      continue;
    }
    Block& prev = merged.back();
    const ScanPoint pp = prev.points.back();
    const ScanPoint pq = next.points.front();
    const double gap = (pq.p - pp.p).norm();
    if (gap >= p.robot_width) {
      merged.push_back(std::move(next));
      back_sum = next_sum;
      back_count = next_count;
      continue;
    }
    const int count = back_count + next_count;
    const double d_aver = count > 0 ? (back_sum + next_sum) / count : 0.0;
    // N = L / d_aver rounded, at least 1 (nothing compensated), at most 1000 (guards a
    // near-zero d_aver).
    int n = d_aver > 0.0 ? static_cast<int>(std::lround(gap / d_aver)) : 1;
    n = std::clamp(n, 1, 1000);
    for (int i = 1; i < n; ++i) {
      const double f = static_cast<double>(i) / n;
      const double r = pp.range + f * (pq.range - pp.range);  // eq. (5)
      const double a = pp.angle + f * (pq.angle - pp.angle);
      prev.points.push_back(ScanPoint{Vec2(r * std::cos(a), r * std::sin(a)), r, a, true});
    }
    prev.points.insert(prev.points.end(), next.points.begin(), next.points.end());
    prev.last_beam = next.last_beam;
    back_sum += next_sum + gap;
    back_count += next_count + n;
  }
  const auto too_small = [&](const Block& b) {
    return static_cast<int>(b.points.size()) < p.min_block_points;
  };
  merged.erase(std::remove_if(merged.begin(), merged.end(), too_small), merged.end());
  return merged;
}

}  // namespace sidestep::tracker
