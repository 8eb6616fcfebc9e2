#include "batch/gt_cache.h"

#include "tofmpi/version.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <cstring>

namespace tofmpi {

std::string gtCacheFolder(const std::string& projectPath)
{
    QString p = QString::fromStdString(projectPath);
    if (p.endsWith(QLatin1String(".tofmpi.json")))
        p.chop(int(QStringLiteral(".tofmpi.json").size()));
    return (p + QStringLiteral(".gt")).toStdString();
}

std::string gtCacheFile(const std::string& projectPath, const std::string& recordingHash, int frame,
                        const GroundTruthParams& params)
{
    QCryptographicHash h(QCryptographicHash::Sha256);
    h.addData(QByteArray::fromStdString(recordingHash));
    h.addData(QByteArray::number(frame));
    h.addData(QJsonDocument(paramsToJson(params)).toJson(QJsonDocument::Compact));
    h.addData(QByteArrayLiteral(TOFMPI_VERSION));
    char name[64];
    std::snprintf(name, sizeof name, "%05d-%s.png", frame, h.result().toHex().left(16).constData());
    return QDir(QString::fromStdString(gtCacheFolder(projectPath))).filePath(QString::fromLatin1(name)).toStdString();
}

bool readGtCache(const std::string& file, int width, int height, QByteArray& png, cv::Mat* depth)
{
    QFile f(QString::fromStdString(file));
    if (!f.open(QIODevice::ReadOnly) || f.size() > (std::int64_t(64) << 20) || f.size() < 57)
        return false;
    png = f.readAll();
    const auto* b = reinterpret_cast<const unsigned char*>(png.constData());
    auto be32 = [&](int at) { return (std::uint32_t(b[at]) << 24) | (b[at + 1] << 16) | (b[at + 2] << 8) | b[at + 3]; };
    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    static const unsigned char iend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
    if (std::memcmp(b, signature, 8) != 0 || std::memcmp(b + 12, "IHDR", 4) != 0 ||
        be32(16) != std::uint32_t(width) || be32(20) != std::uint32_t(height) || b[24] != 16 || b[25] != 0 ||
        std::memcmp(b + png.size() - 12, iend, 12) != 0)
        return false;
    if (!depth)
        return true;
    const cv::Mat buf(1, int(png.size()), CV_8UC1, png.data());
    try {
        *depth = cv::imdecode(buf, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception&) {
        return false;
    }
    return !depth->empty() && depth->type() == CV_16UC1 && depth->cols == width && depth->rows == height;
}

} // namespace tofmpi
