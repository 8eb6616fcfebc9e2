#pragma once
/// @file slurm.h
/// The scheduler's view of a sharded batch run. A batch command started by Slurm records its
/// job in its manifest ("slurm": the array job and task of the shard, the restarts, the node),
/// and `tofmpi merge` reports, per job, which array tasks wrote a shard and which did not.
///
/// Record: { "job_id", "array_job_id", "array_task_id", "array_task_count", "array_task_min",
///           "array_task_max", "array_task_step", "restart_count" (integers), "node", "cluster" }
/// (only what the environment gave; "job_id" always). Report (merge): { "jobs": [ { "job_id"
/// (the array job, or the job of a shard run outside an array), "array" (bool), "tasks" [array
/// task ids that wrote a shard; the job id outside an array], "shards" [their K, same order],
/// "missing_tasks" [the array's task ids without a shard of this job, when the array is a range
/// "task_min"-"task_max"], "task_count", "restarts" [ { "task", "restarts" } ], "nodes" [...] } ],
/// "shards_without_slurm" [K...], "missing_shards" [K...] }.

#include <QJsonObject>

#include <map>
#include <string>

namespace tofmpi {

/// The Slurm job this process runs in, from the variables Slurm gives a batch job
/// (SLURM_JOB_ID, SLURM_ARRAY_JOB_ID, SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT, _MIN, _MAX,
/// _STEP, SLURM_RESTART_COUNT, SLURMD_NODENAME, SLURM_CLUSTER_NAME); an empty object when
/// SLURM_JOB_ID is not a job id (not started by Slurm). Variables that are not numbers are left out.
QJsonObject slurmJobFromEnvironment();

/// The checked "slurm" record of a manifest read from `file`; an empty object when it has none.
/// Throws Error(InvalidInput) naming the file when the record is malformed.
QJsonObject slurmRecordOf(const QJsonObject& manifest, const std::string& file);

/// The report of the shards of one run of `shardCount` shards: `records` holds the checked
/// record of every shard manifest present, by K (an empty object: not run by Slurm). Returns
/// an empty object when no shard was run by Slurm.
QJsonObject slurmReport(const std::map<int, QJsonObject>& records, int shardCount);

/// The report in one line for people ("Slurm array job 17: tasks 1-3 of 1-4 wrote their
/// shards, task 4 did not; task 2 was restarted 1 time"), or "" for an empty report.
std::string describeSlurmReport(const QJsonObject& report);

} // namespace tofmpi
