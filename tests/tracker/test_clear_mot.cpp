#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "tracker/clear_mot.hpp"
#include "tracker/hungarian.hpp"

using namespace sidestep::tracker;

namespace {
MotObject obj(std::int64_t id, double x, double y, double vx = 0, double vy = 0) {
  MotObject o;
  o.id = id;
  o.x = x;
  o.y = y;
  o.vx = vx;
  o.vy = vy;
  return o;
}
}  // namespace

TEST_CASE("clear_mot: hungarian_assign finds the minimum-cost assignment") {
  // 3 x 3. Greedy takes (0,0) = 1 and ends at 1 + 8 + 4 = 13; the optimum is
  // (0,1) = 2, (1,0) = 3, (2,2) = 4: total 9.
  const std::vector<double> c{1, 2, 9,   //
                              3, 8, 9,   //
                              9, 7, 4};
  CHECK(hungarian_assign(c, 3, 3) == std::vector<int>{1, 0, 2});
  // Wide 2 x 3: rows take columns 2 and 0.
  CHECK(hungarian_assign({5, 9, 1, 2, 8, 7}, 2, 3) == std::vector<int>{2, 0});
  // Tall 3 x 2: row 1 stays unassigned.
  CHECK(hungarian_assign({1, 9, 5, 5, 9, 1}, 3, 2) == std::vector<int>{0, -1, 1});
  CHECK(hungarian_assign({}, 0, 0).empty());
}

TEST_CASE("clear_mot: perfect tracking gives MOTA 1 and MOTP 0") {
  ClearMot m;
  for (int f = 0; f < 5; ++f) m.add_frame({obj(1, f, 0), obj(2, 0, f)}, {obj(10, f, 0), obj(20, 0, f)});
  const auto s = m.summary();
  CHECK(s.gt_objects == 10);
  CHECK(s.matches == 10);
  CHECK(s.mota == 1.0);
  CHECK(s.motp == 0.0);
}

TEST_CASE("clear_mot: misses, false positives, the 0.75 m gate and MOTA") {
  ClearMot m;
  // Frame 1: gt 1 matched at 0.3 m; gt 2 has a hypothesis 0.8 m away: a miss and a false positive.
  m.add_frame({obj(1, 0, 0), obj(2, 5, 0)}, {obj(10, 0.3, 0), obj(20, 5.8, 0)});
  // Frame 2: nothing hypothesised: two misses.
  m.add_frame({obj(1, 0, 0), obj(2, 5, 0)}, {});
  const auto s = m.summary();
  // gt 4, misses 3, fp 1, idsw 0: MOTA = 1 - 4 / 4 = 0. MOTP = 0.3.
  CHECK(s.gt_objects == 4);
  CHECK(s.misses == 3);
  CHECK(s.false_positives == 1);
  CHECK(s.id_switches == 0);
  CHECK(s.mota == Approx(0.0));
  CHECK(s.motp == Approx(0.3));
}

TEST_CASE("clear_mot: last frame's matches are kept within the gate, a new id is a switch") {
  ClearMot m;
  m.add_frame({obj(1, 0, 0)}, {obj(10, 0, 0)});
  // Hypothesis 11 is nearer, but 10 is still within 0.75 m: keep 10, 11 is a false positive.
  m.add_frame({obj(1, 0, 0)}, {obj(10, 0.5, 0), obj(11, 0.0, 0)});
  auto s = m.summary();
  CHECK(s.id_switches == 0);
  CHECK(s.false_positives == 1);
  // Hypothesis 10 leaves; 11 takes over: one id switch.
  m.add_frame({obj(1, 0, 0)}, {obj(11, 0.1, 0)});
  s = m.summary();
  CHECK(s.id_switches == 1);
  // gt 3, misses 0, fp 1, idsw 1: MOTA = 1 - 2/3.
  CHECK(s.mota == Approx(1.0 / 3.0));
}

TEST_CASE("clear_mot: velocity RMSE over matches that ask for it") {
  ClearMot m;
  MotObject h = obj(10, 0, 0, 1.3, 0.4);  // error (0.3, 0.4): 0.5 m/s
  m.add_frame({obj(1, 0, 0, 1, 0)}, {h});
  h.score_velocity = false;
  h.vx = 99;
  m.add_frame({obj(1, 0, 0, 1, 0)}, {h});  // not counted
  const auto s = m.summary();
  CHECK(s.velocity_samples == 1);
  CHECK(s.velocity_rmse == Approx(0.5));
  CHECK(rms_norm({0.3, 0.0}, {0.4, 0.0}) == Approx(std::sqrt(0.25 / 2)));
  CHECK(rms_norm({}, {}) == 0.0);
}

TEST_CASE("clear_mot: gated_assign solves each gated cluster, as the global Hungarian does") {
  constexpr double forbidden = 1e6;
  // Two clusters: rows {0, 1} x columns {0, 1}, row 2 x column 2; row 3 has no allowed pair.
  // Cluster 1: (0,0) + (1,1) = 0.5 + 0.5 = 1.0 beats (0,1) + (1,0) = 0.1 + 1.2 = 1.3.
  const double F = forbidden;
  const std::vector<double> c{0.5, 0.1, F,    //
                              1.2, 0.5, F,    //
                              F,   F,   0.3,  //
                              F,   F,   F};
  CHECK(gated_assign(c, 4, 3, forbidden) == std::vector<int>{0, 1, 2, -1});
  CHECK(gated_assign({}, 0, 0, forbidden).empty());
  CHECK(gated_assign({F, F}, 1, 2, forbidden) == std::vector<int>{-1});

  // Random gated matrices (objects in a 4 m square, 0.75 m gate: clusters of every size):
  // the clusters' assignment is the global one with its forbidden pairs dropped.
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(0.0, 4.0);
  std::uniform_int_distribution<int> size(0, 14);
  int clustered = 0;  // matrices with two or more allowed pairs assigned
  for (int trial = 0; trial < 2000; ++trial) {
    const int rows = size(rng), cols = size(rng);
    std::vector<double> rx(static_cast<std::size_t>(rows)), ry(rx.size()), cx(static_cast<std::size_t>(cols)), cy(cx.size());
    for (double& v : rx) v = u(rng);
    for (double& v : ry) v = u(rng);
    for (double& v : cx) v = u(rng);
    for (double& v : cy) v = u(rng);
    std::vector<double> cost(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) {
        const double d = std::hypot(rx[static_cast<std::size_t>(i)] - cx[static_cast<std::size_t>(j)],
                                    ry[static_cast<std::size_t>(i)] - cy[static_cast<std::size_t>(j)]);
        cost[static_cast<std::size_t>(i) * cols + j] = d <= 0.75 ? d : forbidden;
      }
    std::vector<int> global = hungarian_assign(cost, rows, cols);
    for (int i = 0; i < rows; ++i) {
      int& j = global[static_cast<std::size_t>(i)];
      if (j >= 0 && cost[static_cast<std::size_t>(i) * cols + j] >= forbidden) j = -1;
    }
    const std::vector<int> per_cluster = gated_assign(cost, rows, cols, forbidden);
    CAPTURE(trial, rows, cols);
    REQUIRE(per_cluster == global);
    int assigned = 0;
    for (int j : per_cluster) assigned += j >= 0;
    clustered += assigned >= 2 ? 1 : 0;
  }
  CHECK(clustered > 500);  // the comparison covered many multi-pair cases
}
