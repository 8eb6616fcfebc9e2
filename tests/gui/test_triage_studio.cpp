// GUI test of the studio's triage (Xvfb): the quality scan fills the frame table on a worker
// and keeps it in the review project; the table sorts by a quality column (a header click);
// a rule in the --accept-if grammar filters the frames with a live count; Apply to pending
// decides the matching pending frames as one undoable step and one audit-trail entry; a
// parameter change makes the affected summaries stale and the scan makes them again; a merged
// project opens with its conflicts filter and shows both decisions. Screenshot: triage.png.

#include "filmstrip.h"
#include "frame_browser.h"
#include "gt_worker.h"
#include "cloud_view.h"
#include "main_window.h"
#include "overview_chart.h"
#include "view_panels.h"
#include "parameter_panel.h"
#include "model_runner.h"
#include "model_scanner.h"
#include "quality_scanner.h"
#include "vtk_view_widget.h"

#include "support/gui_test_support.h"

#include "groundtruth/groundtruth.h"
#include "io/recording.h"
#include "model/inference.h"
#include "model/model_file.h"
#include "review/merge.h"
#include "review/model_scan.h"
#include "review/project.h"
#include "review/quality_scan.h"
#include "synth/synth.h"

#include <QChartView>
#include <QComboBox>
#include <QHeaderView>
#include <QLineEdit>
#include <QSettings>
#include <QSlider>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <vector>

using tofmpi::FrameStatus;
using tofmpi::gui::FrameBrowser;
using tofmpi::gui::FrameTableModel;
using tofmpi::gui::MainWindow;

class TestTriageStudio : public QObject {
    Q_OBJECT
public:
    static void initMain() { tofmpi::test::initGuiTestProcess(); }

private Q_SLOTS:
    void initTestCase()
    {
        TOFMPI_SKIP_WITHOUT_DISPLAY();
        QVERIFY(tmp_.isValid());
        QSettings().clear();
        user_ = qgetenv("USER");
    }
    void cleanupTestCase() { qputenv("USER", user_); }
    void scanSortFilterApplyUndo();
    void parameterChangeScansAgain();
    void mergedProjectShowsConflicts();
    void previewWhileTheTableFills();
    void modelColumnFollowsTheModel();
    void obliqueViewShowsTheCorrection();

private:
    QString makeRecording(const QString& name, int frames, int seed)
    {
        tofmpi::SynthParams params;
        params.frames = frames;
        params.width = 320;
        params.height = 240;
        params.seed = std::uint64_t(seed);
        params.mpiAmplitudeMm = 45;
        const QString path = tmp_.filePath(name);
        tofmpi::synthesizeRecording(path.toStdString(), params);
        return path;
    }
    /// Opens `rec` in a shown window and waits for the scan the opening starts.
    std::unique_ptr<MainWindow> openAndScan(const QString& rec, const QString& project = {})
    {
        auto w = std::make_unique<MainWindow>();
        QString error;
        if (!w->openRecording(rec, {}, &error, project)) {
            qWarning("%s", qPrintable(error));
            return nullptr;
        }
        w->resize(1600, 900);
        w->show();
        if (!QTest::qWaitForWindowExposed(w.get()))
            return nullptr;
        // The scan starts once the first frame is shown and ends with every summary current.
        const bool done = QTest::qWaitFor(
            [&] {
                if (w->qualityScanner()->running())
                    return false;
                for (int f = 0; f < w->project()->frameCount(); ++f)
                    if (!tofmpi::summaryIsCurrent(*w->project(), f))
                        return false;
                return true;
            },
            60000);
        return done ? std::move(w) : nullptr;
    }

    QTemporaryDir tmp_;
    QByteArray user_;
};

void TestTriageStudio::scanSortFilterApplyUndo()
{
    const int n = 10;
    const QString rec = makeRecording(QStringLiteral("triage.bin"), n, 9311);
    auto w = openAndScan(rec);
    QVERIFY(w);
    const tofmpi::ReviewProject& p = *w->project();
    FrameBrowser* b = w->frameBrowser();

    // Every frame has its quality, and it is in the project file.
    QVERIFY(QTest::qWaitFor([&] { return !p.dirty(); }, 5000));
    const tofmpi::ReviewProject onDisk = tofmpi::ReviewProject::load(p.path());
    std::vector<double> raw;
    for (int f = 0; f < n; ++f) {
        QVERIFY2(onDisk.frame(f).summary.valid, onDisk.frame(f).summary.error.c_str());
        QVERIFY(tofmpi::summaryIsCurrent(onDisk, f));
        raw.push_back(p.frame(f).summary.floorRmsBeforeMm);
    }

    // The overview: every frame drawn; a click goes to a frame, a drag lists a range.
    tofmpi::gui::OverviewChart* ov = w->overview();
    QCOMPARE(ov->pointCounts()[0], n);
    QWidget* plot = ov->chartView()->viewport();
    QTest::mouseClick(plot, Qt::LeftButton, {}, ov->positionOf(7));
    QCOMPARE(w->currentFrame(), 7);
    QTest::mousePress(plot, Qt::LeftButton, {}, ov->positionOf(2));
    QTest::mouseMove(plot, ov->positionOf(4));
    QTest::mouseRelease(plot, Qt::LeftButton, {}, ov->positionOf(5));
    QCOMPARE(ov->range(), std::make_pair(2, 5));
    QCOMPARE(b->visibleRows(), 4);
    QCOMPARE(b->frameAtRow(0), 2);
    ov->clearRange();
    QCOMPARE(b->visibleRows(), n);
    // The filmstrip: the frames in view get their thumbnails (lazily); a click goes to one.
    tofmpi::gui::Filmstrip* strip = w->filmstrip();
    QVERIFY(!strip->framesInView().empty());
    const int inView = int(strip->framesInView().size());
    QVERIFY(QTest::qWaitFor([&] { return strip->cachedThumbnails() >= inView; }, 10000));
    const int target = strip->framesInView().back();
    QTest::mouseClick(strip, Qt::LeftButton, {}, strip->positionOf(target));
    QCOMPARE(w->currentFrame(), target);
    QVERIFY(std::find(strip->framesInView().begin(), strip->framesInView().end(), target) != strip->framesInView().end());

    // A click on the "Raw mm" header sorts by it; a second one reverses.
    QHeaderView* header = b->table()->horizontalHeader();
    const int x = header->sectionViewportPosition(FrameTableModel::RmsRaw) + header->sectionSize(FrameTableModel::RmsRaw) / 2;
    QTest::mouseClick(header->viewport(), Qt::LeftButton, {}, QPoint(x, header->height() / 2));
    auto rawAt = [&](int row) { return p.frame(b->frameAtRow(row)).summary.floorRmsBeforeMm; };
    const Qt::SortOrder first = header->sortIndicatorOrder();
    QCOMPARE(header->sortIndicatorSection(), int(FrameTableModel::RmsRaw));
    for (int r = 1; r < n; ++r)
        QVERIFY(first == Qt::AscendingOrder ? rawAt(r - 1) <= rawAt(r) : rawAt(r - 1) >= rawAt(r));
    QTest::mouseClick(header->viewport(), Qt::LeftButton, {}, QPoint(x, header->height() / 2));
    QVERIFY(header->sortIndicatorOrder() != first);
    for (int r = 1; r < n; ++r)
        QVERIFY(first == Qt::AscendingOrder ? rawAt(r - 1) >= rawAt(r) : rawAt(r - 1) <= rawAt(r));

    // A rule: frames whose raw floor is worse than the median, warnings allowed.
    std::vector<double> sorted = raw;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted[n / 2];
    const QString rule = QStringLiteral("floor_rms_before_mm >= %1 && warnings <= 9").arg(median, 0, 'f', 4);
    int expected = 0;
    for (double v : raw)
        expected += v >= std::stod(QString::number(median, 'f', 4).toStdString()) ? 1 : 0;
    QVERIFY(expected > 0 && expected < n);
    w->setAdvanceAfterDecision(false);
    w->showFrame(b->frameAtRow(0)); // decided by hand first: not pending, so Apply leaves it
    const int byHand = w->currentFrame();
    w->accept();
    QTest::keyClicks(b->ruleEdit(), rule);
    QCOMPARE(b->visibleRows(), expected);
    const bool handMatches = raw[std::size_t(byHand)] >= std::stod(QString::number(median, 'f', 4).toStdString());
    const int pendingMatches = expected - (handMatches ? 1 : 0);
    QVERIFY2(b->ruleCountText().contains(QString::number(expected)), qPrintable(b->ruleCountText()));
    QVERIFY(b->applyButton()->isEnabled());
    // A rule that does not parse says why and filters nothing.
    b->setRule(QStringLiteral("floor_rms >= 2"));
    QVERIFY2(b->ruleCountText().contains(QStringLiteral("floor_rms")), qPrintable(b->ruleCountText()));
    QVERIFY(!b->applyButton()->isEnabled());
    QCOMPARE(b->visibleRows(), n);
    b->setRule(rule);
    QCOMPARE(b->visibleRows(), expected);
    QVERIFY(QTest::qWaitFor([&] { return w->result() && !w->worker()->busy(); }, 15000));
    QTest::qWait(200);
    tofmpi::test::saveScreenshot(tofmpi::gui::VtkViewWidget::grabWithViews(w.get()), QStringLiteral("triage.png"));

    // Apply to pending: one step, one entry naming the rule.
    const int undoBefore = w->undoStack()->count();
    const std::size_t historyBefore = p.history().size();
    QCOMPARE(w->applyRuleToPending(rule, FrameStatus::Flagged, false), pendingMatches);
    QCOMPARE(w->undoStack()->count(), undoBefore + 1);
    QCOMPARE(p.history().size(), historyBefore + 1);
    QCOMPARE(p.history().back().action, std::string("rule:flag"));
    QCOMPARE(int(p.history().back().frames.size()), pendingMatches);
    QVERIFY(p.history().back().note.find(rule.toStdString()) != std::string::npos);
    int flagged = 0;
    for (int f = 0; f < n; ++f)
        flagged += p.frame(f).status == FrameStatus::Flagged ? 1 : 0;
    QCOMPARE(flagged, pendingMatches);
    QCOMPARE(ov->pointCounts()[3], pendingMatches); // the overview colours them flagged
    QVERIFY(p.frame(byHand).status == FrameStatus::Accepted);
    QCOMPARE(w->applyRuleToPending(rule, FrameStatus::Flagged, false), 0); // none pending now
    QCOMPARE(tofmpi::ReviewProject::load(p.path()).counts().flagged, pendingMatches);

    // Undo: all of them pending again, in one step; redo flags them again.
    w->undoStack()->undo();
    QCOMPARE(p.counts().flagged, 0);
    QCOMPARE(p.counts().accepted, 1);
    QCOMPARE(p.history().back().action, std::string("undo:rule:flag"));
    QCOMPARE(tofmpi::ReviewProject::load(p.path()).counts().flagged, 0);
    w->undoStack()->redo();
    QCOMPARE(p.counts().flagged, pendingMatches);
    QCOMPARE(p.history().back().action, std::string("redo:rule:flag"));
}

void TestTriageStudio::parameterChangeScansAgain()
{
    const QString rec = makeRecording(QStringLiteral("params.bin"), 6, 9312);
    auto w = openAndScan(rec);
    QVERIFY(w);
    const tofmpi::ReviewProject& p = *w->project();
    QSignalSpy scanned(w->qualityScanner(), &tofmpi::gui::QualityScanner::frameScanned);
    // New defaults (through the undo stack, as Make defaults does): every frame is stale, and a
    // rule decides none of them until the scan has made their quality again.
    const QString anything = QStringLiteral("warnings <= 99");
    w->setAutoScan(false);
    tofmpi::GroundTruthParams other = p.defaults();
    other.tightThresholdM = 0.008;
    QVERIFY(w->applyDefaults(other));
    for (int f = 0; f < 6; ++f)
        QVERIFY(!tofmpi::summaryIsCurrent(p, f) || f == w->currentFrame()); // the preview remakes the shown one
    w->frameBrowser()->setRule(anything);
    QVERIFY(w->frameBrowser()->visibleRows() <= 1);
    if (w->applyRuleToPending(anything, FrameStatus::Flagged, false) > 0) {
        QVERIFY(tofmpi::summaryIsCurrent(p, w->currentFrame()));
        w->undoStack()->undo(); // the shown frame only
    }
    QCOMPARE(p.counts().flagged, 0);
    w->frameBrowser()->setRule(QString());
    w->setAutoScan(true);
    w->startQualityScan();
    QVERIFY(QTest::qWaitFor([&] {
        if (w->qualityScanner()->running())
            return false;
        for (int f = 0; f < 6; ++f)
            if (!tofmpi::summaryIsCurrent(p, f))
                return false;
        return true;
    }, 60000));
    QVERIFY(scanned.count() >= 5); // the shown frame may have been made by the live preview first
    QCOMPARE(p.frame(3).summary.paramsHash, tofmpi::paramsFingerprint(other));

    // Cancel: a full rescan stopped at once delivers nothing more.
    w->startQualityScan(true);
    QVERIFY(w->qualityScanner()->running());
    w->cancelQualityScan();
    QVERIFY(!w->qualityScanner()->running());
    const int after = scanned.count();
    QTest::qWait(500);
    QCOMPARE(scanned.count(), after);
}

void TestTriageStudio::mergedProjectShowsConflicts()
{
    const QString rec = makeRecording(QStringLiteral("merge.bin"), 5, 9313);
    const std::string a = tmp_.filePath("ana.tofmpi.json").toStdString(), b = tmp_.filePath("ben.tofmpi.json").toStdString();
    {
        qputenv("USER", "ana");
        tofmpi::ReviewProject pa = tofmpi::ReviewProject::openOrCreate(rec.toStdString(), 5, {}, a);
        pa.setDecision(0, FrameStatus::Accepted);
        pa.setDecision(1, FrameStatus::Accepted, "floor fine");
        pa.setDecision(2, FrameStatus::Rejected);
        qputenv("USER", "ben");
        tofmpi::ReviewProject pb = tofmpi::ReviewProject::openOrCreate(rec.toStdString(), 5, {}, b);
        pb.setDecision(0, FrameStatus::Accepted);
        pb.setDecision(1, FrameStatus::Rejected, "wall bent");
        pb.setDecision(2, FrameStatus::Flagged);
        qputenv("USER", user_);
        tofmpi::ReviewProject::merge(pa, pb, tmp_.filePath("merged.tofmpi.json").toStdString());
    }
    auto w = openAndScan(rec, tmp_.filePath("merged.tofmpi.json"));
    QVERIFY(w);
    FrameBrowser* br = w->frameBrowser();
    QCOMPARE(int(tofmpi::mergeConflicts(*w->project()).size()), 2);
    br->setConflictsFilter();
    QCOMPARE(br->visibleRows(), 2);
    QCOMPARE(br->frameAtRow(0), 1);
    QCOMPARE(br->frameAtRow(1), 2);
    QVERIFY(br->filterCombo()->currentText().contains(QStringLiteral("2")));
    w->showFrame(1);
    const QString text = br->conflictText();
    QVERIFY2(text.contains(QStringLiteral("accepted")) && text.contains(QStringLiteral("rejected")) &&
                 text.contains(QStringLiteral("ana")) && text.contains(QStringLiteral("ben")) &&
                 text.contains(QStringLiteral("wall bent")),
             qPrintable(text));
    w->showFrame(0);
    QVERIFY(br->conflictText().isEmpty());
    // Decided again: still listed as a conflict, with what it became.
    w->showFrame(1);
    w->setAdvanceAfterDecision(false);
    w->reject();
    QCOMPARE(br->visibleRows(), 2);
    QVERIFY2(br->conflictText().contains(QStringLiteral("rejected")), qPrintable(br->conflictText()));
    QVERIFY(QTest::qWaitFor([&] { return w->result() && !w->worker()->busy(); }, 15000));
    QTest::qWait(200);
    tofmpi::test::saveScreenshot(tofmpi::gui::VtkViewWidget::grabWithViews(w.get()), QStringLiteral("triage-conflict.png"));
}

void TestTriageStudio::previewWhileTheTableFills()
{
    // The studio's own latency (a parameter edit to both views showing its ground truth) at
    // 640x480, idle and while the scan fills the table; printed, the ratio is in the README.
    tofmpi::SynthParams params;
    params.frames = 24;
    params.seed = 9314;
    const QString rec = tmp_.filePath(QStringLiteral("busy.bin"));
    tofmpi::synthesizeRecording(rec.toStdString(), params);
    MainWindow w;
    w.setAutoScan(false);
    QSignalSpy shown(&w, &MainWindow::groundTruthShown);
    QString error;
    QVERIFY2(w.openRecording(rec, &error), qPrintable(error));
    w.resize(1600, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(QTest::qWaitFor([&] { return w.result() && !w.worker()->busy(); }, 15000));
    QSlider* slider = w.parameterPanel()->tightThresholdSlider();
    const int base = slider->value();
    // Interleaved, so that warming up and the machine's load fall on both alike.
    std::vector<double> idle, busy;
    int scanningEdits = 0, filled = 0;
    for (int i = 0; i < 16; ++i) {
        const bool scanning = i % 2 == 1;
        if (scanning && !w.qualityScanner()->running())
            w.startQualityScan(true);
        if (!scanning)
            w.cancelQualityScan();
        const int before = shown.count(), doneBefore = w.qualityScanner()->done();
        slider->setValue(base + (i % 4 < 2 ? 40 : -40) + 3 * i); // values not used before (results are cached)
        QVERIFY(QTest::qWaitFor([&] { return shown.count() > before && !w.worker()->busy(); }, 15000));
        (scanning ? busy : idle).push_back(w.lastPreviewLatencyMs());
        if (scanning) {
            scanningEdits += w.qualityScanner()->running() ? 1 : 0;
            filled += w.qualityScanner()->done() - doneBefore;
        }
    }
    w.cancelQualityScan();
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    QCOMPARE(scanningEdits, 8); // every other edit was made while the scan ran
    qInfo("640x480 edit to view: idle median %.1f ms, while the table fills %.1f ms (x%.2f); %d frames scanned meanwhile",
          median(idle), median(busy), median(busy) / median(idle), filled);
}

void TestTriageStudio::modelColumnFollowsTheModel()
{
    // With a model loaded the table gets a Model column: the model's floor RMS against each
    // frame's ground truth, measured in the background, kept in the project, measured again
    // after a parameter change; the preview's latency while it runs is printed.
    tofmpi::SynthParams params;
    params.frames = 6;
    params.seed = 9316;
    params.mpiAmplitudeMm = 45;
    const QString rec = tmp_.filePath(QStringLiteral("model-triage.bin"));
    tofmpi::synthesizeRecording(rec.toStdString(), params);
    auto w = openAndScan(rec);
    QVERIFY(w);
    const tofmpi::ReviewProject& p = *w->project();
    QTableView* table = w->frameBrowser()->table();
    QVERIFY(table->isColumnHidden(FrameTableModel::Model));

    torch::manual_seed(11); // random weights: what matters is that the column shows this model's error
    tofmpi::Fpn fpn(tofmpi::FpnConfig{18});
    const QString modelPath = tmp_.filePath(QStringLiteral("triage-r18.model"));
    tofmpi::saveModel(modelPath.toStdString(), fpn, tofmpi::ModelInfo{});
    QString error;
    QVERIFY2(w->loadModel(modelPath, &error), qPrintable(error));
    QVERIFY(!table->isColumnHidden(FrameTableModel::Model));
    const std::string key = w->activeModelKey();
    QCOMPARE(key, tofmpi::modelErrorKey(tofmpi::modelFingerprint(modelPath.toStdString()), false));
    auto allMeasured = [&] {
        if (w->modelScanner()->running())
            return false;
        for (int f = 0; f < p.frameCount(); ++f)
            if (!tofmpi::currentModelError(p, f, key))
                return false;
        return true;
    };
    QVERIFY(QTest::qWaitFor(allMeasured, 240000));

    // Frame 2's value is the model's floor RMS against the ground truth, computed here on its own.
    const auto recording = tofmpi::openRecording(rec.toStdString());
    const tofmpi::Frame frame = recording->readFrame(2);
    const tofmpi::GroundTruthResult gt = tofmpi::computeGroundTruth(frame, p.paramsFor(2));
    tofmpi::CorrectionModel model = tofmpi::CorrectionModel::load(modelPath.toStdString());
    const cv::Mat corrected = tofmpi::correctFrame(model, frame);
    double sum = 0;
    std::size_t n = 0;
    for (int y = 0; y < frame.height(); ++y)
        for (int x = 0; x < frame.width(); ++x) {
            const float c = corrected.at<float>(y, x), r = frame.depth.at<float>(y, x);
            const auto g = gt.depth.at<std::uint16_t>(y, x);
            if (gt.floorMask.at<std::uint8_t>(y, x) && c > 0 && r > 0 && g > 0) {
                sum += (double(c) - g) * (double(c) - g);
                ++n;
            }
        }
    const tofmpi::ModelError* e2 = tofmpi::currentModelError(p, 2, key);
    QVERIFY2(e2->valid, e2->error.c_str());
    QCOMPARE(e2->floorPixels, n);
    QVERIFY2(std::abs(e2->floorRmsMm - std::sqrt(sum / double(n))) < 0.01,
             qPrintable(QStringLiteral("%1 vs %2").arg(e2->floorRmsMm).arg(std::sqrt(sum / double(n)))));
    FrameTableModel* tm = w->frameBrowser()->tableModel();
    QCOMPARE(tm->data(tm->index(2, FrameTableModel::Model), Qt::DisplayRole).toString(),
             QString::number(e2->floorRmsMm, 'f', 2));
    QVERIFY(tm->data(tm->index(2, FrameTableModel::Model), Qt::ToolTipRole).toString().contains(
        QStringLiteral("triage-r18.model")));
    // Sorted by it, the worst frame comes first.
    table->sortByColumn(FrameTableModel::Model, Qt::DescendingOrder);
    double worst = 0;
    for (int f = 0; f < p.frameCount(); ++f)
        worst = std::max(worst, tofmpi::currentModelError(p, f, key)->floorRmsMm);
    QCOMPARE(tofmpi::currentModelError(p, w->frameBrowser()->frameAtRow(0), key)->floorRmsMm, worst);
    table->sortByColumn(FrameTableModel::Index, Qt::AscendingOrder);
    // A rule on it: the frames farther from the ground truth than the median.
    std::vector<double> errors;
    for (int f = 0; f < p.frameCount(); ++f)
        errors.push_back(tofmpi::currentModelError(p, f, key)->floorRmsMm);
    std::vector<double> sortedErrors = errors;
    std::sort(sortedErrors.begin(), sortedErrors.end());
    const double middle = sortedErrors[sortedErrors.size() / 2];
    QVERIFY(w->frameBrowser()->setRule(QStringLiteral("model_floor_rms_mm >= %1 && warnings <= 9").arg(middle, 0, 'f', 9)));
    int expected = 0;
    for (int f = 0; f < p.frameCount(); ++f)
        expected += tofmpi::summaryIsCurrent(p, f) && errors[std::size_t(f)] >= QString::number(middle, 'f', 9).toDouble() ? 1 : 0;
    QVERIFY(expected >= 1 && expected < p.frameCount());
    QCOMPARE(w->frameBrowser()->visibleRows(), expected);
    w->frameBrowser()->setRule(QString());
    // The overview draws it over the frames.
    w->overview()->setQuantity(tofmpi::gui::OverviewChart::Model);
    const auto drawn = w->overview()->pointCounts();
    QCOMPARE(drawn[0] + drawn[1] + drawn[2] + drawn[3], p.frameCount());
    double inferenceMs = 0;
    for (int f = 0; f < p.frameCount(); ++f)
        inferenceMs += tofmpi::currentModelError(p, f, key)->ms / p.frameCount();
    qInfo("model scan at 640x480: %.0f ms inference a frame (resnet18)", inferenceMs);
    QVERIFY(QTest::qWaitFor([&] { return !p.dirty(); }, 5000));
    const tofmpi::ReviewProject onDisk = tofmpi::ReviewProject::load(p.path());
    QVERIFY(tofmpi::currentModelError(onDisk, 2, key));
    QCOMPARE(tofmpi::currentModelError(onDisk, 2, key)->floorRmsMm, e2->floorRmsMm);

    // The preview's latency, idle and while the model scan runs (interleaved).
    QSlider* slider = w->parameterPanel()->tightThresholdSlider();
    const int base = slider->value();
    QSignalSpy shown(w.get(), &MainWindow::groundTruthShown);
    std::vector<double> idle, busy;
    int scanningEdits = 0;
    w->setAutoScan(false);
    for (int i = 0; i < 12; ++i) {
        const bool scanning = i % 2 == 1;
        if (scanning && !w->modelScanner()->running())
            w->startModelScan(true);
        if (!scanning)
            w->cancelModelScan();
        const int before = shown.count();
        slider->setValue(base + (i % 4 < 2 ? 40 : -40) + 3 * i);
        QVERIFY(QTest::qWaitFor([&] { return shown.count() > before && !w->worker()->busy(); }, 15000));
        (scanning ? busy : idle).push_back(w->lastPreviewLatencyMs());
        scanningEdits += scanning && w->modelScanner()->running() ? 1 : 0;
    }
    w->cancelModelScan();
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    QCOMPARE(scanningEdits, 6);
    qInfo("640x480 edit to view: idle median %.1f ms, while the model scan runs %.1f ms (x%.2f)", median(idle),
          median(busy), median(busy) / median(idle));

    // The edits gave the shown frame its own parameters: its error is stale, and measured again.
    const int shownFrame = w->currentFrame();
    QVERIFY(p.frame(shownFrame).params);
    QVERIFY(!tofmpi::currentModelError(p, shownFrame, key));
    QCOMPARE(tm->data(tm->index(shownFrame, FrameTableModel::Model), Qt::ForegroundRole).value<QColor>(),
             QColor(150, 150, 150));
    w->setAutoScan(true);
    w->startModelScan();
    QVERIFY(w->modelScanner()->running());
    QCOMPARE(w->modelScanner()->total(), 1);
    QVERIFY(QTest::qWaitFor(allMeasured, 60000));
    QCOMPARE(tofmpi::currentModelError(p, shownFrame, key)->paramsHash, p.paramsFingerprintFor(shownFrame));

    // The same file with other weights (a training's next checkpoint), loaded again: another key,
    // every frame measured again, the first weights' errors kept beside.
    torch::manual_seed(12);
    tofmpi::Fpn retrained(tofmpi::FpnConfig{18});
    tofmpi::saveModel(modelPath.toStdString(), retrained, tofmpi::ModelInfo{});
    QVERIFY2(w->loadModel(modelPath, &error), qPrintable(error));
    const std::string firstKey = key;
    const std::string secondKey = w->activeModelKey();
    QVERIFY(secondKey != firstKey);
    QCOMPARE(secondKey, tofmpi::modelFingerprint(modelPath.toStdString()));
    auto allMeasuredBy = [&](const std::string& k) {
        if (w->modelScanner()->running())
            return false;
        for (int f = 0; f < p.frameCount(); ++f)
            if (!tofmpi::currentModelError(p, f, k))
                return false;
        return true;
    };
    QVERIFY(QTest::qWaitFor([&] { return allMeasuredBy(secondKey); }, 240000));
    QVERIFY(tofmpi::currentModelError(p, 2, secondKey)->floorRmsMm != tofmpi::currentModelError(p, 2, firstKey)->floorRmsMm);
    QCOMPARE(tm->data(tm->index(2, FrameTableModel::Model), Qt::DisplayRole).toString(),
             QString::number(tofmpi::currentModelError(p, 2, secondKey)->floorRmsMm, 'f', 2));

    // Unloaded: the column goes, the errors stay in the project.
    w->modelRunner()->unload();
    QVERIFY(table->isColumnHidden(FrameTableModel::Model));
    QVERIFY(w->activeModelKey().empty());
    QVERIFY(tofmpi::modelErrorOf(p, 0, key));
}

void TestTriageStudio::obliqueViewShowsTheCorrection()
{
    // The 3D view opens above and behind the camera; Colour by correction paints the floor the
    // ground truth moved towards the camera blue, what it left alone grey.
    const QString rec = makeRecording(QStringLiteral("oblique.bin"), 2, 9315);
    MainWindow w;
    w.setAutoScan(false);
    QString error;
    QVERIFY2(w.openRecording(rec, &error), qPrintable(error));
    w.resize(1600, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(QTest::qWaitFor([&] { return w.result() && !w.worker()->busy(); }, 15000));
    tofmpi::gui::CloudView* view = w.cloudView();
    double position[3], dop[3];
    view->renderer()->GetActiveCamera()->GetPosition(position);
    view->renderer()->GetActiveCamera()->GetDirectionOfProjection(dop);
    QVERIFY2(position[1] < 0 && position[2] < 0, "the opening view is not above and behind the camera");
    QVERIFY(dop[1] > 0.4); // looking down
    w.cloudPanel()->showCombo()->setCurrentIndex(int(tofmpi::gui::CloudView::Show::GroundTruth));
    w.cloudPanel()->colorCombo()->setCurrentIndex(int(tofmpi::gui::CloudView::ColorBy::Correction));
    QCOMPARE(view->colorBy(), tofmpi::gui::CloudView::ColorBy::Correction);
    QCOMPARE(view->visiblePlaneCount(), 2);
    QCOMPARE(view->visibleBandCount(), 2); // the loose and tight inlier bands outlined
    QVERIFY(view->correctionRange() > 1.f); // mm
    const int before = view->renderCount();
    view->update();
    QVERIFY(QTest::qWaitFor([&] { return view->renderCount() > before; }, 5000));
    const QImage image = view->grabFramebuffer();
    int blue = 0, grey = 0;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2) {
            const QRgb c = image.pixel(x, y);
            blue += qBlue(c) > qRed(c) + 40 ? 1 : 0;
            grey += std::abs(qRed(c) - qBlue(c)) < 8 && std::abs(qRed(c) - qGreen(c)) < 8 && qRed(c) > 45 ? 1 : 0;
        }
    const double quarter = image.width() * image.height() / 4.0;
    qInfo("correction colours: %.1f %% blue (moved nearer), %.1f %% grey (unchanged); range +-%.1f mm",
          100.0 * blue / quarter, 100.0 * grey / quarter, double(view->correctionRange()));
    tofmpi::test::saveScreenshot(tofmpi::gui::VtkViewWidget::grabWithViews(&w), QStringLiteral("cloud-correction.png"));
    // Depth colours would paint the walls orange (no grey) and the near floor blue.
    QVERIFY(blue > quarter * 0.01 && grey > quarter * 0.05);
}

QTEST_MAIN(TestTriageStudio)
#include "test_triage_studio.moc"
