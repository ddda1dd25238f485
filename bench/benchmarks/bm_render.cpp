// Rendering speed: one 800x600 frame of a realistic snapshot (Z map, 751 beams, people,
// tracks, band), with and without writing the PNG; and the ratio: a whole 30 s
// trial (zshape6, proposed, seed 1: 300 control ticks, a timeout) with and without a PNG
// frame of every tick, exactly what `sidestep run scenarios/zshape6.yaml --method proposed
// --set time_limit_s=30 [--frames DIR]` does (the PNG queue drained inside the timing).
// Run: build/sidestep_bench --benchmark_filter='BM_Render|BM_Trial'
//          --benchmark_enable_random_interleaving=true   (one command line)
// (interleaving spreads a shared machine's changing load over both trial cases). The
// ratio is BM_TrialWithFramesEveryTick / BM_Trial, goal < 3 at 800x600.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <numbers>

#include "bench/experiment/frame_recorder.hpp"
#include "bench/render/frame_renderer.hpp"
#include "bench/render/png_io.hpp"
#include "bench/trial/trial.hpp"
#include "sim/scenario.hpp"

namespace {

using sidestep::render::Vec2;
namespace bench = sidestep::bench;

/// A Z-shaped corridor 3 m wide, one closed wall polyline, plus two known boxes.
bench::MapView z_map() {
  bench::MapView map;
  map.wall_polylines = {{Vec2(0, 11), Vec2(0, 14), Vec2(15.5, 14), Vec2(15.5, 11.2),
                         Vec2(5.2, 3), Vec2(16, 3), Vec2(16, 0), Vec2(0.5, 0), Vec2(11, 11),
                         Vec2(0, 11)}};
  map.boxes = {{Vec2(3, 13.2), Vec2(3.6, 13.2), Vec2(3.6, 13.8), Vec2(3, 13.8)},
               {Vec2(12, 0.2), Vec2(12.8, 0.2), Vec2(12.8, 0.8), Vec2(12, 0.8)}};
  map.circles = {{Vec2(9.0, 1.5), 0.3}};
  map.bounds_min = Vec2(-0.5, -0.5);
  map.bounds_max = Vec2(16.5, 14.5);
  return map;
}

/// Distance along the ray p + t d (|d| = 1) to segment ab, or +inf.
double ray_segment(const Vec2& p, const Vec2& d, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double den = d.x() * e.y() - d.y() * e.x();
  if (std::abs(den) < 1e-12) return std::numeric_limits<double>::infinity();
  const Vec2 w = a - p;
  const double t = (w.x() * e.y() - w.y() * e.x()) / den;
  const double u = (w.x() * d.y() - w.y() * d.x()) / den;
  return (t > 0.0 && u >= 0.0 && u <= 1.0) ? t : std::numeric_limits<double>::infinity();
}

double ray_circle(const Vec2& p, const Vec2& d, const Vec2& c, double r) {
  const Vec2 w = p - c;
  const double b = w.dot(d), q = w.squaredNorm() - r * r, disc = b * b - q;
  if (disc < 0.0) return std::numeric_limits<double>::infinity();
  const double t = -b - std::sqrt(disc);
  return t > 0.0 ? t : std::numeric_limits<double>::infinity();
}

struct Scene {
  bench::MapView map = z_map();
  sidestep::Scan scan;
  std::vector<Vec2> trail;
  bench::FrameSnapshot snapshot;
};

/// The robot in the top corridor, three walking people ahead, 751 ray-cast beams.
void build_scene(Scene& s) {
  bench::FrameSnapshot& f = s.snapshot;
  f.tick = 123;
  f.time_s = 12.3;
  f.robot_pose = sidestep::Pose2{6.0, 12.5, 0.1};
  f.map = &s.map;
  for (int k = 0; k < 3; ++k) {
    bench::AgentView a;
    a.id = k;
    a.kind = "person";
    a.position = Vec2(9.0 + 1.6 * k, 12.0 + 0.6 * k);
    a.velocity = Vec2(-0.5, 0.0);
    a.radius = 0.25;
    a.legs = {{a.position + Vec2(0.05, 0.1), 0.06}, {a.position + Vec2(-0.05, -0.1), 0.06}};
    f.agents.push_back(a);
  }
  s.scan.angle_min = -135.0 * std::numbers::pi / 180.0;
  s.scan.angle_increment = 0.36 * std::numbers::pi / 180.0;
  s.scan.range_min = 0.02;
  s.scan.range_max = 20.0;
  s.scan.sensor_pose = f.robot_pose;
  const Vec2 p(f.robot_pose.x, f.robot_pose.y);
  for (int i = 0; i < 751; ++i) {
    const double a = f.robot_pose.theta + s.scan.angle(static_cast<std::size_t>(i));
    const Vec2 d(std::cos(a), std::sin(a));
    double best = std::numeric_limits<double>::infinity();
    for (const auto& wall : s.map.wall_polylines)
      for (std::size_t j = 0; j + 1 < wall.size(); ++j)
        best = std::min(best, ray_segment(p, d, wall[j], wall[j + 1]));
    for (const auto& a2 : f.agents)
      for (const auto& leg : a2.legs) best = std::min(best, ray_circle(p, d, leg.center, leg.radius));
    s.scan.ranges.push_back(best <= s.scan.range_max ? best
                                                     : std::numeric_limits<double>::infinity());
  }
  f.scan = &s.scan;
  for (int k = 0; k < 3; ++k) {
    sidestep::planner::CircleObstacle c;
    c.center = f.agents[static_cast<std::size_t>(k)].position;
    c.velocity = Vec2(-0.5, 0.02);
    c.radius = 0.5;
    c.true_radius = 0.25;
    c.dynamic = true;
    c.id = 10 + k;
    f.perceived.circles.push_back(c);
  }
  sidestep::planner::CircleObstacle box_track;
  box_track.center = Vec2(3.3, 13.5);
  box_track.radius = 0.6;
  box_track.true_radius = 0.4;
  box_track.id = 4;
  f.perceived.circles.push_back(box_track);
  f.perceived.segments = {{Vec2(0.2, 14.0), Vec2(15.4, 14.0)}, {Vec2(0.2, 11.0), Vec2(10.9, 11.0)},
                          {Vec2(15.5, 13.9), Vec2(15.5, 11.3)}};
  for (int k = 0; k <= 100; ++k) {
    const double t = k / 100.0;
    f.global_path.push_back(t < 0.5 ? Vec2(1.0 + 26.0 * t, 12.5) : Vec2(14.0 - 24.0 * (t - 0.5), 12.5 - 22.0 * (t - 0.5)));
  }
  for (int k = 0; k < 20; ++k) {
    const double t = 0.15 * k;
    f.local_plan.push_back({Vec2(6.0 + 0.6 * t, 12.5 - 0.3 * std::sin(t)), 0.1, t});
  }
  for (int k = 0; k < 120; ++k) s.trail.push_back(Vec2(1.0 + 0.04 * k, 12.5));
  f.robot_trail = s.trail;
  f.goals = {Vec2(14.0, 12.5), Vec2(2.0, 1.5), Vec2(15.0, 1.5)};
}

struct Case {
  const char* name;
  int width, height;
  bool write_png;
};

void run_case(benchmark::State& state, const Case& c) {
  Scene scene;
  build_scene(scene);
  sidestep::render::RenderOptions options;
  options.width = c.width;
  options.height = c.height;
  sidestep::render::FrameRenderer renderer(options);
  sidestep::render::PngEncoder png;
  // A new file per frame, as a frame sink writes them: rewriting one file measures ext4
  // flushing the truncated file's blocks instead.
  const auto dir = std::filesystem::temp_directory_path() / "sidestep_bm_render";
  std::filesystem::create_directories(dir);
  long frame = 0;
  for (auto _ : state) {
    renderer.render(scene.snapshot);
    if (c.write_png) {
      png.write(dir / ("frame_" + std::to_string(frame++) + ".png"), renderer.width(),
                renderer.height(), renderer.rgba());
    }
    benchmark::DoNotOptimize(renderer.rgba().data());
  }
  std::filesystem::remove_all(dir);  // after the timed loop
}

constexpr Case kCases[] = {
    {"BM_RenderFrame/800x600", 800, 600, false},
    {"BM_RenderFrameAndPng/800x600", 800, 600, true},
    {"BM_RenderFrame/400x300", 400, 300, false},
    {"BM_RenderFrameAndPng/400x300", 400, 300, true},
};

struct TrialCase {
  const char* name;
  int width, height;  ///< 0: no rendering at all
};

void run_trial_case(benchmark::State& state, const TrialCase& c) {
  const sidestep::sim::Scenario scenario = sidestep::sim::load_scenario(
      std::filesystem::path(SIDESTEP_SOURCE_DIR) / "scenarios" / "zshape6.yaml",
      {"time_limit_s=30"});
  const auto dir = std::filesystem::temp_directory_path() / "sidestep_bm_trial_frames";
  bench::TrialRequest request;
  request.scenario = &scenario;
  request.method = "proposed";
  request.seed = 1;
  long frames = 0;
  for (auto _ : state) {
    std::shared_ptr<sidestep::render::FrameSink> sink;
    if (c.width > 0) {
      sidestep::render::FrameSinkOptions o;
      o.frames_dir = dir;
      o.render.width = c.width;
      o.render.height = c.height;
      sink = std::make_shared<sidestep::render::FrameSink>(o);
    }
    request.observer = bench::frame_observer(sink);
    const bench::TrialResult result = bench::run_trial(request);
    if (sink) {
      sink->finish();
      frames = sink->stats().pngs_written;
    }
    benchmark::DoNotOptimize(result.path_length_m);
  }
  state.counters["frames"] = static_cast<double>(frames);
  std::filesystem::remove_all(dir);
}

constexpr TrialCase kTrialCases[] = {
    {"BM_Trial/zshape6_30s", 0, 0},
    {"BM_TrialWithFramesEveryTick/zshape6_30s/800x600", 800, 600},
};

const int kRegistered = [] {
  for (const TrialCase& c : kTrialCases) {
    benchmark::RegisterBenchmark(c.name, [c](benchmark::State& st) { run_trial_case(st, c); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1)
        ->Repetitions(7)
        ->ReportAggregatesOnly(true)
        ->UseRealTime();
  }
  for (const Case& c : kCases) {
    benchmark::RegisterBenchmark(c.name, [c](benchmark::State& st) { run_case(st, c); })
        ->Unit(benchmark::kMillisecond)
        ->Repetitions(5)
        ->ReportAggregatesOnly(true)
        ->UseRealTime();
  }
  return 0;
}();

}  // namespace
