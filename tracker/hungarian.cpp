#include "tracker/hungarian.hpp"

#include "tracker/components.hpp"

#include <algorithm>
#include <limits>

namespace sidestep::tracker {

namespace {

/// Square-or-wide case (n <= m): assigns every row. 1-based potentials u (rows), v (cols);
/// way[j] is the column preceding j on the augmenting path, match[j] the row of column j.
std::vector<int> assign_rows(const std::vector<double>& a, int n, int m) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const auto at = [&](int i, int j) { return a[static_cast<std::size_t>(i - 1) * m + (j - 1)]; };
  std::vector<double> u(static_cast<std::size_t>(n) + 1, 0.0), v(static_cast<std::size_t>(m) + 1, 0.0);
  std::vector<int> match(static_cast<std::size_t>(m) + 1, 0), way(static_cast<std::size_t>(m) + 1, 0);
  for (int i = 1; i <= n; ++i) {
    match[0] = i;
    int j0 = 0;
    std::vector<double> minv(static_cast<std::size_t>(m) + 1, inf);
    std::vector<bool> used(static_cast<std::size_t>(m) + 1, false);
    do {
      used[static_cast<std::size_t>(j0)] = true;
      const int i0 = match[static_cast<std::size_t>(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[static_cast<std::size_t>(j)]) continue;
        const double cur = at(i0, j) - u[static_cast<std::size_t>(i0)] - v[static_cast<std::size_t>(j)];
        if (cur < minv[static_cast<std::size_t>(j)]) {
          minv[static_cast<std::size_t>(j)] = cur;
          way[static_cast<std::size_t>(j)] = j0;
        }
        if (minv[static_cast<std::size_t>(j)] < delta) {
          delta = minv[static_cast<std::size_t>(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[static_cast<std::size_t>(j)]) {
          u[static_cast<std::size_t>(match[static_cast<std::size_t>(j)])] += delta;
          v[static_cast<std::size_t>(j)] -= delta;
        } else {
          minv[static_cast<std::size_t>(j)] -= delta;
        }
      }
      j0 = j1;
    } while (match[static_cast<std::size_t>(j0)] != 0);
    do {
      const int j1 = way[static_cast<std::size_t>(j0)];
      match[static_cast<std::size_t>(j0)] = match[static_cast<std::size_t>(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> row_to_col(static_cast<std::size_t>(n), -1);
  for (int j = 1; j <= m; ++j)
    if (match[static_cast<std::size_t>(j)] > 0) row_to_col[static_cast<std::size_t>(match[static_cast<std::size_t>(j)] - 1)] = j - 1;
  return row_to_col;
}

}  // namespace

std::vector<int> hungarian_assign(const std::vector<double>& cost, int rows, int cols) {
  if (rows <= 0 || cols <= 0) return std::vector<int>(static_cast<std::size_t>(std::max(rows, 0)), -1);
  if (rows <= cols) return assign_rows(cost, rows, cols);
  // Tall: solve the transpose, then invert the mapping.
  std::vector<double> t(cost.size());
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) t[static_cast<std::size_t>(j) * rows + i] = cost[static_cast<std::size_t>(i) * cols + j];
  const std::vector<int> col_to_row = assign_rows(t, cols, rows);
  std::vector<int> row_to_col(static_cast<std::size_t>(rows), -1);
  for (int j = 0; j < cols; ++j)
    if (col_to_row[static_cast<std::size_t>(j)] >= 0) row_to_col[static_cast<std::size_t>(col_to_row[static_cast<std::size_t>(j)])] = j;
  return row_to_col;
}

std::vector<int> gated_assign(const std::vector<double>& cost, int rows, int cols, double forbidden) {
  std::vector<int> row_to_col(static_cast<std::size_t>(std::max(rows, 0)), -1);
  if (rows <= 0 || cols <= 0) return row_to_col;
  const auto at = [&](int i, int j) { return cost[static_cast<std::size_t>(i) * cols + j]; };
  // Union-find over rows [0, rows) and columns [rows, rows + cols); a root is its component's
  // smallest node.
  Components components(rows + cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j)
      if (at(i, j) < forbidden) components.join(i, rows + j);
  std::vector<int> root_of(static_cast<std::size_t>(rows + cols));
  for (int k = 0; k < rows + cols; ++k) root_of[static_cast<std::size_t>(k)] = components.root(k);
  std::vector<int> sub_rows, sub_cols;
  std::vector<double> sub;
  for (int root = 0; root < rows; ++root) {  // every component with an allowed pair has a row
    if (root_of[static_cast<std::size_t>(root)] != root) continue;
    sub_rows.clear();
    sub_cols.clear();
    for (int i = root; i < rows; ++i)
      if (root_of[static_cast<std::size_t>(i)] == root) sub_rows.push_back(i);
    for (int j = 0; j < cols; ++j)
      if (root_of[static_cast<std::size_t>(rows + j)] == root) sub_cols.push_back(j);
    if (sub_cols.empty()) continue;  // a row without an allowed pair
    const int r = static_cast<int>(sub_rows.size()), c = static_cast<int>(sub_cols.size());
    sub.resize(static_cast<std::size_t>(r) * static_cast<std::size_t>(c));
    for (int a = 0; a < r; ++a)
      for (int b = 0; b < c; ++b)
        sub[static_cast<std::size_t>(a) * c + b] = at(sub_rows[static_cast<std::size_t>(a)], sub_cols[static_cast<std::size_t>(b)]);
    const std::vector<int> assigned = hungarian_assign(sub, r, c);
    for (int a = 0; a < r; ++a) {
      const int b = assigned[static_cast<std::size_t>(a)];
      if (b >= 0 && sub[static_cast<std::size_t>(a) * c + b] < forbidden)
        row_to_col[static_cast<std::size_t>(sub_rows[static_cast<std::size_t>(a)])] = sub_cols[static_cast<std::size_t>(b)];
    }
  }
  return row_to_col;
}

}  // namespace sidestep::tracker
