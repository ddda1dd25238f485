#pragma once
/// Small known scenes shared by the render tests: a 10 m x 10 m view on a 100 x 100 px
/// frame, so one pixel is 0.1 m and pixel (col, row-from-top) covers world
/// x in [0.1 col, 0.1 col + 0.1), y in [10 - 0.1 (row + 1), 10 - 0.1 row).
#include "bench/render/frame_renderer.hpp"
#include "bench/snapshot/snapshot.hpp"

namespace sidestep::render::testing {

inline RenderOptions small_view_options() {
  RenderOptions o;
  o.width = 100;
  o.height = 100;
  o.view = ViewBox{Vec2(0.0, 0.0), Vec2(10.0, 10.0)};
  o.draw_clock = false;
  return o;
}

/// One horizontal wall at y = 5.05 from x = 1 to 9 (pixel row 49 from the top) and the
/// robot (r = 0.5 m, 5 px) centred at (7.05, 2.05): pixel (70, 79).
inline bench::MapView wall_map() {
  bench::MapView map;
  map.wall_polylines = {{Vec2(1.0, 5.05), Vec2(9.0, 5.05)}};
  map.bounds_min = Vec2(0.0, 0.0);
  map.bounds_max = Vec2(10.0, 10.0);
  return map;
}

inline bench::FrameSnapshot wall_and_robot_scene(const bench::MapView& map) {
  bench::FrameSnapshot s;
  s.map = &map;
  s.robot_pose = Pose2{7.05, 2.05, 0.0};
  s.robot_radius = 0.5;
  return s;
}

}  // namespace sidestep::render::testing
