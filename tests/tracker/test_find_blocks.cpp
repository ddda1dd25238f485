#include <catch2/catch.hpp>

#include "tracker/preprocess.hpp"

using namespace sidestep::tracker;

TEST_CASE("find_blocks: maximal runs of valid beams with their points") {
  const BeamTable beams = make_beam_table(0.0, 0.1, 8);
  const std::vector<double> r{0, 1, 2, 0, 0, 3, 0, 4};
  const auto blocks = find_blocks(r, beams);
  // Runs: beams 1-2, 5, 7 (R_{i-1} = 0 and R_i != 0 starts a block; Fig. 2(a)).
  REQUIRE(blocks.size() == 3);
  REQUIRE(blocks[0].first_beam == 1);
  REQUIRE(blocks[0].last_beam == 2);
  REQUIRE(blocks[0].points.size() == 2);
  REQUIRE(blocks[1].first_beam == 5);
  REQUIRE(blocks[2].last_beam == 7);
  // Beam 2: angle 0.2 rad, range 2 -> (2 cos 0.2, 2 sin 0.2) = (1.96013, 0.39734).
  CHECK(blocks[0].points[1].p.x() == Approx(1.960133));
  CHECK(blocks[0].points[1].p.y() == Approx(0.397339));
}

TEST_CASE("find_blocks: every range invalid gives no block, all valid gives one") {
  const BeamTable beams = make_beam_table(-1.0, 0.01, 5);
  REQUIRE(find_blocks(std::vector<double>(5, 0.0), beams).empty());
  const auto one = find_blocks(std::vector<double>(5, 1.0), beams);
  REQUIRE(one.size() == 1);
  REQUIRE(one[0].points.size() == 5);
}
