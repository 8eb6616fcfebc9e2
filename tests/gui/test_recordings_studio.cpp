// GUI test of the studio on the recordings of current ADI kits and ROS robots: an .adcam and a
// ROS 1 bag made by the tool's writers and the real ADSD3500 interleaved dump open and show
// their ground truth (screenshots saved); a bag with two depth topics asks which one, keeps the
// choice in the review project and does not ask again. Under Xvfb.

#include "gt_worker.h"
#include "main_window.h"
#include "parameter_panel.h"
#include "vtk_view_widget.h"
#include "support/gui_test_support.h"
#include "support/ros1_bag_writer.h"
#include "support/scene.h"
#include "support/test_support.h"

#include "io/adcam.h"
#include "io/ros_messages.h"
#include "review/project.h"

#include <QGuiApplication>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

using tofmpi::gui::MainWindow;

namespace {

/// A room seen by a camera pitched 25 deg: depth in mm as u16.
cv::Mat roomDepth(int w, int h, std::uint64_t seed)
{
    tofmpi::test::SceneParams sp;
    sp.width = w;
    sp.height = h;
    sp.pitchDeg = 25;
    sp.seed = seed;
    cv::Mat d;
    tofmpi::test::renderScene(sp).depth.convertTo(d, CV_16U);
    return d;
}

} // namespace

class TestRecordingsStudio : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

    static bool settled(MainWindow& w)
    {
        return QTest::qWaitFor([&] { return !w.worker()->busy() && w.lastPreviewLatencyMs() > 0 && w.result(); },
                               30000);
    }

    static bool openShown(MainWindow& w, const QString& rec, const QString& project = {})
    {
        QString error;
        if (!w.openRecording(rec, tofmpi::OpenOptions{}, &error, project)) {
            qWarning("%s", qPrintable(error));
            return false;
        }
        w.resize(1600, 900);
        w.show();
        return QTest::qWaitForWindowExposed(&w) && settled(w);
    }

public:
    static void initMain() { tofmpi::test::initGuiTestProcess(); }

private Q_SLOTS:
    void initTestCase()
    {
        TOFMPI_SKIP_WITHOUT_DISPLAY();
        QSettings().clear();
    }

    void adcamOpens()
    {
        tofmpi::AdcamHeader h;
        h.width = 320;
        h.height = 256;
        h.frameContent = {"depth", "ab"};
        h.dealias.intrinsics = {250.f, 250.f, 159.5f, 127.5f};
        const QString rec = tmp_.filePath("room.adcam");
        {
            tofmpi::AdcamWriter w(rec.toStdString(), h);
            for (int k = 0; k < 2; ++k)
                w.writeFrame(roomDepth(320, 256, 40 + k), cv::Mat(256, 320, CV_16UC1, cv::Scalar(500)));
            w.abandon(); // as a recorder that was not stopped
        }
        MainWindow w;
        QVERIFY(openShown(w, rec));
        QCOMPARE(w.frameCount(), 2);
        QVERIFY(w.result()->floorPixels > 10000);
        tofmpi::test::saveScreenshot(tofmpi::gui::VtkViewWidget::grabWithViews(&w), "recording-adcam.png");
    }

    void realInterleavedDumpOpens()
    {
        TOFMPI_REQUIRE_SHARED("data/real/adsd3500_interleaved/frame_mode3.bin");
        MainWindow w;
        // The shared folder is read-only: the review project goes elsewhere.
        QVERIFY(openShown(w, QString::fromStdString(tofmpi::test::sharedPath("data/real/adsd3500_interleaved/frame_mode3.bin")),
                          tmp_.filePath("mode3.tofmpi.json")));
        QCOMPARE(w.frameCount(), 1);
        QVERIFY(w.result()->changedPixels > 4000);
        tofmpi::test::saveScreenshot(tofmpi::gui::VtkViewWidget::grabWithViews(&w), "recording-interleaved-mode3.png");
    }

    void realFramesOpen_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("screenshot");
        QTest::addColumn<int>("minChanged"); // pixels the ground truth moves with the studio's defaults
        // Whether the studio may show a refusal (with its reason, "no floor") instead of a result.
        QTest::addColumn<bool>("mayRefuse");
        QTest::newRow("pico 3") << "data/real/pico/depth_pico_3.png" << "recording-pico3.png" << 10000 << false;
        QTest::newRow("pico 5") << "data/real/pico/depth_pico_5.png" << "recording-pico5.png" << 10000 << false;
        QTest::newRow("adsd3500 mode 2") << "data/real/adsd3500_interleaved/frame_mode2.bin"
                                         << "recording-interleaved-mode2.png" << 4000 << false;
    }

    void realFramesOpen()
    {
        QFETCH(QString, file);
        QFETCH(QString, screenshot);
        QFETCH(int, minChanged);
        QFETCH(bool, mayRefuse);
        const QString path = QString::fromStdString(tofmpi::test::sharedPath(file));
        if (!QFileInfo::exists(path))
            QSKIP(qPrintable("shared data " + path + " not found; skipping the test that needs it"));
        MainWindow w;
        QVERIFY(openShown(w, path,
                          tmp_.filePath(screenshot + ".tofmpi.json")));
        QCOMPARE(w.frameCount(), 1);
        if (!w.result()) {
            const QString shown = w.parameterPanel()->resultText();
            qInfo("%s: refused: %s", qPrintable(file), qPrintable(shown));
            QVERIFY2(mayRefuse, qPrintable(shown));
            QVERIFY2(shown.contains(QStringLiteral("no floor")), qPrintable(shown));
        } else {
            qInfo("%s: %zu pixels changed, %zu floor pixels", qPrintable(file), std::size_t(w.result()->changedPixels),
                  std::size_t(w.result()->floorPixels));
            QVERIFY(int(w.result()->changedPixels) >= minChanged);
        }
        tofmpi::test::saveScreenshot(tofmpi::gui::VtkViewWidget::grabWithViews(&w), screenshot);
    }

    void bagWithTwoDepthTopicsAsksOnce()
    {
        const QString rec = tmp_.filePath("two.bag");
        {
            tofmpi::test::Ros1BagWriter bag(rec.toStdString(), tofmpi::test::BagCompression::Lz4);
            for (int k = 0; k < 3; ++k) {
                const std::int64_t t = 1700000000000000000LL + k * 100000000LL;
                bag.write("/cam1/depth_image", "sensor_msgs/Image", t, tofmpi::test::imageMessage(roomDepth(160, 120, 50 + k), "mono16", t));
                bag.write("/cam2/depth_image", "sensor_msgs/Image", t, tofmpi::test::imageMessage(roomDepth(160, 120, 60 + k), "mono16", t));
            }
            bag.write("/cam2/depth_image", "sensor_msgs/Image", 1700000000900000000LL,
                      tofmpi::test::imageMessage(roomDepth(160, 120, 63), "mono16", 1700000000900000000LL));
            bag.close();
        }
        QStringList asked;
        {
            MainWindow w;
            w.setTopicChooser([&](const QString&, const QStringList& labels) {
                asked = labels;
                for (int i = 0; i < labels.size(); ++i)
                    if (labels[i].startsWith("/cam2/"))
                        return i;
                return -1;
            });
            QVERIFY(openShown(w, rec));
            QCOMPARE(asked.size(), 2);
            QVERIFY2(asked.join("|").contains("/cam2/depth_image \u2014 mono16, 160x120, frames: 4"), qPrintable(asked.join("|")));
            QVERIFY2(asked.join("|").contains("/cam1/depth_image \u2014 mono16, 160x120, frames: 3"), qPrintable(asked.join("|")));
            QCOMPARE(w.frameCount(), 4); // /cam2 has four frames
            tofmpi::test::saveScreenshot(tofmpi::gui::VtkViewWidget::grabWithViews(&w), "recording-bag.png");
        }
        const auto project = tofmpi::ReviewProject::load(tofmpi::ReviewProject::defaultPath(rec.toStdString()));
        QCOMPARE(QString::fromStdString(project.recordingTopic()), QString("/cam2/depth_image"));
        {
            MainWindow w;
            w.setTopicChooser([](const QString&, const QStringList&) {
                qWarning("asked again");
                return -1;
            });
            QVERIFY(openShown(w, rec));
            QCOMPARE(w.frameCount(), 4);
        }
        // Cancelled: nothing opens.
        QFile::remove(QString::fromStdString(tofmpi::ReviewProject::defaultPath(rec.toStdString())));
        MainWindow w;
        w.setTopicChooser([](const QString&, const QStringList&) { return -1; });
        QString error;
        QVERIFY(!w.openRecording(rec, tofmpi::OpenOptions{}, &error, {}));
        QCOMPARE(w.frameCount(), 0);
    }
};

QTEST_MAIN(TestRecordingsStudio)
#include "test_recordings_studio.moc"
