// Simulator speed: one 751-beam lidar scan and one physics / control step, on the Z map
// with 0 or 20 walking people. Target (issue 2): BM_LidarScan/20 <= 150 us.
// Run: build/sidestep_bench --benchmark_filter='BM_(LidarScan|SimStep)' --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "sim/world.hpp"

namespace {

using sidestep::sim::Vec2;

/// zshape3.yaml plus `people` walkers looping along the three legs' centre line.
sidestep::sim::Scenario z_map_with_walkers(int people) {
  sidestep::sim::Scenario s =
      sidestep::sim::load_scenario(std::filesystem::path(SIDESTEP_SOURCE_DIR) / "scenarios/zshape3.yaml");
  const std::vector<Vec2> legs[3] = {{{0.5, 7.5}, {6.5, 7.5}}, {{6.6, 6.0}, {6.6, 1.0}}, {{8.0, 0.6}, {14.0, 0.6}}};
  for (int i = 0; i < people; ++i) {
    sidestep::sim::PersonSpec p;
    const auto& leg = legs[i % 3];
    const double f = (i / 3) / 7.0;  // spread along the leg
    p.route.points = {leg[0] + f * (leg[1] - leg[0]), leg[1], leg[0]};
    p.route.speed = 0.5 + 0.05 * (i % 5);
    p.route.at_end = sidestep::sim::PathEnd::loop;
    s.people.push_back(p);
  }
  return s;
}

void BM_LidarScan(benchmark::State& state) {
  const auto s = z_map_with_walkers(static_cast<int>(state.range(0)));
  std::mt19937_64 rng(1);
  sidestep::sim::World world(s, rng);
  for (int i = 0; i < 20; ++i) world.step_control_period();  // people spread out, mid-gait
  sidestep::Scan scan;
  for (auto _ : state) {
    world.scan_into(scan);
    benchmark::DoNotOptimize(scan.ranges.data());
  }
  state.counters["beams"] = static_cast<double>(scan.size());
}

void BM_SimStep(benchmark::State& state) {
  const auto s = z_map_with_walkers(static_cast<int>(state.range(0)));
  std::mt19937_64 rng(1);
  sidestep::sim::World world(s, rng);
  world.set_command(0.3, 0.2);
  for (auto _ : state) {
    world.step_control_period();  // 10 physics ticks = 0.1 s sim time
    benchmark::DoNotOptimize(world.tick());
  }
  state.SetLabel("one 10 Hz control period");
}

void BM_SimTick(benchmark::State& state) {
  const auto s = z_map_with_walkers(static_cast<int>(state.range(0)));
  std::mt19937_64 rng(1);
  sidestep::sim::World world(s, rng);
  world.set_command(0.3, 0.2);
  for (auto _ : state) {
    world.step_physics_tick();
    benchmark::DoNotOptimize(world.tick());
  }
}

/// Every case: 0 and 20 walking people, 5 repetitions, median reported.
void people_cases(benchmark::internal::Benchmark* b) {
  b->Arg(0)->Arg(20)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);
}

}  // namespace

BENCHMARK(BM_LidarScan)->Apply(people_cases);
BENCHMARK(BM_SimStep)->Apply(people_cases);
BENCHMARK(BM_SimTick)->Apply(people_cases);
