// tofmpi-studio: the desktop viewer of ToF recordings (depth image + point cloud).

#include "main_window.h"
#include "model_runner.h"
#include "parameter_panel.h"
#include "translations.h"
#include "vtk_view_widget.h"

#include "common/error.h"
#include "common/memory.h"
#include "io/reader_table.h"
#include "io/recording.h"
#include "model/process.h"
#include "synth/synth.h"
#include "review/project.h"
#include "tofmpi/version.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QDir>
#include <QFileInfo>
#include <QIcon>
#include <QProgressDialog>
#include <QStandardPaths>
#include <QSurfaceFormat>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#ifndef TOFMPI_SAMPLE_PATH
#define TOFMPI_SAMPLE_PATH ""
#endif

namespace {

const char* const kUsage =
    "Usage: tofmpi-studio [options] [FILE | PROJECT.tofmpi.json]\n"
    "\n"
    "The review studio: step through a ToF recording, tune the two-stage RANSAC ground truth\n"
    "per frame while it updates live in 2D and 3D, and accept, reject or flag each frame.\n"
    "FILE is any recording that 'tofmpi info' opens, of a format detected from its content\n"
    "(see Formats below). Without FILE the synthetic sample recording is opened (made on\n"
    "first use if the build's copy is missing).\n"
    "\n"
    "Decisions and parameters are saved at once, atomically, in the review project\n"
    "FILE.tofmpi.json beside the recording (created on first use); reopening restores them\n"
    "and the frame where the review left off. A review project file given instead of FILE\n"
    "(such as those tofmpi batch-gt writes) opens its recording with it.\n"
    "\n"
    "Options:\n"
    "  --project PROJECT  use this review project file instead of FILE.tofmpi.json\n"
    "  --frame N          start at frame N (default: where the review left off)\n"
    "  --model MODEL      load a correction model (tofmpi train, or TorchScript) and show\n"
    "                     the corrected depth of every frame\n"
    "  --lang LANG        user-interface language: en, de or ro (default: the system's)\n"
    "  --screenshot PNG   open, wait for the ground truth in both views, save the window\n"
    "                     as an image and exit (for reports; needs a display or Xvfb)\n"
    "  -h, --help         print this help and exit\n"
    "  -v, --version      print the version and exit\n"
    "  Qt's own options (-platform NAME, -display DISPLAY, -style NAME...) are accepted.\n"
    "\n"
    "Keys: A accept, R reject, F flag (with a note), N note, Right / Left next / previous\n"
    "frame, Shift+Right next pending, Ctrl+Z / Ctrl+Shift+Z undo / redo, P copy the previous\n"
    "frame's parameters, T toggle raw / ground truth, D difference image, 1 2 3 overlays,\n"
    "G 3D raw / ground truth / both, C colour by inlier class, F1 all shortcuts.\n"
    "2D: wheel zooms, drag pans. 3D: left drag rotates, Shift + left or middle drag pans,\n"
    "wheel or right drag zooms, click picks a point.\n"
    "\n"
    "The studio needs a display with OpenGL (X11; headless: xvfb-run -a tofmpi-studio).\n"
    "Exit status: 0 success, 1 unexpected error, 2 bad usage or no display,\n"
    "3 the recording cannot be opened.\n";

int usageError(const QString& message)
{
    std::fprintf(stderr, "tofmpi-studio: %s\nTry 'tofmpi-studio --help'.\n",
                 message.toLocal8Bit().constData());
    return 2;
}

const char* const kNoDisplay =
    "tofmpi-studio: the studio needs a display with OpenGL (X11 or Xvfb); the Qt platform "
    "'%s' has none.\n"
    "  Headless, run it under Xvfb: xvfb-run -a tofmpi-studio [FILE]\n"
    "  For batch work use the command-line tool: tofmpi info|export|synth ...\n";

/// Platforms on which QOpenGLWidget cannot work (Qt 6.4's offscreen and minimal crash in it).
bool platformWithoutOpenGL(const QString& name)
{
    return name == QLatin1String("offscreen") || name == QLatin1String("minimal") ||
           name == QLatin1String("linuxfb") || name == QLatin1String("vnc");
}

/// True when the xcb platform would be used without any display to connect to (QApplication
/// would abort).
bool noDisplayAtAll(int argc, char** argv)
{
#if defined(Q_OS_LINUX)
    if (!qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        return false;
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "-platform") == 0 || std::strcmp(argv[i], "-display") == 0)
            return false;
    return qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
#else
    Q_UNUSED(argc);
    Q_UNUSED(argv);
    return false;
#endif
}

/// The sample recording: the installed copy (PREFIX/share/tofmpi/sample, beside PREFIX/bin), the
/// build's copy, else one synthesized into the cache folder.
QString samplePath()
{
    const QString installed = QDir(QCoreApplication::applicationDirPath())
                                  .filePath(QStringLiteral("../share/tofmpi/sample/room.bin"));
    if (QFileInfo::exists(installed))
        return QDir::cleanPath(installed);
    const QString built = QString::fromUtf8(TOFMPI_SAMPLE_PATH);
    if (!built.isEmpty() && QFileInfo::exists(built))
        return built;

    QString dir = QStandardPaths::writableLocation(QStandardPaths::CacheLocation);
    if (dir.isEmpty())
        dir = QDir(QDir::tempPath()).filePath(QStringLiteral("tofmpi-studio"));
    dir = QDir(dir).filePath(QStringLiteral("sample"));
    const QString path = QDir(dir).filePath(QStringLiteral("room.bin"));
    if (QFileInfo::exists(path))
        return path;
    if (!QDir().mkpath(dir))
        throw tofmpi::Error(tofmpi::ErrorCode::Output,
                            dir.toStdString() + ": cannot create the sample folder");

    tofmpi::SynthParams params; // the same sample as the build's `sample` target
    params.frames = 12;
    params.seed = 7;
    params.mpiAmplitudeMm = 50.0;
    params.pitchDeg = 10.0; // within the default angles: the floor is found without tuning
    std::fprintf(stderr, "tofmpi-studio: synthesizing the sample recording %s\n",
                 path.toLocal8Bit().constData());
    QProgressDialog progress(QObject::tr("Synthesizing the sample recording..."), QString(), 0,
                             params.frames);
    progress.setWindowTitle(QObject::tr("tofmpi studio"));
    progress.setMinimumDuration(300);
    tofmpi::synthesizeRecording(path.toStdString(), params, [&progress](int done, int total) {
        progress.setMaximum(total);
        progress.setValue(done);
        QCoreApplication::processEvents();
    });
    return path;
}

/// --screenshot: waits for the ground truth in both views (at most 30 s), saves the window with
/// its 3D view and returns the exit status (4 when the image cannot be written).
int takeScreenshot(QApplication& app, tofmpi::gui::MainWindow& window, const QString& path)
{
    bool shown = false;
    QObject::connect(&window, &tofmpi::gui::MainWindow::groundTruthShown, &app, [&shown] { shown = true; });
    QElapsedTimer timer;
    timer.start();
    // groundTruthShown comes once the current frame's ground truth, or its failure, is drawn.
    while ((!shown || (window.modelRunner()->hasModel() && window.corrected().empty())) && timer.elapsed() < 30000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    for (int i = 0; i < 5; ++i) // let the last paints land
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    const QImage image = tofmpi::gui::VtkViewWidget::grabWithViews(&window);
    if (image.isNull() || !image.save(path)) {
        std::fprintf(stderr, "tofmpi-studio: %s: cannot write the screenshot\n", path.toLocal8Bit().constData());
        return 4;
    }
    if (!shown)
        std::fprintf(stderr, "tofmpi-studio: the ground truth was not shown before the screenshot: %s\n",
                     window.parameterPanel()->resultText().toLocal8Bit().constData());
    std::fprintf(stderr, "tofmpi-studio: saved %s\n", path.toLocal8Bit().constData());
    window.close();
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    tofmpi::flushDenormals(); // before Qt, VTK or libtorch start a thread: they inherit it
    // --help and --version never create a window (nor connect to a display).
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--") == 0)
            break;
        if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
            std::fputs(kUsage, stdout);
            std::fputs(("\nFormats (detected; the studio opens each with its defaults):\n" +
                        tofmpi::formatListText()).c_str(),
                       stdout);
            return 0;
        }
        if (std::strcmp(argv[i], "--version") == 0 || std::strcmp(argv[i], "-v") == 0) {
            std::printf("tofmpi-studio %s\n", TOFMPI_VERSION);
            return 0;
        }
    }
    if (noDisplayAtAll(argc, argv)) {
        std::fputs("tofmpi-studio: no display: DISPLAY is not set. The studio needs a display "
                   "with OpenGL (X11 or Xvfb).\n"
                   "  Headless, run it under Xvfb: xvfb-run -a tofmpi-studio [FILE]\n"
                   "  For batch work use the command-line tool: tofmpi info|export|synth ...\n",
                   stderr);
        return 2;
    }

    tofmpi::keepFreedFrameBuffers();
    // VTK needs OpenGL 3.2 core, depth 24, stencil 8; no multisampling (slow on llvmpipe).
    QSurfaceFormat::setDefaultFormat(tofmpi::gui::VtkViewWidget::vtkSurfaceFormat());
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("tofmpi-studio"));
    QApplication::setOrganizationName(QStringLiteral("tofmpi"));
    QApplication::setApplicationVersion(QStringLiteral(TOFMPI_VERSION));
    // The icon of every window and dialog, and the desktop entry the window belongs to.
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/tofmpi/tofmpi.svg")));
    QGuiApplication::setDesktopFileName(QStringLiteral("io.github.tofmpi.Studio"));

    const QString platform = QGuiApplication::platformName();
    if (platformWithoutOpenGL(platform)) {
        std::fprintf(stderr, kNoDisplay, platform.toLocal8Bit().constData());
        return 2;
    }

    // Qt removed its own options; what is left is ours.
    QStringList args = QApplication::arguments();
    args.removeFirst();
    QString file, project, screenshot, frameText, modelPath, language;
    bool endOfOptions = false;
    for (int i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        if (!endOfOptions && a == QLatin1String("--")) {
            endOfOptions = true;
            continue;
        }
        bool matched = false;
        for (auto [name, value] : {std::pair{"--project", &project}, std::pair{"--screenshot", &screenshot},
                                   std::pair{"--frame", &frameText}, std::pair{"--model", &modelPath},
                                   std::pair{"--lang", &language}}) {
            const QString opt = QLatin1String(name);
            if (endOfOptions || (a != opt && !a.startsWith(opt + QLatin1Char('='))))
                continue;
            if (a.contains(QLatin1Char('=')))
                *value = a.section(QLatin1Char('='), 1);
            else if (i + 1 < args.size())
                *value = args[++i];
            if (value->isEmpty())
                return usageError(QStringLiteral("%1 needs a value").arg(opt));
            matched = true;
        }
        if (matched)
            continue;
        if (!endOfOptions && a.startsWith(QLatin1Char('-')) && a != QLatin1String("-"))
            return usageError(QStringLiteral("unknown option '%1'").arg(a));
        if (!file.isEmpty())
            return usageError(QStringLiteral("only one FILE can be given"));
        file = a;
    }

    QString languageError;
    if (tofmpi::gui::installTranslations(app, language, &languageError).isEmpty())
        return usageError(languageError);

    try {
        tofmpi::gui::MainWindow window;
        // A review project given as FILE (as tofmpi batch-gt writes them into its output
        // folder): its recording, with that project.
        if (file.endsWith(QLatin1String(".tofmpi.json")) && project.isEmpty()) {
            try {
                const tofmpi::ReviewProject p = tofmpi::ReviewProject::load(file.toStdString());
                project = file;
                file = QString::fromStdString(p.recordingPath());
            } catch (const tofmpi::Error& e) {
                std::fprintf(stderr, "tofmpi-studio: %s\n", e.what());
                return 3;
            }
        }
        const QString path = file.isEmpty() ? samplePath() : file;
        QString error;
        int startFrame = -1;
        if (!frameText.isEmpty()) {
            bool ok = false;
            startFrame = frameText.toInt(&ok);
            if (!ok || startFrame < 0)
                return usageError(QStringLiteral("--frame needs a frame index (0, 1, ...), not '%1'").arg(frameText));
        }
        if (startFrame >= 0) {
            // Checked before the window opens the recording (and creates its review project).
            int frames = 0;
            try {
                frames = tofmpi::openRecording(path.toStdString())->frameCount();
            } catch (const std::exception& e) {
                std::fprintf(stderr, "tofmpi-studio: %s\n", e.what());
                return 3;
            }
            if (startFrame >= frames)
                return usageError(QStringLiteral("--frame %1: the recording has %2 frames").arg(startFrame).arg(frames));
        }
        if (!window.openRecording(path, tofmpi::OpenOptions{}, &error, project)) {
            std::fprintf(stderr, "tofmpi-studio: %s\n", error.toLocal8Bit().constData());
            return 3;
        }
        if (startFrame >= 0)
            window.showFrame(startFrame);
        if (!modelPath.isEmpty() && !window.loadModel(modelPath, &error)) {
            std::fprintf(stderr, "tofmpi-studio: %s\n", error.toLocal8Bit().constData());
            return 3;
        }
        window.show();
        if (!screenshot.isEmpty())
            return takeScreenshot(app, window, screenshot);
        window.showHintsIfFirstStart();
        return app.exec();
    } catch (const tofmpi::Error& e) {
        std::fprintf(stderr, "tofmpi-studio: %s\n", e.what());
        return int(e.code());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tofmpi-studio: unexpected error: %s\n", e.what());
        return 1;
    }
}
