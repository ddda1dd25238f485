// Stage: figures (SVG Fig. 7 trajectories, Fig. 8 motion, success rate against speed, heat maps).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/render/figures.hpp"
#include "bench/render/svg_document.hpp"
#include "tests/render/svg_check.hpp"

namespace sidestep::render {

using testing::count_of;
using testing::tag_balance_error;

TEST_CASE("figures success rate has one marker and one error bar per point") {
  SuccessRateFigure fig;
  // 2 methods x 3 speeds; one point with no trials is left out: 5 markers.
  fig.series = {{"tracker", {{0.4, 190, 200, 0.90, 0.97}, {0.8, 180, 200, 0.85, 0.93},
                             {1.2, 150, 200, 0.68, 0.81}}},
                {"baseline", {{0.4, 120, 200, 0.53, 0.67}, {0.8, 0, 0, 0.0, 1.0},
                              {1.2, 40, 200, 0.15, 0.26}}}};
  const std::string svg = success_rate_svg(fig);
  CHECK(tag_balance_error(svg).empty());
  CHECK(count_of(svg, "class=\"marker\"") == 5);
  CHECK(count_of(svg, "class=\"errorbar\"") == 5);
  CHECK(count_of(svg, "class=\"series\"") == 2);
  // Legend: pooled rates (190+180+150)/600 = 86.7 %, (120+40)/400 = 40 %.
  CHECK(count_of(svg, "tracker (86.7 %, n=600)") == 1);
  CHECK(count_of(svg, "baseline (40 %, n=400)") == 1);
  // Same data, same bytes.
  CHECK(success_rate_svg(fig) == svg);
}

TEST_CASE("figures success rate places the marker at the rate and bars at the interval") {
  SuccessRateFigure fig;
  fig.series = {{"only", {{0.5, 50, 100, 0.25, 0.75}}}};
  const std::string svg = success_rate_svg(fig);
  // Plot area: top 40 px, height 440 - 100 = 340 px for 0..100 %. 50 % -> y = 40 + 170 = 210;
  // the bar spans 75 % -> y = 40 + 85 = 125 to 25 % -> y = 295.
  CHECK(count_of(svg, "cy=\"210\" r=\"3.5\" class=\"marker\"") == 1);
  CHECK(count_of(svg, "y1=\"295\"") >= 1);
  CHECK(count_of(svg, "y2=\"125\"") >= 1);
}

TEST_CASE("figures success rate labels categorical x ticks with the categories") {
  SuccessRateFigure fig;
  fig.x_categories = {"scripted", "social_force"};
  fig.series = {{"proposed", {{0.0, 9, 10, 0.6, 0.98}, {1.0, 5, 10, 0.24, 0.76}}}};
  const std::string svg = success_rate_svg(fig);
  CHECK(count_of(svg, ">scripted</text>") == 1);
  CHECK(count_of(svg, ">social_force</text>") == 1);
  CHECK(count_of(svg, "class=\"marker\"") == 2);
}

TEST_CASE("figures heat map has one coloured cell per method per value pair") {
  HeatMapFigure fig;
  fig.x_values = {"0", "0.1", "0.2"};
  fig.y_values = {"3", "20"};
  // cells[row][column]: rows are y values. 2 panels x 2 rows x 3 columns = 12 cells.
  HeatPanel p{"proposed", {{{0, 10}, {5, 10}, {10, 10}}, {{10, 10}, {0, 0}, {1, 4}}}};
  fig.panels = {p, p};
  fig.panels[1].title = "baseline";
  const std::string svg = heatmap_svg(fig);
  CHECK(tag_balance_error(svg).empty());
  CHECK(count_of(svg, "class=\"cell\"") == 12);
  // 0 % red, 50 % yellow, 100 % green (ColorBrewer RdYlGn stops); no trials grey, "-".
  CHECK(count_of(svg, "fill=\"#d73027\"") == 2);
  CHECK(count_of(svg, "fill=\"#fee08b\"") == 2);
  CHECK(count_of(svg, "fill=\"#1a9850\"") == 4);
  CHECK(count_of(svg, "fill=\"#eeeeee\"") == 2);
  CHECK(count_of(svg, ">25 %</text>") == 2);  // 1 of 4
  // 25 % is halfway from red to yellow: (215 + 254) / 2 = 234.5, rounded half away from zero
  // to 235 = 0xeb; (48 + 224) / 2 = 136 = 0x88; (39 + 139) / 2 = 89 = 0x59.
  CHECK(heat_color(0.25) == "#eb8859");
  CHECK(heatmap_svg(fig) == svg);
}

TEST_CASE("figures trajectory draws every footprint as a circle") {
  TrajectoryPanel p;
  p.title = "(a) tracker <0.4 m/s>";  // escaped in the SVG
  FootprintSeries robot{"robot", 0.177, true, {}};
  FootprintSeries obstacle{"obstacle 1", 0.3, false, {}};
  for (int k = 0; k < 10; ++k) {
    robot.samples.push_back({0.2 * k, Vec2(0.14 * k, 0.0)});
    obstacle.samples.push_back({0.2 * k, Vec2(5.0 - 0.16 * k, 0.2)});
  }
  p.series = {robot, obstacle};
  p.goals = {Vec2(4.0, 0.0)};
  p.walls = {{Vec2(-1, -2), Vec2(6, -2)}, {Vec2(-1, 2), Vec2(6, 2)}};
  const std::string svg = trajectory_svg({p, p}, 2);
  CHECK(tag_balance_error(svg).empty());
  CHECK(count_of(svg, "class=\"footprint robot\"") == 20);     // 10 per panel, 2 panels
  CHECK(count_of(svg, "class=\"footprint obstacle\"") == 20);
  CHECK(count_of(svg, "class=\"goal\"") == 2);
  CHECK(count_of(svg, "class=\"wall\"") == 4);
  CHECK(count_of(svg, "&lt;0.4 m/s&gt;") == 2);
  CHECK(count_of(svg, "<0.4") == 0);
  CHECK(count_of(svg, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"920\"") == 1);  // 2 x 460 px
}

TEST_CASE("figures motion stacks v, omega and theta curves per panel") {
  MotionPanel p;
  p.title = "(a)";
  for (int k = 0; k <= 30; ++k) p.samples.push_back({0.1 * k, 0.7, 0.1 * (k % 5), 0.02 * k});
  const std::string svg = motion_svg({p, p, p}, 3);
  CHECK(tag_balance_error(svg).empty());
  CHECK(count_of(svg, "class=\"curve v\"") == 3);
  CHECK(count_of(svg, "class=\"curve omega\"") == 3);
  CHECK(count_of(svg, "class=\"curve theta\"") == 3);
  // 31 samples -> 31 points in the v polyline: 30 separating spaces inside points="...".
  const auto at = svg.find("points=\"");
  const auto end = svg.find('"', at + 8);
  CHECK(count_of(svg.substr(at + 8, end - at - 8), " ") == 30);
}

TEST_CASE("figures handle empty inputs without crashing") {
  CHECK(tag_balance_error(success_rate_svg(SuccessRateFigure{})).empty());
  CHECK(tag_balance_error(trajectory_svg({})).empty());
  CHECK(tag_balance_error(motion_svg({MotionPanel{}})).empty());
  TrajectoryPanel one;
  one.series = {{"robot", 0.2, true, {{0.0, Vec2(1, 1)}}}};
  CHECK(count_of(trajectory_svg({one}), "class=\"footprint robot\"") == 1);
}

TEST_CASE("figures svg numbers are fixed, trimmed and never -0") {
  CHECK(svg_number(1.0) == "1");
  CHECK(svg_number(1.2345) == "1.23");
  CHECK(svg_number(-0.001) == "0");
  CHECK(svg_number(2.50) == "2.5");
}

TEST_CASE("figures write_svg creates the directory and the file") {
  const auto dir = std::filesystem::path(SIDESTEP_BINARY_DIR) / "test_render_tmp" / "svg" / "sub";
  std::filesystem::remove_all(dir.parent_path());
  const std::string svg = success_rate_svg(SuccessRateFigure{});
  write_svg(dir / "x.svg", svg);
  std::ifstream in(dir / "x.svg");
  std::stringstream ss;
  ss << in.rdbuf();
  CHECK(ss.str() == svg);
}

}  // namespace sidestep::render
