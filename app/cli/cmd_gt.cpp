#include "cli/commands.h"

#include "common/error.h"
#include "common/files.h"
#include "groundtruth/groundtruth.h"
#include "io/cloud_files.h"

#include <QDir>
#include <QJsonDocument>

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <iostream>

namespace tofmpi::cli {

namespace {
void writeMaskPng(const std::string& file, const cv::Mat& mask)
{
    std::vector<uchar> buf;
    if (!cv::imencode(".png", mask, buf))
        throwOutputError(file, "PNG encoding failed");
    writeFileAtomically(file, QByteArray(reinterpret_cast<const char*>(buf.data()), qsizetype(buf.size())));
}
} // namespace

int runGt(const std::vector<std::string>& argv)
{
    Args a("tofmpi gt",
           "Make the ground truth of one frame: two-stage RANSAC floor extraction, loose inliers\n"
           "moved onto the tight plane, re-projected into a 16-bit depth image.");
    a.positional("FILE", "recording file, PNG folder or PCD file")
        .option("frame", "N", "frame index", "0")
        .option("out", "DIR", "write gt_depth.png (16-bit mm), mask.png (changed pixels), gt.json")
        .flag("json", "print the result summary as JSON");
    addGroundTruthOptions(a);
    addOpenOptions(a);
    a.epilog("Presets: paper = loose 0.017 m / 20 deg, tight 0.013 m / 15 deg, robust engine;\n"
             "reference = loose 0.13 m / 20 deg, tight 0.03 m / 23 deg, 1000 iterations, the\n"
             "reference code's pipeline (PCL, independent fits, orthogonal projection).\n" +
             exitCodesHelp());
    if (!a.parse(argv))
        return 0;
    GroundTruthParams params = groundTruthParamsFrom(a);
    const auto rec = openForCli(a.positionalValue("FILE"), a);
    resolveRecordingAxis(params, *rec);
    const int n = int(a.integer("frame", 0, 1 << 30));
    const Frame frame = rec->readFrame(n);
    const GroundTruthResult r = computeGroundTruth(frame, params);
    for (const auto& w : r.warnings)
        std::cerr << "warning: frame " << n << ": " << w << "\n";
    QJsonObject summary = groundTruthSummary(r);
    summary["file"] = QString::fromStdString(rec->info().path);
    summary["frame"] = n;
    if (a.has("out")) {
        const std::string out = a.str("out");
        ensureDirectory(out);
        const QDir dir(QString::fromStdString(out));
        writeDepthPng(dir.filePath("gt_depth.png").toStdString(), r.depth);
        writeMaskPng(dir.filePath("mask.png").toStdString(), r.changed);
        writeFileAtomically(dir.filePath("gt.json").toStdString(),
                            QJsonDocument(summary).toJson(QJsonDocument::Indented));
    }
    if (a.has("json")) {
        std::cout << QJsonDocument(summary).toJson(QJsonDocument::Indented).toStdString();
        return 0;
    }
    std::printf("frame %d: floor axis %s: pitch %.1f deg, roll %.1f deg; camera %.3f m above the floor\n", n,
                r.axis.source.c_str(), r.axis.pitchDeg, r.axis.rollDeg, r.axis.floorHeightM);
    std::printf("frame %d: floor normal (%.4f %.4f %.4f) d %.4f m, %zu tight / %zu loose inliers\n", n,
                r.tight.plane.normal.x(), r.tight.plane.normal.y(), r.tight.plane.normal.z(), r.tight.plane.d,
                r.tight.inliers, r.loose.inliers);
    std::printf("  %zu pixels changed of %zu floor pixels (fill %.1f%%); floor RMS %.2f mm -> %.2f mm; %.1f ms\n",
                r.changedPixels, r.floorPixels, 100 * r.fillRate, r.floorRmsBeforeMm, r.floorRmsAfterMm, r.ms);
    return 0;
}

} // namespace tofmpi::cli
