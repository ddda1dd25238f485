// Tests of the trial's global planner provider and the known-map cache its trials share.
#include <catch2/catch.hpp>

#include "bench/trial/global_path.hpp"
#include "tests/planner/grid_fixtures.hpp"

using namespace sidestep;
using planner::Vec2;

namespace {
/// tests/planner's walled 10 m x 6 m box with a wall at x = 5 m from y = 0 to 4 m.
planner::OccupancyGrid walled_map() {
  planner::OccupancyGrid g = testing::bordered_box_map();
  for (int iy = 0; iy < 80; ++iy) g.occupied[static_cast<std::size_t>(iy) * g.width + 100] = 1;
  return g;
}

/// The paths a provider gives from (2, 1) to (8, 1): one replan on the known map, then one
/// each after scans that see a post at (3.5, 2.5) and then at (6.5, 5).
std::vector<std::vector<Vec2>> replans(bench::KnownMapCache* cache) {
  bench::GlobalPathProvider provider(walled_map(), 0.2, bench::GlobalPathParams{}, planner::GlobalPlannerParams{}, cache);
  std::vector<std::vector<Vec2>> out;
  const Vec2 goal(8.0, 1.0);
  out.push_back(provider.path(0, {2.0, 1.0}, goal));
  provider.observe({2.0, 1.0}, {{3.5, 2.5}, {3.55, 2.5}, {3.5, 2.55}});
  out.push_back(provider.path(10, {2.2, 1.2}, goal));
  provider.observe({2.2, 1.2}, {{6.5, 5.0}, {6.55, 5.0}});
  out.push_back(provider.path(20, {2.4, 1.5}, goal));
  return out;
}
}  // namespace

TEST_CASE("global_path trials sharing a known-map cache plan as trials with their own") {
  // The cache lends each trial a planner to mark sensed cells on and reuses it for the next
  // trial once it is back (set_sensed_cells({}) restores the known map): the second and
  // third trials here get the first one's planner, and every path keeps every bit.
  const auto alone = replans(nullptr);
  REQUIRE(alone.size() == 3);
  REQUIRE(alone[0].size() > 2);
  CHECK(alone[1] != alone[0]);  // the sensed post moved the path: the lent planner's cells matter
  bench::KnownMapCache cache;
  for (int trial = 0; trial < 3; ++trial) {
    INFO("trial " << trial);
    CHECK(replans(&cache) == alone);
  }
}

TEST_CASE("global_path the cache lends a new planner while the first is still out") {
  // Two trials at once (two threads of one experiment) each get a planner of their own.
  bench::KnownMapCache cache;
  const planner::OccupancyGrid map = walled_map();
  auto a = cache.lend_planner(map, planner::GlobalPlannerParams{});
  auto b = cache.lend_planner(map, planner::GlobalPlannerParams{});
  CHECK(a.get() != b.get());
  planner::GlobalPlanner* first = a.get();
  a.reset();
  auto c = cache.lend_planner(map, planner::GlobalPlannerParams{});
  CHECK(c.get() == first);  // the returned one, not a third copy
}
