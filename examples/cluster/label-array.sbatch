#!/bin/bash
# One shard of a sleeve map's labelling per task of a Slurm job array: task K of a K-task array
# (--array=0-(K-1)) runs `label_configurations --shard SLURM_ARRAY_TASK_ID --num-shards
# SLURM_ARRAY_TASK_COUNT` on its own node's cores; label-merge.sbatch then joins the shards
# (submit-labels.sh submits both). No MPI needed (docs/cluster.md).
#
#   sbatch --array=0-15 --cpus-per-task=8 examples/cluster/label-array.sbatch
#
# Settings (environment): as label-mpi.sbatch (TOORAD_BIN, PROFILE, SIDE, SUBTASK, SAMPLES, SEED,
# OUT); shard K of S is written to OUT.shard-K-of-S. A shard that stopped resumes when its task
# runs again.
#SBATCH --job-name=toorad-label-shard
#SBATCH --array=0-3
#SBATCH --cpus-per-task=8
#SBATCH --time=01:00:00
#SBATCH --output=toorad-label-%A-%a.log
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?run as a job array (sbatch --array=0-K), or set SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT}"
: "${SLURM_ARRAY_TASK_COUNT:?SLURM_ARRAY_TASK_COUNT is not set: Slurm sets it for a job array}"
# The shards are the task ids 0 .. count-1: an array with gaps or a step would leave indices unlabelled.
if [[ -n "${SLURM_ARRAY_TASK_MIN:-}" && ( "$SLURM_ARRAY_TASK_MIN" != 0 ||
      "${SLURM_ARRAY_TASK_MAX:-}" != $((SLURM_ARRAY_TASK_COUNT - 1)) ) ]]; then
  echo "label-array.sbatch: the array must be 0-$((SLURM_ARRAY_TASK_COUNT - 1)) without gaps" \
       "(it is $SLURM_ARRAY_TASK_MIN-${SLURM_ARRAY_TASK_MAX:-?} with $SLURM_ARRAY_TASK_COUNT tasks)" >&2
  exit 2
fi
bin=${TOORAD_BIN:-build/release/examples}
side=${SIDE:-left}
subtask=${SUBTASK:-all}
out=${OUT:-labels-$side-$subtask.csv}
args=(--side "$side" --subtask "$subtask" --samples "${SAMPLES:-16000}" --seed "${SEED:-1}"
      --threads "${SLURM_CPUS_PER_TASK:-1}" --shard "$SLURM_ARRAY_TASK_ID" --num-shards "$SLURM_ARRAY_TASK_COUNT"
      --out "$out.shard-$SLURM_ARRAY_TASK_ID-of-$SLURM_ARRAY_TASK_COUNT")
if [[ -n "${PROFILE:-}" ]]; then args+=(--profile "$PROFILE"); fi
"$bin/label_configurations" "${args[@]}"
