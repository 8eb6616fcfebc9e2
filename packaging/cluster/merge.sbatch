#!/bin/sh
# tofmpi merge of a sharded batch-gt or export-dataset run, as the job that waits for the array:
#
#   TOFMPI_OUT=/shared/gt sbatch --dependency=afterok:$ARRAY_JOB packaging/cluster/merge.sbatch
#
# It joins the shard manifests in TOFMPI_OUT (for batch-gt it also writes the review projects)
# and reports which array tasks wrote a shard, which did not and which were restarted.
# Environment:
#   TOFMPI_OUT         the run's shared output folder (required)
#   TOFMPI_MERGE_ARGS  further merge options (--json: the counts and the Slurm report as JSON)
#   TOFMPI             the tofmpi program (default: tofmpi on the PATH)
#SBATCH --job-name=tofmpi-merge
#SBATCH --output=tofmpi-merge-%j.out
set -eu
: "${TOFMPI_OUT:?merge.sbatch: set TOFMPI_OUT to the shared output folder of the run}"
# shellcheck disable=SC2086
exec "${TOFMPI:-tofmpi}" merge "$TOFMPI_OUT" ${TOFMPI_MERGE_ARGS:-}
