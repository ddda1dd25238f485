#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "tracker/association.hpp"

using namespace sidestep::tracker;

namespace {
Track track_at(double x, double y, double r, double last_hit = 0.0) {
  Track t;
  t.kf.x << x, 0, y, 0, r, 0;
  t.last_hit_stamp = last_hit;
  return t;
}
Circle circle_at(double x, double y, double r) {
  Circle c;
  c.center = Vec2(x, y);
  c.true_radius = r;
  return c;
}
}  // namespace

TEST_CASE("coarse_association: nearest neighbour both ways, M_r is their union") {
  TrackerParams params;
  params.association.gate = GateVariant::motion_gate;
  const TrackerParams& p = params;
  const std::vector<Track> olds{track_at(0, 0, 0.1), track_at(2, 0, 0.1)};
  const std::vector<Circle> news{circle_at(0.1, 0, 0.1), circle_at(2.0, 0.2, 0.1), circle_at(2.3, 0, 0.1)};
  const auto a = coarse_association(olds, news, 0.1, p);
  // Old 0 -> new 0 (0.1 m). Old 1 -> new 1 (0.2 m; new 2 is 0.3 m).
  // New 0 -> old 0, new 1 -> old 1, new 2 -> old 1 (0.3 m; old 0 is 2.3 m, beyond the
  // motion gate 2.5 * 0.1 + 0.3 = 0.55 m).
  CHECK(a.old_to_new == std::vector<int>{0, 1});
  CHECK(a.new_to_old == std::vector<int>{0, 1, 1});
  REQUIRE(a.m_r.size() == 3);
  CHECK(a.m_r[2].old_index == 1);
  CHECK(a.m_r[2].new_index == 2);
  CHECK(a.m_r[2].distance == Approx(0.3));
}

TEST_CASE("coarse_association: the paper's gates 5 and 3, T_max, and the motion gate") {
  TrackerParams p;
  p.association.gate = GateVariant::paper;
  const std::vector<Track> olds{track_at(0, 0, 0.1)};
  // 4.9 m passes the position threshold 5 (radius distance 0); 5.1 m does not.
  CHECK(coarse_association(olds, {circle_at(4.9, 0, 0.1)}, 0.1, p).old_to_new[0] == 0);
  CHECK(coarse_association(olds, {circle_at(5.1, 0, 0.1)}, 0.1, p).old_to_new[0] == -1);
  // Position 4 m and radius difference 3.5 > 3: rejected.
  CHECK(coarse_association(olds, {circle_at(4, 0, 3.6)}, 0.1, p).old_to_new[0] == -1);
  // Position 4, radius difference 2.9: both pass, but sqrt(16 + 8.41) = 4.94 < T_max = 5: kept;
  // position 4.5, radius difference 2.9: sqrt(20.25 + 8.41) = 5.35 > T_max: removed.
  CHECK(coarse_association(olds, {circle_at(4, 0, 3.0)}, 0.1, p).old_to_new[0] == 0);
  CHECK(coarse_association(olds, {circle_at(4.5, 0, 3.0)}, 0.1, p).old_to_new[0] == -1);
  // Motion gate: 0.1 s after the last hit a circle 1 m away is out (2.5 * 0.1 + 0.3 = 0.55),
  // 1 s after it is in (2.8 m).
  p.association.gate = GateVariant::motion_gate;
  CHECK(coarse_association({track_at(0, 0, 0.1, 0.9)}, {circle_at(1, 0, 0.1)}, 1.0, p).old_to_new[0] == -1);
  CHECK(coarse_association({track_at(0, 0, 0.1, 0.0)}, {circle_at(1, 0, 0.1)}, 1.0, p).old_to_new[0] == 0);
}

TEST_CASE("fine_association: one-to-one, fusion, fission, unmatched") {
  CoarseAssociation c;
  // Olds 0..4, news 0..4. 0-0 one-to-one; olds 1, 2 -> new 1 (fusion); old 3 -> news 2, 3
  // (fission, new 3 nearer); old 4 and new 4 unmatched.
  c.m_r = {{0, 0, 0.1}, {1, 1, 0.2}, {2, 1, 0.3}, {3, 2, 0.4}, {3, 3, 0.1}};
  const auto f = fine_association(c, 5, 5);
  REQUIRE(f.one_to_one.size() == 1);
  CHECK(f.one_to_one[0].old_index == 0);
  REQUIRE(f.fusions.size() == 1);
  CHECK(f.fusions[0].olds == std::vector<int>{1, 2});
  CHECK(f.fusions[0].new_index == 1);
  REQUIRE(f.fissions.size() == 1);
  CHECK(f.fissions[0].old_index == 3);
  CHECK(f.fissions[0].news == std::vector<int>{3, 2});
  CHECK(f.unmatched_old == std::vector<int>{4});
  CHECK(f.unmatched_new == std::vector<int>{4});
}

TEST_CASE("fine_association: a component with several of both pairs greedily") {
  CoarseAssociation c;
  // Olds 0, 1; news 0, 1, 2, all in one component: 0-0 (0.1), 1-1 (0.2), 0-1 (0.3), 1-2 (0.5).
  // Greedy: 0-0, 1-1; new 2 is left over and joins old 1: fission of old 1 into news {1, 2}.
  c.m_r = {{0, 0, 0.1}, {0, 1, 0.3}, {1, 1, 0.2}, {1, 2, 0.5}};
  const auto f = fine_association(c, 2, 3);
  REQUIRE(f.one_to_one.size() == 1);
  CHECK(f.one_to_one[0].old_index == 0);
  CHECK(f.one_to_one[0].new_index == 0);
  REQUIRE(f.fissions.size() == 1);
  CHECK(f.fissions[0].old_index == 1);
  CHECK(f.fissions[0].news == std::vector<int>{1, 2});
  CHECK(f.unmatched_new.empty());
  CHECK(f.unmatched_old.empty());
}

TEST_CASE("coarse_association: the Mahalanobis gate follows the predicted covariance") {
  TrackerParams p;
  p.association.gate = GateVariant::mahalanobis;
  // position_std 0.15 -> R_xy = 0.0225 I. A track with P_xy = 0.0175 I has S = 0.04 I
  // (sigma 0.2 m), so the 99 % gate 9.21 is a radius of 0.2 * sqrt(9.21) = 0.607 m.
  Track t = track_at(0, 0, 0.1);
  t.kf.P = Eigen::Matrix<double, 6, 6>::Identity();
  t.kf.P(0, 0) = t.kf.P(2, 2) = 0.0175;
  CHECK(squared_mahalanobis(t, Vec2(0.6, 0.0), p.kalman) == Approx(0.36 / 0.04));  // 9.0
  CHECK(coarse_association({t}, {circle_at(0.6, 0, 0.1)}, 0.1, p).old_to_new[0] == 0);
  CHECK(coarse_association({t}, {circle_at(0.0, 0.62, 0.1)}, 0.1, p).old_to_new[0] == -1);  // 9.61
  // A coasting track's covariance grows: with P_xy = 0.2275 I, S = 0.25 I (sigma 0.5 m) and
  // 1.5 m is in (9.0) while 1.6 m is out (10.24).
  t.kf.P(0, 0) = t.kf.P(2, 2) = 0.2275;
  CHECK(coarse_association({t}, {circle_at(1.5, 0, 0.1)}, 0.1, p).old_to_new[0] == 0);
  CHECK(coarse_association({t}, {circle_at(1.6, 0, 0.1)}, 0.1, p).old_to_new[0] == -1);
  // Correlated x-y uncertainty stretches the gate along the diagonal: S = [0.25 0.2; 0.2 0.25]
  // has det 0.0225; e = (1, 1): (0.25 + 0.25 - 0.4) / 0.0225 = 4.44 (in), e = (1, -1):
  // (0.25 + 0.25 + 0.4) / 0.0225 = 40 (out).
  t.kf.P(0, 2) = t.kf.P(2, 0) = 0.2;
  CHECK(squared_mahalanobis(t, Vec2(1, 1), p.kalman) == Approx(0.1 / 0.0225));
  CHECK(squared_mahalanobis(t, Vec2(1, -1), p.kalman) == Approx(0.9 / 0.0225));
  // A non-positive-definite S never gates in.
  t.kf.P(0, 0) = t.kf.P(2, 2) = -1.0;
  CHECK(std::isinf(squared_mahalanobis(t, Vec2(0, 0), p.kalman)));
}

TEST_CASE("coarse_association: pairs found by x-sorted news are those of testing every pair") {
  // The rule of association.hpp written over every pair (paper, motion and Mahalanobis gates),
  // against coarse_association, which tests only news within position_threshold in x (with the
  // Mahalanobis gate, within its x bound) when there are 16 or more. Crowds of 16 to 60 in a
  // 30 m x 24 m hall; radii 0.05 .. 3.5 m so the radius gate and T_max cut too; with the
  // Mahalanobis gate, position variances 1e-3 .. 10 m^2 and correlations up to +-0.95 (the
  // strongest ones keep the whole position_threshold window).
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> ux(0.0, 30.0), uy(-12.0, 12.0), ur(0.05, 3.5), since(0.0, 2.0);
  std::uniform_real_distribution<double> log_var(-3.0, 1.0), rho(-0.95, 0.95);
  std::uniform_int_distribution<int> count(16, 60);
  constexpr double inf = std::numeric_limits<double>::infinity();
  long pairs = 0;
  for (int scene = 0; scene < 300; ++scene) {
    TrackerParams params;
    const GateVariant gates[] = {GateVariant::paper, GateVariant::motion_gate, GateVariant::mahalanobis};
    params.association.gate = gates[scene % 3];
    const auto& p = params.association;
    std::vector<Track> olds;
    std::vector<Circle> news;
    for (int i = count(rng); i > 0; --i) {
      olds.push_back(track_at(ux(rng), uy(rng), ur(rng), -since(rng)));
      Eigen::Matrix<double, 6, 6>& P = olds.back().kf.P;
      P(0, 0) = std::pow(10.0, log_var(rng));
      P(2, 2) = std::pow(10.0, log_var(rng));
      P(0, 2) = P(2, 0) = rho(rng) * std::sqrt(P(0, 0) * P(2, 2));
    }
    for (int j = count(rng); j > 0; --j) news.push_back(circle_at(ux(rng), uy(rng), ur(rng)));
    const int n_old = static_cast<int>(olds.size()), n_new = static_cast<int>(news.size());
    std::vector<double> cost(static_cast<std::size_t>(n_old * n_new), inf);
    for (int i = 0; i < n_old; ++i)
      for (int j = 0; j < n_new; ++j) {
        const auto& x = olds[static_cast<std::size_t>(i)].kf.x;
        const Circle& c = news[static_cast<std::size_t>(j)];
        const double d_r = std::abs(c.true_radius - x(4));
        const double d_pos = std::hypot(c.center.x() - x(0), c.center.y() - x(2));
        const double motion = p.max_speed * (0.0 - olds[static_cast<std::size_t>(i)].last_hit_stamp) + p.gate_slack;
        const bool mahalanobis = p.gate != GateVariant::mahalanobis ||
                                 squared_mahalanobis(olds[static_cast<std::size_t>(i)], c.center, params.kalman) <= p.innovation_gate;
        if (d_r < p.radius_threshold && d_pos < p.position_threshold && (p.gate != GateVariant::motion_gate || d_pos <= motion) &&
            mahalanobis)
          cost[static_cast<std::size_t>(i * n_new + j)] = std::hypot(d_pos, d_r);
      }
    std::vector<int> old_to_new(static_cast<std::size_t>(n_old), -1), new_to_old(static_cast<std::size_t>(n_new), -1);
    for (int i = 0; i < n_old; ++i)
      for (int j = 0, best = -1; j < n_new; ++j) {
        const double c = cost[static_cast<std::size_t>(i * n_new + j)];
        if (c <= p.t_max && (best < 0 || c < cost[static_cast<std::size_t>(i * n_new + best)])) old_to_new[static_cast<std::size_t>(i)] = best = j;
      }
    for (int j = 0; j < n_new; ++j)
      for (int i = 0, best = -1; i < n_old; ++i) {
        const double c = cost[static_cast<std::size_t>(i * n_new + j)];
        if (c <= p.t_max && (best < 0 || c < cost[static_cast<std::size_t>(best * n_new + j)])) new_to_old[static_cast<std::size_t>(j)] = best = i;
      }
    const CoarseAssociation a = coarse_association(olds, news, 0.0, params);
    CAPTURE(scene);
    REQUIRE(a.old_to_new == old_to_new);
    REQUIRE(a.new_to_old == new_to_old);
    std::size_t k = 0;
    for (int i = 0; i < n_old; ++i)
      for (int j = 0; j < n_new; ++j) {
        if (old_to_new[static_cast<std::size_t>(i)] != j && new_to_old[static_cast<std::size_t>(j)] != i) continue;
        REQUIRE(k < a.m_r.size());
        CHECK(a.m_r[k].old_index == i);
        CHECK(a.m_r[k].new_index == j);
        CHECK(a.m_r[k].distance == cost[static_cast<std::size_t>(i * n_new + j)]);  // bit for bit
        ++k;
      }
    CHECK(k == a.m_r.size());
    pairs += static_cast<long>(k);
  }
  CHECK(pairs > 2000);  // most scenes had many correspondences
}
