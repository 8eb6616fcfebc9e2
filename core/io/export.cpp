#include "io/export.h"

#include "common/error.h"
#include "common/files.h"
#include "geometry/sidecar.h"
#include "io/cloud_files.h"
#include "io/pcd.h"

#include <QDir>

#include <cstdio>
#include <cstring>

namespace tofmpi {

ExportFormat parseExportFormat(const std::string& name)
{
    if (name == "png16" || name == "png")
        return ExportFormat::Png16;
    if (name == "pcd")
        return ExportFormat::Pcd;
    if (name == "ply")
        return ExportFormat::Ply;
    if (name == "npy")
        return ExportFormat::Npy;
    throwUsageError("unknown export format '" + name + "' (expected png16, pcd, ply or npy)");
}

std::string exportFormatName(ExportFormat f)
{
    switch (f) {
    case ExportFormat::Png16: return "png16";
    case ExportFormat::Pcd: return "pcd";
    case ExportFormat::Ply: return "ply";
    case ExportFormat::Npy: return "npy";
    }
    return "png16";
}

ExportResult exportFrames(const Recording& rec, const ExportParams& p,
                          const std::function<void(int, int)>& progress)
{
    if (p.outDir.empty())
        throwUsageError("no output folder given");
    if (p.frames.first < 0 || p.frames.last >= rec.frameCount() || p.frames.first > p.frames.last)
        throwUsageError("frame range " + std::to_string(p.frames.first) + "-" +
                        std::to_string(p.frames.last) + " is outside the recording's " +
                        std::to_string(rec.frameCount()) + " frames");
    ensureDirectory(p.outDir);
    const QDir dir(QString::fromStdString(p.outDir));
    ExportResult result;
    const int total = p.frames.count();
    for (int i = p.frames.first; i <= p.frames.last; ++i) {
        const Frame f = rec.readFrame(i);
        char stem[32];
        std::snprintf(stem, sizeof stem, "frame_%05d", i);
        auto path = [&](const char* suffix) {
            return dir.filePath(QString::fromLatin1(stem) + QLatin1String(suffix)).toStdString();
        };
        switch (p.format) {
        case ExportFormat::Png16:
            result.files.push_back(path(".png"));
            writeDepthPng(result.files.back(), f.depth);
            break;
        case ExportFormat::Pcd:
            result.files.push_back(path(".pcd"));
            writePcd(result.files.back(), frameCloud(f));
            break;
        case ExportFormat::Ply:
            result.files.push_back(path(".ply"));
            writePly(result.files.back(), frameCloud(f));
            break;
        case ExportFormat::Npy: {
            result.files.push_back(path("_depth.npy"));
            writeNpy(result.files.back(), f.depth);
            const PointCloud c = frameCloud(f);
            cv::Mat xyz(c.height, c.width, CV_32FC3);
            std::memcpy(xyz.data, c.points.data(), c.points.size() * 12);
            result.files.push_back(path("_xyz.npy"));
            writeNpy(result.files.back(), xyz);
            break;
        }
        }
        ++result.framesWritten;
        if (progress)
            progress(result.framesWritten, total);
    }
    result.files.push_back(dir.filePath("camera.json").toStdString());
    writeCameraJson(result.files.back(), rec.info().camera);
    return result;
}

} // namespace tofmpi
