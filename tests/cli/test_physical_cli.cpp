// The physical ground-truth mode from the command line, as a user runs it: gt --mode physical
// reports its estimate, metrics compares it with the robust mode and draws the histograms,
// batch-gt and export-dataset make the frames' ground truth in it, and without AB it says
// what it needs. (A test of its own: under the sanitizers it takes a minute.)

#include "groundtruth/groundtruth.h"
#include "io/recording.h"
#include "review/project.h"
#include "support/cli_run.h"
#include "support/test_support.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

class TestPhysicalCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

private Q_SLOTS:
    void physicalModeFromTheCommandLine()
    {
        const QString rec = dir_.filePath("physical.bin");
        tofmpi::test::CliRun r = tofmpi::test::runTofmpi({"synth", "--out", rec, "--frames", "2", "--width", "160", "--height", "120", "--mpi-model",
                        "physical", "--seed", "12"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = tofmpi::test::runTofmpi({"gt", rec, "--frame", "1", "--mode", "physical", "--loose-threshold", "0.1", "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject g = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(g["params"].toObject()["mode"].toString(), QString("physical"));
        const QJsonObject phys = g["physical"].toObject();
        QVERIFY(phys["scale"].toDouble() > 0.1);
        QCOMPARE(phys["surfaces"].toArray()[0].toObject()["kind"].toString(), QString("floor"));
        QVERIFY(phys["surfaces"].toArray()[0].toObject()["median_bias_mm"].toDouble() > 5);
        const QString out = dir_.filePath("physical-metrics");
        r = tofmpi::test::runTofmpi({"metrics", rec, "--mode", "robust", "--loose-threshold", "0.1", "--compare-mode", "physical",
                    "--out", out, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject m = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(m["compare_mode"].toString(), QString("physical"));
        QCOMPARE(int(m["histograms"].toObject()["compare"].toObject()["n"].toDouble()), 2);
        for (const char* f : {"cg_histogram.csv", "cg_histogram.svg", "cg_histogram.png"})
            QVERIFY2(QFileInfo(QDir(out).filePath(f)).size() > 0, f);
        QVERIFY(QFile(QDir(out).filePath("cg_histogram.csv")).open(QIODevice::ReadOnly));
        QCOMPARE(tofmpi::test::runTofmpi({"metrics", rec, "--no-gt", "--region", "largest-plane", "--compare-mode", "physical"}).code, 2);
        r = tofmpi::test::runTofmpi({"batch-gt", rec, "--out", dir_.filePath("physical-batch"), "--mode", "physical", "--loose-threshold",
                    "0.1", "--accept-if", "inlier_fraction >= 0", "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        // export-dataset makes the frames' ground truth in their mode: the physical one.
        const QString project = QDir(dir_.filePath("physical-batch")).filePath("physical.bin.tofmpi.json");
        const QString ds = dir_.filePath("physical-ds");
        r = tofmpi::test::runTofmpi({"export-dataset", project, "--out", ds, "--seed", "3", "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QFile manifestFile(QDir(ds).filePath("manifest.json"));
        QVERIFY(manifestFile.open(QIODevice::ReadOnly));
        const QJsonArray entries = QJsonDocument::fromJson(manifestFile.readAll()).object()["entries"].toArray();
        QCOMPARE(entries.size(), 2);
        const auto recording = tofmpi::openRecording(rec.toStdString());
        const tofmpi::ReviewProject reviewed = tofmpi::ReviewProject::load(project.toStdString());
        for (const auto& v : entries) {
            const QJsonObject e = v.toObject();
            QCOMPARE(e["status"].toString(), QString("ok"));
            const int index = e["frame"].toInt();
            QCOMPARE(reviewed.paramsFor(index).mode, tofmpi::GtMode::Physical);
            const tofmpi::GroundTruthResult gt =
                tofmpi::computeGroundTruth(recording->readFrame(index), reviewed.paramsFor(index));
            const cv::Mat written = cv::imread(QDir(ds).filePath("depth_gt/" + e["split"].toString() + "/" +
                                                                 e["name"].toString() + ".png").toStdString(),
                                               cv::IMREAD_UNCHANGED);
            QCOMPARE(cv::norm(written, gt.depth, cv::NORM_INF), 0.0);
        }
        // Without AB the mode says what it needs.
        const QString noAb = dir_.filePath("noab.bin");
        QCOMPARE(tofmpi::test::runTofmpi({"synth", "--out", noAb, "--frames", "1", "--width", "160", "--height", "120", "--no-ab"}).code, 0);
        r = tofmpi::test::runTofmpi({"gt", noAb, "--mode", "physical"});
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("AB"), qPrintable(r.err));
    }

#ifdef TOFMPI_MODEL_CLI
    void depthAbModelOnPhysicalFrames()
    {
        // A model trained on physical multipath that sees the AB, evaluated on held-out physical
        // frames, and refused on a recording without AB, naming the frame.
        const QString model = dir_.filePath("phys-ab.model");
        tofmpi::test::CliRun r = tofmpi::test::runTofmpi(
            {"train", "--synthetic", "3", "--size", "64x48", "--mpi-model", "physical", "--input", "depth+ab",
             "--preset", "quick", "--epochs", "1", "--out", model, "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        // The preset's learning rate, and the epochs given explicitly over the preset's 90.
        const QString log = QString::fromUtf8(tofmpi::test::readBytes((model + ".log.csv").toStdString()));
        QVERIFY2(log.count('\n') == 2 && log.section('\n', 1, 1).section(',', 3, 3).toDouble() == 1e-4, qPrintable(log));
        r = tofmpi::test::runTofmpi({"train", "--synthetic", "3", "--preset", "slow", "--out", model + ".x"});
        QVERIFY2(r.code == 2 && r.err.contains("'slow'"), qPrintable(r.err));
        r = tofmpi::test::runTofmpi({"eval", "--model", model, "--synthetic", "1", "--size", "96x72", "--seed", "77",
                                     "--mpi-model", "physical", "--json", "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject e = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QVERIFY2(QString(e["model"].toString()).contains("depth+ab"), qPrintable(e["model"].toString()));
        QVERIFY(e["mean_raw_wall_rms_mm"].toDouble() > 0);
        QVERIFY(e.contains("mean_physical_ground_truth_rms_mm"));
        const QString noAb = dir_.filePath("noab-model.bin");
        QCOMPARE(tofmpi::test::runTofmpi({"synth", "--out", noAb, "--frames", "1", "--width", "64", "--height", "48",
                                          "--no-ab", "--quiet"}).code, 0);
        r = tofmpi::test::runTofmpi({"predict", noAb, "--model", model, "--out", dir_.filePath("pred-noab")});
        QCOMPARE(r.code, 5); // the frame failed
        QVERIFY2(r.err.contains("frame 0") && r.err.contains("depth+ab"), qPrintable(r.err));
        // --mpi-model describes synthetic frames, not a dataset.
        r = tofmpi::test::runTofmpi({"train", "--dataset", dir_.path(), "--mpi-model", "physical", "--out", model + ".x"});
        QCOMPARE(r.code, 2);
    }
#endif
};

QTEST_GUILESS_MAIN(TestPhysicalCli)
#include "test_physical_cli.moc"
