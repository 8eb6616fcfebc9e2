// The batch commands as a batch job runs them: tofmpi batch-gt, export-dataset and merge on
// small synthetic recordings. Outputs are checked against the engine run independently (the
// exported PNGs decode to the raw depth and to computeGroundTruth's result), failed frames are
// reported and counted, --resume after a SIGKILL and shards + merge give the same manifest as
// one uninterrupted run, and existing reviews are never overwritten.

#include "batch/accept_rule.h"
#include "batch/batch_run.h"
#include "batch/gt_cache.h"
#include "groundtruth/groundtruth.h"
#include "io/cloud_files.h"
#include "io/png_encode.h"
#include "io/recording.h"
#include "review/project.h"
#include "support/cli_run.h"
#include "support/test_support.h"

#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QThread>

#include <opencv2/imgcodecs.hpp>

#include <csignal>

using namespace tofmpi;

namespace {

using Run = tofmpi::test::CliRun;

Run runCli(const QStringList& args)
{
    return tofmpi::test::runTofmpi(args);
}

QJsonObject readJson(const QString& file)
{
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

/// The entries of a manifest without what legitimately differs between runs.
QJsonArray comparableEntries(const QJsonObject& manifest)
{
    QJsonArray out;
    for (const auto& v : manifest.value("entries").toArray())
        out.append(v.toObject());
    return out;
}

cv::Mat readPng(const QString& file)
{
    return cv::imread(file.toStdString(), cv::IMREAD_UNCHANGED);
}

bool sameMat(const cv::Mat& a, const cv::Mat& b)
{
    return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

/// Every file under `dir` (relative path -> bytes), hidden journal files left out.
std::map<QString, QByteArray> filesUnder(const QString& dir, const QStringList& skip = {})
{
    std::map<QString, QByteArray> out;
    QDirIterator it(dir, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString f = it.next();
        const QString rel = QDir(dir).relativeFilePath(f);
        bool skipped = false;
        for (const QString& s : skip)
            skipped = skipped || rel.startsWith(s);
        if (!skipped)
            out[rel] = test::readBytes(f.toStdString());
    }
    return out;
}

/// Runs tofmpi with the Slurm variables of `slurm` (NAME=VALUE) and none of the caller's.
Run runAsSlurmTask(const QStringList& args, const QStringList& slurm)
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const QString& key : env.keys())
        if (key.startsWith("SLURM"))
            env.remove(key);
    for (const QString& kv : slurm)
        env.insert(kv.section('=', 0, 0), kv.section('=', 1));
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(TOFMPI_CLI, args);
    if (!p.waitForFinished(300000))
        return {};
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

/// The variables Slurm gives task `task` of array job `job` (tasks 1-`count`).
QStringList arrayTask(int job, int task, int count, int restarts = 0)
{
    QStringList v{QString("SLURM_JOB_ID=%1").arg(job + task), QString("SLURM_ARRAY_JOB_ID=%1").arg(job),
                  QString("SLURM_ARRAY_TASK_ID=%1").arg(task), QString("SLURM_ARRAY_TASK_COUNT=%1").arg(count),
                  "SLURM_ARRAY_TASK_MIN=1", QString("SLURM_ARRAY_TASK_MAX=%1").arg(count), "SLURM_ARRAY_TASK_STEP=1",
                  QString("SLURMD_NODENAME=node-%1").arg(task), "SLURM_CLUSTER_NAME=test"};
    if (restarts > 0)
        v << QString("SLURM_RESTART_COUNT=%1").arg(restarts);
    return v;
}

} // namespace

class TestBatch : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString a_, b_;

    QString path(const QString& name) const { return dir_.filePath(name); }

    /// Runs `args` --out OUT once to its end, then `rounds` times killed (SIGKILL) after a random
    /// delay within its run time and resumed; checks every round against the whole run.
    void killAndResume(QStringList args, const QString& prefix, int rounds, const QStringList& differing)
    {
        const QString whole = path(prefix + "-whole");
        QElapsedTimer clock;
        clock.start();
        Run r = runCli(args + QStringList{"--out", whole});
        const int wholeMs = int(clock.elapsed());
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonArray expected = comparableEntries(readJson(whole + "/manifest.json"));
        const auto expectedFiles = filesUnder(whole, differing);
        QRandomGenerator rng(11);
        int interrupted = 0;
        for (int round = 0; round < rounds; ++round) {
            const QString out = path(QString("%1-%2").arg(prefix).arg(round));
            QProcess p;
            p.start(TOFMPI_CLI, args + QStringList{"--out", out});
            QVERIFY(p.waitForStarted());
            if (!p.waitForFinished(int(rng.bounded(std::max(2, wholeMs * 6 / 5))) + 1)) {
                ::kill(pid_t(p.processId()), SIGKILL);
                ++interrupted;
            }
            p.waitForFinished();
            // Whatever is there is complete: PNGs decode, projects and manifests load.
            for (const auto& file : filesUnder(out)) {
                const QString& rel = file.first; // (clang 14 captures no structured binding in a lambda)
                if (rel.endsWith(".png"))
                    QVERIFY2(!readPng(out + "/" + rel).empty(), qPrintable(rel));
                if (rel.endsWith(".tofmpi.json"))
                    QVERIFY2(test::errorOf([&] { ReviewProject::load((out + "/" + rel).toStdString()); }).empty(),
                             qPrintable(rel));
                if (rel.startsWith("manifest") && rel.endsWith(".json"))
                    QVERIFY2(!readJson(out + "/" + rel).isEmpty(), qPrintable(rel));
            }
            r = runCli(args + QStringList{"--out", out, "--resume"});
            QVERIFY2(r.code == 0, qPrintable(r.err));
            QCOMPARE(comparableEntries(readJson(out + "/manifest.json")), expected);
            QVERIFY(filesUnder(out, differing) == expectedFiles);
            QVERIFY(QDir(out).entryList({".tofmpi-*.journal"}, QDir::Files | QDir::Hidden).isEmpty());
            for (const QString& project : QDir(out).entryList({"*.tofmpi.json"})) {
                const ReviewProject a = ReviewProject::load((out + "/" + project).toStdString());
                const ReviewProject b = ReviewProject::load((whole + "/" + project).toStdString());
                QCOMPARE(a.frameCount(), b.frameCount());
                for (int f = 0; f < a.frameCount(); ++f) {
                    QCOMPARE(a.frame(f).status, b.frame(f).status);
                    QCOMPARE(summaryToJson(a.frame(f).summary), summaryToJson(b.frame(f).summary));
                }
            }
            QDir(out).removeRecursively();
        }
        qInfo("%s: %d of %d runs killed mid-way (whole run %d ms)", qPrintable(args.front()), interrupted, rounds, wholeMs);
        QVERIFY2(interrupted >= rounds / 2, "too few runs were interrupted");
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        a_ = path("rec/a.bin");
        b_ = path("rec/b.bin");
        QDir().mkpath(path("rec"));
        Run r = runCli({"synth", "--out", a_, "--frames", "9", "--width", "160", "--height", "120", "--seed", "3",
                        "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = runCli({"synth", "--out", b_, "--frames", "4", "--width", "160", "--height", "120", "--seed", "4",
                    "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
    }

    void shardsAndRules()
    {
        for (int n : {1, 2, 3, 7}) {
            int covered = 0, last = 0;
            for (int k = 1; k <= n; ++k) {
                int b = 0, e = 0;
                Shard{k, n}.slice(20, b, e);
                QCOMPARE(b, last);
                QVERIFY(e - b == 20 / n || e - b == 20 / n + 1);
                covered += e - b;
                last = e;
            }
            QCOMPARE(covered, 20);
        }
        QCOMPARE(parseShard("3/8").index, 3);
        for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "2/3x"})
            QVERIFY2(!test::errorOf([&] { parseShard(bad); }).empty(), bad);

        ResultSummary s;
        s.valid = true;
        s.validPoints = 1000;
        s.tightInliers = 300;
        s.fillRate = 0.99;
        s.normalsAngleDeg = 2;
        s.floorRmsAfterMm = 0.4;
        std::string why;
        QVERIFY(parseAcceptRule("inlier_fraction >= 0.3 && fill_rate > 0.9").accepts(s, &why));
        QVERIFY(!parseAcceptRule("inlier_fraction >= 0.31 and fill_rate > 0.9").accepts(s, &why));
        QVERIFY2(why.find("inlier_fraction = 0.3, not >= 0.31") != std::string::npos, why.c_str());
        QVERIFY(!parseAcceptRule("floor_rms_after_mm < 0.4").accepts(s));
        QVERIFY(parseAcceptRule("always").accepts(s));
        QVERIFY(!parseAcceptRule("never").accepts(s));
        // A warning the engine gives leaves the frame for review, unless the rule judges warnings.
        s.warnings = {"the MPI-aware refinement rests on 9% of the tight inliers"};
        QVERIFY(!parseAcceptRule("inlier_fraction >= 0.3").accepts(s, &why));
        QVERIFY2(why.find("carries a warning: the MPI-aware refinement rests on 9%") != std::string::npos,
                 why.c_str());
        QVERIFY(!parseAcceptRule(defaultAcceptRule()).accepts(s));
        QVERIFY(parseAcceptRule("inlier_fraction >= 0.3 && warnings <= 1").accepts(s));
        QVERIFY(!parseAcceptRule("warnings == 0").accepts(s, &why));
        QVERIFY2(why.find("warnings = 1, not == 0") != std::string::npos, why.c_str());
        QVERIFY(parseAcceptRule("always").accepts(s));
        const ResultSummary back = summaryFromJson(summaryToJson(s), "test");
        QCOMPARE(back.warnings, s.warnings);
        QVERIFY(!summaryToJson(ResultSummary{}).contains("warnings"));
        QVERIFY(!test::errorOf([] { summaryFromJson(QJsonObject{{"warnings", "one"}}, "ctx"); }).empty());
        s.warnings.clear();
        s.valid = false;
        QVERIFY(!parseAcceptRule("always").accepts(s));
        for (const char* bad : {"", "inliers >= 3", "fill_rate => 1", "fill_rate >= x", "fill_rate >= 1 ||"})
            QVERIFY2(!test::errorOf([&] { parseAcceptRule(bad); }).empty(), bad);
    }

    void pngEncoderRoundTrips()
    {
        cv::Mat one(37, 53, CV_16UC1), three(37, 53, CV_16UC3);
        cv::randu(one, 0, 65535);
        cv::randu(three, 0, 65535);
        for (const cv::Mat& m : {one, three}) {
            const QByteArray png = encodePng16(m, "test.png");
            const cv::Mat back =
                cv::imdecode(cv::Mat(1, int(png.size()), CV_8UC1, const_cast<char*>(png.data())), cv::IMREAD_UNCHANGED);
            QVERIFY(sameMat(back, m));
        }
        QVERIFY(!test::errorOf([] { encodePng16(cv::Mat(4, 4, CV_8UC1), "x.png"); }).empty());
    }

    /// batch-gt: projects, decisions by the rule, the cache equal to the engine's result.
    void batchGtMakesProjects()
    {
        const QString out = path("bg");
        const QString rule = "inlier_fraction >= 0.05 && normals_angle_deg <= 5";
        Run r = runCli({"batch-gt", a_, b_, "--out", out, "--jobs", "2", "--accept-if", rule, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject summary = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(summary.value("total").toInt(), 13);
        QCOMPARE(summary.value("failed").toInt(), 0);
        QCOMPARE(summary.value("projects").toInt(), 2);
        // Plain progress lines when stderr is not a terminal.
        QVERIFY2(r.err.contains("frames/s"), qPrintable(r.err));

        const QJsonObject manifest = readJson(out + "/manifest.json");
        QCOMPARE(manifest.value("command").toString(), QString("batch-gt"));
        const QJsonArray entries = manifest.value("entries").toArray();
        QCOMPARE(entries.size(), 13);
        const QStringList csv = QString::fromUtf8(test::readBytes((out + "/manifest.csv").toStdString()))
                                    .split('\n', Qt::SkipEmptyParts);
        QCOMPARE(csv.size(), 14);
        QVERIFY(csv.front().startsWith("id,recording,frame,status,decision"));

        const AcceptRule accept = parseAcceptRule(rule.toStdString());
        const GroundTruthParams params = groundTruthPreset("paper");
        int accepted = 0;
        for (const QString& rec : {a_, b_}) {
            const ReviewProject project = ReviewProject::load((out + "/" + QFileInfo(rec).fileName() + ".tofmpi.json").toStdString());
            const auto recording = openRecording(rec.toStdString());
            QCOMPARE(project.frameCount(), recording->frameCount());
            QCOMPARE(QString::fromStdString(project.recordingPath()), QFileInfo(rec).absoluteFilePath());
            for (int f = 0; f < project.frameCount(); ++f) {
                // The engine run here, independently of the batch.
                const GroundTruthResult gt = computeGroundTruth(recording->readFrame(f), params);
                const ResultSummary s = summarizeResult(gt);
                const FrameReview& fr = project.frame(f);
                QCOMPARE(fr.summary.tightInliers, s.tightInliers);
                QCOMPARE(fr.summary.floorRmsAfterMm, s.floorRmsAfterMm);
                const bool shouldAccept = accept.accepts(s);
                QCOMPARE(fr.status == FrameStatus::Accepted, shouldAccept);
                if (!shouldAccept)
                    QVERIFY2(QString::fromStdString(fr.note).contains("left for review"), fr.note.c_str());
                accepted += shouldAccept;
                const std::string cache = gtCacheFile(project.path(), project.recordingHash(), f, params);
                QVERIFY2(sameMat(readPng(QString::fromStdString(cache)), gt.depth), cache.c_str());
            }
            QVERIFY(project.history().back().action.rfind("batch-gt:", 0) == 0);
        }
        QCOMPARE(manifest.value("counts").toObject().value("accepted").toInt(), accepted);
        QVERIFY(accepted >= 8); // the synthetic floors pass the rule

        // A second run into the same folder must not silently redo or overwrite it; --resume of
        // the finished run changes nothing (no repeated history events).
        r = runCli({"batch-gt", a_, b_, "--out", out, "--accept-if", rule});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("finished batch-gt run"), qPrintable(r.err));
        const std::size_t events = ReviewProject::load((out + "/a.bin.tofmpi.json").toStdString()).history().size();
        r = runCli({"batch-gt", a_, b_, "--out", out, "--accept-if", rule, "--resume", "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(ReviewProject::load((out + "/a.bin.tofmpi.json").toStdString()).history().size(), events);
    }

    /// A curator's decisions in an existing project survive a batch-gt run into its folder.
    void batchGtKeepsReviews()
    {
        const QString out = path("bg-keep");
        QDir().mkpath(out);
        ReviewProject p = ReviewProject::openOrCreate(a_.toStdString(), 9, groundTruthPreset("paper"),
                                                      (out + "/a.bin.tofmpi.json").toStdString());
        p.setDecision(2, FrameStatus::Rejected, "reflective floor");
        p.setDecision(5, FrameStatus::Flagged, "check the box edge");
        const Run r = runCli({"batch-gt", a_, "--out", out, "--accept-if", "always", "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.err.isEmpty());
        const ReviewProject q = ReviewProject::load((out + "/a.bin.tofmpi.json").toStdString());
        QCOMPARE(q.frame(2).status, FrameStatus::Rejected);
        QCOMPARE(QString::fromStdString(q.frame(2).note), QString("reflective floor"));
        QCOMPARE(q.frame(5).status, FrameStatus::Flagged);
        for (int f : {0, 1, 3, 4, 6, 7, 8})
            QCOMPARE(q.frame(f).status, FrameStatus::Accepted);
        QCOMPARE(readJson(out + "/manifest.json").value("entries").toArray().size(), 9);
    }

    /// export-dataset: the reference layout, checked against the recording and the engine.
    void exportDatasetWritesTheReferenceLayout()
    {
        const QString projectA = path("bg/a.bin.tofmpi.json"), projectB = path("bg/b.bin.tofmpi.json");
        QVERIFY(QFileInfo::exists(projectA));
        const QString out = path("ds");
        Run r = runCli({"export-dataset", projectA, projectB, "--out", out, "--jobs", "2", "--seed", "9", "--npy",
                        "--clouds", "ply", "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject manifest = readJson(out + "/manifest.json");
        const QJsonArray entries = manifest.value("entries").toArray();
        const ReviewProject pa = ReviewProject::load(projectA.toStdString()), pb = ReviewProject::load(projectB.toStdString());
        const int accepted = pa.counts().accepted + pb.counts().accepted;
        QCOMPARE(entries.size(), accepted);
        const QJsonObject counts = manifest.value("counts").toObject();
        QCOMPARE(counts.value("train").toInt() + counts.value("test").toInt(), accepted);
        QCOMPARE(counts.value("train").toInt(), int(std::lround(accepted * 2.0 / 3.0)));
        QVERIFY(QFileInfo::exists(out + "/camera.json"));

        const auto recA = openRecording(a_.toStdString()), recB = openRecording(b_.toStdString());
        for (const auto& v : entries) {
            const QJsonObject e = v.toObject();
            QCOMPARE(e.value("status").toString(), QString("ok"));
            const QString name = e.value("name").toString(), split = e.value("split").toString();
            QVERIFY(split == "train" || split == "test");
            const bool isA = e.value("recording").toString() == QFileInfo(a_).absoluteFilePath();
            const Frame frame = (isA ? *recA : *recB).readFrame(e.value("frame").toInt());
            const cv::Mat input = readPng(out + "/combined_ddd/" + split + "/" + name + ".png");
            QCOMPARE(input.type(), CV_16UC3);
            std::vector<cv::Mat> channels;
            cv::split(input, channels);
            const cv::Mat raw = depthToU16(frame.depth);
            for (const cv::Mat& c : channels)
                QVERIFY(sameMat(c, raw));
            // The recordings have AB: it goes beside the depth for depth+ab models.
            QVERIFY(!frame.ab.empty());
            QVERIFY(sameMat(readPng(out + "/ab/" + split + "/" + name + ".png"), frame.ab));
            const GroundTruthResult gt = computeGroundTruth(frame, groundTruthPreset("paper"));
            QVERIFY(sameMat(readPng(out + "/depth_gt/" + split + "/" + name + ".png"), gt.depth));
            QCOMPARE(e.value("ground_truth").toString(), QString("batch-gt cache"));
            QCOMPARE(e.value("summary").toObject().value("tight_inliers").toInt(), int(gt.tight.inliers));
            for (const QString& f : {"npy/" + split + "/" + name + "_raw.npy", "npy/" + split + "/" + name + "_gt.npy",
                                     "clouds/" + split + "/" + name + "_raw.ply", "clouds/" + split + "/" + name + "_gt.ply"})
                QVERIFY2(QFileInfo(out + "/" + f).size() > 0, qPrintable(f));
            QVERIFY(e.value("tool_version").isString());
            QCOMPARE(e.value("seed").toString(), QString("1"));
        }

        // The cache used without decoding it (no clouds, no arrays): the same images.
        const QString plain = path("ds-plain");
        r = runCli({"export-dataset", projectA, projectB, "--out", plain, "--seed", "9", "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(filesUnder(plain, {"manifest"}) == filesUnder(out, {"manifest", "npy", "clouds"}));

        // Without the cache the ground truth is computed, with the same bytes.
        const QString fresh = path("ds-nocache");
        QDir(path("bg/a.bin.gt")).removeRecursively();
        QDir(path("bg/b.bin.gt")).removeRecursively();
        r = runCli({"export-dataset", projectA, projectB, "--out", fresh, "--seed", "9", "--npy", "--clouds", "ply",
                    "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QStringList skip = {"manifest"};
        QVERIFY(filesUnder(out, skip) == filesUnder(fresh, skip));
        QCOMPARE(readJson(fresh + "/manifest.json").value("entries").toArray().first().toObject().value("ground_truth").toString(),
                 QString("computed"));

#ifdef TOFMPI_MODEL_CLI
        // The training reads it back.
        r = runCli({"train", "--dataset", out, "--epochs", "1", "--out", path("ds.model"), "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
#endif
    }

    void badRunsAreRefused()
    {
        const QString projectA = path("bg/a.bin.tofmpi.json");
        // No accepted frame.
        const QString none = path("none");
        QDir().mkpath(none);
        ReviewProject::openOrCreate(a_.toStdString(), 9, {}, (none + "/a.bin.tofmpi.json").toStdString());
        Run r = runCli({"export-dataset", none + "/a.bin.tofmpi.json", "--out", path("ds-none")});
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("no accepted frame"), qPrintable(r.err));
        // Recordings of different cameras.
        const QString c = path("rec/c.bin");
        QCOMPARE(runCli({"synth", "--out", c, "--frames", "2", "--width", "96", "--height", "64", "--quiet"}).code, 0);
        QCOMPARE(runCli({"batch-gt", c, "--out", path("bg-c"), "--accept-if", "always", "--quiet"}).code, 0);
        r = runCli({"export-dataset", projectA, path("bg-c/c.bin.tofmpi.json"), "--out", path("ds-c")});
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("camera differs"), qPrintable(r.err));
        // Usage errors.
        for (const QStringList& args : {QStringList{"export-dataset", projectA, "--out", path("x"), "--split", "2-1"},
                                        // parts whose sum overflows an int (a fuzzer's find)
                                        QStringList{"export-dataset", projectA, "--out", path("x"), "--split",
                                                    "1555555555:888555555"},
                                        QStringList{"export-dataset", projectA, "--out", path("x"), "--shard", "4/3"},
                                        QStringList{"export-dataset", projectA, "--out", path("x"), "--jobs", "0"},
                                        QStringList{"export-dataset", projectA},
                                        QStringList{"batch-gt", a_, "--out", path("x"), "--accept-if", "bogus > 1"},
                                        QStringList{"batch-gt", a_, "--out", path("x"), "--params", projectA, "--preset", "paper"},
                                        QStringList{"merge", path("bg")}}) {
            r = runCli(args);
            QVERIFY2(r.code == 2 || r.code == 3, qPrintable(args.join(' ') + " -> " + QString::number(r.code) + r.err));
            QVERIFY2(r.err.startsWith("error: "), qPrintable(r.err));
        }
        // --params takes a review project's defaults.
        r = runCli({"batch-gt", b_, "--out", path("bg-params"), "--params", projectA, "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
    }

    /// A frame that cannot be read or has no floor is reported, left out and counted (exit 5).
    void failedFramesAreReportedAndSkipped()
    {
        const QString folder = path("pngs");
        QCOMPARE(runCli({"export", b_, "--to", folder, "--quiet"}).code, 0);
        test::writeBytes((folder + "/frame_00001.png").toStdString(), "not a png");
        cv::imwrite((folder + "/frame_00002.png").toStdString(), cv::Mat(120, 160, CV_16UC1, cv::Scalar(0)));
        const QString out = path("bg-fail");
        const Run r = runCli({"batch-gt", folder, "--out", out, "--accept-if", "always", "--json"});
        QCOMPARE(r.code, 5);
        QVERIFY2(r.err.contains(folder + ": frame 1: ") && r.err.contains("frame_00001.png"), qPrintable(r.err));
        QVERIFY2(r.err.contains(folder + ": frame 2: "), qPrintable(r.err));
        const QJsonObject s = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(s.value("failed").toInt(), 2);
        QCOMPARE(s.value("ok").toInt(), 2);
        QCOMPARE(s.value("failures").toArray().size(), 2);
        const ReviewProject p = ReviewProject::load((out + "/pngs.tofmpi.json").toStdString());
        QCOMPARE(p.frame(0).status, FrameStatus::Accepted);
        QCOMPARE(p.frame(1).status, FrameStatus::Pending);
        QVERIFY(!p.frame(1).summary.valid);
        QVERIFY(QString::fromStdString(p.frame(1).note).contains("no ground truth"));
        QCOMPARE(p.frame(3).status, FrameStatus::Accepted);
    }

    /// SIGKILL at random moments (25 times each for export-dataset and batch-gt), then --resume:
    /// whatever a killed run left is complete and parseable, and the resumed run gives exactly
    /// the uninterrupted run's outputs.
    void resumeAfterKill()
    {
        const QString projectA = path("bg/a.bin.tofmpi.json"), projectB = path("bg/b.bin.tofmpi.json");
#ifdef TOFMPI_SANITIZED
        const int rounds = 12; // each round is two runs, slow under the sanitizers (CI time)
#else
        const int rounds = 25;
#endif
        killAndResume({"export-dataset", projectA, projectB, "--quiet"}, "ds-kill", rounds, {"manifest"});
        killAndResume({"batch-gt", a_, b_, "--accept-if", "always", "--quiet"}, "bg-kill", rounds,
                      {"manifest", "a.bin.tofmpi.json", "b.bin.tofmpi.json"});

        // Without --resume an interrupted run is not overwritten; other options are refused.
        const QString out = path("ds-journal");
        QProcess p;
        p.start(TOFMPI_CLI, {"export-dataset", projectA, projectB, "--out", out, "--quiet"});
        QVERIFY(p.waitForStarted());
        for (int i = 0; i < 400 && !QFileInfo::exists(out + "/.tofmpi-export-dataset.all.journal"); ++i)
            QThread::msleep(5);
        if (p.state() != QProcess::NotRunning)
            ::kill(pid_t(p.processId()), SIGKILL);
        p.waitForFinished();
        if (p.exitStatus() == QProcess::CrashExit && QFileInfo::exists(out + "/.tofmpi-export-dataset.all.journal")) {
            Run r = runCli({"export-dataset", projectA, projectB, "--out", out});
            QCOMPARE(r.code, 2);
            QVERIFY2(r.err.contains("--resume"), qPrintable(r.err));
            r = runCli({"export-dataset", projectA, projectB, "--out", out, "--resume", "--seed", "5"});
            QCOMPARE(r.code, 2);
            QVERIFY2(r.err.contains("seed"), qPrintable(r.err));
        }
    }

    /// Three shards into one folder, merged, equal one whole run (export-dataset and batch-gt).
    void shardsMergeToTheWholeRun()
    {
        const QString projectA = path("bg/a.bin.tofmpi.json"), projectB = path("bg/b.bin.tofmpi.json");
        const QString out = path("ds-shards");
        for (const char* k : {"2/3", "1/3"})
            QCOMPARE(runCli({"export-dataset", projectA, projectB, "--out", out, "--shard", k, "--quiet"}).code, 0);
        Run r = runCli({"merge", out});
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("shard(s) 3 of 3"), qPrintable(r.err));
        QCOMPARE(runCli({"export-dataset", projectA, projectB, "--out", out, "--shard", "3/3", "--quiet"}).code, 0);
        r = runCli({"merge", out, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QString whole = path("ds-kill-whole"); // written by resumeAfterKill
        QCOMPARE(comparableEntries(readJson(out + "/manifest.json")), comparableEntries(readJson(whole + "/manifest.json")));
        QVERIFY(filesUnder(out, {"manifest"}) == filesUnder(whole, {"manifest"}));

        const QString bg = path("bg-shards");
        for (const char* k : {"1/2", "2/2"})
            QCOMPARE(runCli({"batch-gt", a_, b_, "--out", bg, "--shard", k, "--accept-if", "always", "--quiet"}).code, 0);
        QVERIFY(!QFileInfo::exists(bg + "/a.bin.tofmpi.json")); // the projects come with the merge
        QCOMPARE(runCli({"merge", bg}).code, 0);
        const ReviewProject pa = ReviewProject::load((bg + "/a.bin.tofmpi.json").toStdString());
        const ReviewProject pb = ReviewProject::load((bg + "/b.bin.tofmpi.json").toStdString());
        QCOMPARE(pa.counts().accepted + pb.counts().accepted, 13);
    }

    /// Shards run as Slurm array tasks record their job; merge reports the tasks that wrote a
    /// shard, those that did not, the restarted ones and the shards run without Slurm.
    void slurmShardsAreReported()
    {
        const QString out = path("bg-slurm");
        const QStringList run{"batch-gt", a_, b_, "--out", out, "--accept-if", "always", "--quiet"};
        QCOMPARE(runAsSlurmTask(run + QStringList{"--shard", "1/3"}, arrayTask(500, 1, 3)).code, 0);
        QCOMPARE(runAsSlurmTask(run + QStringList{"--shard", "2/3"}, arrayTask(500, 2, 3, 2)).code, 0);
        const QJsonObject shard2 = readJson(out + "/manifest.shard-2-of-3.json").value("slurm").toObject();
        QCOMPARE(shard2.value("job_id").toInt(), 502);
        QCOMPARE(shard2.value("array_job_id").toInt(), 500);
        QCOMPARE(shard2.value("array_task_id").toInt(), 2);
        QCOMPARE(shard2.value("array_task_count").toInt(), 3);
        QCOMPARE(shard2.value("restart_count").toInt(), 2);
        QCOMPARE(shard2.value("node").toString(), QString("node-2"));

        // A task missing: merge refuses, naming the shard and the array task that did not write it.
        Run r = runCli({"merge", out});
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("shard(s) 3 of 3 have not finished"), qPrintable(r.err));
        QVERIFY2(r.err.contains("Slurm array job 500: tasks 1, 2 of 1-3 wrote their shards, task 3 did not; "
                                "task 2 was restarted 2 times"),
                 qPrintable(r.err));

        // The last shard run without Slurm: merged, and reported as such.
        r = runAsSlurmTask(run + QStringList{"--shard", "3/3"}, {});
        QCOMPARE(r.code, 0);
        QVERIFY(!readJson(out + "/manifest.shard-3-of-3.json").contains("slurm"));
        r = runCli({"merge", out, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject report = QJsonDocument::fromJson(r.out.toUtf8()).object().value("slurm").toObject();
        const QJsonArray jobs = report.value("jobs").toArray();
        QCOMPARE(jobs.size(), 1);
        const QJsonObject job = jobs.first().toObject();
        QCOMPARE(job.value("job_id").toInt(), 500);
        QVERIFY(job.value("array").toBool());
        QCOMPARE(job.value("tasks").toArray(), (QJsonArray{1, 2}));
        QCOMPARE(job.value("shards").toArray(), (QJsonArray{1, 2}));
        QCOMPARE(job.value("missing_tasks").toArray(), (QJsonArray{3}));
        QCOMPARE(job.value("task_count").toInt(), 3);
        QCOMPARE(job.value("restarts").toArray(), (QJsonArray{QJsonObject{{"task", 2}, {"restarts", 2}}}));
        QCOMPARE(job.value("nodes").toArray(), (QJsonArray{"node-1", "node-2"}));
        QCOMPARE(report.value("shards_without_slurm").toArray(), (QJsonArray{3}));
        QCOMPARE(report.value("missing_shards").toArray(), QJsonArray{});
        QCOMPARE(readJson(out + "/manifest.json").value("slurm_shards").toObject(), report);
        r = runCli({"merge", out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains("shard 3 not run by Slurm"), qPrintable(r.err));

        // Shards as separate (non-array) jobs; a resubmitted task is a job of its own.
        const QString projectA = path("bg/a.bin.tofmpi.json");
        const QString ds = path("ds-slurm");
        const QStringList exportRun{"export-dataset", projectA, "--out", ds, "--quiet"};
        QCOMPARE(runAsSlurmTask(exportRun + QStringList{"--shard", "1/2"}, {"SLURM_JOB_ID=7"}).code, 0);
        QCOMPARE(runAsSlurmTask(exportRun + QStringList{"--shard", "2/2"}, {"SLURM_JOB_ID=8"}).code, 0);
        r = runCli({"merge", ds});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains("Slurm job 7 wrote shard 1; Slurm job 8 wrote shard 2"), qPrintable(r.err));

        // A malformed record is refused, naming the file.
        QFile f(ds + "/manifest.shard-2-of-2.json");
        QJsonObject m = readJson(f.fileName());
        m["slurm"] = QJsonObject{{"job_id", "eight"}};
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(QJsonDocument(m).toJson());
        f.close();
        r = runCli({"merge", ds});
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("manifest.shard-2-of-2.json") && r.err.contains("job_id is not a job or task number"),
                 qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestBatch)
#include "test_batch.moc"
