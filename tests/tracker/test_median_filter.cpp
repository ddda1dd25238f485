#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

#include "tests/skip.hpp"
#include "tracker/preprocess.hpp"

using sidestep::tracker::cpu_supports;
using sidestep::tracker::Isa;
using sidestep::tracker::median_filter;

TEST_CASE("median_filter: 3x3 median of eq. (2) over scans t-1, t, t+1") {
  const std::vector<double> a{1, 2, 3, 4}, b{5, 6, 7, 8}, c{9, 10, 11, 12};
  const auto m = median_filter(&a, b, &c);
  // Beam 1: {1,2,3,5,6,7,9,10,11} -> 6. Beam 2: {2,3,4,6,7,8,10,11,12} -> 7.
  // Beam 0 (edge, 6 entries {1,2,5,6,9,10}, lower middle): 5. Beam 3: {3,4,7,8,11,12} -> 7.
  REQUIRE(m == std::vector<double>{5, 6, 7, 7});
}

TEST_CASE("median_filter: a single outlier is removed, a step edge is kept") {
  const std::vector<double> row{2, 2, 2, 9, 2, 2, 5, 5, 5};
  const auto m = median_filter(&row, row, &row);
  // Beam 3 sees {2,9,2} x3 -> median 2. The 2->5 step: beam 5 sees {2,2,5}x3 -> 2, beam 6 {2,5,5} -> 5.
  REQUIRE(m == std::vector<double>{2, 2, 2, 2, 2, 2, 5, 5, 5});
}

TEST_CASE("median_filter: invalid neighbours vote, majority valid gives the median of the valid") {
  const std::vector<double> prev{0, 3, 0}, cur{0, 4, 5}, next{0, 0, 6};
  const auto m = median_filter(&prev, cur, &next);
  // Beam 0: entries {0,3,0,4,0,0}: 2 valid of 6, not a majority -> 0.
  // Beam 1: {0,3,0, 0,4,5, 0,0,6}: 4 valid of 9 -> 0.
  // Beam 2: {3,0, 4,5, 0,6}: 4 valid of 6 -> valid {3,4,5,6}, lower middle 4.
  REQUIRE(m == std::vector<double>{0, 0, 4});
}

TEST_CASE("median_filter: missing rows (start of a sequence) and the causal order") {
  const std::vector<double> a{1, 1, 1}, b{2, 2, 2}, c{3, 3, 3};
  // No previous scan: 6 entries {2,2,2,3,3,3} in the middle -> lower middle 2.
  REQUIRE(median_filter(nullptr, b, &c)[1] == 2);
  // The median is symmetric in its rows: causal (t-2, t-1, t) is the same call.
  REQUIRE(median_filter(&a, b, &c) == median_filter(&c, a, &b));
  // One row only: the 1x3 spatial median.
  REQUIRE(median_filter(nullptr, std::vector<double>{1, 7, 3}, nullptr) == std::vector<double>{1, 3, 3});
}

TEST_CASE("median_filter: a single beam and an empty row") {
  const std::vector<double> one{4.0};
  REQUIRE(median_filter(&one, one, &one) == std::vector<double>{4.0});
  REQUIRE(median_filter(nullptr, std::vector<double>{}, nullptr).empty());
}

TEST_CASE("median_filter: fast path equals the brute-force median on random rows") {
  // Deterministic pseudo-random rows (LCG), all valid, so every interior beam takes the fast path.
  std::uint64_t state = 12345;
  const auto next_value = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return 0.5 + static_cast<double>(state >> 40) / static_cast<double>(1ULL << 24);
  };
  std::vector<double> a(50), b(50), c(50);
  for (std::size_t i = 0; i < 50; ++i) {
    a[i] = next_value();
    b[i] = next_value();
    c[i] = next_value();
  }
  const auto m = median_filter(&a, b, &c);
  for (std::size_t i = 1; i + 1 < 50; ++i) {
    std::vector<double> v{a[i - 1], a[i], a[i + 1], b[i - 1], b[i], b[i + 1], c[i - 1], c[i], c[i + 1]};
    std::sort(v.begin(), v.end());
    REQUIRE(m[i] == v[4]);
  }
}

TEST_CASE("median_filter: the one-row (spatial) median equals the majority rule on random rows with gaps") {
  // Entries are valid (> 0, +inf included) or invalid (0, negative, NaN). Per interior beam,
  // with v valid of the 3: v = 3 gives the middle one, v = 2 the smaller, v <= 1 gives 0.
  std::uint64_t state = 987;
  const auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return state >> 33;
  };
  const double kinds[] = {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
  std::vector<double> row(400);
  for (double& r : row) {
    const auto k = next() % 8;
    r = k < 4 ? kinds[k] : 0.1 + static_cast<double>(next() % 1000) / 100.0;  // repeats make ties
  }
  const auto m = median_filter(nullptr, row, nullptr);
  for (std::size_t i = 1; i + 1 < row.size(); ++i) {
    std::vector<double> valid;
    for (std::size_t j = i - 1; j <= i + 1; ++j)
      if (row[j] > 0.0) valid.push_back(row[j]);
    std::sort(valid.begin(), valid.end());
    const double expected = valid.size() >= 2 ? valid[(valid.size() - 1) / 2] : 0.0;
    REQUIRE(std::bit_cast<std::uint64_t>(m[i]) == std::bit_cast<std::uint64_t>(expected));
  }
}

TEST_CASE("median_filter: the one-row (spatial) median's AVX2 build gives the baseline build's bits") {
  // Random rows of every length up to 40 (the vector loops' tails) with invalid entries (0,
  // negative, NaN), +inf and ties: each output bit pattern equal.
  if (!cpu_supports(Isa::avx2)) SIDESTEP_SKIP("this CPU has no AVX2");
  std::uint64_t state = 31;
  const auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return state >> 33;
  };
  const double kinds[] = {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
  std::vector<double> baseline, avx2, columns;
  for (std::size_t n = 0; n <= 40; ++n) {
    std::vector<double> row(n);
    for (double& r : row) {
      const auto k = next() % 8;
      r = k < 4 ? kinds[k] : 0.1 + static_cast<double>(next() % 1000) / 100.0;
    }
    median_filter(nullptr, row, nullptr, baseline, columns, Isa::baseline);
    median_filter(nullptr, row, nullptr, avx2, columns, Isa::avx2);
    REQUIRE(avx2.size() == n);
    for (std::size_t i = 0; i < n; ++i)
      REQUIRE(std::bit_cast<std::uint64_t>(avx2[i]) == std::bit_cast<std::uint64_t>(baseline[i]));
  }
}
