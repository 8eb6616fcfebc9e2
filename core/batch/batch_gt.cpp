#include "batch/batch_gt.h"

#include "batch/gt_cache.h"
#include "batch/manifest.h"
#include "batch/slurm.h"
#include "common/error.h"
#include "common/files.h"
#include "groundtruth/floor_axis.h"
#include "groundtruth/groundtruth.h"
#include "groundtruth/recording_axis.h"
#include "io/cloud_files.h"
#include "review/project.h"
#include "tofmpi/version.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>

#include <chrono>
#include <set>

namespace tofmpi {

void BatchGtParams::validate() const
{
    if (recordings.empty())
        throwUsageError("batch-gt: give at least one recording");
    if (outDir.empty())
        throwUsageError("batch-gt: --out DIR is required");
    if (jobs < 1 || jobs > 256)
        throwUsageError("batch-gt: --jobs must be 1..256");
    if (rule.usesModel()) // it would leave every frame pending
        throwUsageError("batch-gt: the rule '" + rule.text + "' judges a model's error, and batch-gt runs no model");
    params.validate();
}

namespace {
struct Source {
    std::string path, hash, project;
    GroundTruthParams params; ///< the run's, with the recording's axis when estimated
    std::unique_ptr<Recording> recording;
    int firstId = 0;
};

/// DIR/<name>.tofmpi.json, with -2, -3... for recordings of the same name.
std::vector<std::string> projectPaths(const std::vector<std::string>& recordings, const QDir& out)
{
    std::vector<std::string> paths;
    std::set<QString> used;
    for (const std::string& r : recordings) {
        const QString name = QFileInfo(QString::fromStdString(r)).fileName();
        QString candidate = name;
        for (int k = 2; used.count(candidate); ++k)
            candidate = name + "-" + QString::number(k);
        used.insert(candidate);
        paths.push_back(QDir::cleanPath(out.absoluteFilePath(candidate + ".tofmpi.json")).toStdString());
    }
    return paths;
}
} // namespace

BatchSummary batchGroundTruth(const BatchGtParams& p, const std::function<void(const BatchProgress&)>& progress,
                              const std::function<void(const BatchFailure&)>& failed)
{
    p.validate();
    const auto t0 = std::chrono::steady_clock::now();
    ensureDirectory(p.outDir);
    const QDir out(QString::fromStdString(p.outDir));
    const std::vector<std::string> projects = projectPaths(p.recordings, out);
    std::vector<Source> sources;
    QJsonArray recs;
    int total = 0;
    for (std::size_t i = 0; i < p.recordings.size(); ++i) {
        Source s;
        s.path = QFileInfo(QString::fromStdString(p.recordings[i])).absoluteFilePath().toStdString();
        s.recording = openRecording(s.path, p.open);
        s.hash = hashRecordingFile(s.path).hex;
        s.project = projects[i];
        s.firstId = total;
        s.params = p.params;
        total += s.recording->frameCount();
        QJsonObject rec{{"recording", QString::fromStdString(s.path)},
                        {"recording_hash", QString::fromStdString(s.hash)},
                        {"frames", s.recording->frameCount()},
                        {"project", QString::fromStdString(s.project)}};
        if (!s.recording->info().topic.empty()) // a ROS recording: the depth topic read
            rec["topic"] = QString::fromStdString(s.recording->info().topic);
        if (p.recordingAxis) {
            RecordingAxisParams rp;
            rp.minSupport = std::size_t(std::max(3, p.params.minInliers));
            const RecordingAxis ra = estimateRecordingAxis(*s.recording, rp);
            s.params.axisSource = AxisSource::Recording;
            s.params.axis = ra.axis;
            rec["params"] = paramsToJson(s.params); // the projects are written with these
            rec["axis_frames_sampled"] = ra.framesSampled;
            QJsonArray withFloor, disagreeing;
            for (int f : ra.framesWithFloor)
                withFloor.append(f);
            for (int f : ra.disagreeing)
                disagreeing.append(f);
            rec["axis_frames_with_floor"] = withFloor;
            rec["axis_disagreeing"] = disagreeing;
            rec["axis_spread_deg"] = ra.spreadDeg;
        }
        recs.append(rec);
        sources.push_back(std::move(s));
    }
    QJsonObject identity;
    identity["command"] = "batch-gt";
    identity["recordings"] = recs;
    identity["params"] = paramsToJson(p.params);
    identity["recording_axis"] = p.recordingAxis;
    identity["accept_if"] = QString::fromStdString(p.rule.text);
    identity["cache"] = p.cache;
    identity["tool_version"] = TOFMPI_VERSION;

    const std::string base = manifestBaseName(p.shard);
    const std::string manifestPath = out.filePath(QString::fromStdString(base + ".json")).toStdString();
    const std::string journalPath =
        out.filePath(QString::fromStdString(".tofmpi-batch-gt." + p.shard.tag() + ".journal")).toStdString();
    BatchSummary summary;
    summary.command = "batch-gt";
    if (QFileInfo::exists(QString::fromStdString(manifestPath)) &&
        !QFileInfo::exists(QString::fromStdString(journalPath))) {
        if (!p.resume)
            throwUsageError(manifestPath + ": the output folder holds a finished batch-gt run; write to another "
                                           "folder (the projects in it can be reviewed in the studio)");
        const QJsonObject m = readManifest(manifestPath);
        if (m.value("identity").toObject() != identity)
            throwUsageError(manifestPath + ": the finished run was made with other inputs or options");
        const QJsonObject c = m.value("counts").toObject();
        summary.total = summary.resumed = c.value("total").toInt();
        summary.ok = c.value("ok").toInt();
        summary.failed = c.value("failed").toInt();
        summary.manifest = manifestPath;
        if (p.shard.whole()) // the projects may not have been written when the run was killed
            summary.extra = writeBatchGtProjects(m, p.outDir);
        return summary;
    }
    if (p.cache)
        for (const Source& s : sources)
            ensureDirectory(gtCacheFolder(s.project));
    RunJournal journal(journalPath, identity, p.resume);

    auto locate = [&](int id) -> const Source& {
        std::size_t k = sources.size() - 1;
        while (sources[k].firstId > id)
            --k;
        return sources[k];
    };
    int begin = 0, end = 0;
    p.shard.slice(total, begin, end);
    std::vector<int> ids;
    for (int id = begin; id < end; ++id)
        ids.push_back(id);

    const QString outAbsolute = out.absolutePath(); // QDir caches it lazily: not shared with the workers
    auto work = [&](int id) {
        const Source& src = locate(id);
        const int frameIndex = id - src.firstId;
        const Frame frame = src.recording->readFrame(frameIndex);
        QJsonObject e;
        e["recording"] = QString::fromStdString(src.path);
        e["frame"] = frameIndex;
        GroundTruthResult r;
        try {
            r = computeGroundTruth(frame, src.params);
        } catch (const NoFloorError& noFloor) {
            // Not a failure of the run: the frame has no floor to stand behind, and a curator
            // should see why.
            e["decision"] = "pending";
            e["no_floor"] = QString::fromStdString(noFloor.what());
            e["note"] = QString::fromStdString(std::string("batch-gt: no floor: ") + noFloor.what());
            e["tool_version"] = TOFMPI_VERSION;
            return e;
        }
        const ResultSummary s = summarizeResult(r);
        if (p.cache) {
            const std::string file = gtCacheFile(src.project, src.hash, frameIndex, src.params);
            writeFileAtomically(file, encodePng16(r.depth, file));
            e["cache"] = QDir(outAbsolute).relativeFilePath(QString::fromStdString(file)); // a QDir per thread
        }
        std::string why;
        const bool accepted = p.rule.accepts(s, &why);
        e["decision"] = accepted ? "accepted" : "pending";
        if (!accepted)
            e["note"] = QString::fromStdString("batch-gt: left for review: " + why);
        QJsonObject sj = summaryToJson(s);
        sj.remove("ms");
        e["summary"] = sj;
        e["tool_version"] = TOFMPI_VERSION;
        return e;
    };
    auto failedWithSource = [&](const BatchFailure& f) {
        if (failed) {
            const Source& src = locate(f.id);
            const std::string where = src.path + ": frame " + std::to_string(f.id - src.firstId);
            failed({f.id, f.message.find(where) == std::string::npos ? where + ": " + f.message : f.message});
        }
    };
    std::map<int, QJsonObject> entries = runBatchItems(ids, p.jobs, journal, work, progress, failedWithSource);
    for (auto& [id, e] : entries) {
        if (e.value("status").toString() != QLatin1String("ok")) {
            const Source& src = locate(id);
            e["recording"] = QString::fromStdString(src.path);
            e["frame"] = id - src.firstId;
            e["decision"] = "pending";
            e["note"] = "batch-gt: no ground truth: " + e.value("error").toString();
            summary.failures.push_back({id, e.value("error").toString().toStdString()});
        } else if (journal.earlier().count(id) && journal.earlier().at(id).value("status") == QLatin1String("ok")) {
            ++summary.resumed;
        }
    }
    static const std::vector<std::string> columns = {
        "id", "recording", "frame", "status", "decision", "summary.valid_points", "summary.tight_inliers",
        "summary.loose_inliers", "summary.floor_pixels", "summary.changed_pixels", "summary.floor_rms_before_mm",
        "summary.floor_rms_after_mm", "summary.fill_rate", "summary.normals_angle_deg", "summary.axis_source",
        "summary.axis_pitch_deg", "summary.axis_roll_deg", "summary.floor_height_m", "note", "error",
        "cache", "tool_version"};
    QJsonObject manifest = makeManifest("batch-gt", identity, p.shard, entries, columns);
    if (const QJsonObject job = slurmJobFromEnvironment(); !job.isEmpty())
        manifest["slurm"] = job; // the array task that wrote this shard, for tofmpi merge
    summary.manifest = writeManifest(p.outDir, base, manifest);
    journal.finish();
    if (p.shard.whole())
        summary.extra = writeBatchGtProjects(manifest, p.outDir);
    summary.total = int(entries.size());
    summary.failed = int(summary.failures.size());
    summary.ok = summary.total - summary.failed;
    summary.extra["accepted"] = manifest.value("counts").toObject().value("accepted").toInt();
    summary.extra["pending"] = manifest.value("counts").toObject().value("pending").toInt();
    int noFloor = 0;
    for (const auto& [id, e] : entries)
        noFloor += e.contains("no_floor") ? 1 : 0;
    summary.extra["no_floor"] = noFloor;
    summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return summary;
}

QJsonObject writeBatchGtProjects(const QJsonObject& manifest, const std::string& outDir)
{
    const QJsonObject identity = manifest.value("identity").toObject();
    const GroundTruthParams runParams = paramsFromJson(identity.value("params").toObject(), "the batch-gt manifest");
    const std::map<int, QJsonObject> entries = manifestEntries(manifest);
    int firstId = 0, decided = 0, kept = 0, projects = 0;
    for (const auto& v : identity.value("recordings").toArray()) {
        const QJsonObject r = v.toObject();
        const int frames = r.value("frames").toInt();
        const std::string recording = r.value("recording").toString().toStdString();
        // With --axis recording each recording has its own parameters (its axis).
        const GroundTruthParams params = r.contains("params")
                                             ? paramsFromJson(r.value("params").toObject(), "the batch-gt manifest")
                                             : runParams;
        std::string projectPath = r.value("project").toString().toStdString();
        if (QDir::cleanPath(QFileInfo(QString::fromStdString(projectPath)).absolutePath()) !=
            QDir::cleanPath(QFileInfo(QString::fromStdString(outDir)).absoluteFilePath()))
            throwInputError(projectPath, "is not in the output folder " + outDir);
        ReviewProject project = ReviewProject::openOrCreate(recording, frames, params, projectPath);
        project.lockForWriting();
        if (r.contains("topic"))
            project.setRecordingTopic(r.value("topic").toString().toStdString());
        if (r.contains("axis_frames_sampled")) {
            // The recording's estimated axis, cached in its project for the studio and `gt`.
            RecordingAxis ra;
            ra.axis = params.axis.normalized();
            pitchRollOfAxis(ra.axis, ra.pitchDeg, ra.rollDeg);
            ra.framesSampled = r.value("axis_frames_sampled").toInt();
            for (const auto& f : r.value("axis_frames_with_floor").toArray())
                ra.framesWithFloor.push_back(f.toInt());
            for (const auto& f : r.value("axis_disagreeing").toArray())
                ra.disagreeing.push_back(f.toInt());
            ra.spreadDeg = r.value("axis_spread_deg").toDouble();
            const auto& cached = project.recordingAxis();
            if (!cached || !cached->axis.isApprox(ra.axis, 1e-12) || cached->framesWithFloor != ra.framesWithFloor)
                project.setRecordingAxis(ra);
        }
        std::vector<ReviewProject::Decision> decisions;
        std::vector<int> ownParams;
        for (int f = 0; f < frames && f < project.frameCount(); ++f) {
            const auto it = entries.find(firstId + f);
            if (it == entries.end())
                continue;
            if (project.frame(f).status != FrameStatus::Pending) {
                ++kept;
                continue;
            }
            const QJsonObject& e = it->second;
            ReviewProject::Decision d;
            d.index = f;
            const bool ok = e.value("status").toString() == QLatin1String("ok");
            d.summary = !ok ? failedSummary(e.value("error").toString().toStdString())
                        : e.contains("no_floor") ? failedSummary(e.value("no_floor").toString().toStdString())
                                                 : summaryFromJson(e.value("summary").toObject(), "the batch-gt manifest");
            d.status = e.value("decision").toString() == QLatin1String("accepted") ? FrameStatus::Accepted
                                                                                    : FrameStatus::Pending;
            d.note = e.value("note").toString().toStdString();
            if (d.status == FrameStatus::Pending)
                d.action = "batch-gt:needs-review";
            const FrameReview& now = project.frame(f);
            if (now.status == d.status && now.note == d.note && summaryToJson(now.summary) == summaryToJson(d.summary))
                continue; // already recorded (a finished run resumed, or merged again)
            decisions.push_back(d);
            if (paramsToJson(project.paramsFor(f)) != paramsToJson(params))
                ownParams.push_back(f);
        }
        if (!ownParams.empty())
            project.setParams(ownParams, params, "batch-gt:params");
        project.setDecisions(decisions, "batch-gt:");
        decided += int(decisions.size());
        ++projects;
        firstId += frames;
    }
    return QJsonObject{{"projects", projects}, {"decided", decided}, {"kept", kept}};
}

} // namespace tofmpi
