#!/usr/bin/env bash
# Regenerates the README's tables from results/ (never edit them by hand):
#   headline  results/summary.csv (sidestep reproduce --extended: both stacks on every study)
#   speed     results/benchmarks.txt (build/sidestep_bench medians and counters), reproduce_time.txt,
#             memory_soak.txt; goals listed below
#   suite     results/summary.csv (sidestep reproduce --extended): the generalization suite, in
#             docs/robustness.md
# Each table sits between "<!-- generated:NAME -->" and "<!-- /generated:NAME -->".
# Usage: scripts/readme-tables.sh [--check]   (--check: exit 1 when README.md is stale)
set -euo pipefail
cd "$(dirname "$0")/.."
readme=README.md

# study|label: the rows of the headline table, in order.
studies=(
  "zshape3|Z map, 3 new obstacles"
  "zshape6|Z map, 6 new obstacles"
  "forest|obstacle forest, 6 in each of 3 areas"
  "person|1 walker at 0.5 m/s + standing people"
  "headon|head-on mover, 0.4-1.2 m/s, all speeds"
)
# benchmark (as in benchmarks.txt, before _median)|goal [us] (empty: none)|what it measures
benchmarks=(
  "BM_TrackerScan|12|tracker, one 751-beam scan, 10 obstacles"
  "BM_TebCycle|600|TEB cycle, 10 obstacles (3 dynamic), alternatives"
  "BM_BaselineCycle||costmap, converter and TEB cycle"
  "BM_TrackerCrowd/100/751/0|60|tracker, one scan with 100 movers in view"
  "BM_TebCycleCrowd100|1000|TEB cycle, 100 obstacles (30 dynamic)"
  "BM_LidarScan/20|150|lidar scan, 20 walking people"
  "BM_Trial/zshape6_30s||a 30 s trial of proposed, no rendering"
)
# benchmark|counter|goal (at least)|what: closed-loop rates from benchmarks.txt's counters.
rates=(
  "BM_Hall/proposed/100|cpu_real_time_factor|100|\`proposed\`, 30 m x 24 m hall, 100 walkers: sim time / CPU time"
  "BM_Hall/baseline/100|cpu_real_time_factor|100|\`baseline\`, the same hall"
)

# The generalization suite (issue 12), in the order of reproduce --extended.
suite_studies=(crossing overtaking doorway crowd crowd_social stopgo headon_range3 headon_delay headon_stress_predict)

# csv_rows FILE: the CSV's records with fields joined by tabs (quoted fields may hold commas).
csv_rows() {
  awk '{
    out = ""; field = ""; quoted = 0
    for (i = 1; i <= length($0); i++) {
      ch = substr($0, i, 1)
      if (ch == "\"") { quoted = !quoted; continue }
      if (ch == "," && !quoted) { out = out field "\t"; field = ""; continue }
      field = field ch
    }
    print out field
  }' "$1"
}

# suite_table: per study and condition, both stacks' success and proposed's tracking figures.
suite_table() {
  echo "| study | condition | \`proposed\` | \`baseline\` | proposed ≥ baseline | median MOTA | median phantom movers / scan |"
  echo "|---|---|---|---|---|---:|---:|"
  [ -f results/summary.csv ] || return 0
  local study
  for study in "${suite_studies[@]}"; do
    csv_rows results/summary.csv | awk -F'\t' -v s="$study" '
      NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
      $col["experiment"] == s {
        key = $col["condition"]; if (key == "") key = "-"
        if (!(key in seen)) { seen[key] = 1; order[++n] = key }
        cell = sprintf("%.1f %% [%.1f, %.1f]", 100 * $col["success_rate"], 100 * $col["wilson_low"], 100 * $col["wilson_high"])
        rate[key, $col["method"]] = $col["success_rate"]; text[key, $col["method"]] = cell
        if ($col["method"] == "proposed") { mota[key] = $col["median_mota"]; phantom[key] = $col["median_phantom_dynamic_per_scan"] }
      }
      END {
        for (k = 1; k <= n; k++) {
          key = order[k]
          verdict = (rate[key, "proposed"] + 0 >= rate[key, "baseline"] + 0) ? "yes" : "**no**"
          printf "| %s | %s | %s | %s | %s | %s | %s |\n", s, key, text[key, "proposed"], text[key, "baseline"], verdict,
                 (mota[key] == "" ? "n/a" : sprintf("%.2f", mota[key])), (phantom[key] == "" ? "n/a" : sprintf("%.3f", phantom[key]))
        }
      }'
  done
}

# overall_rate STUDY METHOD FILE...: "100.0 % [92.9, 100.0]|trials|paper rate" from the first
# file holding the study's overall row for the method (condition empty or "all").
overall_rate() {
  local study=$1 method=$2
  shift 2
  for f in "$@"; do
    [ -f "$f" ] || continue
    local row
    row=$(awk -F, -v s="$study" -v m="$method" '
      NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
      $col["experiment"] == s && $col["method"] == m && ($col["condition"] == "" || $col["condition"] == "all") {
        paper = $col["paper_success_rate"]
        printf "%.1f %% [%.1f, %.1f]|%d|%s\n", 100 * $col["success_rate"], 100 * $col["wilson_low"],
               100 * $col["wilson_high"], $col["trials"], (paper == "" ? "" : sprintf("%.2f %%", 100 * paper))
        exit
      }' "$f")
    if [ -n "$row" ]; then echo "$row"; return; fi
  done
}

headline_table() {
  echo "| study | trials per method | \`proposed\` | \`baseline\` | the paper (\`proposed\`) |"
  echo "|---|---:|---|---|---|"
  local row study label p b
  for row in "${studies[@]}"; do
    study=${row%%|*}
    label=${row#*|}
    p=$(overall_rate "$study" proposed results/summary.csv)
    [ -n "$p" ] || continue
    b=$(overall_rate "$study" baseline results/summary.csv)
    IFS='|' read -r p_rate p_trials p_paper <<<"$p"
    local b_rate="not run"
    [ -n "$b" ] && b_rate=${b%%|*}
    echo "| $study: $label | $p_trials | $p_rate | $b_rate | ${p_paper:-no rate given} |"
  done
}

speed_table() {
  echo "| benchmark | what | median | goal |"
  echo "|---|---|---:|---|"
  local row name goal what
  for row in "${benchmarks[@]}"; do
    IFS='|' read -r name goal what <<<"$row"
    awk -v n="$name" -v goal="$goal" -v what="$what" '
      # "BM_X/repeats:5_median  18.9 us  18.8 us  5 ..." or "BM_X/.../real_time_median 187 ms ..."
      {
        base = $1; sub(/_median$/, "", base); gsub(/\/(repeats|iterations):[0-9]+|\/real_time/, "", base)
        if ($1 !~ /_median$/ || base != n) next
        t = $2; unit = $3
        us = (unit == "ns") ? t / 1000 : (unit == "ms") ? t * 1000 : (unit == "s") ? t * 1e6 : t
        verdict = (goal == "") ? "" : (us <= goal + 0 ? sprintf("<= %s us: met", goal) : sprintf("<= %s us: not met", goal))
        printf "| %s | %s | %s %s | %s |\n", n, what, t, unit, verdict
        exit
      }' results/benchmarks.txt
  done
  local counter
  for row in "${rates[@]}"; do
    IFS='|' read -r name counter goal what <<<"$row"
    awk -v n="$name" -v c="$counter" -v goal="$goal" -v what="$what" '
      {
        base = $1; sub(/_median$/, "", base); gsub(/\/(repeats|iterations):[0-9]+|\/real_time/, "", base)
        if ($1 !~ /_median$/ || base != n) next
        for (i = 2; i <= NF; i++) if (index($i, c "=") == 1) v = substr($i, length(c) + 2) + 0
        verdict = v >= goal + 0 ? sprintf(">= %sx: met", goal) : sprintf(">= %sx: not met", goal)
        printf "| %s | %s | %.0fx real time per core | %s |\n", n, what, v, verdict
        exit
      }' results/benchmarks.txt
  done
  # results/reproduce_time.txt (scripts/time-reproduce.sh): "wall: 1 min 27 s", then "time: 87.03 s wall, ..."
  awk '/^time: / { s = $2 + 0; printf "| sidestep reproduce | the paper'"'"'s 3,800 trials, --jobs 2 ([results/reproduce_time.txt](results/reproduce_time.txt)) | %d min %d s | <= 2 min: %s |\n", s / 60, s % 60, s <= 120 ? "met" : "not met" }' results/reproduce_time.txt
  # results/memory_soak.txt (scripts/memory-soak.sh): "change 500 -> 10000: +1.0 %, peak +2.0 % (goal: within 5 %)"
  awk '/^change / { c = $5; p = $8; gsub(/[+,%]/, "", c); gsub(/[+,%]/, "", p); ok = (c + 0 <= 5 && c + 0 >= -5 && p + 0 <= 5 && p + 0 >= -5) ? "met" : "not met"
                    printf "| memory soak | resident memory, trial 500 to 10,000 ([results/memory_soak.txt](results/memory_soak.txt)) | %s %%, peak %s %% | within 5 %%: %s |\n", $5, $8, ok }' results/memory_soak.txt
}

# splice NAME: replace the lines between the NAME markers of $readme by the table.
splice() {
  local name=$1 table=$2 out=$3
  awk -v begin="<!-- generated:$name" -v end="<!-- /generated:$name -->" -v table="$table" '
    index($0, begin) == 1 { print; print table; skipping = 1; next }
    index($0, end) == 1 { skipping = 0 }
    !skipping { print }' "$out" > "$out.tmp"
  mv "$out.tmp" "$out"
}

# regenerate FILE NAME...: splices the named tables into FILE (with --check: reports a stale FILE).
stale=0
regenerate() {
  local file=$1
  shift
  local work
  work=$(mktemp)
  cp "$file" "$work"
  for name in "$@"; do splice "$name" "$("${name}_table")" "$work"; done
  if [ "$mode" = "--check" ]; then
    if ! diff -u "$file" "$work"; then
      echo "readme-tables: $file is stale; run scripts/readme-tables.sh" >&2
      stale=1
    fi
  else
    cp "$work" "$file"
  fi
  rm -f "$work" "$work.tmp"
}

mode=${1:-}
regenerate "$readme" headline speed
regenerate docs/robustness.md suite
exit "$stale"
