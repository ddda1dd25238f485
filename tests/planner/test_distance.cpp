// Tests of planner/distance: polygon_offset against distance_to_polygon, and which polygons
// have a 1-Lipschitz distance (the TEB skips their far links on that property).
#include <catch2/catch.hpp>

#include <cstring>
#include <vector>

#include "planner/distance.hpp"

using namespace sidestep::planner;

TEST_CASE("polygon_offset gives the bits of distance_to_polygon, the gradient on demand") {
  // Unit square CCW: (2, 0.5) is 1 m right of the edge x = 1 (gradient (1, 0)); (0.5, 0.4)
  // is inside, 0.4 m above the edge y = 0 (distance -0.4, gradient (0, -1) outward).
  const std::vector<Vec2> square{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  for (const Vec2& p : {Vec2(2.0, 0.5), Vec2(0.5, 0.4), Vec2(-3.0, 7.0)}) {
    const PointDistance full = distance_to_polygon(p, square);
    const ObstacleOffset lazy = polygon_offset(p, square);
    const double d = lazy.distance();
    const Vec2 g = lazy.gradient();
    CHECK(std::memcmp(&d, &full.distance, sizeof d) == 0);
    CHECK(std::memcmp(g.data(), full.gradient.data(), sizeof(double) * 2) == 0);
  }
  CHECK(polygon_offset(Vec2(2.0, 0.5), square).distance() == 1.0);
  CHECK(polygon_offset(Vec2(0.5, 0.4), square).distance() == Approx(-0.4));
}

TEST_CASE("polygon_distance_is_lipschitz: convex CCW polygons of some width, points and segments") {
  const double w = 1e-6;
  CHECK(polygon_distance_is_lipschitz({}, w));
  CHECK(polygon_distance_is_lipschitz({{1.0, 2.0}}, w));
  CHECK(polygon_distance_is_lipschitz({{0.0, 0.0}, {3.0, 0.0}}, w));
  CHECK(polygon_distance_is_lipschitz({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}, w));
  // A collinear vertex on an edge still bounds a convex square.
  CHECK(polygon_distance_is_lipschitz({{0.0, 0.0}, {0.5, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}, w));
  // Clockwise: "inside" (left of every edge) is empty, and the sign rule misreads the square.
  CHECK_FALSE(polygon_distance_is_lipschitz({{0.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}, {1.0, 0.0}}, w));
  // Non-convex (a dent at (0.5, 0.2)): (1, 0) is right of the edge (0, 0) -> (0.5, 0.2).
  CHECK_FALSE(polygon_distance_is_lipschitz({{0.0, 0.0}, {0.5, 0.2}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}, w));
  // A pentagram (a regular pentagon's vertices taken every second one) turns left only.
  CHECK_FALSE(polygon_distance_is_lipschitz(
      {{1.0, 0.0}, {-0.809, 0.588}, {0.309, -0.951}, {0.309, 0.951}, {-0.809, -0.588}}, w));
  // Zero width: three collinear vertices; a sliver 1e-9 m wide across a 1 m edge.
  CHECK_FALSE(polygon_distance_is_lipschitz({{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}}, w));
  CHECK_FALSE(polygon_distance_is_lipschitz({{0.0, 0.0}, {1.0, 0.0}, {0.5, 1e-9}}, w));
  CHECK(polygon_distance_is_lipschitz({{0.0, 0.0}, {1.0, 0.0}, {0.5, 1e-3}}, w));
}
