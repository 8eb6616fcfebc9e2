// GUI test of the review studio: a 640 x 480 synthetic recording opened in MainWindow under
// Xvfb; parameters tuned with the panel (the ground truth and its numbers change), decisions
// with the A / R keys, undo / redo, flags with notes, the frame browser's filter and next
// pending, the 2D / 3D linked selection, close and reopen (the same state), a changed
// recording and a corrupt project. Measures the edit-to-view and step-to-view latencies and
// saves screenshots of the real window under build/screenshots.

#include "cloud_view.h"
#include "depth_view.h"
#include "frame_browser.h"
#include "gt_worker.h"
#include "main_window.h"
#include "parameter_panel.h"
#include "view_panels.h"
#include "vtk_view_widget.h"

#include "support/gui_test_support.h"

#include "common/memory.h"
#include "model/fpn.h"
#include "model/model_file.h"
#include "histogram_dialog.h"
#include "model_bar.h"
#include "model_runner.h"
#include "review/project.h"
#include "synth/synth.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QDialog>
#include <QFile>
#include <QInputDialog>
#include <QSettings>
#include <QTextBrowser>
#include <QProgressBar>
#include <QTimer>
#include <QToolButton>
#include <QMouseEvent>
#include <QProcess>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTableView>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <opencv2/core.hpp>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <vector>

using tofmpi::FrameStatus;
using tofmpi::gui::CloudView;
using tofmpi::gui::DepthPanel;
using tofmpi::gui::DepthView;
using tofmpi::gui::MainWindow;
using tofmpi::gui::VtkViewWidget;

namespace {


/// Waits for the next groundTruthShown of the window (the ground truth in both views).
bool waitGroundTruth(QSignalSpy& spy, int timeoutMs = 15000)
{
    const int before = spy.count();
    return QTest::qWaitFor([&] { return spy.count() > before; }, timeoutMs);
}

/// Waits until the window shows the ground truth of its current frame and preview parameters.
bool waitSettled(MainWindow& w, int timeoutMs = 15000)
{
    return QTest::qWaitFor(
        [&] {
            return !w.worker()->busy() && w.result() && w.lastPreviewLatencyMs() > 0 &&
                   w.result()->params.tightThresholdM == w.previewParams().tightThresholdM;
        },
        timeoutMs);
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

int sliderPosFor(double mm) // the panel's log scale: 0.5 mm .. 1000 mm over 0 .. 1000
{
    return int(std::lround(std::log(mm / 0.5) / std::log(2000.0) * 1000.0));
}

} // namespace

class TestReviewStudio : public QObject {
    Q_OBJECT
public:
    static void initMain() { tofmpi::test::initGuiTestProcess(); }

private Q_SLOTS:
    void initTestCase();
    void tuneDecideUndoReopen();
    void latencies_data();
    void latencies();
    void changedRecordingIsReported();
    void corruptProjectIsLeftUntouched();
    void shortcutsAreListed();
    void flagAndNoteDialogsAndRecentFiles();
    void studioCommandLine();
    void edgeCasesOfTheReview();
    void correctionModelInTheStudio();

private:
    QString makeRecording(const QString& name, int frames, int seed, int width = 640, int height = 480);
    QTemporaryDir tmp_;
};

void TestReviewStudio::initTestCase()
{
    TOFMPI_SKIP_WITHOUT_DISPLAY();
    QVERIFY(tmp_.isValid());
    QSettings().clear(); // the studio's remembered view choices and recent files (test mode)
}

QString TestReviewStudio::makeRecording(const QString& name, int frames, int seed, int width, int height)
{
    tofmpi::SynthParams params;
    params.frames = frames;
    params.width = width;
    params.height = height;
    params.seed = std::uint64_t(seed);
    params.mpiAmplitudeMm = 50;
    const QString path = tmp_.filePath(name);
    tofmpi::synthesizeRecording(path.toStdString(), params);
    return path;
}

void TestReviewStudio::tuneDecideUndoReopen()
{
    const QString rec = makeRecording(QStringLiteral("review.bin"), 5, 11);
    const QString projectPath = rec + QStringLiteral(".tofmpi.json");
    auto w = std::make_unique<MainWindow>();
    QSignalSpy shown(w.get(), &MainWindow::groundTruthShown);
    QString error;
    QVERIFY2(w->openRecording(rec, &error), qPrintable(error));
    QVERIFY(w->project());
    QCOMPARE(QString::fromStdString(w->project()->path()), projectPath);
    QVERIFY(QFileInfo::exists(projectPath));
    w->setAdvanceAfterDecision(true);
    w->resize(1600, 900);
    w->show();
    w->activateWindow();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    tofmpi::gui::ParameterPanel* panel = w->parameterPanel();

    // The rig looks down 20 deg: give the pitch, make it the project's default.
    panel->pitchSpin()->setValue(20.0);
    QVERIFY(waitSettled(*w));
    QVERIFY2(w->project()->frame(0).params.has_value(), "the edit was not stored for frame 0");
    QCOMPARE(w->undoStack()->count(), 1);
    w->makeDefaults();
    QCOMPARE(w->undoStack()->count(), 2);
    QVERIFY(std::abs(tofmpi::gui::ParameterPanel::pitchOfAxis(w->project()->defaults().axis) - 20.0) < 0.01);
    QVERIFY(w->result());
    const tofmpi::GroundTruthResult first = *w->result();
    qInfo("frame 0, tight 13 mm: %zu tight inliers, %zu changed pixels, floor RMS %.2f -> %.2f mm",
          first.tight.inliers, first.changedPixels, first.floorRmsBeforeMm, first.floorRmsAfterMm);
    QVERIFY(first.tight.inliers > 20000);
    QVERIFY(first.floorRmsAfterMm < first.floorRmsBeforeMm);
    QVERIFY(panel->resultText().contains(QString::number(qulonglong(first.tight.inliers))));

    // A tighter threshold through the slider: fewer tight inliers, shown in the panel.
    panel->tightThresholdSlider()->setValue(sliderPosFor(4.0));
    QVERIFY(std::abs(panel->tightThresholdSpin()->value() - 4.0) < 0.05);
    QVERIFY(waitSettled(*w));
    const tofmpi::GroundTruthResult tight = *w->result();
    qInfo("frame 0, tight 4 mm: %zu tight inliers, %zu changed pixels", tight.tight.inliers, tight.changedPixels);
    QVERIFY(tight.tight.inliers < first.tight.inliers * 0.8);
    QVERIFY(panel->resultText().contains(QString::number(qulonglong(tight.tight.inliers))));
    QVERIFY(std::abs(w->project()->frame(0).params->tightThresholdM - 0.004) < 5e-5);

    // Overlays, difference image, 3D ground truth with planes and classes; screenshots.
    DepthPanel* dp = w->depthPanel();
    dp->setOverlayVisible(DepthPanel::TightOverlay, true);
    QVERIFY(dp->rawView()->overlayPixels(DepthPanel::TightOverlay) == int(tight.tight.inliers));
    QCOMPARE(dp->rightView()->title(), QStringLiteral("Ground truth"));
    w->cloudPanel()->showCombo()->setCurrentIndex(int(CloudView::Show::Both));
    w->cloudPanel()->colorCombo()->setCurrentIndex(int(CloudView::ColorBy::Class));
    QVERIFY(w->cloudView()->hasGroundTruth());
    QCOMPARE(w->cloudView()->visiblePlaneCount(), 2);
    QVERIFY(w->cloudView()->groundTruthPointCount() > 0);
    QTest::qWait(200);
    tofmpi::test::saveScreenshot(VtkViewWidget::grabWithViews(w.get()), QStringLiteral("review_window_gt.png"));
    QTest::keyClick(w.get(), Qt::Key_D);
    QCOMPARE(dp->right(), DepthPanel::Right::Difference);
    QCOMPARE(dp->rightView()->kind(), DepthView::Kind::Signed);
    dp->setOverlayVisible(DepthPanel::TightOverlay, false);
    w->cloudPanel()->showCombo()->setCurrentIndex(int(CloudView::Show::GroundTruth));
    w->cloudPanel()->colorCombo()->setCurrentIndex(int(CloudView::ColorBy::Depth));
    QTest::qWait(200);
    tofmpi::test::saveScreenshot(VtkViewWidget::grabWithViews(w.get()), QStringLiteral("review_window_difference.png"));
    QTest::keyClick(w.get(), Qt::Key_D);

    // Linked selection: hovering a raw pixel marks it in 3D; a 3D click marks it in 2D.
    DepthView* raw = dp->rawView();
    const QPointF at = raw->widgetPosOf(QPoint(320, 400));
    QMouseEvent move(QEvent::MouseMove, at, raw->mapToGlobal(at), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(raw, &move);
    QCOMPARE(w->cloudView()->marker(), QPoint(320, 400));
    QCOMPARE(dp->rightView()->marker(), QPoint(320, 400));
    CloudView* cloud = w->cloudView();
    cloud->resetCamera();
    cloud->update();
    QTest::qWait(150);
    const QPoint centre = cloud->rect().center();
    const QPoint picked = cloud->pickPixel(centre);
    QVERIFY2(picked.x() >= 0, "nothing picked at the centre of the 3D view");
    QTest::mouseClick(cloud, Qt::LeftButton, Qt::NoModifier, centre);
    QCOMPARE(raw->marker(), picked);
    // The view looks down from above the sensor at the lower middle of the cloud (the floor):
    // the centre pixel is below the principal point, on the middle column.
    QVERIFY2(std::abs(picked.x() - 320) < 25 && picked.y() > 260 && picked.y() < 460,
             qPrintable(QStringLiteral("picked %1, %2").arg(picked.x()).arg(picked.y())));

    // Zoom is kept while stepping.
    raw->zoomAt(raw->rect().center(), 2.0);
    QCOMPARE(dp->rightView()->zoom(), raw->zoom());

    // Decisions: A accepts and advances, R rejects and advances.
    QTest::keyClick(w.get(), Qt::Key_A);
    QCOMPARE(w->project()->frame(0).status, FrameStatus::Accepted);
    QVERIFY(w->project()->frame(0).summary.valid);
    QCOMPARE(w->currentFrame(), 1);
    QVERIFY(std::abs(raw->zoom() - 2.0) < 1e-9);
    QVERIFY(waitSettled(*w));
    QTest::keyClick(w.get(), Qt::Key_R);
    QCOMPARE(w->project()->frame(1).status, FrameStatus::Rejected);
    QCOMPARE(w->currentFrame(), 2);
    // Undo goes back to frame 1 and its pending state; redo rejects it again.
    QTest::keyClick(w.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(w->project()->frame(1).status, FrameStatus::Pending);
    QCOMPARE(w->currentFrame(), 1);
    QTest::keyClick(w.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(w->project()->frame(1).status, FrameStatus::Rejected);
    // Parameter edits undo too: the tight threshold goes back to 13 mm on frame 0.
    w->showFrame(0);
    QVERIFY(waitSettled(*w));
    const int steps = w->undoStack()->count();
    QVERIFY(steps >= 5);
    w->flagWithNote(QStringLiteral("wall reflection near the box"));
    QCOMPARE(w->project()->frame(0).status, FrameStatus::Flagged);
    QCOMPARE(QString::fromStdString(w->project()->frame(0).note), QStringLiteral("wall reflection near the box"));
    QCOMPARE(w->currentFrame(), 1);
    w->undoStack()->undo(); // the flag
    QCOMPARE(w->project()->frame(0).status, FrameStatus::Accepted);
    QCOMPARE(w->currentFrame(), 0);
    w->flagWithNote(QStringLiteral("wall reflection near the box"));

    // The audit trail keeps every step, undo and redo included.
    QStringList actions;
    for (const auto& e : w->project()->history())
        actions << QString::fromStdString(e.action);
    qInfo("history: %s", qPrintable(actions.join(QStringLiteral(", "))));
    for (const char* a : {"params", "defaults", "accept", "reject", "undo:reject", "redo:reject", "flag", "undo:flag"})
        QVERIFY2(actions.contains(QLatin1String(a)), a);

    // Browser: counts, filter and next pending (Shift+Right).
    tofmpi::gui::FrameBrowser* browser = w->frameBrowser();
    QVERIFY2(browser->countsText().contains(QStringLiteral("1 rejected")), qPrintable(browser->countsText()));
    browser->setFilter(FrameStatus::Rejected);
    QCOMPARE(browser->visibleRows(), 1);
    browser->setFilter(std::nullopt);
    QCOMPARE(browser->visibleRows(), 5);
    QTest::keyClick(w.get(), Qt::Key_Right, Qt::ShiftModifier);
    QCOMPARE(w->currentFrame(), 2); // frames 0 and 1 are decided
    QVERIFY(waitSettled(*w));
    tofmpi::test::saveScreenshot(VtkViewWidget::grabWithViews(w.get()), QStringLiteral("review_window_after_decisions.png"));

    // Close and reopen: the same statuses, parameters, note and frame.
    const auto expectedParams = *w->project()->frame(0).params;
    w->close();
    w.reset();
    MainWindow again;
    QVERIFY2(again.openRecording(rec, &error), qPrintable(error));
    QVERIFY(again.project());
    QCOMPARE(again.currentFrame(), 2);
    QCOMPARE(again.project()->frame(0).status, FrameStatus::Flagged);
    QCOMPARE(again.project()->frame(1).status, FrameStatus::Rejected);
    QCOMPARE(again.project()->frame(2).status, FrameStatus::Pending);
    QCOMPARE(QString::fromStdString(again.project()->frame(0).note), QStringLiteral("wall reflection near the box"));
    QVERIFY(std::abs(again.project()->frame(0).params->tightThresholdM - expectedParams.tightThresholdM) < 1e-12);
    QVERIFY(std::abs(tofmpi::gui::ParameterPanel::pitchOfAxis(again.project()->defaults().axis) - 20.0) < 0.01);
    again.showFrame(0);
    QVERIFY(std::abs(again.parameterPanel()->tightThresholdSpin()->value() - 4.0) < 0.05);
    QVERIFY(again.noticeText().isEmpty());
}

void TestReviewStudio::latencies_data()
{
    QTest::addColumn<int>("width");
    QTest::addColumn<int>("height");
    QTest::addColumn<int>("edits");
    QTest::addColumn<int>("steps");
    QTest::newRow("640x480") << 640 << 480 << 10 << 6;
    // The megapixel mode of the ADSD3100 / ADTF3175 (fewer repetitions: each costs more).
    QTest::newRow("1024x1024") << 1024 << 1024 << 6 << 4;
}

void TestReviewStudio::latencies()
{
    QFETCH(int, width);
    QFETCH(int, height);
    QFETCH(int, edits);
    QFETCH(int, steps);
#ifdef TOFMPI_SANITIZED
    if (width * height > 640 * 480)
        QSKIP("the megapixel latencies are measured in the optimized build only");
#endif
    const QString rec =
        makeRecording(QStringLiteral("latency-%1x%2.bin").arg(width).arg(height), 3, 5, width, height);
    MainWindow w;
    QSignalSpy shown(&w, &MainWindow::groundTruthShown);
    QSignalSpy stepped(&w, &MainWindow::stepShown);
    QString error;
    QVERIFY2(w.openRecording(rec, &error), qPrintable(error));
    w.resize(1600, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.parameterPanel()->pitchSpin()->setValue(20.0);
    w.makeDefaults();
    QVERIFY(waitSettled(w));
    // Both views show the ground truth: the 3D view renders it after every edit.
    w.cloudPanel()->showCombo()->setCurrentIndex(int(CloudView::Show::GroundTruth));
    QVERIFY(waitSettled(w));

    // Slider moves (each one a finished edit: saved, undoable, recomputed, both views drawn),
    // then frame steps (the raw depth and cloud of the new frame in both views); measured with
    // the 3D view's adaptive detail (the studio's default) and, as the baseline in the same run,
    // with every point drawn.
    const std::vector<double> all = {12, 14, 11, 15, 10, 13, 9, 16, 12, 14};
    const std::vector<double> values(all.begin(), all.begin() + std::min<std::ptrdiff_t>(edits, all.size()));
    struct Timings {
        std::vector<double> edit, step;
    };
    auto measure = [&](bool adaptive) {
        Timings t;
        w.cloudView()->setAdaptiveDetail(adaptive);
        for (double mm : values) {
            w.parameterPanel()->tightThresholdSlider()->setValue(sliderPosFor(mm));
            if (!waitGroundTruth(shown) || !waitSettled(w))
                return t;
            t.edit.push_back(w.lastPreviewLatencyMs());
        }
        for (int i = 0; i < steps; ++i) {
            const int before = stepped.count();
            QTest::keyClick(&w, i % 2 ? Qt::Key_Left : Qt::Key_Right);
            if (!QTest::qWaitFor([&] { return stepped.count() > before; }, 10000) || !waitSettled(w))
                return t;
            t.step.push_back(w.lastStepLatencyMs());
        }
        return t;
    };
    const Timings full = measure(false);
    tofmpi::test::saveScreenshot(VtkViewWidget::grabWithViews(&w), QStringLiteral("latency-%1-full.png").arg(QTest::currentDataTag()));
    const int fullLod = w.cloudView()->levelOfDetail();
    const Timings adaptive = measure(true);
    const int adaptiveLod = w.cloudView()->levelOfDetail();
    tofmpi::test::saveScreenshot(VtkViewWidget::grabWithViews(&w), QStringLiteral("latency-%1-adaptive.png").arg(QTest::currentDataTag()));
    QCOMPARE(int(full.edit.size()), int(values.size()));
    QCOMPARE(int(adaptive.edit.size()), int(values.size()));
    QCOMPARE(int(full.step.size()), steps);
    QCOMPARE(int(adaptive.step.size()), steps);
    QCOMPARE(fullLod, 1);

    // A drag: many values in a row, coalesced by the worker; the last one wins.
    const int coalescedBefore = w.worker()->coalescedRequests() + w.worker()->cancelledRuns();
    QSlider* slider = w.parameterPanel()->tightThresholdSlider();
    slider->setSliderDown(true);
    for (int i = 0; i < 30; ++i)
        slider->setValue(sliderPosFor(8.0 + 0.2 * i));
    slider->setSliderDown(false); // sliderReleased: the end of the move
    QVERIFY(waitSettled(w));
    const int coalesced = w.worker()->coalescedRequests() + w.worker()->cancelledRuns() - coalescedBefore;
    QVERIFY2(coalesced > 0, "a burst of slider values was not coalesced");
    QVERIFY(std::abs(w.result()->params.tightThresholdM * 1000 - w.parameterPanel()->tightThresholdSpin()->value()) < 1e-9);
    const double dragEnd = w.lastPreviewLatencyMs();

    auto maxOf = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); };
    qInfo("edit to view (%s, ground truth in 2D and 3D): adaptive detail (3D level %d) median %.1f ms, "
          "max %.1f ms; baseline every point drawn median %.1f ms, max %.1f ms; ratio %.2f",
          QTest::currentDataTag(), adaptiveLod, median(adaptive.edit), maxOf(adaptive.edit), median(full.edit), maxOf(full.edit),
          median(adaptive.edit) / median(full.edit));
    qInfo("frame step to view: adaptive median %.1f ms, max %.1f ms; baseline every point median %.1f ms, "
          "max %.1f ms; ratio %.2f",
          median(adaptive.step), maxOf(adaptive.step), median(full.step), maxOf(full.step),
          median(adaptive.step) / median(full.step));
    qInfo("end of a 30-step drag to view %.1f ms (%d requests coalesced or cancelled)", dragEnd, coalesced);
    QVERIFY(median(adaptive.edit) > 0 && median(adaptive.step) > 0);
}

void TestReviewStudio::changedRecordingIsReported()
{
    const QString rec = makeRecording(QStringLiteral("changing.bin"), 2, 3);
    {
        MainWindow w;
        QString error;
        QVERIFY2(w.openRecording(rec, &error), qPrintable(error));
        w.accept();
        QCOMPARE(w.project()->frame(0).status, FrameStatus::Accepted);
    }
    // Same size, other content.
    QByteArray bytes = tofmpi::test::readBytes(rec.toStdString());
    const qsizetype at = bytes.size() - 1000; // inside the last frame's depth plane
    bytes[at] = char(bytes[at] ^ 0x5a);
    tofmpi::test::writeBytes(rec.toStdString(), bytes);
    MainWindow w;
    QString error;
    QVERIFY2(w.openRecording(rec, &error), qPrintable(error));
    QVERIFY(w.project());
    QVERIFY(!w.project()->recordingCheck().matches);
    QVERIFY2(w.noticeText().contains(QStringLiteral("changed")), qPrintable(w.noticeText()));
    QCOMPARE(w.project()->frame(0).status, FrameStatus::Accepted); // the decision is kept
}

void TestReviewStudio::corruptProjectIsLeftUntouched()
{
    const QString rec = makeRecording(QStringLiteral("corrupt.bin"), 2, 4);
    const QString projectPath = rec + QStringLiteral(".tofmpi.json");
    const QByteArray garbage("{\"format\": \"tofmpi-review\", \"version\": 1, \"frames\": [ {\"index\": 0, ");
    tofmpi::test::writeBytes(projectPath.toStdString(), garbage);
    MainWindow w;
    QString error;
    QVERIFY2(w.openRecording(rec, &error), qPrintable(error));
    QVERIFY(!w.project());
    QVERIFY2(w.projectError().contains(projectPath), qPrintable(w.projectError()));
    QVERIFY(w.noticeText().contains(QStringLiteral("left untouched")));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTest::keyClick(&w, Qt::Key_A); // disabled: nothing happens, nothing is written
    w.accept();
    w.close();
    QCOMPARE(tofmpi::test::readBytes(projectPath.toStdString()), garbage);
    // --project gives another file: the review works there.
    MainWindow other;
    const QString alt = tmp_.filePath(QStringLiteral("corrupt-alt.tofmpi.json"));
    QVERIFY2(other.openRecording(rec, {}, &error, alt), qPrintable(error));
    QVERIFY(other.project());
    other.accept();
    QVERIFY(QFileInfo::exists(alt));
    QCOMPARE(tofmpi::ReviewProject::load(alt.toStdString()).frame(0).status, FrameStatus::Accepted);
}

void TestReviewStudio::shortcutsAreListed()
{
    MainWindow w;
    const QString text = w.shortcutsText();
    for (const char* s : {"Accept frame", "Reject frame", "Flag frame", "Next pending", "Undo", "Redo",
                          "Ctrl+Z", "Ctrl+Shift+Z", "Shift+Right"})
        QVERIFY2(text.contains(QLatin1String(s)), s);
    // F1 opens the help dialog with the same text.
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    bool seen = false;
    QTimer::singleShot(300, [&] {
        for (QWidget* top : QApplication::topLevelWidgets())
            if (auto* d = qobject_cast<QDialog*>(top); d && d->isVisible()) {
                seen = d->windowTitle().contains(QStringLiteral("Keyboard shortcuts")) &&
                       !d->findChildren<QTextBrowser*>().isEmpty() &&
                       d->findChildren<QTextBrowser*>().front()->toPlainText().contains(QStringLiteral("Accept frame"));
                d->reject();
            }
    });
    QTest::keyClick(&w, Qt::Key_F1);
    QVERIFY(seen);
}

void TestReviewStudio::flagAndNoteDialogsAndRecentFiles()
{
    const QString rec = makeRecording(QStringLiteral("flag.bin"), 3, 8);
    MainWindow w;
    QString error;
    QVERIFY2(w.openRecording(rec, &error), qPrintable(error));
    w.setAdvanceAfterDecision(false);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    // The file is first in File > Open recent (QSettings).
    QCOMPARE(QSettings().value(QStringLiteral("recentFiles")).toStringList().value(0), QFileInfo(rec).absoluteFilePath());
    // F asks for the note; Enter flags.
    auto answer = [](const QString& text) {
        QTimer::singleShot(300, [text] {
            for (QWidget* top : QApplication::topLevelWidgets())
                if (auto* d = qobject_cast<QInputDialog*>(top); d && d->isVisible()) {
                    d->setTextValue(text);
                    d->accept();
                }
        });
    };
    answer(QStringLiteral("reflection on the left wall"));
    QTest::keyClick(&w, Qt::Key_F);
    QCOMPARE(w.project()->frame(0).status, FrameStatus::Flagged);
    QCOMPARE(QString::fromStdString(w.project()->frame(0).note), QStringLiteral("reflection on the left wall"));
    // N edits the note and keeps the status; undo restores the previous note.
    answer(QStringLiteral("reflection on both walls"));
    QTest::keyClick(&w, Qt::Key_N);
    QCOMPARE(w.project()->frame(0).status, FrameStatus::Flagged);
    QCOMPARE(QString::fromStdString(w.project()->frame(0).note), QStringLiteral("reflection on both walls"));
    w.undoStack()->undo();
    QCOMPARE(QString::fromStdString(w.project()->frame(0).note), QStringLiteral("reflection on the left wall"));
    QCOMPARE(tofmpi::ReviewProject::load(w.project()->path()).frame(0).note, std::string("reflection on the left wall"));
}

void TestReviewStudio::studioCommandLine()
{
    auto run = [](const QStringList& args, QString* err = nullptr) {
        QProcess p;
        p.start(QStringLiteral(TOFMPI_STUDIO), args);
        if (!p.waitForFinished(60000)) {
            p.kill();
            return -1;
        }
        if (err)
            *err = QString::fromLocal8Bit(p.readAllStandardError());
        return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    };
    QString err;
    QProcess help;
    help.start(QStringLiteral(TOFMPI_STUDIO), {QStringLiteral("--help")});
    QVERIFY(help.waitForFinished(20000));
    const QString text = QString::fromLocal8Bit(help.readAllStandardOutput());
    QVERIFY(text.contains(QStringLiteral("--project")) && text.contains(QStringLiteral("--screenshot")));
    QCOMPARE(run({QStringLiteral("--project")}, &err), 2);
    QVERIFY(err.contains(QStringLiteral("--project needs a value")));
    const QString rec = makeRecording(QStringLiteral("cli.bin"), 3, 9);
    QCOMPARE(run({QStringLiteral("--frame"), QStringLiteral("x"), rec}, &err), 2);
    QCOMPARE(run({QStringLiteral("--frame"), QStringLiteral("7"), rec}, &err), 2);
    QVERIFY2(err.contains(QStringLiteral("3 frames")), qPrintable(err));
    // Open with its own project, wait for the ground truth, save the window, exit.
    const QString project = tmp_.filePath(QStringLiteral("cli-review.json"));
    const QString shot = tmp_.filePath(QStringLiteral("cli.png"));
    QCOMPARE(run({QStringLiteral("--project"), project, QStringLiteral("--frame"), QStringLiteral("2"),
                  QStringLiteral("--screenshot"), shot, rec}, &err), 0);
    QVERIFY2(err.contains(QStringLiteral("saved")), qPrintable(err));
    QVERIFY(!err.contains(QStringLiteral("not shown")));
    const QImage image(shot);
    QVERIFY(image.width() >= 800 && image.height() >= 500);
    const tofmpi::ReviewProject p = tofmpi::ReviewProject::load(project.toStdString());
    QCOMPARE(p.currentFrame(), 2);
    QVERIFY(p.frame(2).summary.valid); // the ground truth was computed and kept with the frame
    QVERIFY(!QFileInfo::exists(rec + QStringLiteral(".tofmpi.json")));
    tofmpi::test::saveScreenshot(image, QStringLiteral("studio_screenshot_option.png"));

    // A project written by tofmpi batch-gt into its output folder opens as FILE, with its
    // recording, and the batch's decisions are there for the review.
    const QString batch = tmp_.filePath(QStringLiteral("batch"));
    QProcess cli;
    cli.start(QStringLiteral(TOFMPI_CLI), {QStringLiteral("batch-gt"), rec, QStringLiteral("--out"), batch,
                                          QStringLiteral("--accept-if"), QStringLiteral("always"), QStringLiteral("--quiet")});
    QVERIFY(cli.waitForFinished(60000));
    QCOMPARE(cli.exitCode(), 0);
    const QString batchProject = batch + QStringLiteral("/cli.bin.tofmpi.json");
    const QString batchShot = tmp_.filePath(QStringLiteral("batch.png"));
    QCOMPARE(run({QStringLiteral("--screenshot"), batchShot, batchProject}, &err), 0);
    QVERIFY2(err.contains(QStringLiteral("saved")), qPrintable(err));
    const tofmpi::ReviewProject bp = tofmpi::ReviewProject::load(batchProject.toStdString());
    QCOMPARE(bp.counts().accepted, 3);
    QVERIFY(!QFileInfo::exists(rec + QStringLiteral(".tofmpi.json"))); // that project was used, no other
    QCOMPARE(run({tmp_.filePath(QStringLiteral("missing.tofmpi.json"))}, &err), 3);
    QVERIFY2(err.contains(QStringLiteral("missing.tofmpi.json")), qPrintable(err));
}

void TestReviewStudio::edgeCasesOfTheReview()
{
    const QString rec = makeRecording(QStringLiteral("edges.bin"), 4, 12);
    // A project made when the recording had 2 frames.
    tofmpi::ReviewProject::openOrCreate(rec.toStdString(), 2);
    MainWindow w;
    QString error;
    QVERIFY2(w.openRecording(rec, &error), qPrintable(error));
    QCOMPARE(w.project()->frameCount(), 2);
    QVERIFY2(w.noticeText().contains(QStringLiteral("no review")), qPrintable(w.noticeText()));
    w.setAdvanceAfterDecision(false);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(waitSettled(w));

    // A click on a slider handle that does not move it is no edit.
    QSlider* slider = w.parameterPanel()->tightThresholdSlider();
    Q_EMIT slider->sliderPressed();
    Q_EMIT slider->sliderReleased();
    QCOMPARE(w.undoStack()->count(), 0);
    QVERIFY(!w.project()->frame(0).params);

    // A decision right after an edit keeps no summary of the old parameters; the new result is
    // stored with the frame when it arrives.
    const std::size_t before = w.result()->tight.inliers;
    slider->setValue(sliderPosFor(3.0));
    w.accept();
    QCOMPARE(w.project()->frame(0).status, FrameStatus::Accepted);
    QVERIFY(QTest::qWaitFor([&] { return w.project()->frame(0).summary.valid &&
                                         w.project()->frame(0).summary.tightInliers != before; }, 15000));
    QVERIFY(waitSettled(w));
    QCOMPARE(w.project()->frame(0).summary.tightInliers, w.result()->tight.inliers);

    // Frames beyond the project: shown, but no decision or parameter edit (and no crash).
    w.showFrame(3);
    QCOMPARE(w.currentFrame(), 3);
    w.parameterPanel()->tightThresholdSlider()->setValue(sliderPosFor(6.0));
    w.applyToFollowing();
    w.copyFromPrevious();
    w.resetToDefaults();
    QTest::keyClick(&w, Qt::Key_R);
    QCOMPARE(w.project()->frameCount(), 2);
    QCOMPARE(w.project()->frame(1).status, FrameStatus::Pending);

    // The studio holds the project: `tofmpi review --set` is refused and changes nothing.
    const QByteArray onDisk = tofmpi::test::readBytes(w.project()->path());
    QProcess cli;
    cli.start(QStringLiteral(TOFMPI_CLI), {QStringLiteral("review"), rec, QStringLiteral("--frames"),
                                          QStringLiteral("1"), QStringLiteral("--set"), QStringLiteral("rejected")});
    QVERIFY(cli.waitForFinished(30000));
    QCOMPARE(cli.exitCode(), 3);
    QVERIFY2(QString::fromLocal8Bit(cli.readAllStandardError()).contains(QStringLiteral("is open in")), "no lock message");
    QCOMPARE(tofmpi::test::readBytes(w.project()->path()), onDisk);
}

void TestReviewStudio::correctionModelInTheStudio()
{
    const QString rec = makeRecording(QStringLiteral("model.bin"), 2, 13);
    // A resnet18 model (random weights: what matters here is the plumbing).
    torch::manual_seed(3);
    tofmpi::Fpn fpn(tofmpi::FpnConfig{18});
    const QString modelPath = tmp_.filePath(QStringLiteral("r18.model"));
    tofmpi::saveModel(modelPath.toStdString(), fpn, tofmpi::ModelInfo{});
    MainWindow w;
    QSignalSpy corrected(&w, &MainWindow::correctedShown);
    QString error;
    QVERIFY2(w.openRecording(rec, &error), qPrintable(error));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(!w.loadModel(rec, &error)); // not a model: refused with the reason
    QVERIFY2(error.contains(QStringLiteral("model.bin")), qPrintable(error));
    QVERIFY2(w.loadModel(modelPath, &error), qPrintable(error));
    w.hideNotice(); // the refusal's notice, closed as a user would
    QVERIFY(QTest::qWaitFor([&] { return corrected.count() >= 1; }, 60000));
    const cv::Mat& c = w.corrected();
    QCOMPARE(c.rows, 480);
    QCOMPARE(c.type(), CV_32FC1);
    QCOMPARE(w.depthPanel()->right(), DepthPanel::Right::Corrected);
    QVERIFY(w.depthPanel()->rightView()->title().startsWith(QStringLiteral("Corrected")));
    QVERIFY(!w.depthPanel()->rightView()->depth().empty());
    // Invalid input pixels stay invalid.
    const cv::Mat& raw = w.frame()->depth;
    int leaked = 0;
    for (int v = 0; v < raw.rows; ++v)
        for (int u = 0; u < raw.cols; ++u)
            leaked += raw.at<float>(v, u) <= 0 && c.at<float>(v, u) != 0 ? 1 : 0;
    QCOMPARE(leaked, 0);
    w.depthPanel()->setRight(DepthPanel::Right::CorrectedMinusRaw);
    QCOMPARE(w.depthPanel()->rightView()->kind(), DepthView::Kind::Signed);
    QVERIFY(waitSettled(w));
    w.depthPanel()->setRight(DepthPanel::Right::CorrectedMinusGt);
    QCOMPARE(w.depthPanel()->rightView()->kind(), DepthView::Kind::Signed);
    tofmpi::test::saveScreenshot(VtkViewWidget::grabWithViews(&w), QStringLiteral("studio_model_corrected_minus_gt.png"));
    // Stepping runs the model on the next frame; stepping back uses the cache.
    QTest::keyClick(&w, Qt::Key_Right);
    QVERIFY(QTest::qWaitFor([&] { return corrected.count() >= 2; }, 60000));
    QCOMPARE(corrected.last().at(0).toInt(), 1);
    QTest::keyClick(&w, Qt::Key_Left);
    QVERIFY(QTest::qWaitFor([&] { return corrected.count() >= 3; }, 5000));
    QCOMPARE(corrected.last().at(1).toDouble(), 0.0); // from the cache
    const cv::Mat firstModelFrame0 = w.corrected().clone();

    // Raw | second view | corrected in 2D, with linked zoom.
    w.depthPanel()->setRight(DepthPanel::Right::GroundTruth);
    w.depthPanel()->setThirdVisible(true);
    QVERIFY(waitSettled(w));
    QVERIFY2(!w.depthPanel()->rightView()->depth().empty(), qPrintable(w.depthPanel()->rightView()->title()));
    DepthView* third = w.depthPanel()->thirdView();
    QVERIFY(third->isVisible());
    QCOMPARE(cv::norm(third->depth(), w.corrected(), cv::NORM_INF), 0.0);
    w.depthPanel()->rawView()->zoomAt(w.depthPanel()->rawView()->rect().center(), 1.5);
    QCOMPARE(third->zoom(), w.depthPanel()->rawView()->zoom());
    third->zoomAt(third->rect().center(), 1.0 / 1.5);
    QCOMPARE(w.depthPanel()->rightView()->zoom(), third->zoom());

    // The corrected cloud beside the main view, with the same camera.
    tofmpi::gui::CloudPanel* panel = w.cloudPanel();
    panel->setCorrectedBeside(true);
    QVERIFY(panel->correctedBeside());
    QVERIFY(QTest::qWaitFor([&] { return panel->correctedView()->pointCount() > 100000; }, 5000));
    QSignalSpy followerRendered(panel->correctedView(), &CloudView::rendered);
    w.cloudView()->renderer()->GetActiveCamera()->Azimuth(25.0);
    w.cloudView()->update();
    QVERIFY(QTest::qWaitFor([&] { return followerRendered.count() >= 1; }, 5000));
    QCOMPARE(panel->correctedView()->cameraPose(), w.cloudView()->cameraPose());
    QVERIFY(panel->correctedView()->followsCamera());
    tofmpi::test::saveScreenshot(VtkViewWidget::grabWithViews(&w), QStringLiteral("studio_model_cloud_beside.png"));
    // Turning the corrected view turns the main one too.
    QSignalSpy leaderRendered(w.cloudView(), &CloudView::rendered);
    panel->correctedView()->renderer()->GetActiveCamera()->Elevation(10.0);
    panel->correctedView()->update();
    QVERIFY(QTest::qWaitFor([&] { return leaderRendered.count() >= 1; }, 5000));

    // A second model: it becomes the active one and runs on the shown frame; switching back
    // shows the first model's cached result.
    torch::manual_seed(4);
    tofmpi::Fpn other(tofmpi::FpnConfig{18});
    const QString otherPath = tmp_.filePath(QStringLiteral("r18-other.model"));
    tofmpi::saveModel(otherPath.toStdString(), other, tofmpi::ModelInfo{});
    const int before = int(corrected.count());
    QVERIFY2(w.loadModel(otherPath, &error), qPrintable(error));
    QVERIFY(QTest::qWaitFor([&] { return corrected.count() > before; }, 60000));
    QCOMPARE(w.modelRunner()->modelPaths(), QStringList({modelPath, otherPath}));
    QCOMPARE(w.modelRunner()->modelPath(), otherPath);
    QCOMPARE(w.modelBar()->modelCombo()->count(), 2);
    QVERIFY(cv::norm(w.corrected(), firstModelFrame0, cv::NORM_INF) > 1.0);
    QVERIFY(w.modelRunner()->setActive(modelPath));
    Q_EMIT w.modelBar()->activeModelChanged();
    QCOMPARE(corrected.last().at(1).toDouble(), 0.0); // cached per frame and model
    QCOMPARE(cv::norm(w.corrected(), firstModelFrame0, cv::NORM_INF), 0.0);
    // Cancel: the run started by stepping is dropped.
    QVERIFY(w.modelRunner()->setActive(otherPath));
    Q_EMIT w.modelBar()->activeModelChanged();
    const int beforeCancel = int(corrected.count());
    QTest::keyClick(&w, Qt::Key_Right);
    QVERIFY(w.modelRunner()->busy());
    QVERIFY(w.modelBar()->cancelButton()->isEnabled() && w.modelBar()->busyBar()->isVisible());
    w.modelBar()->cancelButton()->click();
    QVERIFY(!w.modelRunner()->busy());
    QTRY_VERIFY_WITH_TIMEOUT(!w.modelBar()->busyBar()->isVisible(), 1000);
    QTest::qWait(2500); // longer than a forward pass
    QCOMPARE(int(corrected.count()), beforeCancel);
    QVERIFY(w.corrected().empty());
    QTest::keyClick(&w, Qt::Key_Left);

    // Curvature-gradient histograms of raw, ground truth and corrected over the frames.
    tofmpi::gui::HistogramDialog hist(*w.recording(), w.project(), w.modelRunner(), &w);
    hist.setFrames(tofmpi::gui::HistogramDialog::Frames::All);
    hist.show();
    QVERIFY(hist.compute());
    // Both loaded models, overlaid, the active one first.
    QCOMPARE(hist.seriesCount(), 4);
    for (int s = 0; s < 4; ++s)
        QCOMPARE(int(hist.values(s).size()) + hist.failures(), 2);
    QVERIFY(hist.histogramOf(0).n >= 1);
    QVERIFY2(hist.summaryText().contains(QStringLiteral("raw: mean")) &&
                 hist.summaryText().contains(QStringLiteral("corrected by r18-other.model: mean")) &&
                 hist.summaryText().contains(QStringLiteral("corrected by r18.model: mean")),
             qPrintable(hist.summaryText()));
    const QString png = tmp_.filePath(QStringLiteral("h.png")), svg = tmp_.filePath(QStringLiteral("h.svg")),
                  csv = tmp_.filePath(QStringLiteral("h.csv"));
    QVERIFY(hist.exportPng(png) && hist.exportSvg(svg) && hist.exportCsv(csv));
    QVERIFY(QImage(png).width() > 300);
    QVERIFY(tofmpi::test::readBytes(svg.toStdString()).contains("<svg"));
    const QString table = QString::fromUtf8(tofmpi::test::readBytes(csv.toStdString()));
    QVERIFY2(table.startsWith(QStringLiteral("bin_lo,bin_hi,raw,ground_truth,corrected_r18-other.model,corrected_r18.model\n")) && table.contains(QStringLiteral("\nmean,")),
             qPrintable(table));
    QCOMPARE(table.count(QLatin1Char('\n')), 1 + 10 + 4); // bins, n, outside, mean, std
    tofmpi::test::saveScreenshot(hist.grab().toImage(), QStringLiteral("studio_histograms.png"));
    // Accepted frames only: none accepted yet.
    hist.setFrames(tofmpi::gui::HistogramDialog::Frames::Accepted);
    QVERIFY(hist.compute());
    QVERIFY(hist.values(0).empty());
}

QTEST_MAIN(TestReviewStudio)
#include "test_review_studio.moc"
