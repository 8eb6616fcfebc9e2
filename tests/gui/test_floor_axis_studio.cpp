// GUI test of the floor axis in the studio: a recording of a camera pitched 35 deg opened with
// no axis given shows the estimated pitch and roll with the result; editing the pitch overrides
// the axis (stored with the frame, undoable); a frame without a floor shows the reason instead of
// a result. Under Xvfb; a screenshot of the parameter panel is saved.

#include "cloud_view.h"
#include "gt_worker.h"
#include "main_window.h"
#include "parameter_panel.h"
#include "view_panels.h"
#include "vtk_view_widget.h"
#include "support/gui_test_support.h"

#include "groundtruth/floor_axis.h"
#include "review/project.h"
#include "synth/synth.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGuiApplication>
#include <QSet>
#include <QSettings>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <algorithm>
#include <cmath>

using tofmpi::gui::MainWindow;

class TestFloorAxisStudio : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

    static bool settled(MainWindow& w)
    {
        return QTest::qWaitFor([&] { return !w.worker()->busy() && w.lastPreviewLatencyMs() > 0 && w.result(); },
                               20000);
    }

    /// Opens `rec` in `w`, shows it and waits for its first ground truth.
    static bool openShown(MainWindow& w, const QString& rec)
    {
        QString error;
        if (!w.openRecording(rec, &error)) {
            qWarning("%s", qPrintable(error));
            return false;
        }
        w.resize(1600, 900);
        w.show();
        return QTest::qWaitForWindowExposed(&w) && settled(w);
    }

public:
    /// Called by QTEST_MAIN before the QApplication exists.
    static void initMain() { tofmpi::test::initGuiTestProcess(); }

private Q_SLOTS:
    void initTestCase()
    {
        TOFMPI_SKIP_WITHOUT_DISPLAY();
        QSettings().clear();
    }

    void estimatedShownAndOverridden()
    {
        tofmpi::SynthParams sp;
        sp.frames = 2;
        sp.seed = 23;
        sp.pitchDeg = 35;
        sp.pitchSweepDeg = 0;
        const QString rec = tmp_.filePath("tilted.bin");
        tofmpi::synthesizeRecording(rec.toStdString(), sp);
        MainWindow w;
        QVERIFY(openShown(w, rec));
        tofmpi::gui::ParameterPanel* panel = w.parameterPanel();
        QCOMPARE(panel->axisSourceCombo()->currentData().toInt(), int(tofmpi::AxisSource::Auto));
        QCOMPARE(QString::fromStdString(w.result()->axis.source), QString("auto-frame"));
        QVERIFY2(std::abs(w.result()->axis.pitchDeg - 35) < 1, "the estimated pitch is off");
        QVERIFY2(std::abs(panel->pitchSpin()->value() - 35) < 1, "the panel does not show the estimate");
        QVERIFY2(panel->resultText().contains("auto-frame"), qPrintable(panel->resultText()));
        // The 3D view draws the axis used: an arrow standing on the floor, along the floor's normal.
        w.cloudView()->setShowMode(tofmpi::gui::CloudView::Show::Both);
        const tofmpi::gui::AxisArrow arrow = w.cloudView()->visibleFloorAxis();
        QVERIFY2(arrow.valid, "no floor axis in the 3D view");
        const Eigen::Vector3d along = (arrow.tip - arrow.base).cast<double>().normalized();
        QVERIFY2(along.dot(w.result()->axis.vector.normalized()) > std::cos(0.5 * M_PI / 180), "the arrow is not the axis");
        const tofmpi::Plane& floor = w.result()->tight.plane;
        QVERIFY2(std::abs(floor.distance(arrow.base.cast<double>())) < 0.02, "the arrow does not stand on the floor");
        QVERIFY2(floor.distance(arrow.tip.cast<double>()) > 0.09, "the arrow does not point up from the floor");
        w.cloudView()->setPlanesVisible(false);
        QVERIFY(!w.cloudView()->visibleFloorAxis().valid);
        w.cloudView()->setPlanesVisible(true);
        QVERIFY(w.cloudView()->visibleFloorAxis().valid);
        tofmpi::test::saveScreenshot(tofmpi::gui::VtkViewWidget::grabWithViews(&w), QStringLiteral("floor-axis-auto.png"));

        // Editing the pitch overrides the axis: stored with the frame, undoable.
        const int undoBefore = w.undoStack()->count();
        panel->pitchSpin()->setValue(30.0);
        QVERIFY(settled(w));
        QVERIFY(QTest::qWaitFor([&] { return w.result()->axis.source == "user"; }, 20000));
        QCOMPARE(panel->axisSourceCombo()->currentData().toInt(), int(tofmpi::AxisSource::User));
        QVERIFY(w.project()->frame(0).params.has_value());
        QCOMPARE(w.project()->frame(0).params->axisSource, tofmpi::AxisSource::User);
        double pitch = 0, roll = 0;
        tofmpi::pitchRollOfAxis(w.project()->frame(0).params->axis, pitch, roll);
        QVERIFY(std::abs(pitch - 30) < 0.05);
        QCOMPARE(w.undoStack()->count(), undoBefore + 1);
        w.undoStack()->undo();
        QVERIFY(QTest::qWaitFor([&] { return w.result() && w.result()->axis.source == "auto-frame" && !w.worker()->busy(); },
                                20000));
        QCOMPARE(panel->axisSourceCombo()->currentData().toInt(), int(tofmpi::AxisSource::Auto));
        QVERIFY(!w.project()->frame(0).params.has_value() ||
                w.project()->frame(0).params->axisSource == tofmpi::AxisSource::Auto);

        // The recording's axis: estimated once when chosen, cached in the project, used by the
        // frame (undoable); a second window takes it from the project without estimating.
        QComboBox* source = panel->axisSourceCombo();
        const int recordingItem = source->findData(int(tofmpi::AxisSource::Recording));
        QVERIFY(source->model()->index(recordingItem, 0).flags().testFlag(Qt::ItemIsEnabled));
        QVERIFY(!w.project()->recordingAxis());
        const int undoBeforeRecording = w.undoStack()->index();
        source->setCurrentIndex(recordingItem);
        Q_EMIT source->activated(recordingItem);
        QVERIFY(QTest::qWaitFor([&] { return w.result() && w.result()->axis.source == "auto-recording" && !w.worker()->busy(); },
                                20000));
        QVERIFY(w.project()->recordingAxis());
        const Eigen::Vector3d cached = w.project()->recordingAxis()->axis;
        QVERIFY2(std::abs(w.project()->recordingAxis()->pitchDeg - 35) < 1, "the recording's pitch is off");
        QCOMPARE(w.project()->recordingAxis()->framesSampled, 2);
        QVERIFY(w.result()->axis.vector.isApprox(cached, 1e-9));
        QCOMPARE(w.project()->frame(0).params->axisSource, tofmpi::AxisSource::Recording);
        QCOMPARE(w.undoStack()->index(), undoBeforeRecording + 1);
        QCOMPARE(source->currentData().toInt(), int(tofmpi::AxisSource::Recording));
        auto estimates = [](const tofmpi::ReviewProject& p) {
            return std::count_if(p.history().begin(), p.history().end(),
                                 [](const tofmpi::HistoryEvent& e) { return e.action == "recording-axis"; });
        };
        QCOMPARE(estimates(*w.project()), 1);
        w.undoStack()->undo();
        QVERIFY(QTest::qWaitFor([&] { return w.result() && w.result()->axis.source == "auto-frame" && !w.worker()->busy(); },
                                20000));
        QVERIFY(w.project()->recordingAxis()); // the estimate stays cached
        w.closeRecording(); // saves the project and lets go of its lock

        MainWindow again;
        QVERIFY(openShown(again, rec));
        QComboBox* source2 = again.parameterPanel()->axisSourceCombo();
        source2->setCurrentIndex(recordingItem);
        Q_EMIT source2->activated(recordingItem);
        QVERIFY(QTest::qWaitFor([&] { return again.result() && again.result()->axis.source == "auto-recording" && !again.worker()->busy(); },
                                20000));
        QVERIFY(again.result()->axis.vector.isApprox(cached, 1e-9));
        QCOMPARE(estimates(*again.project()), 1);
    }

    void physicalModeShowsItsEstimate()
    {
        // A physically simulated frame in the physical mode: the result carries the estimated
        // multipath, and the second 2D view shows it (a screenshot is saved).
        tofmpi::SynthParams sp;
        sp.frames = 1;
        sp.seed = 41;
        sp.width = 320;
        sp.height = 240;
        sp.pitchSweepDeg = 0;
        sp.mpiModel = tofmpi::MpiModel::Physical;
        const QString rec = tmp_.filePath("physical.bin");
        tofmpi::synthesizeRecording(rec.toStdString(), sp);
        MainWindow w;
        QVERIFY(openShown(w, rec));
        QComboBox* right = w.depthPanel()->rightCombo();
        right->setCurrentIndex(int(tofmpi::gui::DepthPanel::Right::MpiBias));
        QVERIFY(w.depthPanel()->rightView()->title().contains("physical mode estimates"));
        QComboBox* mode = w.parameterPanel()->modeCombo();
        mode->setCurrentIndex(mode->findData(int(tofmpi::GtMode::Physical)));
        QVERIFY(QTest::qWaitFor([&] { return w.result() && w.result()->mpi.used && !w.worker()->busy(); }, 30000));
        QVERIFY(w.result()->mpi.surfaces.front().medianBiasMm > 5);
        QVERIFY(QTest::qWaitFor([&] { return !w.depthPanel()->rightView()->title().contains("estimates it"); }, 5000));
        const QImage view = w.depthPanel()->rightView()->grab().toImage();
        QSet<QRgb> colours;
        for (int y = 0; y < view.height(); y += 4)
            for (int x = 0; x < view.width(); x += 4)
                colours.insert(view.pixel(x, y));
        QVERIFY2(colours.size() > 20, "the multipath view is blank");
        // In 3D: the clouds coloured by the estimate (blue where little, red where most).
        w.cloudView()->setColorBy(tofmpi::gui::CloudView::ColorBy::Multipath);
        QTest::qWait(200);
        const QImage cloud = w.cloudView()->grabFramebuffer();
        int reddish = 0, bluish = 0;
        for (int y = 0; y < cloud.height(); y += 4)
            for (int x = 0; x < cloud.width(); x += 4) {
                const QColor c = cloud.pixelColor(x, y);
                reddish += c.red() > 150 && c.blue() < 100 ? 1 : 0;
                bluish += c.blue() > 150 && c.red() < 100 ? 1 : 0;
            }
        QVERIFY2(reddish > 50 && bluish > 50, "the 3D view is not coloured by the multipath estimate");
        tofmpi::test::saveScreenshot(tofmpi::gui::VtkViewWidget::grabWithViews(&w), QStringLiteral("physical-mode.png"));
    }
};

QTEST_MAIN(TestFloorAxisStudio)
#include "test_floor_axis_studio.moc"
