// The cluster jobs of packaging/cluster/ on a real scheduler: a one-node Slurm on 127.0.0.1
// (local_slurm.h) runs batch-gt and export-dataset as 4-task array jobs over 2 recordings of 40
// frames, with the merge as a job that depends on the array. The merged outputs must equal a
// single-process run of the same input byte for byte (timestamps aside); a task cancelled in the
// middle of its slice and requeued must finish it with --resume, keeping the frames it had done,
// to the same result; and merge must report the array job, its tasks and the restarted one.
//
// The test skips (exit code 77, SKIP_RETURN_CODE in tests/CMakeLists.txt) only when the Slurm
// daemons cannot run here, saying why; with TOFMPI_REQUIRE_CLUSTER=1 (CI) that fails instead.

#include "cluster/local_slurm.h"
#include "support/cli_run.h"

#include <QCoreApplication>
#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <sys/stat.h>

#include <algorithm>
#include <memory>

using tofmpi::test::ClientRun;
using tofmpi::test::LocalSlurm;

namespace {

constexpr int kSkipped = 77;     // SKIP_RETURN_CODE of test_cluster
constexpr int kTasks = 4;        // shards, one array task each
constexpr int kFrames = 40;      // per recording
constexpr int kWaitMs = 150000;  // for one array job and its merge
const char* const kSize[] = {"--width", "320", "--height", "240"};
// The physical engine: some 0.1 s a frame, so that a task of 20 frames can be cancelled mid-way.
const char* const kGtArgs = "--mode physical";
// The default rule, given as TOFMPI_ACCEPT_IF (one argument with spaces through the script).
const char* const kRule = "inlier_fraction >= 0.1 && fill_rate >= 0.95 && normals_angle_deg <= 5";

QJsonObject readJson(const QString& file)
{
    QFile f(file);
    return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object() : QJsonObject{};
}

QString readText(const QString& file)
{
    QFile f(file);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString{};
}

/// Every file under `dir`, hidden ones included, by relative path; the shard manifests (which a
/// single-process run does not write) left out.
std::map<QString, QByteArray> outputs(const QString& dir)
{
    std::map<QString, QByteArray> out;
    QDirIterator it(dir, QDir::Files | QDir::Hidden, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString f = it.next();
        const QString rel = QDir(dir).relativeFilePath(f);
        if (rel.startsWith("manifest.shard-"))
            continue;
        QFile file(f);
        out[rel] = file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray("(unreadable)");
    }
    return out;
}

/// What must be equal byte for byte: the files as written, except the manifest's creation time
/// and merge record (which name the run, not its result) and the projects' timestamps.
QByteArray comparable(const QString& rel, const QByteArray& bytes)
{
    if (rel == "manifest.json") {
        QJsonObject m = QJsonDocument::fromJson(bytes).object();
        for (const char* key : {"created", "merged_from", "slurm", "slurm_shards"})
            m.remove(key);
        return QJsonDocument(m).toJson(QJsonDocument::Indented);
    }
    if (rel.endsWith(".tofmpi.json")) {
        static const QRegularExpression stamp(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d(\.\d+)?Z)");
        return QString::fromUtf8(bytes).replace(stamp, "<time>").toUtf8();
    }
    return bytes;
}

/// "" when `dir` holds the files of `expected`, otherwise the first difference.
QString difference(const QString& expected, const QString& dir)
{
    const auto a = outputs(expected), b = outputs(dir);
    QStringList missing, extra;
    for (const auto& [rel, bytes] : a)
        if (!b.count(rel))
            missing << rel;
    for (const auto& [rel, bytes] : b)
        if (!a.count(rel))
            extra << rel;
    auto some = [](const QStringList& names) {
        return names.isEmpty() ? QString("nothing")
                               : QString("%1 files (%2%3)")
                                     .arg(names.size())
                                     .arg(names.mid(0, 3).join(", "), names.size() > 3 ? ", ..." : "");
    };
    if (!missing.isEmpty() || !extra.isEmpty())
        return QString("%1 lacks %2 of the single-process run and has %3 besides").arg(dir, some(missing), some(extra));
    if (a.size() < 4)
        return expected + " holds almost nothing";
    for (const auto& [rel, bytes] : a) {
        const QByteArray x = comparable(rel, bytes), y = comparable(rel, b.at(rel));
        if (x == y)
            continue;
        qsizetype at = 0;
        while (at < x.size() && at < y.size() && x[at] == y[at])
            ++at;
        return QString("%1 differs from the single-process run at byte %2: '%3' instead of '%4'")
            .arg(rel)
            .arg(at)
            .arg(QString::fromUtf8(y.mid(std::max<qsizetype>(0, at - 40), 80)),
                 QString::fromUtf8(x.mid(std::max<qsizetype>(0, at - 40), 80)));
    }
    return {};
}

/// The finished ("ok") lines of a journal.
QList<QJsonObject> journalItems(const QString& file)
{
    QList<QJsonObject> out;
    for (const QByteArray& line : readText(file).toUtf8().split('\n')) {
        const QJsonObject o = QJsonDocument::fromJson(line).object();
        if (o.value("status").toString() == "ok")
            out << o;
    }
    return out;
}

ino_t inodeOf(const QString& file)
{
    struct stat st {};
    return ::stat(file.toLocal8Bit().constData(), &st) == 0 ? st.st_ino : 0;
}

} // namespace

class TestCluster : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::unique_ptr<LocalSlurm> slurm_;
    QString skipped_, recordings_, logs_;
    QElapsedTimer clock_; // of each test function

    QString path(const QString& name) const { return dir_.filePath(name); }

    /// Submits a 4-task array of packaging/cluster/KIND.sbatch and its merge with submit.sh;
    /// returns the array job and the merge job.
    std::pair<QString, QString> submit(const QString& kind, const QString& out, const QString& inputs, QString& error)
    {
        QProcessEnvironment env;
        env.insert("TOFMPI", TOFMPI_CLI);
        env.insert("TOFMPI_OUT", out);
        env.insert("TOFMPI_INPUTS", inputs);
        if (kind == "gt") {
            env.insert("TOFMPI_ARGS", kGtArgs);
            env.insert("TOFMPI_ACCEPT_IF", kRule);
        }
        env.insert("TOFMPI_MERGE_SBATCH", "--output=" + logs_ + "/merge-%j.out");
        const ClientRun r = slurm_->client("/bin/sh",
                                           {TOFMPI_CLUSTER_SCRIPTS "/submit.sh", kind, QString("--array=1-%1").arg(kTasks),
                                            "--cpus-per-task=1", "--output=" + logs_ + "/" + kind + "-%A_%a.out"},
                                           env);
        const QStringList ids = r.out.trimmed().split(' ');
        if (r.code == 0 && ids.size() == 2)
            return {ids[0], ids[1]};
        error = QString("submit.sh %1 exited with %2: %3%4").arg(kind).arg(r.code).arg(r.out, r.err);
        return {};
    }

    /// The array job's tasks and the merge all completed; returns "" or what did not.
    QString allCompleted(const QString& array, const QString& merge) const
    {
        QString bad;
        auto st = slurm_->states(array);
        const auto m = slurm_->states(merge);
        st.insert(m.begin(), m.end());
        for (int k = 1; k <= kTasks; ++k)
            if (!st.count(array + "_" + QString::number(k)))
                bad += " no task " + array + "_" + QString::number(k);
        for (const auto& [id, s] : st)
            if (s.first != "COMPLETED")
                bad += " " + id + " " + s.first;
        return bad.isEmpty() && st.size() == std::size_t(kTasks + 1) ? QString() : "not completed:" + bad;
    }

    /// The merge's report of the array job, from the merged manifest and the merge job's log.
    void checkReport(const QString& out, const QString& array, const QString& merge, const QJsonArray& restarts)
    {
        const QJsonObject report = readJson(out + "/manifest.json").value("slurm_shards").toObject();
        const QJsonArray jobs = report.value("jobs").toArray();
        QCOMPARE(jobs.size(), 1);
        const QJsonObject job = jobs.first().toObject();
        QCOMPARE(QString::number(job.value("job_id").toInteger()), array);
        QVERIFY(job.value("array").toBool());
        QCOMPARE(job.value("tasks").toArray(), (QJsonArray{1, 2, 3, 4}));
        QCOMPARE(job.value("shards").toArray(), (QJsonArray{1, 2, 3, 4}));
        QCOMPARE(job.value("missing_tasks").toArray(), QJsonArray{});
        QCOMPARE(job.value("task_count").toInt(), kTasks);
        QCOMPARE(job.value("restarts").toArray(), restarts);
        QCOMPARE(report.value("shards_without_slurm").toArray(), QJsonArray{});
        for (int k = 1; k <= kTasks; ++k) {
            const QJsonObject rec =
                readJson(QString("%1/manifest.shard-%2-of-%3.json").arg(out).arg(k).arg(kTasks)).value("slurm").toObject();
            QCOMPARE(QString::number(rec.value("array_job_id").toInteger()), array);
            QCOMPARE(rec.value("array_task_id").toInt(), k);
            QCOMPARE(rec.value("array_task_count").toInt(), kTasks);
        }
        const QString log = readText(logs_ + "/merge-" + merge + ".out");
        QVERIFY2(log.contains(QString("merged %1 shards").arg(kTasks)), qPrintable(log));
        QVERIFY2(log.contains("Slurm array job " + array + ": tasks 1-4 of 1-4 wrote their shards"), qPrintable(log));
    }

    /// Submits `kind`'s array job over `inputs` with its merge, waits, and compares the output
    /// folder with `reference` (the single-process run's) and the merge's Slurm report.
    void arrayAndMergeGiveTheReference(const QString& kind, const QString& out, const QString& inputs,
                                       const QString& reference)
    {
        QString error;
        const auto [array, merge] = submit(kind, out, inputs, error);
        QVERIFY2(!array.isEmpty(), qPrintable(error));
        QString why;
        QVERIFY2(slurm_->waitEnded(merge, kWaitMs, &why), qPrintable(why + "\n" + slurm_->logTails()));
        const QString bad = allCompleted(array, merge);
        QVERIFY2(bad.isEmpty(), qPrintable(bad));
        const QString diff = difference(reference, out);
        QVERIFY2(diff.isEmpty(), qPrintable(diff));
        checkReport(out, array, merge, {});
        qInfo("%s array and merge: %.1f s", qPrintable(kind), clock_.elapsed() / 1000.0);
    }

public:
    const QString& skipped() const { return skipped_; }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        // munged serves its socket only on a path that everyone may search.
        QVERIFY(QFile::setPermissions(dir_.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner |
                                                       QFile::ReadGroup | QFile::ExeGroup | QFile::ReadOther |
                                                       QFile::ExeOther));
        const QStringList missing = LocalSlurm::missingPrograms();
        QVERIFY2(missing.isEmpty(), qPrintable("not installed: " + missing.join(", ") +
                                               " (apt-get install slurm-wlm munge; packaging/setup.sh installs "
                                               "the packages of packaging/debian-packages.txt)"));
        slurm_ = std::make_unique<LocalSlurm>(path("slurm"));
        const QString why = slurm_->start(std::clamp(QThread::idealThreadCount(), 1, 4));
        if (!why.isEmpty()) {
            if (qEnvironmentVariableIntValue("TOFMPI_REQUIRE_CLUSTER") == 1)
                QFAIL(qPrintable("the Slurm daemons did not start, and TOFMPI_REQUIRE_CLUSTER=1: " + why));
            skipped_ = why;
            QSKIP(qPrintable("the Slurm daemons cannot run here, so the cluster test is skipped: " + why));
        }
        // Nothing listens outside 127.0.0.1; the daemons do listen on their own ports.
        QVERIFY2(slurm_->listeners(true).isEmpty(), qPrintable(slurm_->listeners(true).join("; ")));
        const QString all = slurm_->listeners(false).join("; ");
        QVERIFY2(all.contains(QString(":%1 ").arg(slurm_->controllerPort())) &&
                     all.contains(QString(":%1 ").arg(slurm_->nodePort())),
                 qPrintable(all));

        logs_ = path("logs");
        QVERIFY(QDir().mkpath(logs_));
        QVERIFY(QDir().mkpath(path("rec")));
        for (const char* name : {"a", "b"}) {
            const QString rec = path(QString("rec/%1.bin").arg(name));
            QStringList args{"synth", "--out", rec, "--frames", QString::number(kFrames), "--seed",
                             name[0] == 'a' ? "3" : "4", "--pitch", "10", "--quiet"};
            for (const char* s : kSize)
                args << s;
            const auto r = tofmpi::test::runTofmpi(args);
            QVERIFY2(r.code == 0, qPrintable(r.err));
            recordings_ += (recordings_.isEmpty() ? "" : " ") + rec;
        }
        // The single-process runs that the cluster's must equal, made in the folders the cluster
        // will write (the manifests name them) and moved aside.
        auto r = tofmpi::test::runTofmpi(QStringList{"batch-gt"} + recordings_.split(' ') +
                                         QStringList{"--out", path("gt"), "--accept-if", kRule, "--quiet"} +
                                         QString(kGtArgs).split(' '));
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(QDir().rename(path("gt"), path("ref-gt")));
        const QJsonObject counts = readJson(path("ref-gt/manifest.json")).value("counts").toObject();
        QVERIFY2(counts.value("accepted").toInt() >= 2 * kTasks && counts.value("pending").toInt() > 0,
                 "the recordings should give accepted frames for the dataset and pending ones");
        r = tofmpi::test::runTofmpi({"export-dataset", path("ref-gt/a.bin.tofmpi.json"), path("ref-gt/b.bin.tofmpi.json"),
                                     "--out", path("ds"), "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(QDir().rename(path("ds"), path("ref-ds")));
    }

    void init() { clock_.start(); }

    /// batch-gt as a 4-task array job and the merge after it: the single-process run's files.
    void batchGtArrayAndMerge() { arrayAndMergeGiveTheReference("gt", path("gt"), recordings_, path("ref-gt")); }

    /// A task cancelled in the middle of its slice (scancel), then requeued: --resume finishes
    /// the slice without redoing its finished frames, to the single-process result; the merge,
    /// whose afterok on the whole array the cancel broke, is pointed at the tasks and runs.
    void cancelledTaskIsRequeuedAndResumed()
    {
        const QString out = path("gt"); // the folder of the single-process run, made afresh
        QVERIFY(QDir(out).removeRecursively());
        QString error;
        const auto [array, merge] = submit("gt", out, recordings_, error);
        QVERIFY2(!array.isEmpty(), qPrintable(error));
        const QString task = array + "_1";
        const QString journal = out + QString("/.tofmpi-batch-gt.1-of-%1.journal").arg(kTasks);
        const int slice = 2 * kFrames / kTasks;
        QElapsedTimer t;
        t.start();
        while (journalItems(journal).size() < 2 && t.elapsed() < 60000)
            QThread::msleep(20);
        QVERIFY2(journalItems(journal).size() >= 2, qPrintable("task 1 did not get going: " + readText(journal)));
        // While the tasks run, nothing of the cluster listens outside 127.0.0.1 either.
        QVERIFY2(slurm_->listeners(true).isEmpty(), qPrintable(slurm_->listeners(true).join("; ")));
        QCOMPARE(slurm_->client("scancel", {task}).code, 0);
        QString why;
        QVERIFY2(slurm_->waitEnded(task, 30000, &why), qPrintable(why));
        QCOMPARE(slurm_->states(task)[task].first, QString("CANCELLED"));
        const QList<QJsonObject> done = journalItems(journal);
        QVERIFY2(!QFileInfo::exists(out + QString("/manifest.shard-1-of-%1.json").arg(kTasks)) && done.size() < slice,
                 qPrintable(QString("task 1 finished its %1 frames before the cancel reached it; frames are too "
                                    "small for this machine")
                                .arg(slice)));
        std::map<QString, ino_t> kept; // the ground truth of the frames done before the cancel
        for (const QJsonObject& e : done)
            if (e.contains("cache"))
                kept[out + "/" + e.value("cache").toString()] = inodeOf(out + "/" + e.value("cache").toString());
        QVERIFY(!kept.empty());

        // Requeued, and started at once (Slurm holds a requeued job back for its credentials'
        // lifetime, 2 minutes by default).
        ClientRun r = slurm_->client("scontrol", {"requeue", task});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = slurm_->client("scontrol", {"update", "JobId=" + task, "StartTime=now"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QStringList tasks;
        for (int k = 1; k <= kTasks; ++k)
            tasks << array + "_" + QString::number(k);
        r = slurm_->client("scontrol", {"update", "JobId=" + merge, "Dependency=afterok:" + tasks.join(':')});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(slurm_->waitEnded(merge, kWaitMs, &why), qPrintable(why + "\n" + slurm_->logTails()));
        const QString bad = allCompleted(array, merge);
        QVERIFY2(bad.isEmpty(), qPrintable(bad));

        const QString diff = difference(path("ref-gt"), out);
        QVERIFY2(diff.isEmpty(), qPrintable(diff));
        for (const auto& [file, inode] : kept)
            QVERIFY2(inode != 0 && inodeOf(file) == inode, qPrintable(file + " was made again after the requeue"));
        QCOMPARE(readJson(out + QString("/manifest.shard-1-of-%1.json").arg(kTasks))
                     .value("slurm").toObject().value("restart_count").toInt(),
                 1);
        checkReport(out, array, merge, {QJsonObject{{"task", 1}, {"restarts", 1}}});
        const QString log = readText(logs_ + "/merge-" + merge + ".out");
        QVERIFY2(log.contains("task 1 was restarted 1 time"), qPrintable(log));
        qInfo("task 1 was cancelled after %d of its %d frames, requeued and resumed: %.1f s", int(done.size()), slice,
              clock_.elapsed() / 1000.0);
    }

    /// export-dataset of the single-process projects as an array job: the same dataset.
    void exportDatasetArrayAndMerge()
    {
        arrayAndMergeGiveTheReference("dataset", path("ds"),
                                      path("ref-gt/a.bin.tofmpi.json") + " " + path("ref-gt/b.bin.tofmpi.json"),
                                      path("ref-ds"));
    }

    void cleanupTestCase()
    {
        if (!slurm_)
            return;
        const QStringList killed = slurm_->stop();
        QVERIFY2(killed.isEmpty(), qPrintable("processes of the cluster were left: " + killed.join(", ")));
        QVERIFY(slurm_->processes().empty());
    }
};

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    TestCluster test;
    const int failed = QTest::qExec(&test, argc, argv);
    return failed == 0 && !test.skipped().isEmpty() ? kSkipped : failed;
}

#include "test_cluster.moc"
