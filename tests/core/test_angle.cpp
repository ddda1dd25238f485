#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/angle.hpp"

using sidestep::wrap_angle;

TEST_CASE("wrap_angle: an angle inside the half-open range is unchanged, one outside moves by whole turns") {
  constexpr double kPi = std::numbers::pi;
  CHECK(wrap_angle(0.5) == 0.5);    // inside: returned bit for bit
  CHECK(wrap_angle(-3.0) == -3.0);
  CHECK(wrap_angle(kPi) == kPi);    // +pi belongs to the range
  CHECK(wrap_angle(-kPi) == kPi);   // -pi does not: it maps to +pi
  // 3 pi/2 - 2 pi = -pi/2; -3 pi/2 + 2 pi = pi/2; 7.5 - 2 pi = 1.2168147.
  CHECK(wrap_angle(1.5 * kPi) == Approx(-0.5 * kPi));
  CHECK(wrap_angle(-1.5 * kPi) == Approx(0.5 * kPi));
  CHECK(wrap_angle(7.5) == Approx(1.2168147));
}
