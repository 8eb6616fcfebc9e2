// Controlling a training run from outside, as the studio's training dialog does: JSON progress
// lines, SIGUSR1 (stop after the epoch, keep the model), SIGTERM (cancel: no model, a
// resumable checkpoint); training on a curated dataset with synthetic frames rendered through
// its camera; and an export of accepted frames that is cancelled, then resumed.

#include "batch/export_dataset.h"
#include "common/cancel.h"
#include "review/project.h"
#include "support/cli_run.h"
#include "support/test_support.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>
#include <signal.h>

using namespace tofmpi;

using tofmpi::test::filesUnder;

namespace {

/// Runs `tofmpi ARGS --progress-json`; when the first line of `event` arrives, sends `sig`.
/// Returns the exit code (-1: crashed or hung) and every JSON line.
int runAndSignal(const QStringList& args, const QString& event, int sig, QList<QJsonObject>& lines, QString& err)
{
    QProcess p;
    p.start(TOFMPI_CLI, args + QStringList{"--progress-json"});
    if (!p.waitForStarted(30000))
        return -1;
    QByteArray pending;
    bool sent = false;
    QElapsedTimer t;
    t.start();
    while (p.state() != QProcess::NotRunning && t.elapsed() < 300000) {
        p.waitForReadyRead(200);
        pending += p.readAllStandardOutput();
        for (int nl; (nl = pending.indexOf('\n')) >= 0;) {
            const QJsonObject o = QJsonDocument::fromJson(pending.left(nl)).object();
            pending.remove(0, nl + 1);
            lines << o;
            if (!sent && o.value("event").toString() == event) {
                ::kill(pid_t(p.processId()), sig);
                sent = true;
            }
        }
    }
    if (p.state() != QProcess::NotRunning && !p.waitForFinished(60000)) // false for a finished process too
        return -1;
    pending += p.readAllStandardOutput();
    for (const QByteArray& l : pending.split('\n'))
        if (!l.trimmed().isEmpty())
            lines << QJsonDocument::fromJson(l).object();
    err = QString::fromUtf8(p.readAllStandardError());
    return p.exitStatus() == QProcess::NormalExit && sent ? p.exitCode() : -1;
}

} // namespace

class TestTrainControl : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }

private Q_SLOTS:
    void initTestCase() { QVERIFY(dir_.isValid()); }

    void stopKeepsTheModelAndCancelKeepsACheckpoint()
    {
        const QStringList base{"train", "--synthetic", "4", "--size", "64x48", "--epochs", "1000", "--checkpoint-every", "0"};
        // SIGUSR1 after the first epoch: the epoch ends, the model is written and says why it stopped.
        QList<QJsonObject> lines;
        QString err;
        const QString kept = path("kept.model");
        int code = runAndSignal(base + QStringList{"--out", kept}, "epoch", SIGUSR1, lines, err);
        QVERIFY2(code == 0, qPrintable(err));
        QVERIFY(QFileInfo::exists(kept) && QFileInfo::exists(kept + ".ckpt"));
        QVERIFY2(err.contains("as asked (SIGUSR1)"), qPrintable(err));
        QVERIFY(!lines.isEmpty());
        QCOMPARE(lines.first().value("event").toString(), QString("data"));
        const QJsonObject done = lines.last();
        QCOMPARE(done.value("event").toString(), QString("done"));
        QVERIFY(done.value("epochs_done").toInt() >= 1 && done.value("epochs_done").toInt() < 1000);
        bool sawStep = false;
        for (const QJsonObject& o : lines)
            sawStep = sawStep || (o.value("event") == "step" && o.value("steps").toInt() == 2 && o.value("loss").toDouble() > 0);
        QVERIFY(sawStep);
        const QString log = QString::fromUtf8(test::readBytes((kept + ".log.csv").toStdString()));
        QCOMPARE(log.count('\n'), 1 + done.value("epochs_done").toInt());

        // SIGTERM during a step: no model, the weights so far in a checkpoint that resumes.
        lines.clear();
        const QString cancelled = path("cancelled.model");
        code = runAndSignal(base + QStringList{"--out", cancelled}, "step", SIGTERM, lines, err);
        QVERIFY2(code == kExitCancelled, qPrintable(err));
        QVERIFY(!QFileInfo::exists(cancelled));
        QVERIFY(QFileInfo::exists(cancelled + ".ckpt"));
        QCOMPARE(lines.last().value("event").toString(), QString("cancelled"));
        QVERIFY2(err.contains("no model written") && err.contains("--resume"), qPrintable(err));
        const test::CliRun r = test::runTofmpi({"train", "--synthetic", "4", "--size", "64x48", "--epochs", "1",
                                                "--resume", cancelled + ".ckpt", "--out", cancelled, "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(QFileInfo::exists(cancelled));
    }

    void datasetWithSyntheticFramesAndACancelledExport()
    {
        // A curated recording: every frame accepted by batch-gt.
        const QString rec = path("rec.bin");
        test::CliRun r = test::runTofmpi({"synth", "--out", rec, "--frames", "6", "--width", "96", "--height", "72",
                                          "--seed", "31", "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = test::runTofmpi({"batch-gt", rec, "--out", path("bg"), "--accept-if", "always", "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const std::string project = path("bg/rec.bin.tofmpi.json").toStdString();
        QVERIFY(QFileInfo::exists(QString::fromStdString(project)));

        // The export, cancelled after its first frame: Cancelled, no manifest; resumed: complete,
        // and the same files as an export that was never interrupted.
        ExportDatasetParams p;
        p.projects = {project};
        p.outDir = path("ds").toStdString();
        int seen = 0;
        bool threw = false;
        try {
            exportDataset(p, [&](const BatchProgress& pr) { seen = pr.done; }, {}, [&] { return seen >= 1; });
        } catch (const Cancelled&) {
            threw = true;
        }
        QVERIFY(threw);
        QVERIFY(!QFileInfo::exists(path("ds/manifest.json")));
        p.resume = true;
        const BatchSummary s = exportDataset(p);
        QCOMPARE(s.ok, 6);
        QVERIFY(s.resumed >= 1);
        ExportDatasetParams whole = p;
        whole.resume = false;
        whole.outDir = path("ds-whole").toStdString();
        exportDataset(whole);
        const QStringList files = filesUnder(path("ds"));
        QCOMPARE(files, filesUnder(path("ds-whole")));
        for (const QString& f : files)
            if (!f.startsWith("manifest."))
                QVERIFY2(test::readBytes(path("ds/" + f).toStdString()) == test::readBytes(path("ds-whole/" + f).toStdString()),
                         qPrintable(f));

        // Training on it with 3 synthetic frames rendered through its camera: 4 + 3 training
        // frames, the 2 held-out ones the dataset's own.
        r = test::runTofmpi({"train", "--dataset", path("ds"), "--synthetic", "3", "--mpi-model", "physical", "--epochs",
                             "1", "--out", path("mixed.model")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains("7 training and 2 validation frames"), qPrintable(r.err));
        r = test::runTofmpi({"train", "--dataset", path("ds"), "--synthetic", "3", "--size", "64x48", "--out", path("x.model")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("dataset's camera"), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestTrainControl)
#include "test_train_control.moc"
