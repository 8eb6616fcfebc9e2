#include "support/test_support.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>

#include <opencv2/core.hpp>

namespace tofmpi::test {

QString sharedDir()
{
    const QString env = qEnvironmentVariable("TOFMPI_SHARED");
    const QString dir = env.isEmpty() ? QString::fromLatin1(TOFMPI_SHARED_DIR) : env;
    return QFileInfo(dir).isDir() ? QDir(dir).absolutePath() : QString();
}

std::string sharedPath(const QString& relative)
{
    const QString env = qEnvironmentVariable("TOFMPI_SHARED");
    const QString dir = env.isEmpty() ? QString::fromLatin1(TOFMPI_SHARED_DIR) : env;
    return QDir(dir).filePath(relative).toStdString();
}

QByteArray readBytes(const std::string& path)
{
    QFile f(QString::fromStdString(path));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

void writeBytes(const std::string& path, const QByteArray& bytes)
{
    QFile f(QString::fromStdString(path));
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
        qFatal("cannot write test file %s", path.c_str());
}

QString buildDir() { return QString::fromLatin1(TOFMPI_BUILD_DIR); }

QStringList filesUnder(const QString& dir)
{
    QStringList out;
    QDirIterator it(dir, QDir::Files | QDir::Hidden, QDirIterator::Subdirectories);
    while (it.hasNext())
        out << QDir(dir).relativeFilePath(it.next());
    out.sort();
    return out;
}

std::string errorOf(const std::function<void()>& f, ErrorCode* code)
{
    try {
        f();
    } catch (const Error& e) {
        if (code)
            *code = e.code();
        return e.what();
    }
    return {};
}

double maxDiff(const cv::Mat& a, const cv::Mat& b)
{
    cv::Mat fa, fb;
    a.convertTo(fa, CV_32F);
    b.convertTo(fb, CV_32F);
    return cv::norm(fa.reshape(1), fb.reshape(1), cv::NORM_INF);
}

bool anyContainsAll(const std::vector<std::string>& texts, const std::vector<std::string>& parts)
{
    for (const auto& t : texts) {
        bool all = true;
        for (const auto& p : parts)
            all = all && t.find(p) != std::string::npos;
        if (all)
            return true;
    }
    return false;
}

} // namespace tofmpi::test
