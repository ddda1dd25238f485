#include "tracker/preprocess.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace sidestep::tracker {

std::vector<double> range_filter(const Scan& scan) {
  std::vector<double> out;
  range_filter(scan, out);
  return out;
}

namespace {

/// o[i] = in[i] where lo <= in[i] <= hi, else 0: branch-free, so that GCC vectorizes it.
[[gnu::always_inline]] inline void keep_within(const double* __restrict in, std::size_t n, double lo, double hi,
                                               double* __restrict o) {
  for (std::size_t i = 0; i < n; ++i) {
    const double r = in[i];
    const bool valid = (r >= lo) & (r <= hi);  // non-short-circuit & keeps it branch-free
    o[i] = valid ? r : 0.0;
  }
}
void keep_within_baseline(const double* in, std::size_t n, double lo, double hi, double* o) { keep_within(in, n, lo, hi, o); }
SIDESTEP_TARGET_AVX2 void keep_within_avx2(const double* in, std::size_t n, double lo, double hi, double* o) {
  keep_within(in, n, lo, hi, o);
}

}  // namespace

void range_filter(const Scan& scan, std::vector<double>& out, Isa isa) {
  const std::size_t n = scan.ranges.size();
  out.resize(n);
  // 0 < r < inf (rejecting NaN, +-inf, 0 and negatives) and lo <= r <= hi, as two bounds: for
  // a number r, r > 0 is r >= the least positive double, r < inf is r <= the greatest, and
  // std::max / std::min return a NaN limit unchanged, which no r passes, as before.
  const double lo = std::max(scan.range_min, std::numeric_limits<double>::denorm_min());
  const double hi = std::min(scan.range_max, std::numeric_limits<double>::max());
  (isa == Isa::avx2 ? keep_within_avx2 : keep_within_baseline)(scan.ranges.data(), n, lo, hi, out.data());
}

namespace {

inline void sort2(double& a, double& b) {
  const double lo = std::min(a, b);
  b = std::max(a, b);
  a = lo;
}

/// Each beam's column (a[j], b[j], c[j]) sorted into lo[j] <= mid[j] <= hi[j]. Out of line:
/// inlined into median_filter, GCC 12 does not vectorize it.
[[gnu::noinline]] void sort_columns(const double* __restrict a, const double* __restrict b, const double* __restrict c, std::size_t n,
                  double* __restrict lo, double* __restrict mid, double* __restrict hi) {
  for (std::size_t j = 0; j < n; ++j) {
    double x = a[j], y = b[j], z = c[j];
    sort2(x, y);
    sort2(y, z);
    sort2(x, y);
    lo[j] = x;
    mid[j] = y;
    hi[j] = z;
  }
}

/// Median of three values.
inline double median3(double a, double b, double c) {
  return std::max(std::min(a, b), std::min(std::max(a, b), c));
}

/// The general case: missing rows, edge beams, invalid entries (majority rule).
double median_with_gaps(const std::array<const std::vector<double>*, 3>& rows, std::size_t i,
                        std::size_t n_beams) {
  std::array<double, 9> valid{};
  int n_available = 0;
  int n_valid = 0;
  const std::size_t lo = i == 0 ? 0 : i - 1;
  const std::size_t hi = std::min(i + 1, n_beams - 1);
  for (const auto* row : rows) {
    if (row == nullptr) continue;
    for (std::size_t j = lo; j <= hi; ++j) {
      ++n_available;
      const double r = (*row)[j];
      if (r > 0.0) valid[static_cast<std::size_t>(n_valid++)] = r;
    }
  }
  if (2 * n_valid <= n_available) return 0.0;
  std::sort(valid.begin(), valid.begin() + n_valid);
  return valid[static_cast<std::size_t>((n_valid - 1) / 2)];
}

/// median_with_gaps for an interior beam with all three rows: the 9 entries in any order.
double median_of_valid(const std::array<double, 9>& entries) {
  std::array<double, 9> valid{};
  int n_valid = 0;
  for (const double r : entries)
    if (r > 0.0) {  // insertion sort as they come
      int k = n_valid++;
      for (; k > 0 && valid[static_cast<std::size_t>(k - 1)] > r; --k) valid[static_cast<std::size_t>(k)] = valid[static_cast<std::size_t>(k - 1)];
      valid[static_cast<std::size_t>(k)] = r;
    }
  if (2 * n_valid <= 9) return 0.0;
  return valid[static_cast<std::size_t>((n_valid - 1) / 2)];
}

/// median_with_gaps of one row's interior beams (3 entries each) by selection, branch-free so
/// that GCC vectorizes it: with the invalid entries as +0, median3 is the median when all three
/// are valid, the smaller of two valid ones (the 0 is the minimum), else 0: the same values.
[[gnu::always_inline]] inline void median_of_three_valid(const double* __restrict row, std::size_t n,
                                                         double* __restrict out) {
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double a = row[i - 1] > 0.0 ? row[i - 1] : 0.0;
    const double b = row[i] > 0.0 ? row[i] : 0.0;
    const double c = row[i + 1] > 0.0 ? row[i + 1] : 0.0;
    out[i] = median3(a, b, c);
  }
}
[[gnu::noinline]] void median_of_three_valid_baseline(const double* row, std::size_t n, double* out) {
  median_of_three_valid(row, n, out);
}
[[gnu::noinline]] SIDESTEP_TARGET_AVX2 void median_of_three_valid_avx2(const double* row, std::size_t n, double* out) {
  median_of_three_valid(row, n, out);
}

}  // namespace

std::vector<double> median_filter(const std::vector<double>* row_a, const std::vector<double>& row_b,
                                  const std::vector<double>* row_c) {
  std::vector<double> out, columns;
  median_filter(row_a, row_b, row_c, out, columns);
  return out;
}

void median_filter(const std::vector<double>* row_a, const std::vector<double>& row_b, const std::vector<double>* row_c,
                   std::vector<double>& out, std::vector<double>& columns, Isa isa) {
  const std::size_t n = row_b.size();
  out.resize(n);  // every entry written below
  const std::array<const std::vector<double>*, 3> rows{row_a, &row_b, row_c};
  const bool full = row_a != nullptr && row_c != nullptr && row_a->size() == n && row_c->size() == n;
  if (row_a == nullptr && row_c == nullptr && n >= 3) {  // one row (the spatial median)
    out[0] = median_with_gaps(rows, 0, n);
    (isa == Isa::avx2 ? median_of_three_valid_avx2 : median_of_three_valid_baseline)(row_b.data(), n, out.data());
    out[n - 1] = median_with_gaps(rows, n - 1, n);
    return;
  }
  if (!full || n < 3) {
    for (std::size_t i = 0; i < n; ++i) out[i] = median_with_gaps(rows, i, n);
    return;
  }
  const double* a = row_a->data();
  const double* b = row_b.data();
  const double* c = row_c->data();
  // Fast path: with every one of the 9 entries valid, sort each beam's column of three
  // and take med3(max of minima, med3 of middles, min of maxima), which is the exact
  // median of the 9 (the classic 3x3 median decomposition). Computed for every beam in
  // branch-free passes; the edge beams and any window with an invalid entry then take the
  // general path.
  columns.resize(3 * n);  // every entry written below
  double* __restrict lo = columns.data();
  double* __restrict mid = lo + n;
  double* __restrict hi = mid + n;
  sort_columns(a, b, c, n, lo, mid, hi);
  double* __restrict o = out.data();
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double max_lo = std::max(lo[i - 1], std::max(lo[i], lo[i + 1]));
    const double m = median3(mid[i - 1], mid[i], mid[i + 1]);
    const double min_hi = std::min(hi[i - 1], std::min(hi[i], hi[i + 1]));
    o[i] = median3(max_lo, m, min_hi);
  }
  out[0] = median_with_gaps(rows, 0, n);
  // A column with an invalid entry (its minimum, 0) sends beams j-1..j+1 to the majority rule.
  std::size_t done = 1;  // beams below this are final
  for (std::size_t j = 0; j < n; ++j) {
    if (!(lo[j] <= 0.0)) continue;
    for (std::size_t i = std::max(done, j == 0 ? 0 : j - 1); i <= j + 1 && i + 1 < n; ++i)
      out[i] = median_of_valid({lo[i - 1], mid[i - 1], hi[i - 1], lo[i], mid[i], hi[i], lo[i + 1], mid[i + 1], hi[i + 1]});
    done = std::max(done, j + 2);
  }
  out[n - 1] = median_with_gaps(rows, n - 1, n);
}

BeamTable make_beam_table(double angle_min, double angle_increment, std::size_t n) {
  BeamTable t;
  t.angle_min = angle_min;
  t.angle_increment = angle_increment;
  t.angle.resize(n);
  t.cos.resize(n);
  t.sin.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = angle_min + static_cast<double>(i) * angle_increment;
    t.angle[i] = a;
    t.cos[i] = std::cos(a);
    t.sin[i] = std::sin(a);
  }
  return t;
}

std::vector<Block> find_blocks(const std::vector<double>& ranges, const BeamTable& beams) {
  std::vector<Block> blocks;
  const std::size_t n = std::min(ranges.size(), beams.cos.size());
  std::size_t i = 0;
  while (i < n) {
    if (ranges[i] <= 0.0) {
      ++i;
      continue;
    }
    Block b;
    b.first_beam = i;
    std::size_t end = i;
    while (end < n && ranges[end] > 0.0) ++end;
    b.points.reserve(end - i);
    while (i < n && ranges[i] > 0.0) {
      const double r = ranges[i];
      b.points.push_back(ScanPoint{Vec2(r * beams.cos[i], r * beams.sin[i]), r, beams.angle[i], false});
      ++i;
    }
    b.last_beam = i - 1;
    blocks.push_back(std::move(b));
  }
  return blocks;
}

}  // namespace sidestep::tracker
