// GUI test of tofmpi-studio's widgets: a synthetic recording opened in MainWindow, both views
// rendered under Xvfb and checked for content and orientation, frame stepping, error reporting
// for missing and truncated files, and the 3D render time of a 640 x 480 cloud.

#include "cloud_view.h"
#include "depth_view.h"
#include "camera_dialog.h"
#include "main_window.h"
#include "vtk_view_widget.h"

#include "support/gui_test_support.h"

#include "common/memory.h"
#include "geometry/cloud.h"
#include "synth/synth.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QMouseEvent>
#include <QSet>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QtTest>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using tofmpi::gui::CameraDialog;
using tofmpi::gui::CloudView;
using tofmpi::gui::DepthView;
using tofmpi::gui::MainWindow;
using tofmpi::gui::VtkViewWidget;

namespace {

struct ImageStats {
    double stddev = 0;     ///< of the grey values
    int colours = 0;       ///< distinct RGB values (capped at 5000)
};

ImageStats imageStats(const QImage& image)
{
    ImageStats s;
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    double sum = 0, sum2 = 0;
    QSet<QRgb> colours;
    for (int y = 0; y < img.height(); ++y) {
        const auto* row = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x) {
            const double g = qGray(row[x]);
            sum += g;
            sum2 += g * g;
            if (colours.size() < 5000)
                colours.insert(row[x] & 0xffffff);
        }
    }
    const double n = double(img.width()) * img.height();
    s.stddev = n > 0 ? std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n))) : 0;
    s.colours = int(colours.size());
    return s;
}

bool differs(QRgb a, QRgb b, int tolerance)
{
    return std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) +
               std::abs(qBlue(a) - qBlue(b)) > tolerance;
}

/// Fraction of pixels that differ from `background`.
double foregroundFraction(const QImage& image, QRgb background)
{
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    qint64 count = 0;
    for (int y = 0; y < img.height(); ++y) {
        const auto* row = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x)
            count += differs(row[x], background, 30) ? 1 : 0;
    }
    return double(count) / std::max(1.0, double(img.width()) * img.height());
}

/// Mean (blue - red) of the coloured pixels (not background, not grey) of rows [y0, y1):
/// the Turbo map is blue near and red far, so the near floor gives large values.
double blueness(const QImage& image, QRgb background, double y0, double y1)
{
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    double sum = 0;
    qint64 n = 0;
    for (int y = int(y0 * img.height()); y < int(y1 * img.height()); ++y) {
        const auto* row = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x) {
            const QRgb c = row[x];
            const int spread = std::max({qRed(c), qGreen(c), qBlue(c)}) -
                               std::min({qRed(c), qGreen(c), qBlue(c)});
            if (!differs(c, background, 30) || spread < 40)
                continue;
            sum += qBlue(c) - qRed(c);
            ++n;
        }
    }
    return n ? sum / double(n) : 0.0;
}

double meanAbsDifference(const QImage& a, const QImage& b)
{
    if (a.size() != b.size())
        return 255;
    const QImage x = a.convertToFormat(QImage::Format_RGB32);
    const QImage y = b.convertToFormat(QImage::Format_RGB32);
    double sum = 0;
    for (int r = 0; r < x.height(); ++r) {
        const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(r));
        const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(r));
        for (int c = 0; c < x.width(); ++c)
            sum += std::abs(qGray(p[c]) - qGray(q[c]));
    }
    return sum / std::max(1.0, double(x.width()) * x.height());
}


/// Waits until the view has rendered at least `count` frames.
bool waitRendered(VtkViewWidget* view, int count, int timeoutMs = 10000)
{
    return QTest::qWaitFor([&] { return view->renderCount() >= count; }, timeoutMs);
}

/// Renders the view now (update + wait for paintGL) and returns the render time.
double renderOnce(VtkViewWidget* view)
{
    const int before = view->renderCount();
    view->update();
    if (!waitRendered(view, before + 1))
        return -1;
    return view->lastRenderMs();
}

QRgb rgbOf(const QColor& c) { return c.rgb(); }

} // namespace

class TestStudio : public QObject {
    Q_OBJECT
public:
    /// Called by QTEST_MAIN before the QApplication exists.
    static void initMain() { tofmpi::test::initGuiTestProcess(); }

private Q_SLOTS:
    void initTestCase();
    void colourMap();
    void iconIsCompiledIn();
    void opensRendersAndSteps();
    void missingFileReportsError();
    void truncatedFirstFrameReportsError();
    void truncatedTailOpensWithWarning();
    void cameraIntrinsicsFromTheGui();
    void realAdsd3500Recording();
    void renderTime640x480();

private:
    QString writeTruncated(const QString& name, qint64 size);

    QTemporaryDir tmp_;
    QString recording_;
};

void TestStudio::initTestCase()
{
    TOFMPI_SKIP_WITHOUT_DISPLAY();
    QVERIFY(tmp_.isValid());
    QSettings().clear(); // the studio's remembered view choices and recent files (test mode)
    tofmpi::SynthParams params;
    params.frames = 3;
    params.width = 320;
    params.height = 240;
    params.seed = 3;
    recording_ = tmp_.filePath(QStringLiteral("room.bin"));
    const auto out = tofmpi::synthesizeRecording(recording_.toStdString(), params);
    QCOMPARE(out.frames, 3);
    QVERIFY(QFileInfo::exists(recording_));
}

void TestStudio::iconIsCompiledIn()
{
    QVERIFY(QFile::exists(QStringLiteral(":/tofmpi/tofmpi.svg")));
    MainWindow w;
    const QImage icon = w.windowIcon().pixmap(64, 64).toImage();
    QVERIFY2(!icon.isNull(), "the SVG icon does not render (Qt SVG plugin missing?)");
    QVERIFY(icon.pixelColor(32, 10).alpha() > 0);
}

void TestStudio::colourMap()
{
    using namespace tofmpi::gui;
    const QRgb lo = turboColor(0.f), mid = turboColor(0.5f), hi = turboColor(1.f);
    QVERIFY(qGray(lo) < 60);         // dark at the near end...
    QVERIFY(qBlue(turboColor(0.1f)) > qRed(turboColor(0.1f))); // ...then blue
    QVERIFY(qGreen(mid) > 200);      // green-yellow in the middle
    QVERIFY(qRed(hi) > qBlue(hi));   // dark red
    QCOMPARE(turboColor(-1.f), lo);  // clamped
    QCOMPARE(turboColor(2.f), hi);

    cv::Mat depth(10, 10, CV_32FC1, cv::Scalar(0));
    for (int i = 0; i < 100; ++i)
        depth.at<float>(i / 10, i % 10) = i < 20 ? 0.f : float(1000 + 10 * i);
    const DepthRange r = robustDepthRange(depth);
    QVERIFY(r.valid());
    QVERIFY(r.minMm >= 1200 && r.minMm <= 1220);
    QVERIFY(r.maxMm >= 1970 && r.maxMm <= 1990);
    const QImage img = colorizeDepth(depth, r);
    QCOMPARE(img.size(), QSize(10, 10));
    QCOMPARE(img.pixel(0, 0), invalidDepthColor());
    QCOMPARE(img.pixel(9, 9), hi);
}

void TestStudio::opensRendersAndSteps()
{
    MainWindow w;
    QString error;
    QVERIFY2(w.openRecording(recording_, &error), qPrintable(error));
    QCOMPARE(w.frameCount(), 3);
    QCOMPARE(w.currentFrame(), 0);
    QVERIFY(w.noticeText().isEmpty());
    w.resize(1400, 700);
    w.show();
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    CloudView* cloud = w.cloudView();
    DepthView* depth = w.depthView();
    QVERIFY(waitRendered(cloud, 1));
    QTest::qWait(150);
    QVERIFY(cloud->pointCount() > 320u * 240u / 2);

    const QRgb bg = rgbOf(cloud->background());
    const QImage depth0 = depth->grab().toImage();
    const QImage cloud0 = cloud->grabFramebuffer();
    const QImage window0 = VtkViewWidget::grabWithViews(&w);
    tofmpi::test::saveScreenshot(depth0, QStringLiteral("frame0_depth.png"));
    tofmpi::test::saveScreenshot(cloud0, QStringLiteral("frame0_cloud.png"));
    tofmpi::test::saveScreenshot(window0, QStringLiteral("frame0_window.png"));

    const ImageStats ds = imageStats(depth0), cs = imageStats(cloud0);
    qInfo("frame 0: depth view stddev %.1f, %d colours; 3D view stddev %.1f, %d colours, "
          "%.0f%% foreground, render %.1f ms",
          ds.stddev, ds.colours, cs.stddev, cs.colours, 100 * foregroundFraction(cloud0, bg),
          cloud->lastRenderMs());
    QVERIFY2(ds.stddev > 15 && ds.colours > 50, "the depth view looks blank");
    QVERIFY2(cs.stddev > 10 && cs.colours > 50, "the 3D view looks blank");
    QVERIFY2(foregroundFraction(cloud0, bg) > 0.2, "the 3D view shows too few points");
    // Opaque: the grabbed framebuffer must not carry VTK's alpha-0 background.
    QCOMPARE(qAlpha(cloud0.pixel(2, 2)), 255);

    // Orientation: the synthetic floor is near (blue) and must be at the bottom of both views;
    // the far back wall (red) at the top.
    const QImage depthImage = depth->image();
    QVERIFY(blueness(depthImage, qRgb(1, 2, 3), 0.8, 1.0) > blueness(depthImage, qRgb(1, 2, 3), 0.0, 0.2));
    const double cloudBottom = blueness(cloud0, bg, 0.6, 0.95);
    const double cloudTop = blueness(cloud0, bg, 0.05, 0.4);
    qInfo("3D view blue-red: bottom %.0f, top %.0f", cloudBottom, cloudTop);
    QVERIFY2(cloudBottom > cloudTop + 40, "the 3D view is upside down (the floor is not at the bottom)");

    // The value under the cursor.
    QSignalSpy hovered(depth, &DepthView::hovered);
    const QRect ir = depth->imageRect();
    const QPointF pos(ir.x() + ir.width() * 0.5, ir.y() + ir.height() * 0.75);
    QMouseEvent move(QEvent::MouseMove, pos, depth->mapToGlobal(pos), Qt::NoButton, Qt::NoButton,
                     Qt::NoModifier);
    QApplication::sendEvent(depth, &move);
    QCOMPARE(hovered.count(), 1);
    const int u = hovered.at(0).at(0).toInt(), v = hovered.at(0).at(1).toInt();
    QCOMPARE(u, 160);
    QCOMPARE(v, 180);
    QCOMPARE(hovered.at(0).at(2).toFloat(), w.frame()->depth.at<float>(v, u));
    QVERIFY2(w.hoverText().startsWith(QStringLiteral("160, 180: ")), qPrintable(w.hoverText()));

    // Step one frame with the Right key: the 3D camera must stay where it is.
    double position0[3];
    cloud->renderer()->GetActiveCamera()->GetPosition(position0);
    const cv::Mat depthMat0 = depth->depth().clone();
    const int renders = cloud->renderCount();
    QTest::keyClick(&w, Qt::Key_Right);
    QCOMPARE(w.currentFrame(), 1);
    QCOMPARE(w.frameSlider()->value(), 1);
    QVERIFY(waitRendered(cloud, renders + 1));
    QTest::qWait(100);
    const QImage depth1 = depth->grab().toImage();
    const QImage cloud1 = cloud->grabFramebuffer();
    tofmpi::test::saveScreenshot(depth1, QStringLiteral("frame1_depth.png"));
    tofmpi::test::saveScreenshot(cloud1, QStringLiteral("frame1_cloud.png"));
    tofmpi::test::saveScreenshot(VtkViewWidget::grabWithViews(&w), QStringLiteral("frame1_window.png"));
    QVERIFY(imageStats(depth1).stddev > 15);
    QVERIFY(imageStats(cloud1).colours > 50);
    QVERIFY(foregroundFraction(cloud1, bg) > 0.2);
    QVERIFY2(cv::norm(depthMat0, depth->depth(), cv::NORM_L1) > 0, "frame 1 has the same depth");
    QVERIFY2(meanAbsDifference(depth0, depth1) > 0.5, "the depth view did not change");
    double position1[3];
    cloud->renderer()->GetActiveCamera()->GetPosition(position1);
    QCOMPARE(position1[2], position0[2]);

    // Drag in the 3D view: events reach VTK's trackball style and move the camera.
    const QPoint c = cloud->rect().center();
    QTest::mousePress(cloud, Qt::LeftButton, Qt::NoModifier, c);
    for (int i = 1; i <= 5; ++i) {
        const QPointF p(c.x() + 12 * i, c.y() + 4 * i);
        QMouseEvent drag(QEvent::MouseMove, p, cloud->mapToGlobal(p), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(cloud, &drag);
    }
    QTest::mouseRelease(cloud, Qt::LeftButton, Qt::NoModifier, c + QPoint(60, 20));
    QVERIFY(renderOnce(cloud) >= 0);
    double moved[3];
    cloud->renderer()->GetActiveCamera()->GetPosition(moved);
    QVERIFY2(std::abs(moved[0] - position0[0]) + std::abs(moved[1] - position0[1]) +
                     std::abs(moved[2] - position0[2]) > 1e-3,
             "dragging did not rotate the camera");
    const QImage rotated = cloud->grabFramebuffer();
    tofmpi::test::saveScreenshot(rotated, QStringLiteral("frame1_cloud_rotated.png"));
    QVERIFY(foregroundFraction(rotated, bg) > 0.05);
    cloud->resetCamera();
    QVERIFY(renderOnce(cloud) >= 0);
    double reset[3], dop[3];
    cloud->renderer()->GetActiveCamera()->GetPosition(reset);
    // Oblique: above (-Y) and behind (-Z) the sensor, looking down at the floor.
    cloud->renderer()->GetActiveCamera()->GetDirectionOfProjection(dop);
    QVERIFY2(reset[1] < -0.2 && reset[2] < 0.0, qPrintable(QStringLiteral("%1 %2").arg(reset[1]).arg(reset[2])));
    QVERIFY(std::abs(std::asin(dop[1]) * 180.0 / M_PI - CloudView::kResetElevationDeg) < 0.5);

    // Stepping past the end stays on the last frame.
    w.lastFrame();
    QCOMPARE(w.currentFrame(), 2);
    w.nextFrame();
    QCOMPARE(w.currentFrame(), 2);
    QTest::keyClick(&w, Qt::Key_Left);
    QCOMPARE(w.currentFrame(), 1);
}

void TestStudio::missingFileReportsError()
{
    MainWindow w;
    QString error;
    const QString missing = tmp_.filePath(QStringLiteral("missing.bin"));
    QVERIFY(!w.openRecording(missing, &error));
    QVERIFY2(error.contains(QStringLiteral("missing.bin")), qPrintable(error));
    QVERIFY(!w.hasRecording());
    QCOMPARE(w.currentFrame(), -1);
    // A failed open keeps the recording that was open.
    QVERIFY(w.openRecording(recording_, &error));
    QVERIFY(!w.openRecording(missing, &error));
    QVERIFY(w.hasRecording());
    QCOMPARE(w.recordingPath(), recording_);
}

QString TestStudio::writeTruncated(const QString& name, qint64 size)
{
    const QByteArray bytes = tofmpi::test::readBytes(recording_.toStdString());
    const QString path = tmp_.filePath(name);
    tofmpi::test::writeBytes(path.toStdString(), bytes.left(size));
    return path;
}

void TestStudio::truncatedFirstFrameReportsError()
{
    const qint64 size = QFileInfo(recording_).size();
    // Three frames of the same size: size / 6 is in the middle of the first one.
    const QString path = writeTruncated(QStringLiteral("cut_first.bin"), size / 6);
    MainWindow w;
    QString error;
    QVERIFY(!w.openRecording(path, &error));
    QVERIFY2(error.contains(QStringLiteral("cut_first.bin")), qPrintable(error));
    qInfo("truncated first frame: %s", qPrintable(error));
    QVERIFY(!w.hasRecording());
}

void TestStudio::truncatedTailOpensWithWarning()
{
    const qint64 size = QFileInfo(recording_).size();
    const QString path = writeTruncated(QStringLiteral("cut_tail.bin"), size - size / 6);
    MainWindow w;
    QString error;
    QVERIFY2(w.openRecording(path, &error), qPrintable(error));
    QCOMPARE(w.frameCount(), 2);
    QVERIFY2(!w.noticeText().isEmpty(), "the truncated tail is not reported");
    QVERIFY(w.statusWarning().contains(QStringLiteral("truncated")));
    qInfo("truncated tail: %s", qPrintable(w.noticeText()));
    w.resize(1000, 500);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(waitRendered(w.cloudView(), 1));
    tofmpi::test::saveScreenshot(VtkViewWidget::grabWithViews(&w), QStringLiteral("truncated_notice.png"));
    w.showFrame(5);
    QCOMPARE(w.currentFrame(), 1);
}

void TestStudio::cameraIntrinsicsFromTheGui()
{
    // Work on a copy: the test saves a sidecar next to it.
    const QString copy = tmp_.filePath(QStringLiteral("camera_copy.bin"));
    QVERIFY(QFile::copy(recording_, copy));
    QVERIFY(QFile::copy(recording_ + QStringLiteral(".camera.json"), copy + QStringLiteral(".camera.json")));
    MainWindow w;
    QString error;
    QVERIFY(w.openRecording(copy, &error));
    w.showFrame(2);
    const tofmpi::CameraModel before = w.frame()->camera;
    QCOMPARE(before.source, tofmpi::IntrinsicsSource::Sidecar); // synth writes one

    // The dialog starts from the current camera; a user changes fx and the depth kind.
    CameraDialog dialog(before, QStringLiteral("x.camera.json"));
    QVERIFY(std::abs(dialog.camera().K.fx - before.K.fx) < 1e-6);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    tofmpi::test::saveScreenshot(dialog.grab().toImage(), QStringLiteral("camera_dialog.png"));
    dialog.hide();
    dialog.setIntrinsics(300, 301, 150, 110);
    dialog.setDepthKind(tofmpi::DepthKind::Z);
    const tofmpi::CameraModel edited = dialog.camera();
    QCOMPARE(edited.source, tofmpi::IntrinsicsSource::User);
    QVERIFY(w.applyCamera(edited, false, &error));
    QCOMPARE(w.currentFrame(), 2); // the frame is kept
    QCOMPARE(w.frame()->camera.K.fx, 300.0);
    QCOMPARE(w.frame()->camera.K.cy, 110.0);
    QCOMPARE(w.frame()->camera.depthKind, tofmpi::DepthKind::Z);
    QCOMPARE(w.frame()->camera.source, tofmpi::IntrinsicsSource::User);
    // The 3D view shows the cloud of the new intrinsics: Z depth gives z = depth.
    const tofmpi::PointCloud c = tofmpi::frameCloud(*w.frame());
    const int i = 120 * 320 + 200;
    QVERIFY(std::abs(c.points[std::size_t(i)].z() * 1000 - w.frame()->depth.at<float>(i)) < 1e-2);

    // A preset fills the fields; saving writes the sidecar, which a later open picks up.
    QVERIFY(dialog.applyPreset(QStringLiteral("ad96tof1-eeprom")));
    QVERIFY(!dialog.applyPreset(QStringLiteral("nope")));
    QVERIFY(w.applyCamera(dialog.camera(), true, &error));
    MainWindow again;
    QVERIFY(again.openRecording(copy, &error));
    QCOMPARE(again.frame()->camera.source, tofmpi::IntrinsicsSource::Sidecar);
    QVERIFY(std::abs(again.frame()->camera.K.fx - 391.933 * 320 / 640) < 1e-6);

    // Without a recording there is nothing to apply the camera to.
    MainWindow empty;
    QVERIFY(!empty.applyCamera(edited, true, &error));
}

void TestStudio::realAdsd3500Recording()
{
    TOFMPI_REQUIRE_SHARED("data/adi/adsd3500_qmp_3frames.bin");
    MainWindow w;
    QString error;
    QVERIFY2(w.openRecording(QString::fromStdString(
                                 tofmpi::test::sharedPath("data/adi/adsd3500_qmp_3frames.bin")),
                             {}, &error, tmp_.filePath(QStringLiteral("adsd3500.tofmpi.json"))),
             qPrintable(error));
    w.resize(1300, 700);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(waitRendered(w.cloudView(), 1));
    w.nextFrame();
    QVERIFY(waitRendered(w.cloudView(), 2));
    QCOMPARE(w.currentFrame(), 1);
    const ImageStats depth = imageStats(w.depthView()->grab().toImage());
    const ImageStats cloud = imageStats(w.cloudView()->grabImage());
    QVERIFY2(depth.stddev > 5 && cloud.stddev > 5, "a view of the real frame is blank");
    tofmpi::test::saveScreenshot(VtkViewWidget::grabWithViews(&w), QStringLiteral("adsd3500_window.png"));
}

void TestStudio::renderTime640x480()
{
    tofmpi::SynthParams params;
    params.width = 640;
    params.height = 480;
    std::vector<tofmpi::PointCloud> clouds;
    for (int i = 0; i < 2; ++i) {
        const auto f = tofmpi::renderSynthFrame(params, i);
        clouds.push_back(tofmpi::depthToCloud(f.depth, params.camera()));
    }
    CloudView view;
    view.resize(800, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setCloud(clouds[0], params.depthKind);
    QVERIFY(renderOnce(&view) >= 0);
    std::vector<double> still, changing, updates;
    for (int i = 0; i < 5; ++i)
        still.push_back(renderOnce(&view));
    for (int i = 0; i < 6; ++i) {
        view.setCloud(clouds[std::size_t(i % 2)], params.depthKind);
        updates.push_back(view.lastUpdateMs());
        changing.push_back(renderOnce(&view));
    }
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    qInfo("640x480 cloud (%zu points) in 800x600: render %.1f ms (same cloud), %.1f ms (new cloud "
          "each frame), setCloud %.1f ms",
          view.pointCount(), median(still), median(changing), median(updates));
    qInfo("points drawn %zu (level of detail %d)", view.drawnPointCount(), view.levelOfDetail());
    view.setAxesVisible(false);
    std::vector<double> noAxes;
    for (int i = 0; i < 5; ++i)
        noAxes.push_back(renderOnce(&view));
    view.setAxesVisible(true);
    qInfo("without the orientation axes: %.1f ms; point size %.0f px", median(noAxes),
          double(view.renderedPointSize()));
    tofmpi::test::saveScreenshot(view.grabFramebuffer(), QStringLiteral("cloud_640x480.png"));
    QVERIFY(*std::min_element(still.begin(), still.end()) >= 0);
    QVERIFY(view.pointCount() > 200000);
    QVERIFY(foregroundFraction(view.grabFramebuffer(), rgbOf(view.background())) > 0.2);
}

QTEST_MAIN(TestStudio)
#include "test_studio.moc"
