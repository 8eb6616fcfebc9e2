#!/bin/sh
# tofmpi export-dataset as a Slurm array job: array task K of N exports the K-th slice of the
# accepted frames of the review projects into one shared dataset folder; a requeued task finishes
# its slice (--resume). Merge the shards with merge.sbatch as a job that depends on this one
# (submit.sh submits both). The split is the same in every task (a seeded shuffle).
#
#   TOFMPI_OUT=/shared/ds TOFMPI_INPUTS='/shared/gt/*.tofmpi.json' \
#     sbatch --array=1-8 --cpus-per-task=4 packaging/cluster/dataset.sbatch
#
# Environment (sbatch passes the submitting shell's variables on to the job):
#   TOFMPI_OUT     the shared dataset folder, the same path on every node (required)
#   TOFMPI_INPUTS  the review projects (batch-gt's or the studio's), separated by spaces;
#                  patterns are expanded (required)
#   TOFMPI_ARGS    further export-dataset options, split at spaces, e.g. "--split 4:1 --seed 7 --npy"
#   TOFMPI_SHARDS  N, the number of shards (default: the array's task count; set it when a
#                  single task is submitted again: TOFMPI_SHARDS=8 sbatch --array=3 dataset.sbatch)
#   TOFMPI_JOBS    frames worked on at once (default: the task's CPUs, --cpus-per-task, else 1)
#   TOFMPI         the tofmpi program (default: tofmpi on the PATH)
#SBATCH --job-name=tofmpi-dataset
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=tofmpi-dataset-%A_%a.out
set -eu
: "${TOFMPI_OUT:?dataset.sbatch: set TOFMPI_OUT to the shared dataset folder}"
: "${TOFMPI_INPUTS:?dataset.sbatch: set TOFMPI_INPUTS to the review projects}"
: "${SLURM_ARRAY_TASK_ID:?dataset.sbatch: submit it as an array job (sbatch --array=1-N dataset.sbatch)}"
shards=${TOFMPI_SHARDS:-${SLURM_ARRAY_TASK_COUNT:?}}
if [ "$SLURM_ARRAY_TASK_ID" -lt 1 ] || [ "$SLURM_ARRAY_TASK_ID" -gt "$shards" ]; then
  echo "dataset.sbatch: array task $SLURM_ARRAY_TASK_ID is not one of the shards 1-$shards (use" \
       "--array=1-$shards, or set TOFMPI_SHARDS)" >&2
  exit 2
fi
# The inputs and options are split into words and their patterns expanded on purpose.
# shellcheck disable=SC2086
exec "${TOFMPI:-tofmpi}" export-dataset $TOFMPI_INPUTS --out "$TOFMPI_OUT" \
     --shard "$SLURM_ARRAY_TASK_ID/$shards" --jobs "${TOFMPI_JOBS:-${SLURM_CPUS_PER_TASK:-1}}" --resume --quiet \
     ${TOFMPI_ARGS:-}
