#pragma once
/// @file manifest.h
/// The manifest of a batch run, as JSON and CSV (`DIR/manifest.json`, `DIR/manifest.csv`, or
/// `DIR/manifest.shard-K-of-N.*` for one shard), and the merge of the shards' manifests.
///
/// JSON: { "format": "tofmpi-manifest", "version": 1, "command": "export-dataset" | "batch-gt",
///         "tool_version", "created", "identity": { the run's inputs and options },
///         "shard": "all" | "K/N", "counts": { "total", "ok", "failed", ... },
///         "slurm": { the Slurm job that ran it, slurm.h; only when run by Slurm },
///         "csv_columns": [ dotted entry paths ], "entries": [ one object per item, by id ] }
/// The CSV has one row per entry with the columns named by csv_columns ('.' -> '_').

#include "batch/batch_run.h"

#include <QJsonArray>
#include <QJsonObject>

#include <map>
#include <string>
#include <vector>

namespace tofmpi {

/// "manifest" or "manifest.shard-K-of-N".
std::string manifestBaseName(const Shard& shard);

/// Builds the manifest object of a run: counts of "status" ok / failed, and of the ok entries'
/// "split" and "decision" values.
QJsonObject makeManifest(const std::string& command, const QJsonObject& identity, const Shard& shard,
                         const std::map<int, QJsonObject>& entries, const std::vector<std::string>& csvColumns);
/// Writes DIR/BASE.json and DIR/BASE.csv atomically; returns the JSON's path.
std::string writeManifest(const std::string& dir, const std::string& baseName, const QJsonObject& manifest);
/// Reads and checks a manifest; throws Error(InvalidInput) naming the file.
QJsonObject readManifest(const std::string& file);

/// Joins the shard manifests in `dir` (manifest.shard-K-of-N.json): they must be all N shards
/// of one run (same command and identity) or Error(InvalidInput) names the missing or
/// mismatched ones (and, for shards run by Slurm, which array tasks wrote theirs). Returns the
/// merged manifest (shard "all", "merged_from": N, and "slurm_shards": the report of slurm.h
/// when shards were run by Slurm), not yet written.
QJsonObject mergeShardManifests(const std::string& dir);

/// The entries of a manifest by id.
std::map<int, QJsonObject> manifestEntries(const QJsonObject& manifest);

} // namespace tofmpi
