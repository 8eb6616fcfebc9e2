#pragma once
/// @file gui_test_support.h
/// What the studio's GUI tests share: the process set-up before the QApplication exists, and
/// screenshots under the build folder.

#include "support/test_support.h"

#include "vtk_view_widget.h"

#include "common/memory.h"

#include <QDir>
#include <QGuiApplication>
#include <QImage>
#include <QStandardPaths>
#include <QSurfaceFormat>

namespace tofmpi::test {

/// For QTEST_MAIN's initMain(): VTK's surface format, Qt settings apart from the user's, and
/// the allocator setting of tofmpi-studio's main().
inline void initGuiTestProcess()
{
    QSurfaceFormat::setDefaultFormat(tofmpi::gui::VtkViewWidget::vtkSurfaceFormat());
    QStandardPaths::setTestModeEnabled(true);
    tofmpi::keepFreedFrameBuffers();
}

/// Saves `image` as build/screenshots/`name` (a warning when it cannot).
inline void saveScreenshot(const QImage& image, const QString& name)
{
    const QString dir = QDir(buildDir()).filePath(QStringLiteral("screenshots"));
    QDir().mkpath(dir);
    if (!image.save(QDir(dir).filePath(name)))
        qWarning("could not save %s", qPrintable(name));
}

/// Whether the platform is one QOpenGLWidget cannot run on (Qt 6.4's offscreen crashes in it).
inline bool lacksRealDisplay()
{
    const QString platform = QGuiApplication::platformName();
    return platform == QLatin1String("offscreen") || platform == QLatin1String("minimal");
}

} // namespace tofmpi::test

/// In a GUI test's initTestCase(): skips the whole test without a real display.
#define TOFMPI_SKIP_WITHOUT_DISPLAY()                                                                              \
    do {                                                                                                           \
        if (tofmpi::test::lacksRealDisplay())                                                                      \
            QSKIP("QOpenGLWidget needs a real display (run under xvfb-run)");                                      \
    } while (false)
