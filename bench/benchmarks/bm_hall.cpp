// The crowd benchmarks (issue 14): bench/benchmarks/hall.yaml with N walkers on looping
// routes, N = 0, 10, 25, 50, 100.
//  - BM_Hall/<method>/N: one closed-loop trial per iteration, 30 s unless it ends at a
//    collision (sim_s: its length, collided: the share of trials that did). Counters: the
//    real-time factor (sim time / wall time; cpu_real_time_factor: / process CPU time, the
//    per-core figure on a shared machine) and the trial's median perception and planning
//    wall time per tick. As in an experiment, the trials share one KnownMapCache (the
//    known-map planner and goal field are setup, not the loop): an untimed first trial
//    fills it, and setup_ms is that trial's CPU time minus a timed trial's, so the factors
//    mean "closed loop per tick".
//  - BM_HallSim/N: the simulator's stages per 10 Hz tick (physics: step_control_period,
//    lidar: scan_into) with the robot driving across, as counters in microseconds of thread
//    CPU time; far_discs: the mean number of bodies stepped outside b2World::Step.
// Run: build/sidestep_bench --benchmark_filter='BM_Hall' (scripts/scaling.sh renders them).
#include <benchmark/benchmark.h>

#include <ctime>
#include <cmath>
#include <filesystem>
#include <optional>
#include <random>
#include <string>

#include "bench/trial/global_path.hpp"
#include "bench/trial/trial.hpp"
#include "sim/scenario.hpp"
#include "sim/world.hpp"

namespace {

namespace sim = sidestep::sim;
using sim::Vec2;

constexpr int kWalkerCounts[] = {0, 10, 25, 50, 100};

/// hall.yaml plus n walkers: walker i loops between two points drawn (seeded by i) in the
/// hall 1 m from the walls, both at least 2.5 m from the robot's start, at 0.4 .. 1.0 m/s.
sim::Scenario hall_with_walkers(int n) {
  sim::Scenario s = sim::load_scenario(std::filesystem::path(SIDESTEP_SOURCE_DIR) / "bench/benchmarks/hall.yaml");
  const Vec2 start(s.robot.start.x, s.robot.start.y);
  for (int i = 0; i < n; ++i) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(i) + 1);
    std::uniform_real_distribution<double> ux(1.0, 29.0), uy(1.0, 23.0), speed(0.4, 1.0);
    auto point = [&] {
      for (;;) {
        const Vec2 p(ux(rng), uy(rng));
        if ((p - start).norm() >= 2.5) return p;
      }
    };
    sim::PersonSpec p;
    p.route.points = {point(), point()};
    p.route.speed = speed(rng);
    p.route.at_end = sim::PathEnd::loop;
    s.people.push_back(p);
  }
  return s;
}

/// [s] process CPU time of f().
template <class F>
double cpu_seconds(F&& f) {
  const std::clock_t c0 = std::clock();
  f();
  return static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
}

void hall_trial(benchmark::State& state, const std::string& method) {
  const sim::Scenario scenario = hall_with_walkers(static_cast<int>(state.range(0)));
  sidestep::bench::TrialRequest request;
  request.scenario = &scenario;
  request.method = method;
  request.seed = 1;
  sidestep::bench::KnownMapCache known_maps;
  request.known_maps = &known_maps;
  const double first_cpu_s = cpu_seconds([&] { sidestep::bench::run_trial(request); });
  double sim_s = 0.0, wall_s = 0.0, cpu_s = 0.0, perception = 0.0, planning = 0.0, collided = 0.0;
  for (auto _ : state) {
    sidestep::bench::TrialResult r;
    cpu_s += cpu_seconds([&] { r = sidestep::bench::run_trial(request); });
    sim_s += r.sim_time_s;
    wall_s += r.wall_time_s;
    perception += r.perception_us_median;
    planning += r.planning_us_median;
    collided += r.outcome == sidestep::bench::Outcome::collision ? 1.0 : 0.0;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["real_time_factor"] = wall_s > 0.0 ? sim_s / wall_s : 0.0;
  state.counters["cpu_real_time_factor"] = cpu_s > 0.0 ? sim_s / cpu_s : 0.0;  // per core
  state.counters["perception_us"] = perception / n;
  state.counters["planning_us"] = planning / n;
  state.counters["setup_ms"] = 1e3 * (first_cpu_s - cpu_s / n);
  state.counters["sim_s"] = sim_s / n;
  state.counters["collided"] = collided / n;
  state.counters["walkers"] = static_cast<double>(state.range(0));
}

void hall_sim(benchmark::State& state) {
  const sim::Scenario scenario = hall_with_walkers(static_cast<int>(state.range(0)));
  // Thread CPU time, so other processes on a shared machine do not count.
  const auto cpu_now = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
  };
  double physics_us = 0.0, lidar_us = 0.0, far = 0.0;
  long ticks = 0;
  std::mt19937_64 rng(1);
  std::optional<sim::World> world;
  world.emplace(scenario, rng);
  world->set_command(0.7, 0.0);
  sidestep::Scan scan;
  for (auto _ : state) {
    if (ticks > 0 && ticks % 300 == 0) {  // 30 s: back to the start (the robot would reach the far wall)
      state.PauseTiming();
      world.emplace(scenario, rng);
      world->set_command(0.7, 0.0);
      state.ResumeTiming();
    }
    const double t0 = cpu_now();
    world->step_control_period();
    const double t1 = cpu_now();
    world->scan_into(scan);
    const double t2 = cpu_now();
    benchmark::DoNotOptimize(scan.ranges.data());
    physics_us += t1 - t0;
    lidar_us += t2 - t1;
    far += world->far_disc_count();
    ++ticks;
  }
  const double n = static_cast<double>(std::max(ticks, 1L));
  state.counters["physics_us"] = physics_us / n;
  state.counters["lidar_us"] = lidar_us / n;
  state.counters["far_discs"] = far / n;
  state.counters["walkers"] = static_cast<double>(state.range(0));
}

const int kRegistered = [] {
  for (const char* method : {"proposed", "baseline"}) {
    auto* b = benchmark::RegisterBenchmark((std::string("BM_Hall/") + method).c_str(),
                                           [m = std::string(method)](benchmark::State& st) { hall_trial(st, m); });
    for (int n : kWalkerCounts) b->Arg(n);
    b->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime()->Unit(benchmark::kMillisecond);
  }
  auto* b = benchmark::RegisterBenchmark("BM_HallSim", hall_sim);
  for (int n : kWalkerCounts) b->Arg(n);
  b->Repetitions(3)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);
  return 0;
}();

}  // namespace
