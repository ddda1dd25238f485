// Stage: frame_renderer (OSMesa top-down view of one FrameSnapshot).
#include <catch2/catch.hpp>

#include <map>
#include <tuple>

#include "bench/render/digit_font.hpp"
#include "tests/render/scene_fixtures.hpp"

namespace sidestep::render {
namespace {

long count_pixels(const FrameRenderer& r, const Rgba& c) {
  long n = 0;
  for (int y = 0; y < r.height(); ++y)
    for (int x = 0; x < r.width(); ++x) n += r.pixel(x, y) == c ? 1 : 0;
  return n;
}

}  // namespace

TEST_CASE("frame_renderer maps world points to pixels with row 0 at the top") {
  FrameRenderer r(testing::small_view_options());
  const bench::MapView map = testing::wall_map();
  r.render(testing::wall_and_robot_scene(map));
  // x = 3.05 -> column floor(30.5) = 30; y = 5.05 -> 50.5 px from the bottom -> row
  // 100 - 1 - 50 = 49 from the top.
  const auto p = r.world_to_pixel(Vec2(3.05, 5.05));
  REQUIRE(p.has_value());
  CHECK(p->first == 30);
  CHECK(p->second == 49);
  CHECK_FALSE(r.world_to_pixel(Vec2(-0.01, 5.0)).has_value());
  CHECK_FALSE(r.world_to_pixel(Vec2(5.0, 10.0)).has_value());
}

TEST_CASE("frame_renderer draws the wall, the robot and background elsewhere") {
  FrameRenderer r(testing::small_view_options());
  const bench::MapView map = testing::wall_map();
  r.render(testing::wall_and_robot_scene(map));
  // The wall runs through pixel centres of row 49 (y = 5.05), 3 px wide: rows 48..50.
  for (double x : {1.55, 3.05, 5.05, 8.45}) {
    const auto p = r.world_to_pixel(Vec2(x, 5.05));
    REQUIRE(p);
    CHECK(r.pixel(p->first, p->second) == colors::wall);
  }
  // Robot centre (7.05, 2.05) -> pixel (70, 79): the fill, not the heading tick, which
  // starts 0.4 r = 0.2 m (2 px) ahead of the centre.
  const auto c = r.world_to_pixel(Vec2(7.05, 2.05));
  REQUIRE(c);
  CHECK(c->first == 70);
  CHECK(c->second == 79);
  CHECK(r.pixel(c->first, c->second) == colors::robot);
  // Behind the centre (heading 0 points +x) the disc is plain fill too.
  const auto behind = r.world_to_pixel(Vec2(6.75, 2.05));
  REQUIRE(behind);
  CHECK(r.pixel(behind->first, behind->second) == colors::robot);
  // The heading tick from x = 7.25 to 7.55 on y = 2.05: pixel at x = 7.45.
  const auto tick = r.world_to_pixel(Vec2(7.45, 2.05));
  REQUIRE(tick);
  CHECK(r.pixel(tick->first, tick->second) == colors::robot_heading);
  // Far (> 1 m) from both the wall and the robot, every sampled pixel is background.
  for (int y = 0; y < 100; y += 3) {
    for (int x = 0; x < 100; x += 3) {
      const double wx = 0.1 * x + 0.05, wy = 10.0 - 0.1 * y - 0.05;
      const bool near_wall = std::abs(wy - 5.05) < 1.0 && wx > 0.0 && wx < 10.0;
      const bool near_robot = std::hypot(wx - 7.05, wy - 2.05) < 1.0;
      if (near_wall || near_robot) continue;
      INFO("pixel " << x << "," << y);
      CHECK(r.pixel(x, y) == colors::background);
    }
  }
}

TEST_CASE("frame_renderer reuses its context and buffer across frames") {
  FrameRenderer r(testing::small_view_options());
  const bench::MapView map = testing::wall_map();
  bench::FrameSnapshot s = testing::wall_and_robot_scene(map);
  r.render(s);
  const auto* data = r.rgba().data();
  // Move the robot: its old centre becomes background, the new one robot colour.
  s.robot_pose = Pose2{2.05, 8.05, 1.0};
  r.render(s);
  CHECK(r.rgba().data() == data);
  CHECK(r.frames_rendered() == 2);
  CHECK(r.pixel(70, 79) == colors::background);
  CHECK(r.pixel(20, 19) == colors::robot);  // (2.05, 8.05) -> col 20, row 99 - 80 = 19
}

TEST_CASE("frame_renderer colours tracks dynamic versus static and writes the id") {
  const bench::MapView map = testing::wall_map();
  bench::FrameSnapshot s = testing::wall_and_robot_scene(map);
  planner::CircleObstacle track;
  track.center = Vec2(3.0, 8.0);
  track.radius = 0.6;
  track.true_radius = 0.3;
  track.velocity = Vec2(1.0, 0.0);
  track.id = 7;
  SECTION("dynamic") {
    track.dynamic = true;
    s.perceived.circles = {track};
    FrameRenderer r(testing::small_view_options());
    r.render(s);
    CHECK(count_pixels(r, colors::track_dynamic) > 0);
    CHECK(count_pixels(r, colors::track_static) == 0);
    // The arrow: from (3, 8) to (4, 8); a pixel on it past the outer ring (x = 3.75).
    const auto a = r.world_to_pixel(Vec2(3.75, 8.0));
    REQUIRE(a);
    CHECK(r.pixel(a->first, a->second) == colors::track_dynamic);
    // Id "7": the glyph lights 3 + 1 + 1 + 1 + 1 = 7 cells of 2 x 2 px = 28 label pixels,
    // drawn last among the track's marks; nothing else uses the label colour here.
    CHECK(count_pixels(r, colors::track_label) == 28);
  }
  SECTION("static") {
    track.dynamic = false;
    s.perceived.circles = {track};
    FrameRenderer r(testing::small_view_options());
    r.render(s);
    CHECK(count_pixels(r, colors::track_static) > 0);
    CHECK(count_pixels(r, colors::track_dynamic) == 0);
  }
}

TEST_CASE("frame_renderer draws a realistic snapshot with every layer") {
  const bench::MapView map = testing::wall_map();
  bench::FrameSnapshot s = testing::wall_and_robot_scene(map);
  Scan scan;
  scan.angle_min = -1.0;
  scan.angle_increment = 0.01;
  scan.range_min = 0.05;
  scan.range_max = 20.0;
  scan.ranges.assign(201, 2.0);
  scan.ranges[5] = std::numeric_limits<double>::quiet_NaN();
  scan.ranges[6] = std::numeric_limits<double>::infinity();
  scan.sensor_pose = Pose2{7.05, 2.05, 1.57};
  s.scan = &scan;
  bench::AgentView person;
  person.kind = "person";
  person.position = Vec2(2.0, 2.0);
  person.radius = 0.4;
  person.legs = {{Vec2(1.85, 2.0), 0.13}, {Vec2(2.15, 2.0), 0.13}};
  s.agents = {person};
  s.local_plan = {{Vec2(7.05, 2.05), 1.57, 0.0}, {Vec2(7.05, 2.6), 1.57, 0.5},
                  {Vec2(7.05, 3.2), 1.57, 1.0}};
  s.global_path = {Vec2(7.05, 2.05), Vec2(7.05, 9.0)};
  const std::vector<Vec2> trail = {Vec2(8.0, 1.0), Vec2(7.05, 2.05)};
  s.robot_trail = trail;
  s.goals = {Vec2(8.5, 8.5)};
  s.perceived.segments = {{Vec2(1.0, 4.9), Vec2(9.0, 4.9)}};
  FrameRenderer r(testing::small_view_options());
  REQUIRE_NOTHROW(r.render(s));
  // Each layer leaves pixels of its own colour somewhere.
  for (const Rgba& c : {colors::scan_area, colors::scan_hit, colors::person_leg,
                        colors::person_body, colors::goal, colors::robot, colors::wall}) {
    INFO("colour " << int(c.r) << "," << int(c.g) << "," << int(c.b));
    CHECK(count_pixels(r, c) > 0);
  }
  // The band's first pose is band_early, its last band_late (t = 1.0 of 1.0).
  const auto last = r.world_to_pixel(Vec2(7.05, 3.2));
  REQUIRE(last);
  CHECK(r.pixel(last->first, last->second) == colors::band_late);
  // Inside the lidar's fan (ranges 2 m, beams from -1 to +1 rad around heading 1.57):
  // 1.5 m out at +0.5 rad -> (7.05 - 0.72, 2.05 + 1.32) = (6.33, 3.37), nothing else there.
  const auto fan = r.world_to_pixel(Vec2(6.33, 3.37));
  REQUIRE(fan);
  CHECK(r.pixel(fan->first, fan->second) == colors::scan_area);
  // Outside it: 1.5 m behind the robot.
  const auto behind = r.world_to_pixel(Vec2(7.05, 0.55));
  REQUIRE(behind);
  CHECK(r.pixel(behind->first, behind->second) == colors::background);
  // Left leg centre (1.85, 2.0).
  const auto leg = r.world_to_pixel(Vec2(1.85, 2.0));
  REQUIRE(leg);
  CHECK(r.pixel(leg->first, leg->second) == colors::person_leg);
}

TEST_CASE("frame_renderer simplifies long polylines but keeps a trail's turning point") {
  // A trail of 201 points out along y = 1.05 to x = 9 and back to x = 5: simplified to
  // half a pixel it is three points, and the tip at x = 9 must still be drawn, e.g. the
  // pixel of (8.85, 1.05): column 88, row 10 - 1.05 -> 89 from the top (0.1 m per pixel).
  const bench::MapView map = testing::wall_map();
  bench::FrameSnapshot s = testing::wall_and_robot_scene(map);
  std::vector<Vec2> trail;
  for (int k = 0; k <= 100; ++k) trail.push_back(Vec2(1.0 + 0.08 * k, 1.05));
  for (int k = 1; k <= 100; ++k) trail.push_back(Vec2(9.0 - 0.04 * k, 1.05));
  s.robot_trail = trail;
  FrameRenderer r(testing::small_view_options());
  r.render(s);
  CHECK(r.pixel(88, 89) == colors::robot_trail);
  CHECK(r.pixel(20, 89) == colors::robot_trail);
  CHECK(r.pixel(92, 89) == colors::background);  // beyond the tip (x = 9.25)
  CHECK(r.pixel(50, 80) == colors::background);  // 0.9 m off the line
}

TEST_CASE("frame_renderer fits the automatic view to the frame's aspect ratio") {
  // A 4 m x 2 m box on a 100 x 100 frame: y grows to 4 m around its middle (y = 1).
  const ViewBox v = fit_aspect(ViewBox{Vec2(0, 0), Vec2(4, 2)}, 100, 100);
  CHECK(v.min.x() == Approx(0.0));
  CHECK(v.max.x() == Approx(4.0));
  CHECK(v.min.y() == Approx(-1.0));
  CHECK(v.max.y() == Approx(3.0));
  // No map: the robot alone, padded by the margin 0.5 m on each side.
  bench::FrameSnapshot s;
  s.robot_pose = Pose2{1.0, 2.0, 0.0};
  s.goals = {Vec2(3.0, 2.0)};
  const ViewBox a = automatic_view(s, 0.5);
  CHECK(a.min.x() == Approx(0.5));
  CHECK(a.max.x() == Approx(3.5));
  CHECK(a.min.y() == Approx(1.5));
  CHECK(a.max.y() == Approx(2.5));
}

TEST_CASE("frame_renderer rejects a frame size it cannot create") {
  RenderOptions o;
  o.width = 0;
  CHECK_THROWS_AS(FrameRenderer(o), std::runtime_error);
}

TEST_CASE("digit_font has every digit and the punctuation of labels") {
  for (char c : std::string("0123456789.-: ")) CHECK(glyph_for(c).has_value());
  CHECK_FALSE(glyph_for('x').has_value());
  // "1" = rows 010, 110, 010, 010, 111: top row lit only in the middle column.
  const Glyph one = *glyph_for('1');
  CHECK_FALSE(glyph_cell(one, 0, 0));
  CHECK(glyph_cell(one, 1, 0));
  CHECK(glyph_cell(one, 2, 4));
  CHECK(text_width_cells("12") == 7);  // 4 + 3
}

}  // namespace sidestep::render

namespace sidestep::render {

TEST_CASE("colors lerp blends channel by channel and clamps") {
  // 0 -> 255 at 0.5: 127.5 rounds half away from zero to 128.
  const Rgba mid = lerp(Rgba{0, 0, 0, 255}, Rgba{255, 100, 10, 255}, 0.5);
  CHECK(mid == Rgba{128, 50, 5, 255});
  CHECK(lerp(colors::band_early, colors::band_late, -1.0) == colors::band_early);
  CHECK(lerp(colors::band_early, colors::band_late, 2.0) == colors::band_late);
}

}  // namespace sidestep::render
