#!/bin/sh
# Submits a sharded tofmpi run to Slurm: the array job (gt.sbatch or dataset.sbatch) and the merge
# (merge.sbatch) that starts when every task has succeeded (--dependency=afterok). Prints the two
# job ids, "ARRAY_JOB MERGE_JOB".
#
#   TOFMPI_OUT=/shared/gt TOFMPI_INPUTS='/shared/rec/*.bin' \
#     packaging/cluster/submit.sh gt --array=1-16 --cpus-per-task=4 [more sbatch options]
#
# The sbatch options after the kind go to the array job; TOFMPI_MERGE_SBATCH holds options
# for the merge job (e.g. "--output=/shared/logs/merge-%j.out"). The environment is that of
# gt.sbatch, dataset.sbatch and merge.sbatch.
set -eu
usage="usage: $0 gt|dataset --array=1-N [sbatch options] (one array task per shard)"
[ $# -ge 1 ] || { echo "$usage" >&2; exit 2; }
case "$1" in
  gt|dataset) script="$(dirname "$0")/$1.sbatch" ;;
  *) echo "$usage" >&2; exit 2 ;;
esac
shift
: "${TOFMPI_OUT:?$0: set TOFMPI_OUT to the shared output folder}"
array=$(sbatch --parsable "$@" "$script")
array=${array%%;*} # "JOB;CLUSTER" on a multi-cluster set-up
# shellcheck disable=SC2086
merge=$(sbatch --parsable --dependency="afterok:$array" ${TOFMPI_MERGE_SBATCH:-} "$(dirname "$0")/merge.sbatch")
echo "$array ${merge%%;*}"
