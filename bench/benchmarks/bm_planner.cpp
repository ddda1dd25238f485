// BM_TebCycleCrowd100: the proposed TEB in Scene::crowd (100 obstacles, 30 dynamic).
// Planner speed: one control cycle of the proposed stack's TEB (tracked circles and
// segments in, with and without alternatives), of the paper's baseline (rolling costmap
// from a 751-beam scan + CostmapToPolygonsDBSMCCH + the same TEB), and the A* global
// planner on a 30 m x 30 m map at 0.05 m.
// Each case first drives its own stack closed-loop through a corridor scene (robot 0.7 m/s
// toward 3 people walking at it, 5 static boxes, 2 walls = 10 obstacles) and records
// the inputs of every cycle; the timed loop replays those cycles with a fresh stack, so
// warm starts are realistic and only perception + planning is timed.
// BM_TebSolve: one LM solve (banded Cholesky) on TEB-shaped normal equations.
// Run: build/sidestep_bench --benchmark_filter='BM_(Teb|Baseline|Global|Costmap)'
//        --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "planner/banded_cholesky.hpp"
#include "planner/costmap_to_polygons.hpp"
#include "planner/global_planner.hpp"
#include "planner/rolling_costmap.hpp"
#include "planner/teb_planner.hpp"

namespace {

using namespace sidestep::planner;

struct Person { Vec2 position; Vec2 velocity; double radius; };

/// Corridor x in [0, 14], walls at y = +-1.5; static boxes; people walking toward -x.
struct Scene {
  std::vector<SegmentObstacle> walls{{{0.0, 1.5}, {14.0, 1.5}}, {{0.0, -1.5}, {14.0, -1.5}}};
  std::vector<CircleObstacle> boxes;
  std::vector<Person> people;
  OccupancyGrid known_map;  ///< the walls only (what the global planner knows)
  Vec2 start{0.5, 0.0}, goal{13.5, 0.0};

  Scene() {
    const double bx[5][3] = {{3.0, 0.9, 0.2}, {4.5, -0.8, 0.25}, {6.5, 1.0, 0.2}, {8.0, -0.9, 0.3}, {9.5, 0.7, 0.2}};
    for (const auto& b : bx) boxes.push_back({{b[0], b[1]}, {0, 0}, b[2], b[2], false, -1});
    people = {{{5.0, 0.1}, {-0.8, 0.0}, 0.3}, {{7.5, -0.4}, {-0.5, 0.05}, 0.3}, {{9.0, 0.5}, {-0.6, -0.05}, 0.3}};
    known_map.origin = {-1.0, -3.0};
    known_map.resolution = 0.05;
    known_map.width = 320;
    known_map.height = 120;
    known_map.occupied.assign(static_cast<std::size_t>(known_map.width) * known_map.height, 0);
    for (int ix = 0; ix < known_map.width; ++ix)
      for (double y : {1.5, -1.5}) {
        const int iy = static_cast<int>(std::floor((y - known_map.origin.y()) / 0.05));
        known_map.occupied[static_cast<std::size_t>(iy) * known_map.width + ix] = 1;
      }
  }

  /// The proposed stack's perception, idealised: tracked circles (radius + 0.1 m margin)
  /// with velocities and the walls as segments.
  ObstacleSet tracked() const {
    ObstacleSet o;
    o.segments = walls;
    o.circles = boxes;
    std::int64_t id = 0;
    for (const Person& p : people) o.circles.push_back({p.position, p.velocity, p.radius + 0.1, p.radius, true, id++});
    return o;
  }

  /// 751 beams over 270 deg at 0.36 deg, 20 m range; returns hit points and no-return ends.
  void scan(const RobotState& s, std::vector<Vec2>& hits, std::vector<Vec2>& misses) const {
    hits.clear();
    misses.clear();
    for (int i = 0; i < 751; ++i) {
      const double a = s.theta + (-135.0 + 0.36 * i) * std::numbers::pi / 180.0;
      const Vec2 d(std::cos(a), std::sin(a));
      double best = 20.0;
      bool hit = false;
      for (const SegmentObstacle& w : walls) {
        const Vec2 e = w.last_point - w.first_point, q = w.first_point - s.position;
        const double den = d.x() * e.y() - d.y() * e.x();
        if (std::abs(den) < 1e-12) continue;
        const double t = (q.x() * e.y() - q.y() * e.x()) / den, u = (q.x() * d.y() - q.y() * d.x()) / den;
        if (t > 0.0 && u >= 0.0 && u <= 1.0 && t < best) { best = t; hit = true; }
      }
      auto circle = [&](const Vec2& c, double r) {
        const Vec2 w = s.position - c;
        const double b = w.dot(d), disc = b * b - (w.squaredNorm() - r * r);
        if (disc < 0.0) return;
        const double t = -b - std::sqrt(disc);
        if (t > 0.0 && t < best) { best = t; hit = true; }
      };
      for (const CircleObstacle& c : boxes) circle(c.center, c.true_radius);
      for (const Person& p : people) circle(p.position, p.radius);
      (hit ? hits : misses).push_back(s.position + best * d);
    }
  }

  /// The crowd case: a 30 m x 24 m hall (4 wall segments), `statics` seeded posts and
  /// `dynamics` seeded walkers (0.3 m, 0.4 .. 1.0 m/s any direction); the robot crosses along
  /// y = 12. 66 posts + 4 walls + 30 walkers = 100 obstacles, 30 dynamic.
  static Scene crowd(int statics, int dynamics) {
    Scene c;
    c.walls = {{{0.0, 0.0}, {30.0, 0.0}}, {{30.0, 0.0}, {30.0, 24.0}}, {{30.0, 24.0}, {0.0, 24.0}}, {{0.0, 24.0}, {0.0, 0.0}}};
    c.start = {1.5, 12.0};
    c.goal = {28.5, 12.0};
    c.boxes.clear();
    c.people.clear();
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> ux(1.0, 29.0), uy(1.0, 23.0), speed(0.4, 1.0), heading(-3.14159, 3.14159);
    auto clear_of_ends = [&](const Vec2& p) { return (p - c.start).norm() > 1.5 && (p - c.goal).norm() > 1.5; };
    while (static_cast<int>(c.boxes.size()) < statics) {
      const Vec2 p(ux(rng), uy(rng));
      if (clear_of_ends(p)) c.boxes.push_back({p, {0, 0}, 0.2, 0.2, false, -1});
    }
    while (static_cast<int>(c.people.size()) < dynamics) {
      const Vec2 p(ux(rng), uy(rng));
      const double v = speed(rng), h = heading(rng);
      if (clear_of_ends(p)) c.people.push_back({p, Vec2(v * std::cos(h), v * std::sin(h)), 0.3});
    }
    return c;
  }

  void step(double dt) {
    for (Person& p : people) p.position += p.velocity * dt;
  }
};

enum class Stack { proposed, baseline, conversion_only };

struct Case {
  const char* name;
  Stack stack;
  bool alternatives;
  bool crowd = false;  ///< Scene::crowd(66, 30) instead of the corridor
};

Scene scene_for(const Case& c) { return c.crowd ? Scene::crowd(66, 30) : Scene(); }

const Case kCases[] = {
    {"BM_TebCycle", Stack::proposed, true},
    {"BM_TebCycleSingleBand", Stack::proposed, false},
    {"BM_BaselineCycle", Stack::baseline, true},
    {"BM_BaselineCycleSingleBand", Stack::baseline, false},
    {"BM_CostmapConversion", Stack::conversion_only, true},
    {"BM_TebCycleCrowd100", Stack::proposed, true, true},
};

struct Frame {
  RobotState state;
  ObstacleSet tracked;
  std::vector<Vec2> hits, misses;
};

/// One stack instance: perception (for the baseline) and the TEB.
struct StackInstance {
  PlannerParams params;
  RollingCostmap costmap;
  TebPlanner teb;
  StackInstance(const PlannerParams& p, const OccupancyGrid* map) : params(p), costmap(p.costmap, map), teb(p) {}

  LocalPlan cycle(const Case& c, const Frame& f, const std::vector<Vec2>& path, int& obstacles) {
    if (c.stack == Stack::proposed) {
      obstacles = static_cast<int>(f.tracked.circles.size() + f.tracked.segments.size());
      return teb.plan(f.state, path, f.tracked);
    }
    costmap.update(f.state.position, f.hits, f.misses);
    ObstacleSet polys;
    polys.polygons = costmap_to_polygons(costmap, params.converter);
    obstacles = static_cast<int>(polys.polygons.size());
    if (c.stack == Stack::conversion_only) return {};
    return teb.plan(f.state, path, polys);
  }
};

PlannerParams params_for(const Case& c) {
  PlannerParams p;
  p.teb.enable_homotopy_class_planning = c.alternatives;
  return p;
}

/// Drives the case's own stack for `cycles` control periods and records the inputs.
std::vector<Frame> record(const Case& c, int cycles) {
  Scene scene = scene_for(c);
  const Case driver = c.stack == Stack::conversion_only ? Case{"", Stack::baseline, true} : c;
  StackInstance stack(params_for(driver), &scene.known_map);
  const std::vector<Vec2> path{scene.start, scene.goal};
  RobotState s;
  s.position = scene.start;
  std::vector<Frame> frames;
  for (int k = 0; k < cycles; ++k) {
    Frame f;
    f.state = s;
    f.tracked = scene.tracked();
    scene.scan(s, f.hits, f.misses);
    int n = 0;
    const LocalPlan plan = stack.cycle(driver, f, path, n);
    frames.push_back(std::move(f));
    const double dt = 0.1;
    s.position += Vec2(std::cos(s.theta), std::sin(s.theta)) * (plan.command.v * dt);
    s.theta += plan.command.omega * dt;
    s.v = plan.command.v;
    s.omega = plan.command.omega;
    scene.step(dt);
  }
  return frames;
}

void run_case(benchmark::State& state, const Case& c) {
  const std::vector<Frame> frames = record(c, 60);
  const Scene scene = scene_for(c);
  const std::vector<Vec2> path{scene.start, scene.goal};
  std::optional<StackInstance> stack;
  std::size_t k = frames.size();
  double poses = 0.0, candidates = 0.0, iterations = 0.0, obstacles = 0.0;
  long cycles = 0;
  for (auto _ : state) {
    if (k == frames.size()) {
      state.PauseTiming();
      stack.emplace(params_for(c), &scene.known_map);
      k = 0;
      state.ResumeTiming();
    }
    int n = 0;
    const LocalPlan plan = stack->cycle(c, frames[k++], path, n);
    benchmark::DoNotOptimize(plan.command);
    const TebPlanStats& st = stack->teb.last_stats();
    poses += st.band_poses;
    candidates += st.candidates;
    iterations += st.iterations;
    obstacles += n;
    ++cycles;
  }
  const double denom = static_cast<double>(std::max(cycles, 1L));
  state.counters["band_poses"] = poses / denom;
  state.counters["candidates"] = candidates / denom;
  state.counters["lm_iterations"] = iterations / denom;
  state.counters["obstacles"] = obstacles / denom;
}

/// A* (or the cached goal field) across a 30 m x 30 m map at 0.05 m (600 x 600 cells)
/// with 6 staggered walls; the field case replans from a start that moves every call.
void global_plan_case(benchmark::State& state, bool field) {
  OccupancyGrid g;
  g.resolution = 0.05;
  g.width = g.height = 600;
  g.occupied.assign(600 * 600, 0);
  for (int w = 0; w < 6; ++w) {
    const int ix = 80 + 80 * w;
    const bool low = w % 2 == 0;
    for (int iy = low ? 0 : 120; iy < (low ? 480 : 600); ++iy) g.occupied[static_cast<std::size_t>(iy) * 600 + ix] = 1;
  }
  GlobalPlanner planner(g);
  if (field) planner.plan_with_goal_field({1.0, 1.0}, {29.0, 29.0});  // build the field once, untimed
  double length = 0.0;
  int k = 0;
  for (auto _ : state) {
    const Vec2 start(1.0 + 0.01 * (k++ % 100), 1.0);
    const GlobalPlanResult r = field ? planner.plan_with_goal_field(start, {29.0, 29.0}) : planner.plan(start, {29.0, 29.0});
    benchmark::DoNotOptimize(r.length);
    length = r.length;
  }
  state.counters["path_m"] = length;
}

/// The hall's 1 Hz replan (bench/trial/global_path.cpp): A* over the known map plus sensed
/// cells, guided by the known map's goal field. 30 m x 24 m at 0.05 m, no inner walls, 100
/// sensed discs of 0.25 m radius (walkers) at seeded positions; the start moves every call.
void global_plan_guided_case(benchmark::State& state) {
  OccupancyGrid g;
  g.resolution = 0.05;
  g.width = 600;
  g.height = 480;
  g.occupied.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  GlobalPlanner known(g);
  const Vec2 goal(29.0, 12.0);
  known.plan_with_goal_field({1.5, 12.0}, goal);  // the goal field, untimed
  GlobalPlanner sensed(g);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> ux(1.0, 29.0), uy(1.0, 23.0);
  std::vector<int> cells;
  for (int k = 0; k < 100; ++k) {
    const Vec2 c(ux(rng), uy(rng));
    if ((c - Vec2(1.5, 12.0)).norm() < 1.0 || (c - goal).norm() < 1.0) continue;
    for (int dy = -5; dy <= 5; ++dy)
      for (int dx = -5; dx <= 5; ++dx)
        if (dx * dx + dy * dy <= 25) {
          const int ix = static_cast<int>(c.x() / 0.05) + dx, iy = static_cast<int>(c.y() / 0.05) + dy;
          if (ix >= 0 && iy >= 0 && ix < g.width && iy < g.height) cells.push_back(iy * g.width + ix);
        }
  }
  sensed.set_sensed_cells(cells);
  double length = 0.0;
  long expanded = 0;
  int k = 0;
  for (auto _ : state) {
    const Vec2 start(1.5 + 0.01 * (k++ % 100), 12.0);
    const GlobalPlanResult r = sensed.plan_guided(start, goal, known.goal_field());
    benchmark::DoNotOptimize(r.length);
    length = r.length;
    expanded = r.expanded;
  }
  state.counters["path_m"] = length;
  state.counters["expanded"] = static_cast<double>(expanded);
}

/// One LM solve of the TEB (planner/banded_cholesky.hpp) on normal equations shaped as a
/// 48-pose band's (185 variables): seeded Jacobian rows of the time and kinematics edges on
/// every segment and of the acceleration edges on one in five (few are active), so the rows
/// of H end at 3 .. 9 of 10, mostly 3 .. 6, as BM_TebCycle's do. The copy of H is timed too
/// (the optimizer factorises a copy).
void banded_cholesky_case(benchmark::State& state) {
  const int poses = 48, n = 4 * poses - 7, stride = kTebBandwidth + 1;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> H(static_cast<std::size_t>(n * stride), 0.0), rhs(static_cast<std::size_t>(n));
  auto var = [&](int i, int c) { return (i <= 0 || i >= poses - 1) ? -1 : 4 * i - 3 + c; };
  auto add_row = [&](std::initializer_list<int> vars) {
    std::vector<std::pair<int, double>> j;
    for (const int v : vars)
      if (v >= 0) j.emplace_back(v, u(rng));
    for (std::size_t a = 0; a < j.size(); ++a)
      for (std::size_t b = a; b < j.size(); ++b)
        H[static_cast<std::size_t>(j[a].first * stride + j[b].first - j[a].first)] += j[a].second * j[b].second;
  };
  for (int p = 0; p + 1 < poses; ++p) {
    add_row({4 * p});
    add_row({var(p, 0), var(p, 1), var(p, 2), var(p + 1, 0), var(p + 1, 1), var(p + 1, 2)});
    if (p + 2 < poses && rng() % 5 == 0)
      add_row({var(p, 0), var(p, 1), 4 * p, var(p + 1, 0), var(p + 1, 1), 4 * p + 4, var(p + 2, 0), var(p + 2, 1)});
    if (p + 2 < poses && rng() % 5 == 0) add_row({var(p, 2), 4 * p, var(p + 1, 2), 4 * p + 4, var(p + 2, 2)});
  }
  for (int i = 0; i < n; ++i) {
    H[static_cast<std::size_t>(i * stride)] += 1e-3;  // the LM damping
    rhs[static_cast<std::size_t>(i)] = u(rng);
  }
  std::vector<double> factor, x;
  std::vector<unsigned char> row_ends;
  for (auto _ : state) {
    factor = H;
    x = rhs;
    benchmark::DoNotOptimize(banded_cholesky_solve(factor, n, x, row_ends));
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["variables"] = n;
}

const bool kRegistered = [] {
  for (const Case& c : kCases)
    benchmark::RegisterBenchmark(c.name, [c](benchmark::State& s) { run_case(s, c); })
        ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_GlobalPlan30m", [](benchmark::State& s) { global_plan_case(s, false); })
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_GlobalPlanGoalField30m", [](benchmark::State& s) { global_plan_case(s, true); })
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_GlobalPlanGuidedHall", global_plan_guided_case)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_TebSolve", banded_cholesky_case)->Unit(benchmark::kMicrosecond);
  return true;
}();

}  // namespace
