#include "tracker/segmentation.hpp"

#include "tracker/rounding.hpp"

#include <algorithm>
#include <array>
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

namespace {

/// Eq. (3)-(4): split between returns r_i and r_next (cos_da = cos of the beam spacing)
/// when their distance exceeds k W; compared squared (no sqrt per beam).
bool splits(double r_i, double r_next, double cos_da, const TrackerParams::Segmentation& p) {
  const double d2 = r_i * r_i + r_next * r_next - 2.0 * r_i * r_next * cos_da;  // eq. (3), squared
  const double threshold = amplification_factor(r_i, r_next, p) * p.robot_width;
  return d2 > threshold * threshold;
}

/// ends[k] (k < m) = 1 when a run through beam k stops there: k is the last of the `left` beams
/// r[0..left), beam k + 1 is not > 0, or splits() between k and k + 1. Computed for every k
/// whatever r[k] is, as selects of doubles, so that GCC vectorizes the loop.
void find_run_ends(const double* __restrict r, std::size_t m, std::size_t left, double cos_da,
                   const TrackerParams::Segmentation& p, double* __restrict ends) {
  const std::size_t pairs = std::min(m, left - 1);  // k with a beam k + 1
  const double t_d = p.t_d, k_near = p.k_near, w = p.robot_width;
  const bool printed = p.variant == SegmentationVariant::printed;
  for (std::size_t k = 0; k < pairs; ++k) {
    const double r_i = r[k], r_next = r[k + 1];
    const double d2 = r_i * r_i + r_next * r_next - 2.0 * r_i * r_next * cos_da;  // eq. (3), squared
    const double mean = 0.5 * (r_i + r_next);  // amplification_factor
    const double k_far = printed ? w * r_i * r_next / (100.0 * (r_i + r_next)) : k_near * mean / t_d;
    const double threshold = (mean <= t_d ? k_near : k_far) * w;
    const double stop = r_next > 0.0 ? 0.0 : 1.0;
    ends[k] = d2 > threshold * threshold ? 1.0 : stop;
  }
  for (std::size_t k = pairs; k < m; ++k) ends[k] = 1.0;  // the last beam
}

}  // namespace

std::vector<Block> segment(std::vector<Block> blocks, double angle_increment,
                           const TrackerParams::Segmentation& p) {
  std::vector<Block> out;
  out.reserve(blocks.size() * 2);
  const double cos_da = std::cos(angle_increment);
  std::vector<std::size_t> cuts;  // split after these point indices
  for (Block& b : blocks) {
    cuts.clear();
    for (std::size_t i = 0; i + 1 < b.points.size(); ++i) {
      if (splits(b.points[i].range, b.points[i + 1].range, cos_da, p)) cuts.push_back(i);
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

PointRuns find_segmented_runs(const std::vector<double>& ranges, const BeamTable& beams, double angle_increment,
                              const TrackerParams::Segmentation& p) {
  PointRuns out;
  find_segmented_runs(ranges, beams, angle_increment, p, out);
  return out;
}

void find_segmented_runs(const std::vector<double>& ranges, const BeamTable& beams, double angle_increment,
                         const TrackerParams::Segmentation& p, PointRuns& out) {
  const std::size_t n = std::min(ranges.size(), beams.cos.size());
  out.points.resize(n);  // at most one point per beam; cut to the points used at the end
  out.runs.clear();
  const double cos_da = std::cos(angle_increment);
  const double* __restrict r = ranges.data();
  const double* __restrict cos_a = beams.cos.data();
  const double* __restrict sin_a = beams.sin.data();
  const double* __restrict angle = beams.angle.data();
  ScanPoint* __restrict points = out.points.data();
  std::size_t used = 0;
  // A run starts at a beam that is not <= 0 and goes on to the next beam while that one is
  // > 0 and eq. (3) stays within k W, exactly as segment(): the ends are found a chunk of beams
  // at a time, branch-free.
  constexpr std::size_t kChunk = 256;
  std::array<double, kChunk> ends;  // 1.0: a run stops at that beam (find_run_ends writes [0, m))
  bool in_run = false;              // may go on from the previous chunk
  std::size_t run_begin = 0, run_first_beam = 0;
  for (std::size_t base = 0; base < n; base += kChunk) {
    const std::size_t m = std::min(kChunk, n - base);
    find_run_ends(r + base, m, n - base, cos_da, p, ends.data());
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t i = base + k;
      const double ri = r[i];
      if (!in_run) {
        if (ri <= 0.0) continue;
        in_run = true;
        run_begin = used;
        run_first_beam = i;
      }
      ScanPoint& q = points[used++];
      q.p = Vec2(ri * cos_a[i], ri * sin_a[i]);
      q.range = ri;
      q.angle = angle[i];
      q.compensated = false;
      if (ends[k] != 0.0) {
        out.runs.push_back(PointRun{run_begin, used, run_first_beam, i});
        in_run = false;
      }
    }
  }
  out.points.resize(used);
}

namespace {

/// Sum of adjacent-point distances of points [begin, end) and their count.
void add_spacing(const std::vector<ScanPoint>& pts, std::size_t begin, std::size_t end, double& sum, int& count) {
  for (std::size_t i = begin + 1; i < end; ++i) {
    sum += (pts[i].p - pts[i - 1].p).norm();
    ++count;
  }
}

}  // namespace

PointRuns merge_runs(const PointRuns& in, const TrackerParams::Segmentation& p) {
  PointRuns out;
  merge_runs(in, p, out);
  return out;
}

void merge_runs(const PointRuns& in, const TrackerParams::Segmentation& p, PointRuns& out) {
  out.points.clear();
  out.runs.clear();
  out.points.reserve(in.points.size() + 128);
  out.runs.reserve(in.runs.size());
  const auto append = [&](const PointRun& r) {
    out.points.insert(out.points.end(), in.points.begin() + static_cast<std::ptrdiff_t>(r.begin),
                      in.points.begin() + static_cast<std::ptrdiff_t>(r.end));
  };
  // Sum and count of adjacent-point spacings of the last output run, so a long wall made of
  // many merges stays O(points) (compensated spacings count as the gap L over N of them).
  // Computed only when a merge needs it: until then the run is one input run, `pending`.
  double back_sum = 0.0;
  int back_count = 0;
  const PointRun* pending = nullptr;
  for (const PointRun& next : in.runs) {
    if (next.size() == 0) continue;
    const double gap = out.runs.empty()
                           ? 0.0
                           : (in.points[next.begin].p - out.points[out.runs.back().end - 1].p).norm();
    if (out.runs.empty() || gap >= p.robot_width) {
      out.runs.push_back(PointRun{out.points.size(), out.points.size() + next.size(), next.first_beam, next.last_beam});
      append(next);
      pending = &next;
      continue;
    }
    if (pending != nullptr) {
      back_sum = 0.0;
      back_count = 0;
      add_spacing(in.points, pending->begin, pending->end, back_sum, back_count);
      pending = nullptr;
    }
    double next_sum = 0.0;
    int next_count = 0;
    add_spacing(in.points, next.begin, next.end, next_sum, next_count);
    const ScanPoint pp = out.points[out.runs.back().end - 1];
    const ScanPoint& pq = in.points[next.begin];
    const int count = back_count + next_count;
    const double d_aver = count > 0 ? (back_sum + next_sum) / count : 0.0;
    // N = L / d_aver rounded, at least 1 (nothing compensated), at most 1000 (guards a
    // near-zero d_aver).
    int n = d_aver > 0.0 ? static_cast<int>(round_to_long(gap / d_aver)) : 1;
    n = std::clamp(n, 1, 1000);
    for (int i = 1; i < n; ++i) {
      const double f = static_cast<double>(i) / n;
      const double r = pp.range + f * (pq.range - pp.range);  // eq. (5)
      const double a = pp.angle + f * (pq.angle - pp.angle);
      out.points.push_back(ScanPoint{Vec2(r * std::cos(a), r * std::sin(a)), r, a, true});
    }
    append(next);
    out.runs.back().end = out.points.size();
    out.runs.back().last_beam = next.last_beam;
    back_sum += next_sum + gap;
    back_count += next_count + n;
  }
  const auto too_small = [&](const PointRun& r) { return static_cast<int>(r.size()) < p.min_block_points; };
  out.runs.erase(std::remove_if(out.runs.begin(), out.runs.end(), too_small), out.runs.end());
}

std::vector<Block> merge_blocks(const std::vector<Block>& blocks, const TrackerParams::Segmentation& p) {
  return to_blocks(merge_runs(to_point_runs(blocks), p));
}

PointRuns to_point_runs(const std::vector<Block>& blocks) {
  PointRuns out;
  out.runs.reserve(blocks.size());
  for (const Block& b : blocks) {
    out.runs.push_back(PointRun{out.points.size(), out.points.size() + b.points.size(), b.first_beam, b.last_beam});
    out.points.insert(out.points.end(), b.points.begin(), b.points.end());
  }
  return out;
}

std::vector<Block> to_blocks(const PointRuns& runs) {
  std::vector<Block> out;
  out.reserve(runs.runs.size());
  for (const PointRun& r : runs.runs) {
    Block& b = out.emplace_back();
    b.first_beam = r.first_beam;
    b.last_beam = r.last_beam;
    b.points.assign(runs.points.begin() + static_cast<std::ptrdiff_t>(r.begin),
                    runs.points.begin() + static_cast<std::ptrdiff_t>(r.end));
  }
  return out;
}

}  // namespace sidestep::tracker
