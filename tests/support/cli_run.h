#pragma once
// Runs the tofmpi command line (TOFMPI_CLI, which tests/CMakeLists.txt defines for every test
// target) and collects its exit code and output.

#include <QProcess>
#include <QString>
#include <QStringList>

namespace tofmpi::test {

struct CliRun {
    int code = -1; ///< -1: it crashed or did not finish in time
    QString out, err;
};

inline CliRun runTofmpi(const QStringList& args, int timeoutMs = 300000, const QString& workingDir = {})
{
    QProcess p;
    if (!workingDir.isEmpty())
        p.setWorkingDirectory(workingDir);
    p.start(TOFMPI_CLI, args);
    if (!p.waitForFinished(timeoutMs))
        return {};
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

} // namespace tofmpi::test
