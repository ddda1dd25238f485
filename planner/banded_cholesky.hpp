#pragma once
/// The TEB's linear solve: banded Cholesky H = R^T R of its normal equations (half-bandwidth
/// kTebBandwidth) with the forward and back substitutions. It gives the bits of the plain
/// loops over the full band (tests/planner/test_banded_cholesky.cpp pins that).
#include <vector>

#include "planner/teb_edges.hpp"

namespace sidestep::planner {

/// In-place banded Cholesky H = R^T R of the n x n matrix in upper band storage (row i holds
/// H(i, i .. i + kTebBandwidth)), then solves H x = rhs in place of x. False when H is not
/// positive definite.
bool banded_cholesky_solve(std::vector<double>& H, int n, std::vector<double>& x);
/// The same with the caller's scratch for each row's last nonzero entry (no allocation).
bool banded_cholesky_solve(std::vector<double>& H, int n, std::vector<double>& x, std::vector<unsigned char>& row_ends);

}  // namespace sidestep::planner
