// Tests of the TEB's edges one type at a time (analytic Jacobian against central
// differences of that edge's residuals) and of the banded Cholesky solve against a dense one.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>

#include "planner/teb_edges.hpp"
#include "planner/teb_optimizer.hpp"

using namespace sidestep::planner;

namespace {

/// Adds one edge type's rows for the band in `c` (already prepared).
using EdgeRows = std::function<void(const TebEdgeContext& c, TebRows& rows)>;

/// A 7-pose band built so every penalty is active somewhere: steps of 0.25 m in 0.2 s
/// (1.25 m/s > max_v 0.7), turns of 0.3 rad in 0.05 s (6 rad/s > max_omega), dT from 0.05 to
/// 0.4 s (accelerations past the limits), pose 4 facing backwards (forward-drive penalty).
Band test_band() {
  Band band;
  for (int i = 0; i < 7; ++i) band.poses.push_back({0.25 * i, 0.05 * i * i, 0.3 * i - 0.5});
  band.poses[4].theta += 3.0;
  band.dts = {0.2, 0.1, 0.4, 0.3, 0.05, 0.3};
  return band;
}

void perturb(Band& b, int var, double h) {
  if (var % 4 == 0) {
    b.dts[static_cast<std::size_t>(var / 4)] += h;
    return;
  }
  BandPose& p = b.poses[static_cast<std::size_t>((var + 3) / 4)];
  const int comp = (var + 3) % 4;
  (comp == 0 ? p.x : comp == 1 ? p.y : p.theta) += h;
}

/// Residuals (and, with j, dense Jacobian rows) of `edge` at `band`.
std::vector<double> edge_rows(const EdgeRows& edge, const Band& band, std::vector<std::vector<double>>* j = nullptr) {
  static const TebParams teb;
  static const RobotLimits robot;
  TebEdgeContext c;
  c.set_params(teb, robot);
  c.prepare(band);
  std::vector<double> r;
  std::vector<std::vector<double>> jac;
  TebRows rows;
  rows.n_vars = 4 * static_cast<int>(band.size()) - 7;
  rows.r_out = &r;
  rows.j_out = &jac;
  edge(c, rows);
  if (j) *j = std::move(jac);
  return r;
}

/// Checks every Jacobian entry of `edge` against central differences (h = 1e-6, agreement
/// to 1e-4 absolute or relative); variables whose perturbation switches a penalty on or off
/// are skipped. Returns how many entries were checked.
int check_jacobian(const EdgeRows& edge) {
  const Band band = test_band();
  std::vector<std::vector<double>> J;
  const std::vector<double> r0 = edge_rows(edge, band, &J);
  REQUIRE(!r0.empty());
  const int n_vars = 4 * static_cast<int>(band.size()) - 7;
  int checked = 0;
  for (int v = 0; v < n_vars; ++v) {
    const double h = 1e-6;
    Band plus = band, minus = band;
    perturb(plus, v, h);
    perturb(minus, v, -h);
    const std::vector<double> rp = edge_rows(edge, plus), rm = edge_rows(edge, minus);
    if (rp.size() != r0.size() || rm.size() != r0.size()) continue;
    for (std::size_t k = 0; k < r0.size(); ++k) {
      INFO("var " << v << " residual " << k);
      CHECK(J[k][static_cast<std::size_t>(v)] == Approx((rp[k] - rm[k]) / (2 * h)).margin(1e-4).epsilon(1e-4));
      ++checked;
    }
  }
  return checked;
}

void each_segment(const TebEdgeContext& c, TebRows& rows, void (*edge)(const TebEdgeContext&, int, TebRows&),
                  int last_offset) {
  for (int j = 0; j + last_offset < c.n(); ++j) edge(c, j, rows);
}

}  // namespace

TEST_CASE("teb_edges EdgeTimeOptimal Jacobian matches finite differences") {
  // r = sqrt(w) dT_j: 6 rows, each with one entry sqrt(w) on dT_j; 6 x 21 entries checked.
  CHECK(check_jacobian([](const TebEdgeContext& c, TebRows& r) { each_segment(c, r, add_time_optimal_edge, 1); }) ==
        6 * 21);
}

TEST_CASE("teb_edges EdgeVelocity Jacobian matches finite differences") {
  // v = 1.25 m/s and omega = 1.5 .. 6 rad/s exceed their limits: at least one row per segment.
  CHECK(check_jacobian([](const TebEdgeContext& c, TebRows& r) { each_segment(c, r, add_velocity_edge, 1); }) >=
        6 * 21);
}

TEST_CASE("teb_edges EdgeKinematicsDiffDrive Jacobian matches finite differences") {
  // One non-holonomic row per segment, plus forward-drive rows next to the reversed pose 4.
  CHECK(check_jacobian([](const TebEdgeContext& c, TebRows& r) { each_segment(c, r, add_kinematics_edge, 1); }) >
        6 * 21);
}

TEST_CASE("teb_edges EdgeAcceleration Jacobian matches finite differences") {
  CHECK(check_jacobian([](const TebEdgeContext& c, TebRows& r) { each_segment(c, r, add_acceleration_edge, 2); }) >=
        21);
}

TEST_CASE("teb_edges EdgeAccelerationStart and Goal Jacobians match finite differences") {
  // Start from (0.3 m/s, -0.2 rad/s) to 1.25 m/s in 0.2 s: 4.75 m/s^2 > acc_v; the goal
  // segment stops from 1.25 m/s in 0.3 s.
  CHECK(check_jacobian([](const TebEdgeContext& c, TebRows& r) {
          add_acceleration_end_edge(c, 0, 0.3, -0.2, 1.0, r);
          add_acceleration_end_edge(c, c.n() - 2, 0.0, 0.0, -1.0, r);
        }) >= 2 * 21);
}

TEST_CASE("teb_edges EdgeInflatedObstacle and EdgeDynamicObstacle Jacobians match finite differences") {
  // A circle, a segment, a polygon and a moving circle, each within min_obstacle_dist of a
  // pose; the link's time is fixed (as the association fixes it), so d/d(dT) is 0.
  ObstacleSet obs;
  obs.circles.push_back({{0.8, 0.5}, {0.3, -0.1}, 0.2, 0.2, true, 1});
  obs.circles.push_back({{0.4, -0.3}, {0.0, 0.0}, 0.1, 0.1, false, -1});
  obs.segments.push_back({{0.0, -0.4}, {1.5, -0.3}});
  obs.polygons.push_back({{{1.0, 0.9}, {1.4, 0.9}, {1.2, 1.3}}});
  const std::vector<TebObstacleLink> links{
      {3, 0, 0.7, true, 0.25}, {2, 1, 0.0, false, 0.25}, {1, 2, 0.0, false, 0.25}, {5, 3, 0.0, false, 0.1}};
  CHECK(check_jacobian([&](const TebEdgeContext& c, TebRows& r) {
          for (const TebObstacleLink& l : links) add_obstacle_edge(c, obs, l, 2.0, r);
        }) >= 4 * 21);
}

TEST_CASE("teb_edges EdgeViaPoint Jacobian matches finite differences") {
  CHECK(check_jacobian([](const TebEdgeContext& c, TebRows& r) {
          add_via_point_edge(c, 2, {0.6, 0.0}, r);
          add_via_point_edge(c, 4, {1.1, 0.5}, r);
        }) == 4 * 21);
}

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
}  // namespace

TEST_CASE("banded_cholesky_solve gives the bits of the plain loops for every row length") {
  // The solver skips the zero tail of each row, unrolls rows ending at 7 .. 10 and works on
  // pairs; none of that may change a bit. Systems B^T B + d I with B banded (1 .. 6 entries a
  // row, so rows of H end anywhere in 0 .. 10), a tenth of B's entries exactly zero, and
  // right-hand sides with exact zeros of both signs: x and R agree bit for bit. (The plain
  // loops subtract products with zero entries of R; starting from +0 those leave H as it is,
  // and the solver applies them in R x = y where a sign could change.)
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int solved = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 40);
    const int bw = 1 + static_cast<int>(rng() % 6);
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = i; j < std::min(n, i + bw); ++j) B(i, j) = rng() % 10 == 0 ? 0.0 : u(rng);
    const Eigen::MatrixXd A = B.transpose() * B + std::ldexp(1.0, -static_cast<int>(rng() % 30)) *
                                                      Eigen::MatrixXd::Identity(n, n);
    std::vector<double> H(static_cast<std::size_t>(n) * (kTebBandwidth + 1), 0.0);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k <= kTebBandwidth && i + k < n; ++k)
        H[static_cast<std::size_t>(i) * (kTebBandwidth + 1) + k] = A(i, i + k) + 0.0;  // no -0 in H
    std::vector<double> x(static_cast<std::size_t>(n));
    for (double& v : x) v = rng() % 8 == 0 ? (rng() % 2 ? 0.0 : -0.0) : u(rng);
    std::vector<double> H_plain = H, x_plain = x;
    const bool ok = banded_cholesky_solve(H, n, x);
    REQUIRE(ok == plain_banded_cholesky_solve(H_plain, n, x_plain));
    if (!ok) continue;
    ++solved;
    for (std::size_t k = 0; k < x.size(); ++k) REQUIRE(std::signbit(x[k]) == std::signbit(x_plain[k]));
    REQUIRE(std::memcmp(x.data(), x_plain.data(), x.size() * sizeof(double)) == 0);
    REQUIRE(std::memcmp(H.data(), H_plain.data(), H.size() * sizeof(double)) == 0);
  }
  CHECK(solved > 1900);  // d >= 2^-29 keeps nearly every system positive definite in doubles
}
