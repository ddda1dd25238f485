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

TEST_CASE("range_filter: the two-bound test equals 0 < r < inf and range_min <= r <= range_max") {
  // Every pair of special and ordinary values as reading and as either limit (NaN, +-inf,
  // +-0, the least positive double, negatives): the rule as the III-A-1 text states it.
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> values{std::nan(""), inf, -inf, 0.0, -0.0, std::numeric_limits<double>::denorm_min(),
                                   std::numeric_limits<double>::max(), -1.0, 0.05, 0.1, 1.0, 10.0, 10.5};
  Scan s;
  s.ranges = values;
  for (const double lo : values)
    for (const double hi : values) {
      s.range_min = lo;
      s.range_max = hi;
      const std::vector<double> r = tracker::range_filter(s);
      for (std::size_t i = 0; i < values.size(); ++i) {
        const double v = values[i];
        const bool valid = v > 0.0 && v < inf && v >= lo && v <= hi;
        INFO("reading " << v << ", limits " << lo << " .. " << hi);
        CHECK(std::signbit(r[i]) == std::signbit(valid ? v : 0.0));
        CHECK((r[i] == (valid ? v : 0.0)));
      }
    }
}
