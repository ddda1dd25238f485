#!/usr/bin/env bash
# Regenerates results/benchmarks.txt: every Google Benchmark case, median of 5 repetitions
# (cases with their own repetition count keep it), with the machine's load before and after
# (the machine may be shared: compare the CPU column). Usage: scripts/benchmarks.sh [BUILD_DIR] [OUT]
# (OUT: results/benchmarks.txt, which scripts/readme-tables.sh reads: make it on a quiet machine)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-results/benchmarks.txt}
{
  echo "\$ scripts/benchmarks.sh $build $out   ($build/sidestep_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true)"
  echo "# $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(date -u +%F), git $(git rev-parse --short HEAD)"
  echo "# load before: $(uptime | sed 's/.*load average/load average/')"
  "$build/sidestep_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true 2> /dev/null |
    grep -E '^(-|Benchmark|BM_.*_(median|BigO|RMS))'
  echo "# load after: $(uptime | sed 's/.*load average/load average/')"
} > "$out.tmp"
mv "$out.tmp" "$out"
cat "$out"
