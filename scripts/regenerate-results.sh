#!/usr/bin/env bash
# Regenerates everything under results/ from the code (each file names its command):
#   results/summary.md, summary.csv, <study>/, *.svg  sidestep reproduce --extended (the paper's
#                                                     3,800 trials with the baseline beside proposed
#                                                     on every study, issue 11's stress grids, issue
#                                                     12's generalization suite)
#   results/variants/zshape3/                         proposed vs proposed-paper on zshape3
#   results/ablations/<field>.md                      scripts/ablations.sh: each experiments-preset
#                                                     field against its default (10 trials)
#   results/options/<key>.md                          scripts/planner-options.sh: planner options on both
#                                                     stacks (feasibility check, command look-ahead)
#   results/tracking_moving1.txt                      sidestep track on the annotated real sequence
#                                                     (experiments' tracker, both circles; the paper's)
#   results/benchmarks.txt                            scripts/benchmarks.sh (medians of 5)
#   README.md tables                                  scripts/readme-tables.sh (from the files above)
#   results/frame_headon.png                          one rendered frame of a head-on trial
#   docs/parameters.md                                sidestep params (every parameter)
# Needs ../shared for the real-data part (skipped with a message when absent).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
B=build/sidestep

$B params --preset experiments --format md > docs/parameters.md

$B reproduce --extended --out results

$B experiment zshape3 --methods proposed,proposed-paper --out results/variants/zshape3 > /dev/null

bash scripts/ablations.sh build 10
bash scripts/planner-options.sh build 20

shared=../shared/data/real/leg-tracker/general_tracking_moving_1
if [ -d "$shared" ]; then
  {
    for background in none self; do
      for circle in chord lsq; do
        echo "\$ $B track $shared --odom $shared/odom.csv --gt $shared/gt_people.csv --circle $circle --background $background"
        $B track "$shared" --odom "$shared/odom.csv" --gt "$shared/gt_people.csv" --circle "$circle" --background "$background"
        echo
      done
      echo "\$ $B track $shared --odom $shared/odom.csv --gt $shared/gt_people.csv --preset paper --background $background"
      $B track "$shared" --odom "$shared/odom.csv" --gt "$shared/gt_people.csv" --preset paper --background "$background"
      echo
    done
  } > results/tracking_moving1.txt 2>&1
else
  echo "regenerate-results: ../shared absent, results/tracking_moving1.txt not regenerated" >&2
fi

rm -rf /tmp/sidestep-frames
$B run scenarios/headon.yaml --method proposed --seed 1 --frames /tmp/sidestep-frames --every 10 --size 800x600 > /dev/null
cp /tmp/sidestep-frames/frame_000060.png results/frame_headon.png

bash scripts/benchmarks.sh build results/benchmarks.txt > /dev/null
bash scripts/readme-tables.sh
echo "regenerate-results: done"
