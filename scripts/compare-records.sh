#!/usr/bin/env bash
# Are trial records byte-identical to an earlier commit's (issue 14: speed work must not change
# them)? Builds BASE's sidestep in a temporary worktree, then, with both binaries and seed 1:
#  - `sidestep experiment S --trials 1` with every method for every file in scenarios/: its
#    trials.jsonl (every condition) must be the same once the wall-clock fields (wall_time_s,
#    *_us_median) are left out;
#  - `sidestep run S --method M --record` for every file that is a scene itself: the result
#    line and the whole per-tick record must be the same bytes. Conditions with
#    delays.compute_scale > 0 feed measured compute time into the trial (not deterministic by
#    design) and are listed apart.
# Writes results/records_identical.txt. Usage: scripts/compare-records.sh BASE [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
base=${1:?usage: scripts/compare-records.sh BASE_COMMIT [BUILD_DIR]}
build=${2:-build}
tmp=$(mktemp -d)
trap 'git worktree remove --force "$tmp/base" > /dev/null 2>&1 || true; rm -rf "$tmp"' EXIT
git worktree add --detach "$tmp/base" "$base" > /dev/null
launcher=(); command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
CCACHE_BASEDIR="$tmp/base" cmake -S "$tmp/base" -B "$tmp/base/build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" > /dev/null
CCACHE_BASEDIR="$tmp/base" cmake --build "$tmp/base/build" -j2 --target sidestep > /dev/null
cp "$build/sidestep" "$tmp/new"
old="$tmp/base/build/sidestep" new="$tmp/new"
methods=(proposed baseline proposed-paper direct)
same=0 differ=0 rows=()
for s in scenarios/*.yaml; do
  name=$(basename "$s" .yaml)
  "$old" experiment "$s" --methods "$(IFS=,; echo "${methods[*]}")" --trials 1 --jobs 1 --out "$tmp/$name.old" > /dev/null 2>&1
  "$new" experiment "$s" --methods "$(IFS=,; echo "${methods[*]}")" --trials 1 --jobs 1 --out "$tmp/$name.new" > /dev/null 2>&1
  verdict=$(python3 - "$tmp/$name.old/trials.jsonl" "$tmp/$name.new/trials.jsonl" <<'PY'
import json, sys
def rows(path):
    out = {}
    for line in open(path):
        r = json.loads(line)
        key = (r["condition"], r["method"], r["trial"])
        out[key] = {k: v for k, v in r.items() if k != "wall_time_s" and not k.endswith("_us_median")}
    return out
a, b = rows(sys.argv[1]), rows(sys.argv[2])
measured = [k for k in a if "compute_scale" in k[0] and "compute_scale=0," not in k[0] + ","]
fixed = [k for k in a if k not in measured]
bad = [k for k in fixed if a[k] != b.get(k)] + [k for k in b if k not in a]
note = f", {len(measured)} with measured compute time not compared" if measured else ""
print(f"{'same' if not bad else 'DIFFERENT'} ({len(fixed)} trials{note})")
PY
)
  rows+=("| $name | experiment --trials 1, every condition and method | $verdict |")
  [[ $verdict == same* ]] && same=$((same + 1)) || differ=$((differ + 1))
  grep -q '^map:' "$s" || continue  # an experiment file over another scenario: nothing to run alone
  for m in "${methods[@]}"; do
    "$old" run "$s" --method "$m" --seed 1 --record "$tmp/r.old" > "$tmp/o.old"
    "$new" run "$s" --method "$m" --seed 1 --record "$tmp/r.new" > "$tmp/o.new"
    if cmp -s "$tmp/r.old" "$tmp/r.new" && cmp -s "$tmp/o.old" "$tmp/o.new"; then
      verdict="same ($(wc -l < "$tmp/r.new") ticks)"; same=$((same + 1))
    else
      verdict="DIFFERENT"; differ=$((differ + 1))
    fi
    rows+=("| $name | run --method $m --record, every tick | $verdict |")
  done
done
{
  echo "\$ scripts/compare-records.sh $base"
  echo "Records of $(git rev-parse --short "$base") against $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- . ':!results' || echo ' (with uncommitted changes)'), seed 1: $same same, $differ different."
  echo
  echo "| scenario | command | records |"
  echo "|---|---|---|"
  printf '%s\n' "${rows[@]}"
} > results/records_identical.txt
cat results/records_identical.txt
[ "$differ" -eq 0 ]
