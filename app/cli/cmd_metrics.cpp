#include "cli/commands.h"

#include "common/error.h"
#include "common/frame_range.h"
#include "groundtruth/groundtruth.h"
#include "metrics/curvature.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <cstdio>
#include <iostream>

namespace tofmpi::cli {

int runMetrics(const std::vector<std::string>& argv)
{
    Args a("tofmpi metrics",
           "Curvature gradient (the paper's equation 5) of the largest plane per frame, for the raw\n"
           "depth and its ground truth, with histograms over [0, 1].");
    a.positional("FILE", "recording file, PNG folder or PCD file")
        .option("frames", "A-B", "frames: N, A-B, A-, -B or all", "all")
        .option("bins", "N", "histogram bins over [0, 1]", "10")
        .option("metric-threshold", "FRACTION", "largest-plane RANSAC distance / median depth", "0.02")
        .option("metric-seed", "S", "seed of the largest-plane RANSAC", "1")
        .flag("no-gt", "raw frames only (no ground truth)")
        .flag("json", "print JSON")
        .flag("csv", "print CSV (one line per frame)");
    addGroundTruthOptions(a);
    addOpenOptions(a);
    a.epilog("Frames whose ground truth or metric fails are reported on stderr and left out of the\n"
             "histograms; the exit code is then 3.\n" +
             exitCodesHelp());
    if (!a.parse(argv))
        return 0;
    if (a.has("json") && a.has("csv"))
        throwUsageError("tofmpi metrics: give --json or --csv, not both");
    GroundTruthParams gtParams = groundTruthParamsFrom(a);
    CurvatureParams mp;
    mp.thresholdRelative = a.real("metric-threshold");
    mp.seed = std::uint64_t(a.integer("metric-seed", 0, (1ll << 62)));
    mp.validate();
    const int bins = int(a.integer("bins", 1, 1000));
    const auto rec = openForCli(a.positionalValue("FILE"), a);
    if (!a.has("no-gt"))
        resolveRecordingAxis(gtParams, *rec);
    const FrameRange range = parseFrameRange(a.str("frames"), rec->frameCount());
    const bool withGt = !a.has("no-gt");

    QJsonArray frames;
    std::vector<double> rawValues, gtValues;
    int failures = 0;
    if (a.has("csv"))
        std::printf("frame,raw_cg,raw_robust_cg,raw_plane_rms_mm,raw_inliers%s\n",
                    withGt ? ",gt_cg,gt_robust_cg,gt_plane_rms_mm,gt_inliers" : "");
    for (int i = range.first; i <= range.last; ++i) {
        QJsonObject fo;
        fo["index"] = i;
        try {
            const Frame frame = rec->readFrame(i);
            const CurvatureResult raw = curvatureGradient(frame, mp);
            fo["curvature_gradient"] = raw.curvatureGradient;
            fo["raw"] = curvatureToJson(raw);
            rawValues.push_back(raw.curvatureGradient);
            CurvatureResult gt;
            if (withGt) {
                const GroundTruthResult g = computeGroundTruth(frame, gtParams);
                gt = curvatureGradient(g.depth, frame.camera, mp,
                                       rec->info().path + ": ground truth of frame " + std::to_string(i));
                fo["gt"] = curvatureToJson(gt);
                gtValues.push_back(gt.curvatureGradient);
            }
            if (a.has("csv")) {
                std::printf("%d,%.6f,%.6f,%.4f,%zu", i, raw.curvatureGradient, raw.robustGradient,
                            raw.planeRms * 1e3, raw.inliers);
                if (withGt)
                    std::printf(",%.6f,%.6f,%.4f,%zu", gt.curvatureGradient, gt.robustGradient,
                                gt.planeRms * 1e3, gt.inliers);
                std::printf("\n");
            } else if (!a.has("json")) {
                std::printf("frame %5d  raw cg %.4f (robust %.4f, rms %.2f mm)", i, raw.curvatureGradient,
                            raw.robustGradient, raw.planeRms * 1e3);
                if (withGt)
                    std::printf("   gt cg %.4f (robust %.4f, rms %.2f mm)", gt.curvatureGradient,
                                gt.robustGradient, gt.planeRms * 1e3);
                std::printf("\n");
            }
        } catch (const Error& e) {
            if (e.code() != ErrorCode::InvalidInput)
                throw;
            ++failures;
            fo["error"] = QString::fromStdString(e.what());
            std::cerr << "error: " << e.what() << " (frame skipped)\n";
        }
        frames.append(fo);
    }
    const Histogram hr = histogram(rawValues, bins);
    const Histogram hg = histogram(gtValues, bins);
    if (a.has("json")) {
        QJsonObject o;
        o["file"] = QString::fromStdString(rec->info().path);
        o["frames"] = frames;
        o["failed_frames"] = failures;
        QJsonObject h;
        h["raw"] = histogramToJson(hr);
        if (withGt)
            h["gt"] = histogramToJson(hg);
        o["histograms"] = h;
        o["metric_threshold_relative"] = mp.thresholdRelative;
        if (withGt)
            o["gt_params"] = paramsToJson(gtParams);
        std::cout << QJsonDocument(o).toJson(QJsonDocument::Indented).toStdString();
    } else if (!a.has("csv")) {
        auto show = [&](const char* name, const Histogram& h) {
            std::printf("%s: %zu planes, mean %.4f, std %.4f, histogram", name, h.n, h.mean, h.stddev);
            for (auto c : h.counts)
                std::printf(" %zu", c);
            std::printf("\n");
        };
        show("raw", hr);
        if (withGt)
            show("gt ", hg);
    }
    return failures ? int(ErrorCode::InvalidInput) : 0;
}

} // namespace tofmpi::cli
