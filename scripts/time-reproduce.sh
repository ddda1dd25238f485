#!/usr/bin/env bash
# Wall time of the full `sidestep reproduce` (3,800 trials) on this machine with --jobs 2,
# the load before and after, and whether each row of its summary.csv (timing columns aside)
# equals the committed results/summary.csv's row of the same experiment, method and condition
# (that file comes from `reproduce --extended`, a superset). Writes results/reproduce_time.txt.
# Usage: scripts/time-reproduce.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=$(mktemp -d)
load_before=$(uptime | sed 's/.*load average/load average/')
start=$(date +%s.%N)
/usr/bin/time -f "%e s wall, %U s user, %S s sys, %M kB max RSS" -o "$out/time.txt" \
  "$build/sidestep" reproduce --jobs 2 --out "$out/run" > "$out/log.txt" 2>&1
end=$(date +%s.%N)
{
  echo "\$ scripts/time-reproduce.sh   ($build/sidestep reproduce --jobs 2, $(nproc) cores, git $(git rev-parse --short HEAD), $(date -u +%F))"
  echo "wall: $(python3 -c "s = $end - $start; print(f'{int(s // 60)} min {s % 60:.0f} s')")"
  echo "time: $(cat "$out/time.txt")"
  echo "load before: $load_before"
  echo "load after:  $(uptime | sed 's/.*load average/load average/')"
  python3 - "$out/run/summary.csv" results/summary.csv <<'PY'
import csv, sys
timing = {"mean_perception_us", "mean_planning_us", "wall_time_s", "real_time_factor"}
def rows(path):
    return {(r["experiment"], r["method"], r["condition"]): {k: v for k, v in r.items() if k not in timing}
            for r in csv.DictReader(open(path))}
run, committed = rows(sys.argv[1]), rows(sys.argv[2])
# The extended summary has extra axis columns (its grids): compare the columns both files have.
def same(a, b):
    return b is not None and all(a[c] == b[c] for c in a.keys() & b.keys())
differ = [k for k in run if not same(run[k], committed.get(k))]
print(f"summary.csv without its timing columns: {len(run) - len(differ)} of {len(run)} rows identical to",
      "results/summary.csv" + ("" if not differ else "; DIFFER: " + ", ".join("/".join(k) for k in differ)))
PY
} > results/reproduce_time.txt
cat results/reproduce_time.txt
rm -rf "$out"
