#!/usr/bin/env bash
# Where a trial's time goes (issue 14): runs `sidestep run` under valgrind's callgrind for
# each scenario and method and splits the instructions executed by run_trial into its stages
# (inclusive counts of the stage entry points). Instruction counts do not depend on the
# machine's load. The hall columns run BM_Hall/M/100 (sidestep_bench: 100 walkers; each of
# its three repetitions is an untimed trial that fills the known-map cache, then a timed
# one); the goal field that setup computes is left out of both the stage and the total. Writes results/profile.md.
# Usage: scripts/profile-trial.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
tmp=$(mktemp -d)
runs=("zshape6 proposed" "zshape6 baseline" "headon proposed" "headon baseline" "hall100 proposed" "hall100 baseline")
for r in "${runs[@]}"; do
  set -- $r
  if [[ $1 == hall100 ]]; then
    command=("$build/sidestep_bench" "--benchmark_filter=^BM_Hall/$2/100/" --benchmark_repetitions=1)
  else
    command=("$build/sidestep" run "scenarios/$1.yaml" --method "$2")
  fi
  valgrind --tool=callgrind --callgrind-out-file="$tmp/$1-$2.out" "${command[@]}" > /dev/null 2> "$tmp/$1-$2.err"
  callgrind_annotate --inclusive=yes --threshold=100 "$tmp/$1-$2.out" > "$tmp/$1-$2.txt" 2> /dev/null
done
python3 - "$tmp" "${runs[@]}" > results/profile.md <<'PY'
import re, sys
tmp, runs = sys.argv[1], sys.argv[2:]
stages = [  # (stage, symbols whose inclusive counts add up to it)
    ("physics (Box2D, people)", ["sidestep::sim::World::step_physics_tick("]),
    ("lidar (ray casts)", ["sidestep::sim::World::scan_into("]),
    ("tracker", ["sidestep::tracker::Tracker::process("]),
    ("costmap + converter (baseline perception)", ["sidestep::bench::CostmapConverterPerception::perceive("]),
    ("TEB", ["sidestep::planner::TebPlanner::plan("]),
    ("global planner (obstacle layer, A*)", ["sidestep::bench::GlobalPathProvider::observe(",
                                             "sidestep::bench::GlobalPathProvider::path(",
                                             "sidestep::bench::GlobalPathProvider::GlobalPathProvider("]),
    ("MOT scoring (CLEAR MOT per scan)", ["sidestep::bench::TrialMotScorer::add_frame("]),
]
def inclusive(text, symbol):
    total = 0
    for line in text.splitlines():
        m = re.match(r"\s*([\d,]+)\s+\([^)]*\)\s+\S*?:(.*)", line)
        if m and m.group(2).startswith(symbol):
            total = max(total, int(m.group(1).replace(",", "")))
    return total
print("# Where a trial's time goes")
print()
print("Made by `scripts/profile-trial.sh` (valgrind callgrind on `sidestep run scenarios/S.yaml --method M`,")
print("seed 1): instructions executed per stage as a share of run_trial's. Instruction counts do not")
print("depend on the load of the machine; time per instruction differs between stages (the TEB's")
print("divisions and square roots cost more than the lidar's loads), so these shares are a guide.")
print("Records (trials.jsonl, written once per trial) are below 0.1 % and not listed. hall100: BM_Hall/M/100")
print("(bench/benchmarks/bm_hall.cpp, 100 walkers), its six trials without the known map's goal field (setup).")
print()
header = "| stage | " + " | ".join(r.replace(" ", " / ") for r in runs) + " |"
print(header)
print("|---|" + "---:|" * len(runs))
texts = {r: open(f"{tmp}/{r.replace(' ', '-')}.txt").read() for r in runs}
setup = {r: inclusive(texts[r], "sidestep::planner::GlobalPlanner::compute_goal_field(") if r.startswith("hall")
         else 0 for r in runs}  # BM_Hall's untimed first trial
totals = {r: inclusive(texts[r], "sidestep::bench::run_trial(") - setup[r] for r in runs}
rest = {r: totals[r] for r in runs}
for name, symbols in stages:
    cells = []
    for r in runs:
        v = sum(inclusive(texts[r], s) for s in symbols)
        if name.startswith("global planner"):
            v -= setup[r]
        rest[r] -= v
        cells.append(f"{100.0 * v / totals[r]:.1f} %" if totals[r] else "-")
    print(f"| {name} | " + " | ".join(cells) + " |")
print("| rest of the loop (snapshots, metrics, stacks' glue) | " +
      " | ".join(f"{100.0 * rest[r] / totals[r]:.1f} %" for r in runs) + " |")
print("| run_trial, instructions | " + " | ".join(f"{totals[r] / 1e6:.0f} M" for r in runs) + " |")
PY
rm -rf "$tmp"
cat results/profile.md
