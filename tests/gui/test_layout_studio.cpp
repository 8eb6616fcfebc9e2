// GUI test of the studio's layout (Xvfb): the window at 1366x768 and 1920x1080 with a 640x480,
// a 640x360 and a 1024x1024 recording. The window fits the screen; the 2D views keep the
// image's aspect, side by side or stacked, whichever shows the images larger; the 3D cloud
// fills a good part of its view. Screenshots layout-<screen>-<image>.png to look at.

#include "cloud_view.h"
#include "gt_worker.h"
#include "main_window.h"
#include "view_panels.h"
#include "vtk_view_widget.h"

#include "support/gui_test_support.h"

#include "synth/synth.h"

#include <QSettings>
#include <QSplitter>
#include <QTemporaryDir>
#include <QtTest>

using tofmpi::gui::MainWindow;

class TestLayoutStudio : public QObject {
    Q_OBJECT
public:
    static void initMain() { tofmpi::test::initGuiTestProcess(); }

private Q_SLOTS:
    void initTestCase()
    {
        TOFMPI_SKIP_WITHOUT_DISPLAY();
        QVERIFY(tmp_.isValid());
    }
    void screensAndImages_data()
    {
        QTest::addColumn<QSize>("screen");
        QTest::addColumn<QSize>("image");
        for (const QSize screen : {QSize(1366, 768), QSize(1920, 1080)})
            for (const QSize image : {QSize(640, 480), QSize(640, 360), QSize(1024, 1024)})
                QTest::addRow("%dx%d-%dx%d", screen.width(), screen.height(), image.width(), image.height())
                    << screen << image;
    }
    void screensAndImages();

private:
    QTemporaryDir tmp_;
};

void TestLayoutStudio::screensAndImages()
{
    QFETCH(QSize, screen);
    QFETCH(QSize, image);
    QSettings().clear(); // a first start: the layout the studio chooses
    tofmpi::SynthParams params;
    params.frames = 2;
    params.width = image.width();
    params.height = image.height();
    params.seed = 9316;
    const QString rec = tmp_.filePath(QStringLiteral("room-%1x%2.bin").arg(image.width()).arg(image.height()));
    if (!QFileInfo::exists(rec))
        tofmpi::synthesizeRecording(rec.toStdString(), params);
    MainWindow w;
    w.setAutoScan(false);
    QString error;
    QVERIFY2(w.openRecording(rec, &error), qPrintable(error));
    const QSize minimum = w.minimumSizeHint();
    QVERIFY2(minimum.width() <= screen.width() && minimum.height() <= screen.height(),
             qPrintable(QStringLiteral("the window needs %1x%2").arg(minimum.width()).arg(minimum.height())));
    w.resize(screen);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(QTest::qWaitFor([&] { return w.result() && !w.worker()->busy(); }, 30000));
    QTest::qWait(400); // the first-start dock sizes and the fit of the views
    QCOMPARE(w.size(), screen);

    tofmpi::gui::DepthPanel* dp = w.depthPanel();
    const double fill = dp->imageFill();
    const bool stacked = dp->viewsOrientation() == Qt::Vertical;
    const QImage cloud = w.cloudView()->grabFramebuffer();
    const QRgb bg = cloud.pixel(2, 2);
    qint64 drawn = 0;
    for (int y = 0; y < cloud.height(); y += 2)
        for (int x = 0; x < cloud.width(); x += 2) {
            const QRgb c = cloud.pixel(x, y);
            drawn += std::abs(qRed(c) - qRed(bg)) + std::abs(qGreen(c) - qGreen(bg)) + std::abs(qBlue(c) - qBlue(bg)) > 40;
        }
    const double cloudFill = drawn / (cloud.width() * cloud.height() / 4.0);
    const QList<int> sizes = w.splitter()->sizes();
    qInfo("%dx%d screen, %dx%d image: 2D views %s, images fill %.0f %% of them; 2D | 3D %d | %d px, the cloud "
          "fills %.0f %% of the 3D view",
          screen.width(), screen.height(), image.width(), image.height(), stacked ? "stacked" : "side by side",
          100 * fill, sizes.value(0), sizes.value(1), 100 * cloudFill);
    tofmpi::test::saveScreenshot(tofmpi::gui::VtkViewWidget::grabWithViews(&w),
                                 QStringLiteral("layout-%1.png").arg(QTest::currentDataTag()));
    // A wide image beside another leaves the views' height empty; stacked the other way round.
    QVERIFY2(fill > 0.4, qPrintable(QStringLiteral("the images fill only %1 %% of their views").arg(100 * fill)));
    QVERIFY2(cloudFill > 0.2, qPrintable(QStringLiteral("the cloud fills only %1 %% of the 3D view").arg(100 * cloudFill)));
    QVERIFY(sizes.value(1) > 0.35 * (sizes.value(0) + sizes.value(1))); // the 3D view keeps its share
}

QTEST_MAIN(TestLayoutStudio)
#include "test_layout_studio.moc"
