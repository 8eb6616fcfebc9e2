#!/bin/sh
# tofmpi batch-gt as a Slurm array job: array task K of N works the K-th slice of the frames of
# all recordings into one shared folder; a requeued task finishes its slice (--resume). Merge the
# shards with merge.sbatch as a job that depends on this one (submit.sh submits both).
#
#   TOFMPI_OUT=/shared/gt TOFMPI_INPUTS='/shared/rec/*.bin' \
#     sbatch --array=1-16 --cpus-per-task=4 packaging/cluster/gt.sbatch
#
# Environment (sbatch passes the submitting shell's variables on to the job):
#   TOFMPI_OUT     the shared output folder, the same path on every node (required)
#   TOFMPI_INPUTS  the recordings, separated by spaces; patterns are expanded (required)
#   TOFMPI_ARGS    further batch-gt options, split at spaces, e.g. "--preset paper --mode physical"
#   TOFMPI_ACCEPT_IF  the acceptance rule, one argument, e.g. "inlier_fraction >= 0.2 && warnings <= 1"
#   TOFMPI_SHARDS  N, the number of shards (default: the array's task count; set it when a
#                  single task is submitted again: TOFMPI_SHARDS=16 sbatch --array=3 gt.sbatch)
#   TOFMPI_JOBS    frames worked on at once (default: the task's CPUs, --cpus-per-task, else 1)
#   TOFMPI         the tofmpi program (default: tofmpi on the PATH)
#SBATCH --job-name=tofmpi-gt
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=tofmpi-gt-%A_%a.out
set -eu
: "${TOFMPI_OUT:?gt.sbatch: set TOFMPI_OUT to the shared output folder}"
: "${TOFMPI_INPUTS:?gt.sbatch: set TOFMPI_INPUTS to the recordings}"
: "${SLURM_ARRAY_TASK_ID:?gt.sbatch: submit it as an array job (sbatch --array=1-N gt.sbatch)}"
shards=${TOFMPI_SHARDS:-${SLURM_ARRAY_TASK_COUNT:?}}
if [ "$SLURM_ARRAY_TASK_ID" -lt 1 ] || [ "$SLURM_ARRAY_TASK_ID" -gt "$shards" ]; then
  echo "gt.sbatch: array task $SLURM_ARRAY_TASK_ID is not one of the shards 1-$shards (use --array=1-$shards," \
       "or set TOFMPI_SHARDS)" >&2
  exit 2
fi
# The inputs and options are split into words and their patterns expanded on purpose.
# shellcheck disable=SC2086
set -- $TOFMPI_INPUTS
set -- "$@" --out "$TOFMPI_OUT" --shard "$SLURM_ARRAY_TASK_ID/$shards" \
       --jobs "${TOFMPI_JOBS:-${SLURM_CPUS_PER_TASK:-1}}" --resume --quiet
[ -z "${TOFMPI_ACCEPT_IF:-}" ] || set -- "$@" --accept-if "$TOFMPI_ACCEPT_IF"
# shellcheck disable=SC2086
exec "${TOFMPI:-tofmpi}" batch-gt "$@" ${TOFMPI_ARGS:-}
