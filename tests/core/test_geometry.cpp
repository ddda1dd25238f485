#include <catch2/catch.hpp>

#include "core/geometry.hpp"

using sidestep::Vec2;

TEST_CASE("distance_to_segment: perpendicular foot inside, nearest end outside, a point segment") {
  const Vec2 a(0.0, 0.0), b(4.0, 0.0);
  CHECK(sidestep::distance_to_segment(Vec2(1.0, 3.0), a, b) == Approx(3.0));  // foot (1, 0)
  CHECK(sidestep::distance_to_segment(Vec2(7.0, 4.0), a, b) == Approx(5.0));  // nearest b: (3, 4)
  CHECK(sidestep::distance_to_segment(Vec2(-3.0, -4.0), a, b) == Approx(5.0));  // nearest a
  CHECK(sidestep::distance_to_segment(Vec2(3.0, 4.0), a, a) == Approx(5.0));  // zero length: |p - a|
  const Vec2 foot = sidestep::closest_point_on_segment(Vec2(2.0, -1.0), a, b);
  CHECK(foot.x() == Approx(2.0));
  CHECK(foot.y() == Approx(0.0).margin(1e-15));
}
