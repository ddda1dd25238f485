#!/usr/bin/env bash
# Memory soak (issue 14): 10,000 trials of one experiment in one process, sharding off; samples
# the process's resident memory (VmRSS) against the trials written so far and writes
# results/memory_soak.txt. Usage: scripts/memory-soak.sh [TRIALS] [SCENARIO] [METHOD] [JOBS]
# (one condition: the scenario's sweep pinned to --speeds 0.8). SIDESTEP_BIN overrides the binary
# (a copy, so a rebuild during the soak does not replace it).
set -euo pipefail
cd "$(dirname "$0")/.."
trials=${1:-10000}
scenario=${2:-headon}
method=${3:-proposed}
jobs=${4:-1}
bin=${SIDESTEP_BIN:-build/sidestep}
out=$(mktemp -d)
samples=$out/samples.txt
"$bin" experiment "$scenario" --methods "$method" --speeds 0.8 --trials "$trials" --jobs "$jobs" --out "$out/run" \
  > "$out/log.txt" 2>&1 &
pid=$!
while kill -0 "$pid" 2> /dev/null; do
  rss=$(awk '/VmRSS/ {print $2}' "/proc/$pid/status" 2> /dev/null || true)
  done_trials=$(wc -l < "$out/run/trials.jsonl" 2> /dev/null || echo 0)
  [ -n "$rss" ] && echo "$done_trials $rss" >> "$samples"
  sleep 0.5
done
wait "$pid"
python3 - "$samples" "$trials" "$scenario" "$method" "$jobs" > results/memory_soak.txt <<'PY'
import sys
path, trials, scenario, method, jobs = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]
rows = [tuple(map(int, l.split())) for l in open(path) if len(l.split()) == 2]
def rss_at(n):  # first sample at or after n trials written
    return next(r for t, r in rows if t >= n)
at_500 = rss_at(min(500, trials))
last = max(r for t, r in rows if t >= trials * 0.99) if any(t >= trials * 0.99 for t, _ in rows) else rows[-1][1]
peak_after = max(r for t, r in rows if t >= 500)
print(f"$ scripts/memory-soak.sh {trials} {scenario} {method} {jobs}")
print(f"sidestep experiment {scenario} --methods {method} --speeds 0.8 --trials {trials} --jobs {jobs} (one process, sharding off)")
print(f"VmRSS at trial 500: {at_500} kB")
print(f"VmRSS at trial {trials}: {last} kB")
print(f"peak VmRSS after trial 500: {peak_after} kB")
print(f"change 500 -> {trials}: {100.0 * (last - at_500) / at_500:+.1f} %, peak {100.0 * (peak_after - at_500) / at_500:+.1f} % (goal: within 5 %)")
print("trials_written vmrss_kB (every 1000th trial)")
shown = set()
for t, r in rows:
    k = t // 1000
    if k not in shown:
        shown.add(k)
        print(t, r)
PY
cat results/memory_soak.txt
rm -rf "$out"
