// tofmpi: the headless command-line tool. Never creates a window, a QGuiApplication or a VTK
// render window, so it runs on machines without a display.

#include "cli/commands.h"
#include "common/error.h"
#include "common/memory.h"
#include "tofmpi/version.h"

#include <QCoreApplication>

#include <cerrno>
#include <cstring>
#include <unistd.h>

#include <exception>
#include <iostream>
#include <opencv2/core/version.hpp>

namespace {

const char* const kUsage =
    "Usage: tofmpi COMMAND [options]     (tofmpi COMMAND --help for details)\n"
    "\n"
    "Turns Time-of-Flight recordings into ground truth for MPI planar correction.\n"
    "\n"
    "Commands:\n"
    "  info            describe a recording (format, frames, planes, intrinsics, depth statistics)\n"
    "  export          write frames as 16-bit PNG, PCD, PLY or NumPy files\n"
    "  synth           write a synthetic ray-cast recording with a known floor\n"
    "  gt              make the ground truth of a frame (two-stage RANSAC floor rectification)\n"
    "  metrics         curvature gradient of the largest plane, raw and ground truth, histograms\n"
    "  review          list or set the frames' review statuses (the studio's project file)\n"
    "  batch-gt        ground truth of whole recordings, accepted by a rule, into review projects\n"
    "  export-dataset  the accepted frames of review projects as a training dataset\n"
    "  merge           join the manifests of a sharded batch-gt or export-dataset run\n"
    "  train           train the FPN correction model with the paper's 3D loss\n"
    "  predict         correct frames with a model; corrected depth, timing, curvature gradient\n"
    "  eval            a model on held-out synthetic frames or a dataset: floor RMS, histograms\n"
    "\n"
    "Options:\n"
    "  --help          show this help\n"
    "  --version    show the version\n"
    "\n";

/// `tofmpi train|predict|eval ...` runs `tofmpi-model train|predict|eval ...` from the same folder (it
/// replaces this process: same arguments, streams and exit status).
int runModelProgram(int argc, char** argv)
{
    const std::string program =
        (QCoreApplication::applicationDirPath() + QStringLiteral("/tofmpi-model")).toStdString();
    std::vector<char*> args;
    args.push_back(const_cast<char*>(program.c_str()));
    for (int i = 1; i < argc; ++i)
        args.push_back(argv[i]);
    args.push_back(nullptr);
    std::cout.flush();
    ::execv(program.c_str(), args.data());
    std::cerr << "error: " << program << ": cannot run it (" << std::strerror(errno)
              << "); this tofmpi was built without the model (TOFMPI_WITH_MODEL=OFF)?\n";
    return int(tofmpi::ErrorCode::Internal);
}

void printVersion()
{
    std::cout << "tofmpi " << TOFMPI_VERSION << " (Qt " << qVersion() << ", OpenCV "
              << CV_VERSION << ")\n";
}

} // namespace

int main(int argc, char** argv)
{
    tofmpi::keepFreedFrameBuffers();
    QCoreApplication app(argc, argv); // Qt Core only: JSON and file helpers
    QCoreApplication::setApplicationName("tofmpi");
    QCoreApplication::setApplicationVersion(TOFMPI_VERSION);
    std::vector<std::string> args(argv + 1, argv + argc);
    using namespace tofmpi;
    try {
        if (args.empty()) {
            std::cerr << kUsage << cli::exitCodesHelp() << "\n";
            return int(ErrorCode::Usage);
        }
        const std::string cmd = args.front();
        const std::vector<std::string> rest(args.begin() + 1, args.end());
        if (cmd == "--help" || cmd == "-h" || cmd == "help") {
            if (cmd == "help" && !rest.empty())
                args = {rest.front(), "--help"};
            else {
                std::cout << kUsage << cli::exitCodesHelp() << "\n";
                return 0;
            }
        }
        if (cmd == "--version" || cmd == "version") {
            printVersion();
            return 0;
        }
        const std::string name = args.front();
        const std::vector<std::string> sub(args.begin() + 1, args.end());
        for (const auto& a : sub)
            if (a == "--version") {
                printVersion();
                return 0;
            }
        if (name == "info")
            return cli::runInfo(sub);
        if (name == "export")
            return cli::runExport(sub);
        if (name == "synth")
            return cli::runSynth(sub);
        if (name == "gt")
            return cli::runGt(sub);
        if (name == "metrics")
            return cli::runMetrics(sub);
        if (name == "review")
            return cli::runReview(sub);
        if (name == "export-dataset")
            return cli::runExportDataset(sub);
        if (name == "batch-gt")
            return cli::runBatchGt(sub);
        if (name == "merge")
            return cli::runMerge(sub);
        if (name == "train" || name == "predict" || name == "eval")
            return runModelProgram(argc, argv);
        std::cerr << "tofmpi: unknown command '" << name << "'\n\n" << kUsage;
        return int(ErrorCode::Usage);
    } catch (const Error& e) {
        std::cerr << "error: " << e.what() << "\n";
        return int(e.code());
    } catch (const std::bad_alloc&) {
        std::cerr << "error: out of memory\n";
        return int(ErrorCode::Internal);
    } catch (const std::exception& e) {
        std::cerr << "internal error: " << e.what() << "\n";
        return int(ErrorCode::Internal);
    }
}
