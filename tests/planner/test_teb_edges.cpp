// Tests of the TEB's edges one type at a time (analytic Jacobian against central
// differences of that edge's residuals).
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "planner/teb_edges.hpp"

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
