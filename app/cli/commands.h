#pragma once
/// @file commands.h
/// The `tofmpi` subcommands. Each takes the arguments after its name and returns the exit code;
/// errors are thrown as tofmpi::Error and mapped to exit codes by main().

#include "cli/args.h"
#include "groundtruth/params.h"
#include "io/recording.h"
#include "review/project.h"

#include <optional>
#include <string>
#include <vector>

namespace tofmpi::cli {

int runInfo(const std::vector<std::string>& args);
int runExport(const std::vector<std::string>& args);
int runSynth(const std::vector<std::string>& args);
int runGt(const std::vector<std::string>& args);
int runMetrics(const std::vector<std::string>& args);
int runReview(const std::vector<std::string>& args);
int runExportDataset(const std::vector<std::string>& args);
int runBatchGt(const std::vector<std::string>& args);
int runMerge(const std::vector<std::string>& args);

/// Declares the ground-truth options (--preset, --mode, thresholds, angles, --axis...).
void addGroundTruthOptions(Args& args);
GroundTruthParams groundTruthParamsFrom(const Args& args);
/// Whether any option of addGroundTruthOptions was given on the command line.
bool groundTruthOptionsGiven(const Args& args);
/// `--axis recording`: the recording's consensus floor axis into p.axis (from its review project
/// when that holds one, else estimated from its frames, with a line on stderr); nothing for
/// other axis sources.
void resolveRecordingAxis(GroundTruthParams& p, const Recording& recording);
/// The recording's review project (beside it), when there is one and it still matches the
/// recording; `mismatch` (when given) receives why a project found does not.
std::optional<ReviewProject> matchingReviewProject(const Recording& recording, std::string* mismatch = nullptr);

/// Declares the options that choose how a recording is opened (--format, --width, --height,
/// --type, --intrinsics, --distortion, --camera-json, --camera-preset, --depth-kind, --pcd-unit).
void addOpenOptions(Args& args);
OpenOptions openOptionsFrom(const Args& args);
/// Opens the recording and prints its warnings to stderr.
std::unique_ptr<Recording> openForCli(const std::string& path, const Args& args);

/// Text of the exit-code table, shared by every --help.
std::string exitCodesHelp();

} // namespace tofmpi::cli
