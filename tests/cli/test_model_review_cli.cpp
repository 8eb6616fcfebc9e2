// tofmpi eval --model M --review FILE and the rules on a model's error (review/model_scan.h,
// batch/accept_rule.h) from the command line: each frame's error against its own ground truth
// kept in the review project and not measured again; review --where with --model lists the
// frames a rule on it matches; batch-gt refuses such a rule. The model has random weights
// (what matters is the plumbing; the numbers are checked against the project file).

#include "model/fpn.h"
#include "model/model_file.h"
#include "review/project.h"
#include "support/cli_run.h"
#include "support/test_support.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <vector>

using namespace tofmpi;

namespace {
using Run = tofmpi::test::CliRun;
Run runCli(const QStringList& args) { return tofmpi::test::runTofmpi(args, 300000); }
} // namespace

class TestModelReviewCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

private Q_SLOTS:
    void evalReviewAndModelRules()
    {
        QVERIFY(dir_.isValid());
        torch::manual_seed(21);
        Fpn fpn(FpnConfig{18});
        const QString model = dir_.filePath("r18.model");
        saveModel(model.toStdString(), fpn, ModelInfo{});
        Run r;
        // On a reviewed recording: each frame's error against its own ground truth, kept in the
        // project (the studio's Model column) and not measured again.
        const QString reviewed = dir_.filePath("reviewed.bin");
        QCOMPARE(runCli({"synth", "--out", reviewed, "--frames", "3", "--width", "160", "--height", "120", "--seed",
                         "5151", "--quiet"}).code, 0);
        r = runCli({"eval", "--model", model, "--review", reviewed, "--json", "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject onReviewed = QJsonDocument::fromJson(r.out.toUtf8()).object()["models"].toArray()[0].toObject();
        QCOMPARE(onReviewed["measured"].toInt(), 3);
        QCOMPARE(onReviewed["frames"].toArray().size(), 3);
        for (const auto& f : onReviewed["frames"].toArray())
            QVERIFY2(f.toObject()["valid"].toBool() && f.toObject()["floor_rms_mm"].toDouble() > 0 &&
                         f.toObject()["raw_floor_rms_mm"].toDouble() > 0,
                     qPrintable(QJsonDocument(f.toObject()).toJson()));
        const ReviewProject kept = ReviewProject::load((reviewed + ".tofmpi.json").toStdString());
        QCOMPARE(int(kept.frame(1).modelErrors.size()), 1);
        QCOMPARE(QString::fromStdString(kept.frame(1).modelErrors[0].model), onReviewed["fingerprint"].toString());
        QCOMPARE(kept.frame(1).modelErrors[0].floorRmsMm, onReviewed["frames"].toArray()[1].toObject()["floor_rms_mm"].toDouble());
        r = runCli({"eval", "--model", model, "--review", reviewed, "--quiet"});
        QVERIFY2(r.code == 0 && r.out.contains("0 frames measured") && r.out.contains("3 up to date"),
                 qPrintable(r.out + r.err));
        QVERIFY2(r.out.contains("farthest from the ground truth"), qPrintable(r.out));
        // A rule on the model's error: the frames farther from the ground truth than a threshold.
        QCOMPARE(runCli({"review", reviewed, "--scan"}).code, 0);
        std::vector<double> modelRms;
        for (const auto& f : onReviewed["frames"].toArray())
            modelRms.push_back(f.toObject()["floor_rms_mm"].toDouble());
        std::sort(modelRms.begin(), modelRms.end());
        const QString modelRule = QStringLiteral("model_floor_rms_mm > %1 && warnings <= 9").arg(modelRms[0], 0, 'f', 9);
        r = runCli({"review", reviewed, "--where", modelRule, "--model", model, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(QJsonDocument::fromJson(r.out.toUtf8()).object()["frames"].toArray().size(), 2);
        r = runCli({"review", reviewed, "--where", modelRule});
        QVERIFY2(r.code == 2 && r.err.contains("--model"), qPrintable(r.err));
        r = runCli({"batch-gt", reviewed, "--out", dir_.filePath("bm"), "--accept-if", "model_rms_mm < 3"});
        QVERIFY2(r.code == 2 && r.err.contains("runs no model"), qPrintable(r.err));
        r = runCli({"eval", "--model", model, "--review", reviewed, "--synthetic", "2"});
        QVERIFY2(r.code == 2 && r.err.contains("--synthetic"), qPrintable(r.err));
        r = runCli({"eval", "--model", model, "--synthetic", "2", "--rescan"});
        QVERIFY2(r.code == 2 && r.err.contains("goes with --review"), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestModelReviewCli)
#include "test_model_review_cli.moc"
