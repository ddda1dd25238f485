#pragma once
/// The Hungarian (Kuhn-Munkres) method for a rectangular assignment problem.
#include <vector>

namespace sidestep::tracker {

/// Minimum-cost assignment of rows to columns of `cost` (rows x cols, row-major; any
/// shape). Returns, per row, its column or -1. Every row is assigned when rows <= cols,
/// otherwise every column. Costs must be finite (encode "forbidden" as a large value and
/// filter the result). O(n^2 m) with potentials and shortest augmenting paths.
std::vector<int> hungarian_assign(const std::vector<double>& cost, int rows, int cols);

/// The same assignment restricted to allowed pairs (cost < forbidden): per row its column, or
/// -1 when the row is left without an allowed pair. Rows and columns split into the connected
/// components of the allowed pairs and the Hungarian method runs on each, O(sum k^3) instead
/// of O(n^3). With forbidden above the sum of all allowed costs, this is the global
/// hungarian_assign with its forbidden pairs dropped (both maximise the allowed pairs, then
/// minimise their cost, and that splits over components) wherever that optimum is unique.
std::vector<int> gated_assign(const std::vector<double>& cost, int rows, int cols, double forbidden);

}  // namespace sidestep::tracker
