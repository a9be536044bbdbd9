#!/bin/bash
# Joins the SHARDS shards of label-array.sbatch into OUT (label_configurations --merge), after the
# array has ended well: submit-labels.sh submits it with --dependency=afterok:<array job>.
#
#   SHARDS=16 sbatch --dependency=afterok:1234 examples/cluster/label-merge.sbatch
#
# Settings (environment): SHARDS (the array's task count), TOORAD_BIN, SIDE, SUBTASK, OUT as for
# label-array.sbatch. Every shard file must be there; the merge refuses shards of different samples.
#SBATCH --job-name=toorad-label-merge
#SBATCH --ntasks=1
#SBATCH --time=00:10:00
#SBATCH --output=toorad-label-merge-%j.log
set -euo pipefail
: "${SHARDS:?set SHARDS to the task count of the job array}"
bin=${TOORAD_BIN:-build/release/examples}
side=${SIDE:-left}
subtask=${SUBTASK:-all}
out=${OUT:-labels-$side-$subtask.csv}
shards=()
for ((k = 0; k < SHARDS; ++k)); do
  shard="$out.shard-$k-of-$SHARDS"
  if [[ ! -f "$shard" ]]; then
    echo "label-merge.sbatch: $shard is missing (did array task $k end well?)" >&2
    exit 2
  fi
  shards+=("$shard")
done
"$bin/label_configurations" --merge "${shards[@]}" --out "$out"
