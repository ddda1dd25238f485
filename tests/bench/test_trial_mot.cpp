// Closed-loop CLEAR MOT scoring (bench/trial/trial_mot.hpp): which tracks are scored.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>

#include "bench/trial/trial_mot.hpp"

using namespace sidestep;
using planner::Vec2;

namespace {

/// A 180-degree scan from the origin facing +x, 1-degree beams, 5 m range, all beams without
/// a return except those listed (beam index, range).
Scan open_scan(std::initializer_list<std::pair<int, double>> returns) {
  Scan s;
  s.angle_min = -std::numbers::pi / 2;
  s.angle_increment = std::numbers::pi / 180;
  s.range_min = 0.02;
  s.range_max = 5.0;
  s.ranges.assign(181, std::numeric_limits<double>::infinity());
  for (const auto& [i, r] : returns) s.ranges[static_cast<std::size_t>(i)] = r;
  return s;
}

planner::ObstacleSet one_dynamic_track(Vec2 center) {
  planner::ObstacleSet set;
  planner::CircleObstacle c;
  c.center = center;
  c.velocity = Vec2(-1.0, 0.0);
  c.radius = 0.3;
  c.true_radius = 0.2;
  c.dynamic = true;
  c.id = 4;
  set.circles.push_back(c);
  return set;
}

}  // namespace

TEST_CASE("trial_mot scores a dynamic track where the scan looked and nothing moves as a false positive") {
  // No movers. A track at (3, 0): beam 90 looks along +x and has no return within 5 m, so the
  // scan saw that place empty: a false positive and a phantom.
  bench::TrialMotScorer scorer;
  scorer.add_frame(open_scan({}), {}, one_dynamic_track(Vec2(3.0, 0.0)));
  CHECK(scorer.result().false_positives == 1);
  CHECK(scorer.phantom_dynamic_per_scan() == 1.0);
}

TEST_CASE("trial_mot does not score a track beyond range, behind an occluder or out of view, but counts it a phantom") {
  // (6, 0): its near side 6 - 0.2 - 0.05 = 5.75 m lies beyond range_max 5. (3, 0) behind a
  // return at 1 m on beams 85..95 (the track spans +-3.8 degrees at 3 m). (-3, 0): behind the
  // 180-degree view. None can be confirmed or refuted; each is still a dynamic track near no mover.
  std::initializer_list<std::pair<int, double>> wall = {{85, 1.0}, {86, 1.0}, {87, 1.0}, {88, 1.0}, {89, 1.0}, {90, 1.0},
                                                        {91, 1.0}, {92, 1.0}, {93, 1.0}, {94, 1.0}, {95, 1.0}};
  bench::TrialMotScorer scorer;
  scorer.add_frame(open_scan({}), {}, one_dynamic_track(Vec2(6.0, 0.0)));
  scorer.add_frame(open_scan(wall), {}, one_dynamic_track(Vec2(3.0, 0.0)));
  scorer.add_frame(open_scan({}), {}, one_dynamic_track(Vec2(-3.0, 0.0)));
  CHECK(scorer.result().false_positives == 0);
  CHECK(scorer.phantom_dynamic_per_scan() == 1.0);
  // The same place with a return behind the track's near side (4 m) was observed: scored.
  bench::TrialMotScorer seen;
  seen.add_frame(open_scan({{90, 4.0}}), {}, one_dynamic_track(Vec2(3.0, 0.0)));
  CHECK(seen.result().false_positives == 1);
}

TEST_CASE("trial_mot matches a track to a mover the scan saw") {
  // A 0.2 m cylinder at (3, 0) moving -x at 1 m/s; beams 87..93 hit its front at about 2.8 m.
  sim::AgentTruth mover;
  mover.id = 0;
  mover.kind = sim::AgentKind::cylinder;
  mover.position = Vec2(3.0, 0.0);
  mover.velocity = Vec2(-1.0, 0.0);
  mover.radius = 0.2;
  Scan s = open_scan({});
  for (int i = 87; i <= 93; ++i) {
    const double a = s.angle(static_cast<std::size_t>(i));
    // Range to the disc along bearing a: 3 cos a - sqrt(0.04 - 9 sin^2 a).
    s.ranges[static_cast<std::size_t>(i)] = 3.0 * std::cos(a) - std::sqrt(0.04 - 9.0 * std::sin(a) * std::sin(a));
  }
  bench::TrialMotScorer scorer;
  scorer.add_frame(s, {mover}, one_dynamic_track(Vec2(3.1, 0.0)));
  const bench::TrialMot m = scorer.result();
  CHECK(m.gt_objects == 1);
  CHECK(m.matches == 1);
  CHECK(m.false_positives == 0);
  CHECK(m.mota == 1.0);
  CHECK(scorer.phantom_dynamic_per_scan() == 0.0);
}
