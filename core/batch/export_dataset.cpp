#include "batch/export_dataset.h"

#include "batch/gt_cache.h"
#include "batch/manifest.h"
#include "batch/slurm.h"
#include "common/error.h"
#include "common/files.h"
#include "geometry/sidecar.h"
#include "groundtruth/groundtruth.h"
#include "io/cloud_files.h"
#include "io/pcd.h"
#include "review/project.h"
#include "tofmpi/version.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <cstdio>
#include <numeric>
#include <random>

namespace tofmpi {

void parseSplit(const std::string& text, int& train, int& test)
{
    const auto colon = text.find(':');
    try {
        if (colon == std::string::npos)
            throw std::invalid_argument("no colon");
        std::size_t a = 0, b = 0;
        train = std::stoi(text.substr(0, colon), &a);
        test = std::stoi(text.substr(colon + 1), &b);
        if (a != colon || b != text.size() - colon - 1)
            throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
        throwUsageError("--split must be TRAIN:TEST (e.g. 2:1), not '" + text + "'");
    }
    // Range first: train + test of two large parts would overflow.
    if (train < 0 || test < 0 || train > 1000 || test > 1000 || train + test == 0)
        throwUsageError("--split " + text + ": parts must be 0..1000 and not both 0");
}

DatasetClouds parseDatasetClouds(const std::string& text)
{
    if (text == "none")
        return DatasetClouds::None;
    if (text == "pcd")
        return DatasetClouds::Pcd;
    if (text == "ply")
        return DatasetClouds::Ply;
    throwUsageError("--clouds must be none, pcd or ply, not '" + text + "'");
}

void ExportDatasetParams::validate() const
{
    if (projects.empty())
        throwUsageError("export-dataset: give at least one review project");
    if (outDir.empty())
        throwUsageError("export-dataset: --out DIR is required");
    if (splitTrain < 0 || splitTest < 0 || splitTrain + splitTest == 0)
        throwUsageError("export-dataset: the split parts must not be negative nor both 0");
    if (jobs < 1 || jobs > 256)
        throwUsageError("export-dataset: --jobs must be 1..256");
}

namespace {

struct Source {
    std::string projectPath, recordingPath, recordingHash;
    std::vector<FrameReview> frames;
    GroundTruthParams defaults;
    std::unique_ptr<Recording> recording;
};

struct Item {
    int source = 0;
    int frame = 0;
    GroundTruthParams params;
    ResultSummary stored;
};

QJsonObject summaryForManifest(const ResultSummary& s)
{
    QJsonObject o = summaryToJson(s);
    o.remove("ms"); // timings differ between runs; the manifest of a resumed run must not
    return o;
}

std::string cameraText(const std::string& project, const CameraModel& c)
{
    char b[200];
    std::snprintf(b, sizeof b, "%s: %dx%d fx %.2f fy %.2f cx %.2f cy %.2f %s", project.c_str(), c.width, c.height,
                  c.K.fx, c.K.fy, c.K.cx, c.K.cy, depthKindName(c.depthKind).c_str());
    return b;
}

} // namespace

BatchSummary exportDataset(const ExportDatasetParams& p, const std::function<void(const BatchProgress&)>& progress,
                           const std::function<void(const BatchFailure&)>& failed,
                           const std::function<bool()>& cancel)
{
    p.validate();
    const auto t0 = std::chrono::steady_clock::now();
    // ---- The sources and the list of accepted frames.
    std::vector<Source> sources;
    std::vector<Item> items;
    for (const std::string& path : p.projects) {
        ReviewProject project = ReviewProject::load(path);
        Source s;
        s.projectPath = project.path();
        s.recordingPath = project.recordingPath();
        OpenOptions open = p.open;
        if (open.topic.empty()) // the depth topic the project was reviewed on
            open.topic = project.recordingTopic();
        s.recording = openRecording(s.recordingPath, open);
        project.verifyRecording(s.recording->frameCount());
        if (!project.recordingCheck().matches)
            throwInputError(project.path(), project.recordingCheck().message +
                                                " - its decisions may not fit the frames; review it again");
        s.recordingHash = project.recordingHash();
        s.frames = project.frames();
        s.defaults = project.defaults();
        for (const FrameReview& f : project.frames())
            if (f.status == FrameStatus::Accepted)
                items.push_back({int(sources.size()), f.index, project.paramsFor(f.index), f.summary});
        sources.push_back(std::move(s));
    }
    const CameraModel camera = sources.front().recording->info().camera;
    for (const Source& s : sources) {
        const CameraModel& c = s.recording->info().camera;
        if (c.width != camera.width || c.height != camera.height || c.depthKind != camera.depthKind ||
            !c.sameGeometry(camera))
            throwInputError(s.projectPath, "its recording's camera differs from the first project's (" +
                                               cameraText(sources.front().projectPath, camera) + "; " +
                                               cameraText(s.projectPath, c) +
                                               "): a dataset has one camera, export them separately");
    }
    if (items.empty())
        throwInputError(p.projects.front(), "the review project(s) have no accepted frame to export");

    // ---- The split: a seeded shuffle of all items, the same in every shard.
    const int n = int(items.size());
    std::vector<int> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    std::mt19937_64 rng(p.seed); // Fisher-Yates with the raw generator: the same split with any library
    for (std::size_t i = order.size(); i > 1; --i)
        std::swap(order[i - 1], order[std::size_t(rng() % i)]);
    const int nTrain = int(std::lround(double(n) * p.splitTrain / double(p.splitTrain + p.splitTest)));
    std::vector<bool> isTrain(std::size_t(n), false);
    for (int k = 0; k < nTrain; ++k)
        isTrain[std::size_t(order[std::size_t(k)])] = true;

    // ---- The run's identity (resume and merge compare it).
    QJsonObject identity;
    identity["command"] = "export-dataset";
    QJsonArray projects;
    QCryptographicHash itemsHash(QCryptographicHash::Sha256);
    for (const Source& s : sources)
        projects.append(QJsonObject{{"project", QString::fromStdString(s.projectPath)},
                                    {"recording", QString::fromStdString(s.recordingPath)},
                                    {"recording_hash", QString::fromStdString(s.recordingHash)}});
    for (const Item& it : items) {
        itemsHash.addData(QByteArray::number(it.source) + ":" + QByteArray::number(it.frame) + ":");
        itemsHash.addData(QJsonDocument(paramsToJson(it.params)).toJson(QJsonDocument::Compact));
    }
    identity["projects"] = projects;
    identity["frames"] = n;
    identity["frames_hash"] = QString::fromLatin1(itemsHash.result().toHex());
    identity["split"] = QString("%1:%2").arg(p.splitTrain).arg(p.splitTest);
    identity["seed"] = QString::number(p.seed);
    identity["clouds"] = p.clouds == DatasetClouds::None ? "none" : p.clouds == DatasetClouds::Pcd ? "pcd" : "ply";
    identity["npy"] = p.npy;
    identity["tool_version"] = TOFMPI_VERSION;

    // ---- The output folder.
    ensureDirectory(p.outDir);
    const QDir out(QString::fromStdString(p.outDir));
    const std::string base = manifestBaseName(p.shard);
    const std::string manifestPath = out.filePath(QString::fromStdString(base + ".json")).toStdString();
    const std::string journalPath =
        out.filePath(QString::fromStdString(".tofmpi-export-dataset." + p.shard.tag() + ".journal")).toStdString();
    BatchSummary summary;
    summary.command = "export-dataset";
    if (QFileInfo::exists(QString::fromStdString(manifestPath)) &&
        !QFileInfo::exists(QString::fromStdString(journalPath))) {
        if (!p.resume)
            throwUsageError(manifestPath + ": the output folder holds a finished export; write to another folder");
        const QJsonObject m = readManifest(manifestPath);
        if (m.value("identity").toObject() != identity)
            throwUsageError(manifestPath + ": the finished export was made with other inputs or options");
        summary.total = m.value("counts").toObject().value("total").toInt();
        summary.ok = m.value("counts").toObject().value("ok").toInt();
        summary.failed = m.value("counts").toObject().value("failed").toInt();
        summary.resumed = summary.total;
        summary.manifest = manifestPath;
        return summary;
    }
    for (const char* top : {"combined_ddd", "depth_gt"})
        for (const char* split : {"train", "test"})
            ensureDirectory(out.filePath(QString("%1/%2").arg(top, split)).toStdString());
    if (p.clouds != DatasetClouds::None || p.npy)
        for (const char* split : {"train", "test"}) {
            if (p.clouds != DatasetClouds::None)
                ensureDirectory(out.filePath(QString("clouds/%1").arg(split)).toStdString());
            if (p.npy)
                ensureDirectory(out.filePath(QString("npy/%1").arg(split)).toStdString());
        }
    RunJournal journal(journalPath, identity, p.resume); // checks the folder's run before writing into it
    writeCameraJson(out.filePath("camera.json").toStdString(), camera);

    int begin = 0, end = 0;
    p.shard.slice(n, begin, end);
    std::vector<int> ids;
    for (int id = begin; id < end; ++id)
        ids.push_back(id);

    const int digits = std::max(5, int(std::to_string(n - 1).size()));
    auto work = [&](int id) {
        const Item& it = items[std::size_t(id)];
        const Source& src = sources[std::size_t(it.source)];
        const Frame frame = src.recording->readFrame(it.frame);
        const std::string split = isTrain[std::size_t(id)] ? "train" : "test";
        char nameBuf[32];
        std::snprintf(nameBuf, sizeof nameBuf, "%0*d", digits, id);
        const std::string name = nameBuf;
        auto rel = [&](const std::string& folder, const std::string& suffix) {
            return folder + "/" + split + "/" + name + suffix;
        };
        auto abs = [&](const std::string& relative) { return out.filePath(QString::fromStdString(relative)).toStdString(); };

        QByteArray gtPng;
        cv::Mat gtDepth;
        ResultSummary result;
        const std::string cache = gtCacheFile(src.projectPath, src.recordingHash, it.frame, it.params);
        const bool needDepth = p.clouds != DatasetClouds::None || p.npy;
        const bool cached = it.stored.valid && readGtCache(cache, frame.width(), frame.height(), gtPng,
                                                           needDepth ? &gtDepth : nullptr);
        if (cached) {
            result = it.stored;
        } else {
            const GroundTruthResult r = computeGroundTruth(frame, it.params);
            gtDepth = r.depth;
            gtPng = encodePng16(r.depth, abs(rel("depth_gt", ".png")));
            result = summarizeResult(r);
        }
        const cv::Mat raw = depthToU16(frame.depth);
        cv::Mat raw3;
        cv::merge(std::vector<cv::Mat>{raw, raw, raw}, raw3);
        QJsonArray files;
        auto put = [&](const std::string& relative, const QByteArray& bytes) {
            writeFileAtomically(abs(relative), bytes);
            files.append(QString::fromStdString(relative));
        };
        put(rel("combined_ddd", ".png"), encodePng16(raw3, abs(rel("combined_ddd", ".png"))));
        put(rel("depth_gt", ".png"), gtPng);
        if (!frame.ab.empty() && frame.ab.type() == CV_16UC1) { // the input of depth+ab models
            ensureDirectory(out.filePath(QString::fromStdString("ab/" + split)).toStdString());
            put(rel("ab", ".png"), encodePng16(frame.ab, abs(rel("ab", ".png"))));
        }
        if (p.clouds != DatasetClouds::None) {
            const char* ext = p.clouds == DatasetClouds::Pcd ? ".pcd" : ".ply";
            cv::Mat gtMm;
            gtDepth.convertTo(gtMm, CV_32FC1);
            for (const auto& [suffix, depth] : {std::pair<std::string, cv::Mat>{"_raw", frame.depth}, {"_gt", gtMm}}) {
                const std::string relative = rel("clouds", suffix + ext);
                const PointCloud cloud = depthToCloud(depth, frame.camera);
                if (p.clouds == DatasetClouds::Pcd)
                    writePcd(abs(relative), cloud);
                else
                    writePly(abs(relative), cloud);
                files.append(QString::fromStdString(relative));
            }
        }
        if (p.npy) {
            cv::Mat gtMm;
            gtDepth.convertTo(gtMm, CV_32FC1);
            writeNpy(abs(rel("npy", "_raw.npy")), frame.depth);
            files.append(QString::fromStdString(rel("npy", "_raw.npy")));
            writeNpy(abs(rel("npy", "_gt.npy")), gtMm);
            files.append(QString::fromStdString(rel("npy", "_gt.npy")));
        }
        QJsonObject e;
        e["name"] = QString::fromStdString(name);
        e["split"] = QString::fromStdString(split);
        e["project"] = QString::fromStdString(src.projectPath);
        e["recording"] = QString::fromStdString(src.recordingPath);
        e["frame"] = it.frame;
        e["params"] = paramsToJson(it.params);
        e["seed"] = QString::number(it.params.seed);
        e["summary"] = summaryForManifest(result);
        e["ground_truth"] = cached ? "batch-gt cache" : "computed";
        e["files"] = files;
        e["tool_version"] = TOFMPI_VERSION;
        return e;
    };
    auto failedWithSource = [&](const BatchFailure& f) {
        if (failed) {
            const Item& it = items[std::size_t(f.id)];
            const std::string where = sources[std::size_t(it.source)].recordingPath + ": frame " + std::to_string(it.frame);
            failed({f.id, f.message.find(where) == std::string::npos ? where + ": " + f.message : f.message});
        }
    };
    std::map<int, QJsonObject> entries = runBatchItems(ids, p.jobs, journal, work, progress, failedWithSource, cancel);
    for (auto& [id, e] : entries)
        if (e.value("status").toString() != QLatin1String("ok")) {
            const Item& it = items[std::size_t(id)];
            e["recording"] = QString::fromStdString(sources[std::size_t(it.source)].recordingPath);
            e["project"] = QString::fromStdString(sources[std::size_t(it.source)].projectPath);
            e["frame"] = it.frame;
            summary.failures.push_back({id, e.value("error").toString().toStdString()});
        } else if (journal.earlier().count(id) && journal.earlier().at(id).value("status") == QLatin1String("ok")) {
            ++summary.resumed;
        }
    static const std::vector<std::string> columns = {
        "id", "name", "split", "status", "recording", "frame", "seed", "params.loose_threshold_m",
        "params.loose_angle_deg", "params.tight_threshold_m", "params.tight_angle_deg", "params.mode",
        "summary.tight_inliers", "summary.loose_inliers", "summary.floor_pixels", "summary.changed_pixels",
        "summary.floor_rms_before_mm", "summary.floor_rms_after_mm", "summary.fill_rate", "summary.axis_source",
        "summary.axis_pitch_deg", "summary.axis_roll_deg", "params.axis_source", "ground_truth", "tool_version",
        "error", "project"};
    QJsonObject manifest = makeManifest("export-dataset", identity, p.shard, entries, columns);
    if (const QJsonObject job = slurmJobFromEnvironment(); !job.isEmpty())
        manifest["slurm"] = job; // the array task that wrote this shard, for tofmpi merge
    summary.manifest = writeManifest(p.outDir, base, manifest);
    journal.finish();
    summary.total = int(entries.size());
    summary.failed = int(summary.failures.size());
    summary.ok = summary.total - summary.failed;
    summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    summary.extra["train"] = manifest.value("counts").toObject().value("train").toInt();
    summary.extra["test"] = manifest.value("counts").toObject().value("test").toInt();
    return summary;
}

} // namespace tofmpi
