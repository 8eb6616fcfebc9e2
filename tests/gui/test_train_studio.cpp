// Model > Train on accepted frames... in the studio, under Xvfb: the dialog trains a model on the
// project's accepted frames in a worker process (progress, the loss chart), the model lands in
// the model list and runs on the shown frame; a run can be cancelled (no model, a checkpoint)
// and one on a project without accepted frames cannot start. A screenshot of the dialog after a
// run is saved.

#include "histogram_dialog.h"
#include "main_window.h"
#include "model_runner.h"
#include "train_dialog.h"
#include "view_panels.h"
#include "support/gui_test_support.h"
#include "review/project.h"
#include "synth/synth.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QLineEdit>
#include <QPushButton>
#include <QAction>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

using tofmpi::gui::MainWindow;
using tofmpi::gui::TrainDialog;
using tofmpi::gui::TrainJob;

class TestTrainStudio : public QObject {
    Q_OBJECT
public:
    static void initMain() { tofmpi::test::initGuiTestProcess(); }

private Q_SLOTS:
    void initTestCase()
    {
        TOFMPI_SKIP_WITHOUT_DISPLAY();
        QVERIFY(tmp_.isValid());
        QSettings().clear();
    }

    void trainOnAcceptedFrames()
    {
        const QString rec = makeRecording(QStringLiteral("curated.bin"), 6, 41);
        MainWindow w;
        QString error;
        QVERIFY2(w.openRecording(rec, &error), qPrintable(error));
        w.resize(1280, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.showTrainDialog();
        TrainDialog* d = w.trainDialog();
        QVERIFY(d && d->isVisible());
        QVERIFY(!d->trainButton()->isEnabled()); // nothing accepted yet
        d->close();
        for (int i = 0; i < 6; ++i) {
            w.showFrame(i);
            w.accept();
        }
        QCOMPARE(w.project()->counts().accepted, 6);

        w.showTrainDialog();
        QCOMPARE(w.trainDialog(), d);
        d->setProgram(QStringLiteral(TOFMPI_CLI));
        QVERIFY(d->trainButton()->isEnabled());
        QVERIFY(d->modelEdit()->text().endsWith(QStringLiteral(".model")));
        const QString model = tmp_.filePath(QStringLiteral("studio.model"));
        d->modelEdit()->setText(model);
        d->epochsSpin()->setValue(3);
        d->minutesSpin()->setValue(0);
        QVERIFY2(d->commandText().contains(QStringLiteral("train --dataset ")) &&
                     d->commandText().contains(QStringLiteral("--preset quick --epochs 3 --max-minutes 0")) &&
                     d->commandText().contains(model),
                 qPrintable(d->commandText()));
        // The recording has AB: depth+ab can be chosen.
        d->inputCombo()->setCurrentIndex(d->inputCombo()->findData(QStringLiteral("depth+ab")));
        QCOMPARE(d->inputCombo()->currentData().toString(), QStringLiteral("depth+ab"));

        QSignalSpy ready(d, &TrainDialog::modelReady);
        QSignalSpy progress(d->job(), &TrainJob::progress);
        d->startTraining();
        QVERIFY(d->job()->running());
        QVERIFY(d->cancelButton()->isEnabled() && !d->trainButton()->isEnabled());
        QVERIFY2(QTest::qWaitFor([&] { return !d->job()->running(); }, 400000), qPrintable(d->statusText()));
        QVERIFY2(ready.count() == 1, qPrintable(d->statusText() + "\n" + d->job()->processLog()));
        QCOMPARE(ready.first().first().toString(), model);
        QVERIFY(QFileInfo::exists(model) && QFileInfo::exists(model + QStringLiteral(".dataset/manifest.json")));
        QCOMPARE(d->epochsCharted(), 3);
        bool sawExport = false, sawStep = false;
        for (const auto& args : progress) {
            const auto p = args.first().value<tofmpi::gui::TrainJobProgress>();
            sawExport = sawExport || (p.stage == QLatin1String("export") && p.total == 6);
            sawStep = sawStep || (p.stage == QLatin1String("train") && p.epochs == 3 && p.steps >= 1);
        }
        QVERIFY(sawExport && sawStep);
        QVERIFY2(d->statusText().contains(QStringLiteral("after 3 epochs")), qPrintable(d->statusText()));
        // Loaded into the model list as the active model, and run on the shown frame.
        QVERIFY(w.modelRunner()->modelPaths().contains(model));
        QCOMPARE(w.modelRunner()->modelPath(), model);
        QVERIFY2(QTest::qWaitFor([&] { return !w.corrected().empty(); }, 120000), "no corrected depth");
        tofmpi::test::saveScreenshot(d->grab().toImage(), QStringLiteral("train_dialog.png"));

        // Model > Fast inference (bf16): the shown correction is computed again in bfloat16,
        // within a fraction of a millimetre of float's; switched off, float's exactly.
        QAction* fast = w.findChild<QAction*>(QStringLiteral("fastInference"));
        QVERIFY(fast);
        if (!tofmpi::gui::ModelRunner::fastInferenceAvailable()) {
            QVERIFY(!fast->isEnabled());
        } else {
            const cv::Mat inFloat = w.corrected().clone();
            fast->trigger();
            QVERIFY2(w.modelRunner()->description().contains(QStringLiteral("bf16")),
                     qPrintable(w.modelRunner()->description()));
            QVERIFY2(QTest::qWaitFor([&] { return !w.corrected().empty(); }, 120000), "no bf16 correction");
            const double bf16Diff = tofmpi::test::maxDiff(w.corrected(), inFloat);
            qInfo("bf16 vs float correction of the shown frame: max %.3f mm", bf16Diff);
            QVERIFY(bf16Diff < 2.0);
            fast->trigger();
            QVERIFY(!w.modelRunner()->description().contains(QStringLiteral("bf16")));
            QVERIFY(QTest::qWaitFor([&] { return !w.corrected().empty(); }, 120000));
            QCOMPARE(tofmpi::test::maxDiff(w.corrected(), inFloat), 0.0);
        }

        // The same name again is refused (its dataset exists), and nothing starts.
        d->startTraining();
        QVERIFY(!d->job()->running());
        QVERIFY2(d->statusText().contains(QStringLiteral("exists")), qPrintable(d->statusText()));

        // Cancelled during training: no model, the checkpoint of the weights so far.
        const QString cancelled = tmp_.filePath(QStringLiteral("cancelled.model"));
        d->modelEdit()->setText(cancelled);
        d->epochsSpin()->setValue(10000);
        QSignalSpy cancelledSpy(d->job(), &TrainJob::cancelled);
        QSignalSpy epochs(d->job(), &TrainJob::epochFinished);
        d->startTraining();
        QVERIFY(QTest::qWaitFor([&] { return epochs.count() >= 1; }, 400000));
        d->cancelButton()->click();
        QVERIFY(QTest::qWaitFor([&] { return !d->job()->running(); }, 120000));
        QCOMPARE(cancelledSpy.count(), 1);
        QVERIFY(!QFileInfo::exists(cancelled));
        QVERIFY(QFileInfo::exists(cancelled + QStringLiteral(".ckpt")));
        QVERIFY2(d->statusText().contains(QStringLiteral("Cancelled")), qPrintable(d->statusText()));
        QCOMPARE(w.modelRunner()->modelPaths().size(), 1);

        // Two models loaded (the trained one and the cancelled run's checkpoint): the histograms
        // overlay both, on the same frames and pixels, the active model first.
        QString error2;
        QVERIFY2(w.loadModel(cancelled + QStringLiteral(".ckpt"), &error2), qPrintable(error2));
        QVERIFY(w.modelRunner()->setActive(model));
        tofmpi::gui::HistogramDialog hist(*w.recording(), w.project(), w.modelRunner(), &w);
        hist.setFrames(tofmpi::gui::HistogramDialog::Frames::Accepted);
        QVERIFY(hist.compute());
        QCOMPARE(hist.seriesCount(), 4);
        for (int s = 0; s < 4; ++s)
            QCOMPARE(int(hist.values(s).size()) + hist.failures(), 6);
        QCOMPARE(hist.seriesName(2), QStringLiteral("corrected by studio.model"));
        QCOMPARE(hist.seriesName(3), QStringLiteral("corrected by cancelled.model.ckpt"));
        QVERIFY2(hist.summaryText().contains(QStringLiteral("corrected by cancelled.model.ckpt: mean")),
                 qPrintable(hist.summaryText()));
        const QString csv = tmp_.filePath(QStringLiteral("two.csv"));
        QVERIFY(hist.exportCsv(csv));
        QVERIFY(tofmpi::test::readBytes(csv.toStdString())
                    .startsWith("bin_lo,bin_hi,raw,ground_truth,corrected_studio.model,corrected_cancelled.model.ckpt\n"));

        // Compare the two: A (the active, trained model) | B (the checkpoint) | A - B in 2D, and
        // both corrected clouds beside the raw one in 3D; both run on every frame shown.
        const QString ckpt = cancelled + QStringLiteral(".ckpt");
        QVERIFY(!w.setCompareModel(model)); // the active model is A, it cannot be B
        QVERIFY(!w.setCompareModel(tmp_.filePath(QStringLiteral("not-loaded.model"))));
        tofmpi::gui::DepthPanel* panel = w.depthPanel();
        panel->setSideBySide(false); // compare mode shows the three views, and gives this back
        const bool besideBefore = w.cloudPanel()->correctedBeside();
        QVERIFY(w.setCompareModel(ckpt));
        QVERIFY(panel->compareMode() && panel->sideBySide() && panel->thirdView()->isVisible());
        w.showFrame(2);
        QVERIFY2(QTest::qWaitFor([&] { return !w.corrected().empty() && !w.compared().empty(); }, 120000),
                 "no comparison");
        QVERIFY(QTest::qWaitFor([&] { return !w.modelRunner()->busy(); }, 120000));
        QVERIFY2(panel->rawView()->title() == QStringLiteral("A: studio.model"), qPrintable(panel->rawView()->title()));
        QVERIFY2(panel->rightView()->title() == QStringLiteral("B: cancelled.model.ckpt"),
                 qPrintable(panel->rightView()->title()));
        QCOMPARE(panel->thirdView()->kind(), tofmpi::gui::DepthView::Kind::Signed);
        int checked = 0;
        for (int v = 0; v < 72; v += 7)
            for (int u = 0; u < 96; u += 5) {
                const float a = w.corrected().at<float>(v, u), b = w.compared().at<float>(v, u);
                if (a <= 0 || b <= 0)
                    continue;
                QCOMPARE(panel->rawView()->depthAt(u, v), a);
                QCOMPARE(panel->rightView()->depthAt(u, v), b);
                QVERIFY(std::abs(panel->thirdView()->depthAt(u, v) - (a - b)) < 1e-3f);
                ++checked;
            }
        QVERIFY(checked > 50);
        QVERIFY(tofmpi::test::maxDiff(w.corrected(), w.compared()) > 0); // two different models
        tofmpi::gui::CloudPanel* clouds = w.cloudPanel();
        QVERIFY(clouds->correctedView()->isVisible() && clouds->comparedView()->isVisible());
        QVERIFY(clouds->comparedView()->pointCount() > 0 && clouds->correctedView()->pointCount() > 0);
        QCOMPARE(clouds->correctedCaption(), QStringLiteral("A: studio.model"));
        QCOMPARE(clouds->comparedCaption(), QStringLiteral("B: cancelled.model.ckpt"));
        w.resize(1500, 900);
        QTest::qWait(300);
        tofmpi::test::saveScreenshot(tofmpi::gui::VtkViewWidget::grabWithViews(&w), QStringLiteral("compare_models.png"));
        // Ended: the raw view shows the raw depth again. Making B the active model ends it too.
        QVERIFY(w.setCompareModel(QString()));
        QVERIFY(!panel->compareMode() && !clouds->comparedView()->isVisible());
        QCOMPARE(clouds->correctedCaption(), QStringLiteral("Corrected (model)"));
        QCOMPARE(tofmpi::test::maxDiff(panel->rawView()->depth(), w.frame()->depth), 0.0);
        QVERIFY(!panel->sideBySide() && clouds->correctedBeside() == besideBefore);
        panel->setSideBySide(true);
        // The raw view takes each frame's own colour range again (compare mode had fixed it).
        w.showFrame(3);
        const tofmpi::gui::DepthRange own = tofmpi::gui::robustDepthRange(w.frame()->depth);
        QCOMPARE(panel->rawView()->range().minMm, own.minMm);
        QCOMPARE(panel->rawView()->range().maxMm, own.maxMm);
        QVERIFY(w.setCompareModel(ckpt));
        QVERIFY(w.modelRunner()->setActive(ckpt));
        QVERIFY(!panel->compareMode() && w.compareModel().isEmpty());
    }

private:
    QString makeRecording(const QString& name, int frames, int seed)
    {
        tofmpi::SynthParams params;
        params.frames = frames;
        params.width = 96;
        params.height = 72;
        params.seed = std::uint64_t(seed);
        const QString path = tmp_.filePath(name);
        tofmpi::synthesizeRecording(path.toStdString(), params);
        return path;
    }
    QTemporaryDir tmp_;
};

QTEST_MAIN(TestTrainStudio)
#include "test_train_studio.moc"
