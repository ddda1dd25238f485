#!/usr/bin/env bash
# One ablation per field where the `experiments` preset departs from the library default:
# each study runs the proposed stack at the preset's value and at the default, same seeds,
# and results/ablations/FIELD.md gets the table and the command. The fields come from
# `sidestep params --preset experiments` (its bold rows), so a new preset entry gets its
# ablation the next time this runs.
#   scripts/ablations.sh [BUILD_DIR] [TRIALS] [FIELDS]   (defaults: build, 20, every field)
# FIELDS: an extended regex; only matching preset fields are (re)run.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
trials=${2:-20}
only=${3:-}
sidestep="$build/sidestep"
work="$build/ablations"
mkdir -p results/ablations "$work"
# study|extra arguments: the paper's studies (head-on at two speeds) and two suite scenes with movers.
studies=("zshape3|" "zshape6|" "forest|" "person|" "headon|--speeds 0.8,1.2" "crossing|--speeds 1.2" "crowd|")

"$sidestep" params --preset experiments --format md > "$work/params.md"
mapfile -t fields < <(python3 - "$work/params.md" <<'PY'
import sys
for line in open(sys.argv[1]):
    cells = [c.strip() for c in line.strip().strip('|').split('|')]
    if len(cells) > 2 and cells[1].startswith('**'):
        print(f"{cells[0].strip('`')}|{cells[1].strip('*')}|{cells[2]}")
PY
)
for entry in "${fields[@]}"; do
  IFS='|' read -r key preset default <<< "$entry"
  if [[ -n "$only" ]] && ! [[ "$key" =~ $only ]]; then continue; fi
  mkdir -p "$work/$key"
  for s in "${studies[@]}"; do
    IFS='|' read -r study extra <<< "$s"
    # shellcheck disable=SC2086
    "$sidestep" experiment "$study" --methods proposed $extra --sweep "$key=$preset,$default" \
      --trials "$trials" --jobs 2 --out "$work/$key/$study" > /dev/null 2> "$work/$key/$study.log" ||
      { cat "$work/$key/$study.log" >&2; exit 1; }
  done
  python3 - "$work/$key" "$key" "$preset" "$default" "$trials" "${studies[@]}" > "results/ablations/$key.md" <<'PY'
import csv, sys
work, key, preset, default, trials, studies = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5], sys.argv[6:]
def pct(x): return f"{100 * float(x):.0f} %" if x not in ('', None) else "n/a"
def num(x): return f"{float(x):.2f}" if x not in ('', None) else "n/a"
print(f"# Ablation: `{key}`\n")
print(f"The `experiments` preset sets `{key}` to `{preset}`; the library default is `{default}`.")
print(f"Proposed stack, {trials} trials per study and condition, the same seeds for both values.\n")
print("Made by `scripts/ablations.sh` (per study: `sidestep experiment STUDY --methods proposed "
      f"--sweep {key}={preset},{default} --trials {trials}`; head-on and crossing as listed).\n")
print("| study | condition | " + f"success `{preset}` | success `{default}` | median MOTA `{preset}` | median MOTA `{default}` "
      f"| phantom movers / scan `{preset}` | phantom movers / scan `{default}` |")
print("|---|---|---:|---:|---:|---:|---:|---:|")
for s in studies:
    study, extra = s.split('|', 1)
    rows = list(csv.DictReader(open(f"{work}/{study}/summary.csv")))
    by = {}
    for r in rows:
        if r['condition'] == 'all': continue
        parts = r['condition'].split(',')
        value = next((p.split('=', 1)[1] for p in parts if p.startswith(key + '=')), '')
        rest = ','.join(p for p in parts if not p.startswith(key + '='))
        by.setdefault(rest, {})[value] = r
    for rest, v in by.items():
        a, b = v.get(preset, {}), v.get(default, {})
        print(f"| {study} | {rest or '-'} | {pct(a.get('success_rate'))} | {pct(b.get('success_rate'))} | "
              f"{num(a.get('median_mota'))} | {num(b.get('median_mota'))} | "
              f"{num(a.get('median_phantom_dynamic_per_scan'))} | {num(b.get('median_phantom_dynamic_per_scan'))} |")
PY
  echo "ablations: $key done" >&2
done
