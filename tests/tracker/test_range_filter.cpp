#include <catch2/catch.hpp>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "tests/skip.hpp"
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

TEST_CASE("range_filter: the AVX2 build gives the baseline build's bits") {
  // Every length up to 40 (the vector loops' tails) over special and ordinary readings, NaN
  // limits included: each output bit pattern equal.
  if (!tracker::cpu_supports(tracker::Isa::avx2)) SIDESTEP_SKIP("this CPU has no AVX2");
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> kinds{std::nan(""), inf, -inf, 0.0, -0.0, std::numeric_limits<double>::denorm_min(), -1.0,
                                  0.1, 10.0, 10.5, 3.25};
  std::uint64_t state = 5;
  Scan s;
  std::vector<double> baseline, avx2;
  for (const double range_max : {10.0, std::nan("")}) {
    s.range_min = 0.1;
    s.range_max = range_max;
    for (std::size_t n = 0; n <= 40; ++n) {
      s.ranges.resize(n);
      for (double& r : s.ranges) {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        r = kinds[(state >> 33) % kinds.size()];
      }
      tracker::range_filter(s, baseline, tracker::Isa::baseline);
      tracker::range_filter(s, avx2, tracker::Isa::avx2);
      REQUIRE(avx2.size() == n);
      for (std::size_t i = 0; i < n; ++i)
        REQUIRE(std::bit_cast<std::uint64_t>(avx2[i]) == std::bit_cast<std::uint64_t>(baseline[i]));
    }
  }
}
