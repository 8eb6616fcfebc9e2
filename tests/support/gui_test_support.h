#pragma once
/// @file gui_test_support.h
/// What the studio's GUI tests share: the process set-up before the QApplication exists, and
/// screenshots under the build folder.

#include "support/test_support.h"

#include "vtk_view_widget.h"

#include "common/memory.h"

#include <QDir>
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

} // namespace tofmpi::test
