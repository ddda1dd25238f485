#!/usr/bin/env bash
# Scaling curves (issue 14): runs the crowd benchmark families with --benchmark_format=json
# and renders results/scaling.svg and results/scaling.md (scripts/render_scaling.py).
# Usage: scripts/scaling.sh [BUILD_DIR]   (needs build/sidestep_bench, Release)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
"$build/sidestep_bench" --benchmark_filter='BM_Hall|BM_TrackerCrowd|BM_TrackerBeams|BM_TebCycleCrowd100' \
  --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_format=json --benchmark_out=results/scaling.json --benchmark_out_format=json > /dev/null
python3 scripts/render_scaling.py results/scaling.json results/scaling.svg results/scaling.md "$(uptime)"
