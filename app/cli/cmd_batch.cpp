// The batch commands: tofmpi batch-gt, tofmpi export-dataset and tofmpi merge (over
// core/batch; the same functions the studio would call).

#include "cli/commands.h"
#include "cli/progress.h"

#include "batch/batch_gt.h"
#include "batch/export_dataset.h"
#include "batch/manifest.h"
#include "batch/slurm.h"
#include "common/error.h"
#include "common/files.h"

#include <QJsonDocument>

#include <iostream>
#include <mutex>
#include <thread>

namespace tofmpi::cli {

namespace {
void addBatchOptions(Args& a)
{
    a.option("jobs", "N", "frames worked on at once (threads)", "1")
        .option("shard", "K/N", "work only the K-th of N slices (cluster array jobs; then tofmpi merge DIR)")
        .flag("resume", "go on with an interrupted run in the same folder, without redoing finished frames")
        .flag("quiet", "no progress, only errors")
        .flag("json", "print the summary as JSON on stdout");
}

const char* const kBatchEpilog =
    "A frame that fails is reported (file, frame, reason) and left out; the run goes on, and it\n"
    "exits with 5 when any frame failed. Every output is written to a temporary name and renamed,\n"
    "and a journal in the output folder records the finished frames: --resume finishes a killed\n"
    "run. Shards (--shard K/N) write manifest.shard-K-of-N.*; tofmpi merge DIR joins them.\n";

void applyBatchOptions(const Args& a, int& jobs, Shard& shard, bool& resume)
{
    jobs = int(a.integer("jobs", 1, 256));
    if (a.has("shard"))
        shard = parseShard(a.str("shard"));
    resume = a.has("resume");
}

/// Runs `run` with a progress meter and failure lines; prints the summary; returns the exit code.
int report(const Args& a, const std::string& label, const std::string& outDir,
           const std::function<BatchSummary(const std::function<void(const BatchProgress&)>&,
                                            const std::function<void(const BatchFailure&)>&)>& run)
{
    const bool quiet = a.has("quiet"), json = a.has("json");
    ProgressMeter meter(label, quiet);
    std::mutex mutex;
    const BatchSummary s = run(
        [&](const BatchProgress& p) {
            std::lock_guard<std::mutex> lock(mutex);
            meter.update(p.done, p.total, p.failed, p.resumed, p.elapsedS);
        },
        [&](const BatchFailure& f) {
            std::lock_guard<std::mutex> lock(mutex);
            meter.message("error: " + f.message);
        });
    meter.finish();
    if (json) {
        std::cout << QJsonDocument(s.toJson()).toJson(QJsonDocument::Indented).constData();
    } else if (!quiet) {
        std::cerr << label << ": " << s.ok << " of " << s.total << " frames done";
        if (s.resumed)
            std::cerr << " (" << s.resumed << " by the earlier run)";
        if (s.failed)
            std::cerr << ", " << s.failed << " FAILED";
        for (auto it = s.extra.begin(); it != s.extra.end(); ++it)
            std::cerr << ", " << it.key().toStdString() << " " << it.value().toInt();
        char rate[64];
        std::snprintf(rate, sizeof rate, "%.1f s", s.seconds);
        std::cerr << "; " << rate << "; manifest " << s.manifest << "\n";
        (void)outDir;
    }
    return s.exitCode();
}
} // namespace

int runExportDataset(const std::vector<std::string>& argv)
{
    Args a("tofmpi export-dataset",
           "Write the accepted frames of review projects as a training dataset in the reference\n"
           "code's layout: combined_ddd/{train,test}/NNNNN.png (3-channel 16-bit depth, mm),\n"
           "depth_gt/{train,test}/NNNNN.png (16-bit ground truth), camera.json, and a manifest\n"
           "(manifest.json, manifest.csv) with each frame's source, parameters, seed and result.");
    a.positionalList("PROJECT", "review project files (RECORDING.tofmpi.json, from the studio, tofmpi review or batch-gt)")
        .option("out", "DIR", "output folder (created if missing)")
        .option("split", "TRAIN:TEST", "share of train and test frames, by a seeded shuffle", "2:1")
        .option("seed", "S", "seed of the split", "1")
        .option("clouds", "none|pcd|ply", "also write the raw and ground-truth clouds (metres)", "none")
        .flag("npy", "also write the raw and ground-truth depth as NumPy float32 arrays (mm)");
    addBatchOptions(a);
    addOpenOptions(a);
    a.epilog(std::string(kBatchEpilog) +
             "The ground truth that tofmpi batch-gt cached beside a project is reused when the frame's\n"
             "parameters have not changed; otherwise it is computed with the frame's parameters.\n" +
             exitCodesHelp());
    if (!a.parse(argv))
        return 0;
    ExportDatasetParams p;
    p.projects = a.positionalValues("PROJECT");
    if (!a.has("out"))
        throwUsageError("tofmpi export-dataset: --out DIR is required");
    p.outDir = a.str("out");
    parseSplit(a.str("split"), p.splitTrain, p.splitTest);
    p.seed = std::uint64_t(a.integer("seed", 0, (1ll << 62)));
    p.clouds = parseDatasetClouds(a.str("clouds"));
    p.npy = a.has("npy");
    applyBatchOptions(a, p.jobs, p.shard, p.resume);
    p.open = openOptionsFrom(a);
    return report(a, "export-dataset", p.outDir, [&](const auto& progress, const auto& failed) {
        return exportDataset(p, progress, failed);
    });
}

namespace {
GroundTruthParams paramsFromFile(const std::string& file)
{
    const QByteArray bytes = readWholeFile(file, 16 << 20);
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &err);
    if (err.error != QJsonParseError::NoError || !doc.isObject())
        throwInputError(file, "is not a JSON object of ground-truth parameters (" + err.errorString().toStdString() +
                                  " at byte " + std::to_string(err.offset) + ")");
    QJsonObject o = doc.object();
    // A review project: its default parameters.
    if (o.value("format").toString() == QLatin1String("tofmpi-review"))
        o = o.value("defaults").toObject();
    GroundTruthParams p = paramsFromJson(o, file);
    try {
        p.validate();
    } catch (const Error& e) {
        throwInputError(file, e.what());
    }
    return p;
}
} // namespace

int runBatchGt(const std::vector<std::string>& argv)
{
    Args a("tofmpi batch-gt",
           "Make the ground truth of whole recordings without a review: every frame with one\n"
           "parameter set, accepted by a rule or left pending for a curator, written to review\n"
           "projects DIR/<recording>.tofmpi.json that the studio opens, a ground-truth cache that\n"
           "export-dataset reuses, and a manifest (manifest.json, manifest.csv).");
    a.positionalList("RECORDING", "recording files, PNG folders or PCD files")
        .option("out", "DIR", "output folder (created if missing)")
        .option("params", "FILE", "ground-truth parameters as JSON (as in a project's defaults), or a review project")
        .option("accept-if", "EXPR", "acceptance rule (see below); always, never", defaultAcceptRule())
        .flag("no-cache", "do not keep the ground-truth images beside the projects");
    addGroundTruthOptions(a);
    addBatchOptions(a);
    addOpenOptions(a);
    std::string names;
    for (const auto& n : acceptRuleNames(false))
        names += (names.empty() ? "" : ", ") + n;
    a.epilog("--accept-if: clauses NAME OP NUMBER joined by &&, OP one of < <= > >= == !=; NAME one of\n" + names +
             ".\nA frame that meets it is accepted; one that does not is left pending with a note naming\n"
             "the clause. A frame whose result carries a warning is left pending too, unless the rule\n"
             "judges 'warnings' itself (e.g. 'warnings <= 1') or is 'always'. Frames a curator already\n"
             "decided in an existing project keep their decision.\n" +
             kBatchEpilog + exitCodesHelp());
    if (!a.parse(argv))
        return 0;
    BatchGtParams p;
    p.recordings = a.positionalValues("RECORDING");
    if (!a.has("out"))
        throwUsageError("tofmpi batch-gt: --out DIR is required");
    p.outDir = a.str("out");
    if (a.has("params")) {
        for (const char* o : {"preset", "mode", "loose-threshold", "loose-angle", "tight-threshold", "tight-angle",
                              "axis", "axis-pitch", "axis-roll", "iterations", "probability", "min-inliers", "projection",
                              "tight-on", "seed"})
            if (a.has(o))
                throwUsageError(std::string("tofmpi batch-gt: give either --params FILE or --") + o + ", not both");
        p.params = paramsFromFile(a.str("params"));
    } else {
        p.params = groundTruthParamsFrom(a);
        p.recordingAxis = p.params.axisSource == AxisSource::Recording; // --axis recording
    }
    p.rule = parseAcceptRule(a.str("accept-if"));
    if (p.rule.usesModel())
        throwUsageError("tofmpi batch-gt: --accept-if '" + p.rule.text +
                        "' judges a model's error, and batch-gt runs no model (tofmpi eval --model MODEL --review "
                        "FILE measures it; tofmpi review FILE --where RULE --model MODEL --set STATUS then decides)");
    p.cache = !a.has("no-cache");
    applyBatchOptions(a, p.jobs, p.shard, p.resume);
    p.open = openOptionsFrom(a);
    return report(a, "batch-gt", p.outDir, [&](const auto& progress, const auto& failed) {
        return batchGroundTruth(p, progress, failed);
    });
}

int runMerge(const std::vector<std::string>& argv)
{
    Args a("tofmpi merge",
           "Join the manifests of the N shards of a batch-gt or export-dataset run (DIR/manifest.\n"
           "shard-K-of-N.json, all written to the same folder) into DIR/manifest.json and .csv;\n"
           "for batch-gt also write the review projects. Shards run by Slurm recorded their job: the\n"
           "merge reports which array tasks wrote a shard, which did not and which were restarted.");
    a.positional("DIR", "the run's output folder")
        .flag("json", "print the merged counts as JSON");
    a.epilog(exitCodesHelp());
    if (!a.parse(argv))
        return 0;
    const std::string dir = a.positionalValue("DIR");
    QJsonObject merged = mergeShardManifests(dir);
    const std::string file = writeManifest(dir, "manifest", merged);
    QJsonObject out = merged.value("counts").toObject();
    out["manifest"] = QString::fromStdString(file);
    out["shards"] = merged.value("merged_from");
    if (merged.contains("slurm_shards")) // the shards' array jobs and tasks (Slurm's view)
        out["slurm"] = merged.value("slurm_shards");
    if (merged.value("command").toString() == QLatin1String("batch-gt")) {
        const QJsonObject projects = writeBatchGtProjects(merged, dir);
        for (auto it = projects.begin(); it != projects.end(); ++it)
            out[it.key()] = it.value();
    }
    if (a.has("json"))
        std::cout << QJsonDocument(out).toJson(QJsonDocument::Indented).constData();
    else
        std::cerr << "merged " << out.value("shards").toInt() << " shards: " << out.value("ok").toInt() << " of "
                  << out.value("total").toInt() << " frames ok, " << out.value("failed").toInt()
                  << " failed; manifest " << file << "\n";
    if (!a.has("json") && out.contains("slurm"))
        std::cerr << describeSlurmReport(out.value("slurm").toObject()) << "\n";
    return out.value("failed").toInt() > 0 ? kExitSomeItemsFailed : 0;
}

} // namespace tofmpi::cli
