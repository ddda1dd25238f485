// Tests of the banded Cholesky solve of the TEB's normal equations: against a dense solve,
// and bit for bit against the plain loops of its definition on every kernel.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <random>
#include <vector>

#include "planner/banded_cholesky.hpp"

using namespace sidestep::planner;

TEST_CASE("banded_cholesky_solve matches a dense solve") {
  // A = B^T B + I with B upper-banded (5 above the diagonal): A has half-bandwidth 10, the
  // optimizer's. Its banded solution equals Eigen's dense LLT to 1e-10 (A is well conditioned).
  const int n = 37;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = i; j < std::min(n, i + 6); ++j) B(i, j) = u(rng);
  const Eigen::MatrixXd A = B.transpose() * B + Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b(i) = u(rng);
  std::vector<double> H(static_cast<std::size_t>(n) * (kTebBandwidth + 1), 0.0);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k <= kTebBandwidth && i + k < n; ++k)
      H[static_cast<std::size_t>(i) * (kTebBandwidth + 1) + k] = A(i, i + k);
  std::vector<double> x(b.data(), b.data() + n);
  REQUIRE(banded_cholesky_solve(H, n, x));
  const Eigen::VectorXd dense = A.llt().solve(b);
  for (int i = 0; i < n; ++i) CHECK(x[static_cast<std::size_t>(i)] == Approx(dense(i)).margin(1e-10));
}

TEST_CASE("banded_cholesky_solve rejects a matrix that is not positive definite") {
  // diag(1, -1, 1): the second pivot is negative.
  std::vector<double> H(3 * (kTebBandwidth + 1), 0.0);
  H[0] = 1.0;
  H[kTebBandwidth + 1] = -1.0;
  H[2 * (kTebBandwidth + 1)] = 1.0;
  std::vector<double> x{1.0, 1.0, 1.0};
  CHECK_FALSE(banded_cholesky_solve(H, 3, x));
}

TEST_CASE("banded_cholesky_solve subtracts the zero entries of R as the full back substitution does") {
  // A = I (2 x 2), so R = I and R(0, 1) = +0. rhs = (-0, -1): R^T y = rhs gives y = (-0, -1)
  // (y1 = -1 - (+0 * -0) = -1). Back substitution: x1 = -1, x0 = -0 - (+0 * -1) = -0 + 0 = +0.
  // A solver that skipped the zero entry would return x0 = -0.
  std::vector<double> H(2 * (kTebBandwidth + 1), 0.0);
  H[0] = 1.0;
  H[kTebBandwidth + 1] = 1.0;
  std::vector<double> x{-0.0, -1.0};
  REQUIRE(banded_cholesky_solve(H, 2, x));
  CHECK(x[1] == -1.0);
  CHECK(x[0] == 0.0);
  CHECK_FALSE(std::signbit(x[0]));
  // rhs = (1, inf): x1 = inf and x0 = 1 - (+0 * inf) = NaN, as the full loop computes.
  H.assign(2 * (kTebBandwidth + 1), 0.0);
  H[0] = 1.0;
  H[kTebBandwidth + 1] = 1.0;
  x = {1.0, std::numeric_limits<double>::infinity()};
  REQUIRE(banded_cholesky_solve(H, 2, x));
  CHECK(std::isinf(x[1]));
  CHECK(std::isnan(x[0]));
}

namespace {
/// The banded Cholesky solve as written in its definition, one entry at a time over the full
/// band: R(i, i+k) = H(i, i+k) / R(i, i), H(i+k, i+l) -= R(i, i+k) R(i, i+l) in the order of
/// i, then R^T y = rhs and R x = y with every product.
bool plain_banded_cholesky_solve(std::vector<double>& H, int n, std::vector<double>& x) {
  const int s = kTebBandwidth + 1;
  for (int i = 0; i < n; ++i) {
    double* row = H.data() + static_cast<std::ptrdiff_t>(i) * s;
    if (!(row[0] > 0.0)) return false;
    row[0] = std::sqrt(row[0]);
    const int w = std::min(kTebBandwidth, n - 1 - i);
    for (int k = 1; k <= w; ++k) row[k] /= row[0];
    for (int k = 1; k <= w; ++k)
      for (int l = k; l <= w; ++l) H[static_cast<std::size_t>((i + k) * s + (l - k))] -= row[k] * row[l];
    x[static_cast<std::size_t>(i)] /= row[0];
    for (int k = 1; k <= w; ++k) x[static_cast<std::size_t>(i + k)] -= row[k] * x[static_cast<std::size_t>(i)];
  }
  for (int i = n - 1; i >= 0; --i) {
    const double* row = H.data() + static_cast<std::ptrdiff_t>(i) * s;
    const int w = std::min(kTebBandwidth, n - 1 - i);
    double sum = x[static_cast<std::size_t>(i)];
    for (int k = 1; k <= w; ++k) sum -= row[k] * x[static_cast<std::size_t>(i + k)];
    x[static_cast<std::size_t>(i)] = sum / row[0];
  }
  return true;
}
/// Upper band storage of A (n x n, half-bandwidth <= kTebBandwidth), + 0.0 so no entry is -0
/// (the TEB's accumulated normal equations never hold -0).
std::vector<double> band_of(const Eigen::MatrixXd& A) {
  const int n = static_cast<int>(A.rows());
  std::vector<double> H(static_cast<std::size_t>(n) * (kTebBandwidth + 1), 0.0);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k <= kTebBandwidth && i + k < n; ++k)
      H[static_cast<std::size_t>(i) * (kTebBandwidth + 1) + k] = A(i, i + k) + 0.0;
  return H;
}

/// B^T B + d I with B banded (1 .. 6 entries a row, so rows of H end anywhere in 0 .. 10), a
/// tenth of B's entries exactly zero, d = 2^-(0 .. 29).
Eigen::MatrixXd random_banded_system(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 1 + static_cast<int>(rng() % 40);
  const int bw = 1 + static_cast<int>(rng() % 6);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = i; j < std::min(n, i + bw); ++j) B(i, j) = rng() % 10 == 0 ? 0.0 : u(rng);
  return B.transpose() * B + std::ldexp(1.0, -static_cast<int>(rng() % 30)) * Eigen::MatrixXd::Identity(n, n);
}

/// J^T J + d I shaped as the TEB's normal equations for 3 .. 60 poses (variables dT0, p1, dT1,
/// p2, ...): time rows, kinematics rows over two poses (each present with probability 3/4) and
/// acceleration rows over three (probability 1/4, as few penalties are active), so rows end
/// anywhere in 0 .. 9 of 10 with zero tails, mostly at 3 .. 6 as the TEB's do.
Eigen::MatrixXd random_teb_system(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int poses = 3 + static_cast<int>(rng() % 58), n = 4 * poses - 7;
  auto pose_var = [&](int i, int c) { return (i <= 0 || i >= poses - 1) ? -1 : 4 * i - 3 + c; };
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  auto add_row = [&](std::initializer_list<int> vars, bool likely) {
    if ((rng() % 4 == 0) == likely) return;
    Eigen::VectorXd j = Eigen::VectorXd::Zero(n);
    for (const int v : vars)
      if (v >= 0) j(v) = u(rng);
    A += j * j.transpose();
  };
  for (int p = 0; p + 1 < poses; ++p) {
    add_row({4 * p}, true);
    add_row({pose_var(p, 0), pose_var(p, 1), pose_var(p, 2), pose_var(p + 1, 0), pose_var(p + 1, 1), pose_var(p + 1, 2)},
            true);
    if (p + 2 < poses) {
      add_row({pose_var(p, 0), pose_var(p, 1), 4 * p, pose_var(p + 1, 0), pose_var(p + 1, 1), 4 * p + 4,
               pose_var(p + 2, 0), pose_var(p + 2, 1)},
              false);
      add_row({pose_var(p, 2), 4 * p, pose_var(p + 1, 2), 4 * p + 4, pose_var(p + 2, 2)}, false);
    }
  }
  return A + std::ldexp(1.0, -static_cast<int>(rng() % 30)) * Eigen::MatrixXd::Identity(n, n);
}

/// Solves `trials` systems of make_system and the same by the plain loops, with right-hand
/// sides holding exact zeros of both signs; x and R must agree bit for bit. Returns how many
/// were positive definite.
template <class MakeSystem>
int solve_like_the_plain_loops(MakeSystem make_system, int trials) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<unsigned char> row_ends;
  int solved = 0;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<double> H = band_of(make_system(rng));
    const int n = static_cast<int>(H.size()) / (kTebBandwidth + 1);
    std::vector<double> x(static_cast<std::size_t>(n));
    for (double& v : x) v = rng() % 8 == 0 ? (rng() % 2 ? 0.0 : -0.0) : u(rng);
    std::vector<double> H_plain = H, x_plain = x;
    const bool ok = banded_cholesky_solve(H, n, x, row_ends);
    REQUIRE(ok == plain_banded_cholesky_solve(H_plain, n, x_plain));
    if (!ok) continue;
    ++solved;
    for (std::size_t k = 0; k < x.size(); ++k) REQUIRE(std::signbit(x[k]) == std::signbit(x_plain[k]));
    REQUIRE(std::memcmp(x.data(), x_plain.data(), x.size() * sizeof(double)) == 0);
    REQUIRE(std::memcmp(H.data(), H_plain.data(), H.size() * sizeof(double)) == 0);
  }
  return solved;
}

}  // namespace

TEST_CASE("banded_cholesky_solve gives the bits of the plain loops for every row length") {
  // The solver skips the zero tail of each row, unrolls rows ending at 2 .. 10, works on
  // pairs and passes each pivot in a register; none of that may change a bit. (The plain
  // loops subtract products with zero entries of R; starting from +0 those leave H as it is,
  // and the solver applies them in R x = y where a sign could change.) d >= 2^-29 keeps
  // nearly every system positive definite in doubles.
  CHECK(solve_like_the_plain_loops(random_banded_system, 2000) > 1900);
}

TEST_CASE("banded_cholesky_solve gives the bits of the plain loops on systems shaped as the TEB's") {
  // Rows ending anywhere in 0 .. 9 with zero tails, bands of 3 .. 60 poses.
  CHECK(solve_like_the_plain_loops(random_teb_system, 300) > 285);
}
