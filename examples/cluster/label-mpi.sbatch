#!/bin/bash
# One sleeve map's labelling as one MPI job over every task Slurm allocates: label_configurations
# under srun (or mpirun), one rank per task, --cpus-per-task threads per rank (docs/cluster.md).
#
#   sbatch --ntasks=8 --cpus-per-task=16 examples/cluster/label-mpi.sbatch
#   PROFILE=person.json SIDE=right SUBTASK=forearm sbatch examples/cluster/label-mpi.sbatch
#
# Settings (environment): TOORAD_BIN (the built examples; default build/release/examples, a build
# with -DTOORAD_WITH_MPI=ON), PROFILE (default: the built-in person), SIDE (left), SUBTASK (all),
# SAMPLES (16000), SEED (1), OUT (labels-SIDE-SUBTASK.csv), LAUNCH (how ranks start: default
# `srun`, which needs Slurm's PMI support for the MPI library — `srun --mpi=list` shows it; or
# `mpirun`, which reads the allocation itself). The file is the same bytes for any task count, and
# a resubmitted job resumes it.
#SBATCH --job-name=toorad-label
#SBATCH --ntasks=4
#SBATCH --cpus-per-task=8
#SBATCH --time=01:00:00
#SBATCH --output=toorad-label-%j.log
set -euo pipefail
bin=${TOORAD_BIN:-build/release/examples}
side=${SIDE:-left}
subtask=${SUBTASK:-all}
args=(--side "$side" --subtask "$subtask" --samples "${SAMPLES:-16000}" --seed "${SEED:-1}"
      --threads "${SLURM_CPUS_PER_TASK:-1}" --out "${OUT:-labels-$side-$subtask.csv}")
if [[ -n "${PROFILE:-}" ]]; then args+=(--profile "$PROFILE"); fi
# shellcheck disable=SC2086  # LAUNCH is a command and its options
${LAUNCH:-srun} "$bin/label_configurations" "${args[@]}"
