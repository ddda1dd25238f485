#!/usr/bin/env bash
# One sidestep experiment split across a Slurm job array, one shard per array task, then
# merged by a dependent job. Usage (from the repository root, after scripts/build.sh):
#
#   sbatch --array=1-8 scripts/slurm-sweep.sh            # headon, 8 shards
#   EXPERIMENT=forest sbatch --array=1-4 scripts/slurm-sweep.sh
#
# Each task runs `sidestep experiment NAME --shard K/N --resume`: a requeued or re-submitted
# task continues its own trials.jsonl. The last task to start submits the merge job, which
# waits for the whole array (afterok) and writes OUT/merged/{trials.jsonl,summary.*}.
# Records are identical for any shard count, so the merged result equals one long run.
#SBATCH --job-name=sidestep-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=sidestep-sweep-%A_%a.log
set -euo pipefail

EXPERIMENT=${EXPERIMENT:-headon}
OUT=${OUT:-sweep/${EXPERIMENT}}
SIDESTEP=${SIDESTEP:-build/sidestep}
EXTRA=${EXTRA:-}   # e.g. EXTRA="--trials 50 --seed 2"

if [[ -z "${SLURM_ARRAY_TASK_ID:-}" ]]; then
  echo "slurm-sweep.sh: submit it as a job array: sbatch --array=1-N $0" >&2
  exit 2
fi
K=${SLURM_ARRAY_TASK_ID}
N=${SLURM_ARRAY_TASK_COUNT:-${SLURM_ARRAY_TASK_MAX}}

# shellcheck disable=SC2086  # EXTRA is a list of flags
"${SIDESTEP}" experiment "${EXPERIMENT}" --shard "${K}/${N}" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --resume --out "${OUT}/shard-${K}" ${EXTRA}

if [[ "${K}" == "${SLURM_ARRAY_TASK_MAX}" ]]; then
  sbatch --dependency="afterok:${SLURM_ARRAY_JOB_ID}" --job-name=sidestep-merge \
    --output="sidestep-merge-%j.log" \
    --wrap="${SIDESTEP} merge ${OUT}/shard-* --out ${OUT}/merged"
fi
