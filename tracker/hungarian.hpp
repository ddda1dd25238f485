#pragma once
/// The Hungarian (Kuhn-Munkres) method for a rectangular assignment problem.
#include <vector>

namespace sidestep::tracker {

/// Minimum-cost assignment of rows to columns of `cost` (rows x cols, row-major; any
/// shape). Returns, per row, its column or -1. Every row is assigned when rows <= cols,
/// otherwise every column. Costs must be finite (encode "forbidden" as a large value and
/// filter the result). O(n^2 m) with potentials and shortest augmenting paths.
std::vector<int> hungarian_assign(const std::vector<double>& cost, int rows, int cols);

}  // namespace sidestep::tracker
