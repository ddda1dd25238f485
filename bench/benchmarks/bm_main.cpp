// build/sidestep_bench: Google Benchmark binary. Each module's cases live in bm_<module>.cpp.
// Run: build/sidestep_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
