#include "planner/banded_cholesky.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

namespace sidestep::planner {

namespace {

constexpr int kBandwidth = kTebBandwidth;
constexpr int kStride = kBandwidth + 1;

/// Two doubles in one SSE register (GCC/Clang vector extension): element-wise IEEE
/// operations, so a pair computes exactly what two scalar statements compute.
typedef double Pair __attribute__((vector_size(16)));

/// Row i's elimination step with its pivot d = R(i, i): scales R(i, i+1 .. i+w) and updates
/// the rows below, two entries at a time; the same operations on every entry as the scalar
/// loop. Returns H(i+1, i+1) as updated (w >= 1).
inline double eliminate_row(double* a, int i, double d, int w) {
  double* row = a + static_cast<std::ptrdiff_t>(i) * kStride;
  for (int k = 1; k <= w; ++k) row[k] /= d;
  for (int k = 1; k <= w; ++k) {  // H(i+k, i+l) -= R(i, i+k) R(i, i+l), l >= k
    double* target = a + static_cast<std::ptrdiff_t>(i + k) * kStride - k;
    const double rk = row[k];
    const Pair rk2 = {rk, rk};
    int l = k;
    for (; l < w; l += 2) {
      Pair t, r;
      std::memcpy(&t, target + l, sizeof t);
      std::memcpy(&r, row + l, sizeof r);
      t -= rk2 * r;
      std::memcpy(target + l, &t, sizeof t);
    }
    if (l == w) target[l] -= rk * row[l];
  }
  return row[kStride];
}

typedef long long PairMask __attribute__((vector_size(16)));

/// eliminate_row for w = W >= 2 known at compile time, with row i's scaled entries held in
/// registers as the pairs (2m, 2m+1) in which the rows above stored them (so no load spans
/// two stores); the pairs (l, l+1) for odd l are shuffled from two of them. The same
/// operations on every entry. Returns H(i+1, i+1) as updated.
template <int W>
inline double eliminate_row_in_registers(double* a, int i, double d) {
  static_assert(W >= 2 && W <= kBandwidth);
  constexpr int M = W / 2 + 1;  // P[m] = R(i, i+2m .. i+2m+1); P[0] holds R(i, i+1) in lane 1
  double* row = a + static_cast<std::ptrdiff_t>(i) * kStride;
  const Pair d2 = {d, d};
  Pair P[M];
  const double r1 = row[1] / d;
  P[0] = Pair{d, r1};
  row[1] = r1;
  // H(i+1, i+1) - R(i, i+1)^2, as the pair update below computes it, straight from the
  // division's register (no shuffles on the pivot chain).
  const double next_pivot = a[static_cast<std::ptrdiff_t>(i + 1) * kStride] - r1 * r1;
#pragma GCC unroll 5
  for (int m = 1; m < M; ++m) {
    if (2 * m + 1 <= W) {
      std::memcpy(&P[m], row + 2 * m, sizeof(Pair));
      P[m] /= d2;
      std::memcpy(row + 2 * m, &P[m], sizeof(Pair));
    } else {  // W even: R(i, i+W) alone
      P[m] = Pair{row[W] / d, 0.0};
      row[W] = P[m][0];
    }
  }
  auto entry = [&](int l) { return P[l / 2][l % 2]; };
  auto pair_at = [&](int l) {  // (R(i, i+l), R(i, i+l+1)), l + 1 <= W
    return (l % 2 == 0) ? P[l / 2] : __builtin_shuffle(P[l / 2], P[l / 2 + 1], PairMask{1, 2});
  };
#pragma GCC unroll 10
  for (int k = 1; k <= W; ++k) {  // H(i+k, i+l) -= R(i, i+k) R(i, i+l), l >= k
    double* target = a + static_cast<std::ptrdiff_t>(i + k) * kStride - k;
    const double rk = entry(k);
    const Pair rk2 = {rk, rk};
    int l = k;
#pragma GCC unroll 10
    for (; l < W; l += 2) {
      Pair t;
      std::memcpy(&t, target + l, sizeof t);
      t -= rk2 * pair_at(l);
      std::memcpy(target + l, &t, sizeof t);
    }
    if (l == W) target[l] -= rk * entry(l);
  }
  return next_pivot;
}

/// y[i + k] -= R(i, i+k) y[i] for k = 1 .. w (element-wise, the same operations one at a
/// time or two at a time); W > 0: w known at compile time. The pairs start at even indices,
/// so each row reloads exactly the pairs the row before stored (store-to-load forwarding).
template <int W>
inline void forward_update(const double* row, double* y, int i, int w_runtime) {
  const int w = W > 0 ? W : w_runtime;
  const double yi = y[i];
  const Pair yi2 = {yi, yi};
  int k = 1;
  if (((i + 1) & 1) != 0 && w >= 1) {
    y[i + 1] -= row[1] * yi;
    k = 2;
  }
#pragma GCC unroll 5
  for (; k < w; k += 2) {
    Pair t, r;
    std::memcpy(&t, y + i + k, sizeof t);
    std::memcpy(&r, row + k, sizeof r);
    t -= r * yi2;
    std::memcpy(y + i + k, &t, sizeof t);
  }
  if (k == w) y[i + k] -= row[k] * yi;
}

/// y[i] - sum of R(i, i+k) y[i+k] for k = 1 .. e >= 1, subtracted in that order, with
/// y[i+1] = y_next from a register (it was stored just before); E > 0: e known at compile time.
template <int E>
inline double back_sum(const double* row, const double* y, int i, double y_next, int e_runtime) {
  const int e = E > 0 ? E : e_runtime;
  double sum = y[i] - row[1] * y_next;
#pragma GCC unroll 10
  for (int k = 2; k <= e; ++k) sum -= row[k] * y[i + k];
  return sum;
}

/// H = R^T R in place and R^T y = rhs in place of y; row_ends[i]: row i's last nonzero entry.
bool factor_and_forward(double* a, int n, double* y, unsigned char* row_ends) {
  // Right-looking so every inner loop runs over contiguous memory. Row i is eliminated only
  // up to its last nonzero entry e: the skipped steps would divide zeros and subtract zero
  // products, which leaves every entry as it is (the TEB's rows end at 3 .. 9 of the 10).
  // R^T y = rhs runs in the same loop, row i as soon as it is final: y[j] still gets its
  // updates in the order of i and its division last, and the two dependency chains overlap.
  // The pivot chain (sqrt, division, the update of the next pivot) is the critical path: the
  // next pivot passes in a register, not through a store and a reload.
  double pivot = n > 0 ? a[0] : 0.0;  // H(i, i) as updated by the rows above
  for (int i = 0; i < n; ++i) {
    double* row = a + static_cast<std::ptrdiff_t>(i) * kStride;
    if (!(pivot > 0.0)) return false;
    const double d = std::sqrt(pivot);
    row[0] = d;
    const int w = std::min(kBandwidth, n - 1 - i);
    int e = w;
    while (e > 0 && row[e] == 0.0) --e;
    row_ends[i] = static_cast<unsigned char>(e);
    switch (e) {
      case kBandwidth: pivot = eliminate_row_in_registers<kBandwidth>(a, i, d); break;
      case kBandwidth - 1: pivot = eliminate_row_in_registers<kBandwidth - 1>(a, i, d); break;
      case kBandwidth - 2: pivot = eliminate_row_in_registers<kBandwidth - 2>(a, i, d); break;
      case kBandwidth - 3: pivot = eliminate_row_in_registers<kBandwidth - 3>(a, i, d); break;
      case kBandwidth - 4: pivot = eliminate_row_in_registers<kBandwidth - 4>(a, i, d); break;
      case kBandwidth - 5: pivot = eliminate_row_in_registers<kBandwidth - 5>(a, i, d); break;
      case kBandwidth - 6: pivot = eliminate_row_in_registers<kBandwidth - 6>(a, i, d); break;
      case kBandwidth - 7: pivot = eliminate_row_in_registers<kBandwidth - 7>(a, i, d); break;
      case kBandwidth - 8: pivot = eliminate_row_in_registers<kBandwidth - 8>(a, i, d); break;
      case 0: pivot = w > 0 ? row[kStride] : 0.0; break;  // row i + 1 untouched
      default: pivot = eliminate_row(a, i, d, e);
    }
    y[i] /= d;
    if (w == kBandwidth)
      forward_update<kBandwidth>(row, y, i, w);
    else
      forward_update<0>(row, y, i, w);
  }
  return true;
}

/// R x = y in place of y.
void back_substitute(const double* a, int n, double* y, const unsigned char* row_ends) {
  // A product with a zero entry of R is +-0 while every y is finite, and subtracting +-0
  // leaves a nonzero sum as it is: those terms are applied only to a zero sum (whose sign
  // they may flip) or after a non-finite y, so x keeps every bit of the full loop. Row i's
  // entries after row_ends[i] were zeros before its scaling, which left them as they were:
  // the search for its last nonzero entry starts there.
  bool finite = std::all_of(y, y + n, [](double v) { return std::isfinite(v); });
  double y_next = 0.0;  // y[i + 1], the row before's result
  for (int i = n - 1; i >= 0; --i) {
    const double* row = a + static_cast<std::ptrdiff_t>(i) * kStride;
    const int w = std::min(kBandwidth, n - 1 - i);
    int e = w;
    if (finite) {
      e = row_ends[i];
      while (e > 0 && row[e] == 0.0) --e;
    }
    double sum = y[i];
    switch (e) {
      case 0: break;
      case kBandwidth: sum = back_sum<kBandwidth>(row, y, i, y_next, e); break;
      case kBandwidth - 1: sum = back_sum<kBandwidth - 1>(row, y, i, y_next, e); break;
      case kBandwidth - 2: sum = back_sum<kBandwidth - 2>(row, y, i, y_next, e); break;
      case kBandwidth - 3: sum = back_sum<kBandwidth - 3>(row, y, i, y_next, e); break;
      case kBandwidth - 4: sum = back_sum<kBandwidth - 4>(row, y, i, y_next, e); break;
      case kBandwidth - 5: sum = back_sum<kBandwidth - 5>(row, y, i, y_next, e); break;
      case kBandwidth - 6: sum = back_sum<kBandwidth - 6>(row, y, i, y_next, e); break;
      default: sum = back_sum<0>(row, y, i, y_next, e);
    }
    if (sum == 0.0)
      for (int k = e + 1; k <= w; ++k) sum -= row[k] * y[i + k];
    y_next = sum / row[0];
    y[i] = y_next;
    finite = finite && std::isfinite(y_next);
  }
}

}  // namespace

bool banded_cholesky_solve(std::vector<double>& H, int n, std::vector<double>& x, std::vector<unsigned char>& row_ends) {
  row_ends.resize(static_cast<std::size_t>(std::max(n, 0)));
  if (!factor_and_forward(H.data(), n, x.data(), row_ends.data())) return false;
  back_substitute(H.data(), n, x.data(), row_ends.data());
  return true;
}

bool banded_cholesky_solve(std::vector<double>& H, int n, std::vector<double>& x) {
  std::vector<unsigned char> row_ends;
  return banded_cholesky_solve(H, n, x, row_ends);
}

}  // namespace sidestep::planner
