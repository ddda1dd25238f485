#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "tracker/preprocess.hpp"

using namespace sidestep;

TEST_CASE("range_filter: NaN, inf, below range_min and above range_max become 0") {
  Scan s;
  s.range_min = 0.1;
  s.range_max = 10.0;
  const double inf = std::numeric_limits<double>::infinity();
  s.ranges = {1.0, std::nan(""), inf, -inf, 0.05, 10.5, 10.0, 0.1, 0.0, -1.0};
  const auto r = tracker::range_filter(s);
  // Kept: 1.0, the limits themselves (10.0 and 0.1 are inside [range_min, range_max]).
  const std::vector<double> expected{1.0, 0, 0, 0, 0, 0, 10.0, 0.1, 0, 0};
  REQUIRE(r == expected);
}

TEST_CASE("range_filter: an empty scan gives an empty row") {
  Scan s;
  REQUIRE(tracker::range_filter(s).empty());
}
