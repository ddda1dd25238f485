#!/usr/bin/env bash
# Planner options measured on both stacks (issue 12): each option's two values, the same seeds,
# proposed and baseline, on the paper's head-on study and suite scenes; results/options/KEY.md
# gets the table and the command.
#   scripts/planner-options.sh [BUILD_DIR] [TRIALS]     (defaults: build, 20)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
trials=${2:-20}
sidestep="$build/sidestep"
work="$build/options"
mkdir -p results/options "$work"
# key|value A (the option)|value B (the default)|studies (study:extra arguments, space-separated)
options=(
  "planner.teb.costmap_feasibility_check|true|false|headon:--speeds=0.4,0.8,1.2 zshape3: forest: crossing: doorway: crowd: stopgo: headon_range3:"
  "planner.teb.control_look_ahead_poses|3|1|headon:--speeds=0.4,0.8,1.2 headon_delay: headon_range3: crowd: doorway:"
)
for entry in "${options[@]}"; do
  IFS='|' read -r key a b studies <<< "$entry"
  mkdir -p "$work/$key"
  for s in $studies; do
    study=${s%%:*}
    extra=${s#*:}
    extra=${extra/=/ }
    # shellcheck disable=SC2086
    "$sidestep" experiment "$study" --methods proposed,baseline $extra --sweep "$key=$a,$b" \
      --trials "$trials" --jobs 2 --out "$work/$key/$study" > /dev/null 2> "$work/$key/$study.log" ||
      { cat "$work/$key/$study.log" >&2; exit 1; }
  done
  python3 - "$work/$key" "$key" "$a" "$b" "$trials" $studies > "results/options/$key.md" <<'PY'
import csv, sys
work, key, a, b, trials, studies = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5], sys.argv[6:]
def pct(x): return f"{100 * float(x):.0f} %" if x not in ('', None) else "n/a"
print(f"# Planner option: `{key}`\n")
print(f"`{a}` against the default `{b}`, both stacks, {trials} trials per study, method and condition, the same seeds.\n")
print(f"Made by `scripts/planner-options.sh` (per study: `sidestep experiment STUDY --methods proposed,baseline "
      f"--sweep {key}={a},{b} --trials {trials}`; head-on at the speeds listed).\n")
print(f"| study | condition | proposed `{a}` | proposed `{b}` | baseline `{a}` | baseline `{b}` |")
print("|---|---|---:|---:|---:|---:|")
for s in studies:
    study = s.split(':', 1)[0]
    by = {}
    for r in csv.DictReader(open(f"{work}/{study}/summary.csv")):
        if r['condition'] == 'all': continue
        parts = r['condition'].split(',')
        value = next((p.split('=', 1)[1] for p in parts if p.startswith(key + '=')), '')
        rest = ','.join(p for p in parts if not p.startswith(key + '='))
        by.setdefault(rest, {})[(r['method'], value)] = r['success_rate']
    for rest, v in by.items():
        cells = [pct(v.get((m, x))) for m in ('proposed', 'baseline') for x in (a, b)]
        print(f"| {study} | {rest or '-'} | " + " | ".join(cells) + " |")
PY
  echo "planner-options: $key done" >&2
done
