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
[[gnu::always_inline]] inline void find_run_ends(const double* __restrict r, std::size_t m, std::size_t left,
                                                 double cos_da, const TrackerParams::Segmentation& p,
                                                 double* __restrict ends) {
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
void find_run_ends_baseline(const double* r, std::size_t m, std::size_t left, double cos_da,
                            const TrackerParams::Segmentation& p, double* ends) {
  find_run_ends(r, m, left, cos_da, p, ends);
}
SIDESTEP_TARGET_AVX2 void find_run_ends_avx2(const double* r, std::size_t m, std::size_t left, double cos_da,
                                             const TrackerParams::Segmentation& p, double* ends) {
  find_run_ends(r, m, left, cos_da, p, ends);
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

namespace {

/// Calls run(s, e) for each run of beams [s, e] of find_segmented_runs, in beam order. A run
/// starts at a beam that is not <= 0 and goes on to the next beam while that one is > 0 and
/// eq. (3) stays within k W, exactly as segment(): the ends are found a chunk of beams at a
/// time, branch-free.
template <class Run>
void for_each_segmented_run(const std::vector<double>& ranges, const BeamTable& beams, double angle_increment,
                            const TrackerParams::Segmentation& p, Isa isa, const Run& run) {
  const auto run_ends = isa == Isa::avx2 ? find_run_ends_avx2 : find_run_ends_baseline;
  const std::size_t n = std::min(ranges.size(), beams.cos.size());
  const double cos_da = std::cos(angle_increment);
  const double* r = ranges.data();
  constexpr std::size_t kChunk = 256;
  std::array<double, kChunk> ends;  // 1.0: a run stops at that beam (find_run_ends writes [0, m))
  bool in_run = false;  // may go on from the previous chunk
  std::size_t first = 0;
  for (std::size_t base = 0; base < n; base += kChunk) {
    const std::size_t m = std::min(kChunk, n - base);
    run_ends(r + base, m, n - base, cos_da, p, ends.data());
    std::size_t k = 0;
    while (k < m) {  // two tight searches: the next start (a beam not <= 0), then its end
      if (!in_run) {
        while (k < m && r[base + k] <= 0.0) ++k;
        if (k == m) break;
        in_run = true;
        first = base + k;
      }
      while (k < m && ends[k] == 0.0) ++k;
      if (k == m) break;  // the run goes on into the next chunk
      run(first, base + k);
      in_run = false;
      ++k;
    }
  }
}

/// The points of the beams: point(i) is beam i's return (range r[i]) in the sensor frame.
struct BeamPoints {
  const double* __restrict r;
  const double* __restrict cos;
  const double* __restrict sin;
  const double* __restrict angle;
  BeamPoints(const std::vector<double>& ranges, const BeamTable& beams)
      : r(ranges.data()), cos(beams.cos.data()), sin(beams.sin.data()), angle(beams.angle.data()) {}
  ScanPoint operator()(std::size_t i) const { return ScanPoint{Vec2(r[i] * cos[i], r[i] * sin[i]), r[i], angle[i], false}; }
};

/// Eq. (5): appends input runs one at a time to `out`, each merged into the last output run
/// when the gap between them is below W; finish() then drops the runs that are too small.
class RunMerger {
 public:
  /// `points`: the expected number of input points (storage only).
  RunMerger(const TrackerParams::Segmentation& p, PointRuns& out, std::size_t points) : p_(p), out_(out) {
    if (out_.points.size() < points) out_.points.resize(points);
    out_.runs.clear();
  }

  /// Appends the run point(0), ..., point(len - 1) of beams first_beam..last_beam.
  template <class PointAt>
  void add(std::size_t len, std::size_t first_beam, std::size_t last_beam, const PointAt& point) {
    if (len == 0) return;
    // Written where a new output run would start; moved up when compensated points go first.
    ScanPoint* next = room(len);
    copy_points(next, len, point);
    const double gap = out_.runs.empty() ? 0.0 : (next[0].p - out_.points[used_ - 1].p).norm();
    if (out_.runs.empty() || gap >= p_.robot_width) {
      out_.runs.push_back(PointRun{used_, used_ + len, first_beam, last_beam});
      used_ += len;
      pending_ = true;
      return;
    }
    PointRun& back = out_.runs.back();  // ends at used_
    if (pending_) {                     // the spacing of the last output run, which is one input run
      back_sum_ = 0.0;
      for (std::size_t i = back.begin + 1; i < back.end; ++i) back_sum_ += (out_.points[i].p - out_.points[i - 1].p).norm();
      back_count_ = static_cast<int>(back.size()) - 1;
      pending_ = false;
    }
    double next_sum = 0.0;
    for (std::size_t j = 1; j < len; ++j) next_sum += (next[j].p - next[j - 1].p).norm();
    const int next_count = static_cast<int>(len) - 1;
    const int count = back_count_ + next_count;
    const double d_aver = count > 0 ? (back_sum_ + next_sum) / count : 0.0;
    // N = L / d_aver rounded, at least 1 (nothing compensated), at most 1000 (guards a
    // near-zero d_aver).
    int n = d_aver > 0.0 ? static_cast<int>(round_to_long(gap / d_aver)) : 1;
    n = std::clamp(n, 1, 1000);
    if (n > 1) {
      const ScanPoint pp = out_.points[used_ - 1];
      const ScanPoint pq = next[0];
      ScanPoint* dst = room(static_cast<std::size_t>(n - 1) + len);
      std::copy_backward(dst, dst + len, dst + len + (n - 1));
      compensate(pp, pq, n, dst);
    }
    used_ += static_cast<std::size_t>(n - 1) + len;
    back.end = used_;
    back.last_beam = last_beam;
    back_sum_ += next_sum + gap;
    back_count_ += next_count + n;
  }

  /// Drops the runs that are too small. The points past the last run are unused storage, kept
  /// for the next use of `out` (growing a vector of points constructs every new one).
  void finish() {
    const auto too_small = [&](const PointRun& r) { return static_cast<int>(r.size()) < p_.min_block_points; };
    out_.runs.erase(std::remove_if(out_.runs.begin(), out_.runs.end(), too_small), out_.runs.end());
  }

 private:
  /// Where the next `count` points go (storage grown when short).
  ScanPoint* room(std::size_t count) {
    if (used_ + count > out_.points.size()) out_.points.resize(used_ + count + 128);
    return out_.points.data() + used_;
  }
  /// Eq. (5): the n - 1 points between p and q into dst.
  static void compensate(const ScanPoint pp, const ScanPoint pq, int n, ScanPoint* __restrict dst) {
    for (int i = 1; i < n; ++i) {
      const double f = static_cast<double>(i) / n;
      const double r = pp.range + f * (pq.range - pp.range);
      const double a = pp.angle + f * (pq.angle - pp.angle);
      dst[i - 1] = ScanPoint{Vec2(r * std::cos(a), r * std::sin(a)), r, a, true};
    }
  }
  template <class PointAt>
  static void copy_points(ScanPoint* __restrict dst, std::size_t len, const PointAt& point) {
    for (std::size_t j = 0; j < len; ++j) dst[j] = point(j);
  }

  const TrackerParams::Segmentation& p_;
  PointRuns& out_;
  std::size_t used_ = 0;
  // Sum and count of adjacent-point spacings of the last output run, so a long wall made of
  // many merges stays O(points) (compensated spacings count as the gap L over N of them).
  // Computed only when a merge needs it: until then the run is one input run (`pending_`).
  double back_sum_ = 0.0;
  int back_count_ = 0;
  bool pending_ = false;
};

}  // namespace

PointRuns find_segmented_runs(const std::vector<double>& ranges, const BeamTable& beams, double angle_increment,
                              const TrackerParams::Segmentation& p) {
  PointRuns out;
  find_segmented_runs(ranges, beams, angle_increment, p, out);
  return out;
}

void find_segmented_runs(const std::vector<double>& ranges, const BeamTable& beams, double angle_increment,
                         const TrackerParams::Segmentation& p, PointRuns& out, Isa isa) {
  out.points.resize(std::min(ranges.size(), beams.cos.size()));  // at most one point per beam
  out.runs.clear();
  ScanPoint* __restrict points = out.points.data();
  std::size_t used = 0;
  const BeamPoints point(ranges, beams);
  for_each_segmented_run(ranges, beams, angle_increment, p, isa, [&](std::size_t s, std::size_t e) {
    const std::size_t begin = used;
    for (std::size_t i = s; i <= e; ++i) points[used++] = point(i);
    out.runs.push_back(PointRun{begin, used, s, e});
  });
  out.points.resize(used);
}

PointRuns merge_runs(const PointRuns& in, const TrackerParams::Segmentation& p) {
  PointRuns out;
  merge_runs(in, p, out);
  return out;
}

void merge_runs(const PointRuns& in, const TrackerParams::Segmentation& p, PointRuns& out) {
  RunMerger merger(p, out, in.points.size());
  for (const PointRun& r : in.runs)
    merger.add(r.size(), r.first_beam, r.last_beam, [&](std::size_t j) { return in.points[r.begin + j]; });
  merger.finish();
}

void segment_and_merge(const std::vector<double>& ranges, const BeamTable& beams, double angle_increment,
                       const TrackerParams::Segmentation& p, PointRuns& out, Isa isa) {
  RunMerger merger(p, out, std::min(ranges.size(), beams.cos.size()));
  const BeamPoints point(ranges, beams);
  for_each_segmented_run(ranges, beams, angle_increment, p, isa, [&](std::size_t s, std::size_t e) {
    merger.add(e - s + 1, s, e, [point, s](std::size_t j) { return point(s + j); });
  });
  merger.finish();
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
