#!/bin/bash
# Submits one sleeve map's labelling as a Slurm job array of SHARDS tasks and its merge, which runs
# once every task has ended well (docs/cluster.md).
#
#   SHARDS=16 PROFILE=person.json SIDE=left SUBTASK=all examples/cluster/submit-labels.sh
#
# The settings pass to both jobs through the environment (sbatch exports it by default).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
: "${SHARDS:?set SHARDS to the number of array tasks}"
export SHARDS
array=$(sbatch --parsable --array=0-$((SHARDS - 1)) "$here/label-array.sbatch")
array=${array%%;*}  # --parsable prints "id" or "id;cluster"
sbatch --dependency=afterok:"$array" "$here/label-merge.sbatch"
