#!/usr/bin/env bash
# Memory soak (issue 14): TRIALS trials of one experiment in one process, sharding off; samples
# the process's resident memory (VmRSS) every 0.25 s against the trials written so far, takes
# the whole run's peak from the kernel when it ends (getrusage ru_maxrss: it also covers the
# summaries written after the last trial, which can fall between two samples) and writes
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
trap 'rm -rf "$out"' EXIT
python3 - "$bin" "$out" "$trials" "$scenario" "$method" "$jobs" > "$out/report.txt" <<'PY'
import os, subprocess, sys, time
binary, out, trials, scenario, method, jobs = sys.argv[1], sys.argv[2], int(sys.argv[3]), *sys.argv[4:]
cmd = [binary, "experiment", scenario, "--methods", method, "--speeds", "0.8", "--trials", str(trials),
       "--jobs", jobs, "--out", os.path.join(out, "run")]
with open(os.path.join(out, "log.txt"), "wb") as log:
    proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
pid = proc.pid
trials_file = os.path.join(out, "run", "trials.jsonl")
rows, written, offset = [], 0, 0  # (trials written, VmRSS kB) samples
while True:
    done, status, usage = os.wait4(pid, os.WNOHANG)  # reaps it with its rusage
    if done == pid:
        break
    try:
        with open(f"/proc/{pid}/status") as f:
            rss = next(int(l.split()[1]) for l in f if l.startswith("VmRSS:"))
        with open(trials_file, "rb") as f:  # count the new lines only
            f.seek(offset)
            chunk = f.read()
        offset += len(chunk)
        written += chunk.count(b"\n")
        rows.append((written, rss))
    except (OSError, StopIteration):
        pass  # not started yet, or just exited
    time.sleep(0.25)
proc.returncode = os.waitstatus_to_exitcode(status)
if proc.returncode != 0:
    sys.exit(f"memory-soak: {' '.join(cmd)} failed; its log: {open(os.path.join(out, 'log.txt')).read()[-2000:]}")
peak = usage.ru_maxrss  # [kB] the process's largest resident set over its whole life
at_500 = next(r for t, r in rows if t >= min(500, trials))
at_end = [r for t, r in rows if t >= trials]
last = max(at_end) if at_end else rows[-1][1]
print(f"$ scripts/memory-soak.sh {trials} {scenario} {method} {jobs}")
print(f"sidestep experiment {scenario} --methods {method} --speeds 0.8 --trials {trials} --jobs {jobs} (one process, sharding off)")
print(f"VmRSS at trial 500: {at_500} kB")
print(f"VmRSS after trial {trials} (the read-back and the summaries), largest sample: {last} kB")
print(f"peak resident set of the whole run (getrusage ru_maxrss): {peak} kB")
print(f"change 500 -> {trials}: {100.0 * (last - at_500) / at_500:+.1f} %, peak {100.0 * (peak - at_500) / at_500:+.1f} % (goal: within 5 %)")
print(f"trials_written vmrss_kB (the first sample of every 1000 trials, then the last; {len(rows)} samples every 0.25 s)")
shown = set()
for i, (t, r) in enumerate(rows):
    if t // 1000 not in shown or i == len(rows) - 1:
        shown.add(t // 1000)
        print(t, r)
PY
cp "$out/report.txt" results/memory_soak.txt
cat results/memory_soak.txt
