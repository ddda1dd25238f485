#!/usr/bin/env bash
# The same sweep as scripts/slurm-sweep.sh, on one machine (or several, with -S) with GNU
# parallel: N shards, each a `sidestep experiment --shard K/N`, then `sidestep merge`.
# Usage: scripts/parallel-sweep.sh [EXPERIMENT] [SHARDS]   (defaults: headon 4)
#   across hosts: PARALLEL_OPTS="-S host1,host2 --wd $PWD" scripts/parallel-sweep.sh headon 8
set -euo pipefail
EXPERIMENT=${1:-headon}
SHARDS=${2:-4}
OUT=${OUT:-sweep/${EXPERIMENT}}
SIDESTEP=${SIDESTEP:-build/sidestep}

# shellcheck disable=SC2086  # PARALLEL_OPTS is a list of options
parallel ${PARALLEL_OPTS:-} --jobs "${SHARDS}" --halt now,fail=1 \
  "${SIDESTEP}" experiment "${EXPERIMENT}" --shard {}/"${SHARDS}" --jobs 1 --resume \
  --out "${OUT}/shard-{}" ::: $(seq 1 "${SHARDS}")
"${SIDESTEP}" merge "${OUT}"/shard-* --out "${OUT}/merged"
