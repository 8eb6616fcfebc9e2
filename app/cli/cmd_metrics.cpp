#include "cli/commands.h"

#include "common/error.h"
#include "common/frame_range.h"
#include "groundtruth/groundtruth.h"
#include "metrics/curvature.h"
#include "common/files.h"
#include "metrics/frame_curvature.h"
#include "metrics/histogram_plot.h"
#include "review/project.h"

#include <QDir>

#include <opencv2/core.hpp>


#include <QJsonArray>
#include <QJsonDocument>

#include <cstdio>
#include <optional>
#include <iostream>

namespace tofmpi::cli {

int runMetrics(const std::vector<std::string>& argv)
{
    Args a("tofmpi metrics",
           "Curvature gradient (the paper's equation 5) per frame, of the raw depth and its ground\n"
           "truth, with histograms over [0, 1]. By default both are measured on the ground truth's\n"
           "floor pixels, each in its least-squares plane (one pixel set, no random draw).");
    a.positional("FILE", "recording file, PNG folder or PCD file")
        .option("frames", "A-B", "frames: N, A-B, A-, -B or all", "all")
        .option("bins", "N", "histogram bins over [0, 1]", "10")
        .option("region", "floor|largest-plane",
                "pixels measured: the ground truth's floor (the same pixels in raw and ground truth), or "
                "each image's largest plane (clouds without a floor)",
                "floor")
        .option("metric", "least-squares|reference",
                "plane of the metric's coordinates: least squares (a function of the surface), or the reference "
                "code's point2plane.py (Open3D-style RANSAC, its normalisation bug; largest plane)",
                "least-squares")
        .option("metric-threshold", "FRACTION", "largest-plane inlier distance / median depth", "0.02")
        .option("metric-seed", "S", "seed of the largest-plane RANSAC (the least-squares plane does not depend on it)", "1")
        .flag("no-gt", "do not report the ground truth's metric (its floor is still the floor region)")
        .option("compare-mode", "robust|plain|reference|physical",
                "also the ground truth of this mode (the other parameters the same); the floor region is then the "
                "floor both rectified")
        .option("out", "DIR", "write cg_histogram.csv, .svg and .png of the series there")
        .flag("json", "print JSON")
        .flag("csv", "print CSV (one line per frame)");
    addGroundTruthOptions(a);
    addOpenOptions(a);
    a.epilog("The ground truth of a frame is computed with its parameters in the recording's review project\n"
             "when it has one and no ground-truth option is given, else with the options.\n"
             "Frames whose ground truth or metric fails are reported on stderr and left out of the\n"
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
    setMetricOptions(mp, a.str("metric"), a.str("region"), a.has("region"), "tofmpi metrics");
    mp.validate();
    const bool floorRegion = mp.region == MetricRegion::Floor;
    const int bins = int(a.integer("bins", 1, 1000));
    const auto rec = openForCli(a.positionalValue("FILE"), a);
    const bool withGt = !a.has("no-gt");
    const bool needGt = withGt || floorRegion;
    std::optional<GtMode> compareMode;
    if (a.has("compare-mode")) {
        if (!withGt)
            throwUsageError("tofmpi metrics: --compare-mode compares ground truths; it cannot go with --no-gt");
        compareMode = parseGtMode(a.str("compare-mode"));
    }
    const std::string outDir = a.has("out") ? a.str("out") : std::string();
    if (!outDir.empty())
        ensureDirectory(outDir);
    // The frames' own parameters from the review project, unless the command line gives some.
    std::optional<ReviewProject> project;
    if (needGt && !groundTruthOptionsGiven(a)) {
        std::string mismatch;
        project = matchingReviewProject(*rec, &mismatch);
        if (project)
            std::fprintf(stderr, "ground-truth parameters of each frame from its review project %s\n",
                         project->path().c_str());
        else if (!mismatch.empty())
            std::fprintf(stderr, "warning: %s; the options' parameters are used\n", mismatch.c_str());
    }
    if (needGt && !project)
        resolveRecordingAxis(gtParams, *rec);
    const FrameRange range = parseFrameRange(a.str("frames"), rec->frameCount());

    QJsonArray frames;
    std::vector<double> rawValues, gtValues, compareValues;
    int failures = 0;
    if (a.has("csv"))
        std::printf("frame,raw_cg,raw_robust_cg,raw_plane_rms_mm,raw_inliers%s%s\n",
                    withGt ? ",gt_cg,gt_robust_cg,gt_plane_rms_mm,gt_inliers" : "",
                    compareMode ? ",compare_cg,compare_robust_cg,compare_plane_rms_mm,compare_inliers" : "");
    for (int i = range.first; i <= range.last; ++i) {
        QJsonObject fo;
        fo["index"] = i;
        try {
            const Frame frame = rec->readFrame(i);
            std::optional<GroundTruthResult> g;
            if (needGt) {
                const GroundTruthParams fp = project ? project->paramsFor(i) : gtParams;
                if (project)
                    fo["gt_params"] = paramsToJson(fp);
                try {
                    g = computeGroundTruth(frame, fp);
                } catch (const Error& e) {
                    if (e.code() != ErrorCode::InvalidInput || !floorRegion)
                        throw;
                    throwInputError(e.what(), "the metric's floor region needs a ground truth; use --region "
                                              "largest-plane for a cloud without a floor");
                }
            }
            // The compared mode's ground truth is measured as a third image on the same pixels.
            cv::Mat compared;
            if (compareMode) {
                GroundTruthParams cp = project ? project->paramsFor(i) : gtParams;
                setGtMode(cp, *compareMode);
                const GroundTruthResult other = computeGroundTruth(frame, cp);
                other.depth.convertTo(compared, CV_32F);
                // One pixel set: the floor both ground truths rectified.
                if (g)
                    cv::bitwise_and(g->floorMask, other.floorMask, g->floorMask);
            }
            const FrameCurvature fc = frameCurvature(frame, g ? &*g : nullptr, compareMode ? &compared : nullptr, mp);
            const CurvatureResult& raw = fc.raw;
            const CurvatureResult& gt = fc.groundTruth;
            fo["curvature_gradient"] = raw.curvatureGradient;
            fo["raw"] = curvatureToJson(raw);
            rawValues.push_back(raw.curvatureGradient);
            if (withGt) {
                fo["gt"] = curvatureToJson(gt);
                gtValues.push_back(gt.curvatureGradient);
            }
            if (compareMode) {
                fo["compare"] = curvatureToJson(fc.corrected);
                compareValues.push_back(fc.corrected.curvatureGradient);
            }
            if (!raw.converged || (withGt && !gt.converged))
                std::fprintf(stderr, "warning: frame %d: the metric's plane did not settle in %d rounds\n", i,
                             mp.maxRefineRounds);
            if (a.has("csv")) {
                std::printf("%d,%.6f,%.6f,%.4f,%zu", i, raw.curvatureGradient, raw.robustGradient,
                            raw.planeRms * 1e3, raw.inliers);
                if (withGt)
                    std::printf(",%.6f,%.6f,%.4f,%zu", gt.curvatureGradient, gt.robustGradient,
                                gt.planeRms * 1e3, gt.inliers);
                if (compareMode)
                    std::printf(",%.6f,%.6f,%.4f,%zu", fc.corrected.curvatureGradient, fc.corrected.robustGradient,
                                fc.corrected.planeRms * 1e3, fc.corrected.inliers);
                std::printf("\n");
            } else if (!a.has("json")) {
                std::printf("frame %5d  raw cg %.4f (robust %.4f, rms %.2f mm)", i, raw.curvatureGradient,
                            raw.robustGradient, raw.planeRms * 1e3);
                if (withGt)
                    std::printf("   gt cg %.4f (robust %.4f, rms %.2f mm)", gt.curvatureGradient,
                                gt.robustGradient, gt.planeRms * 1e3);
                if (compareMode)
                    std::printf("   %s cg %.4f", gtModeName(*compareMode).c_str(), fc.corrected.curvatureGradient);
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
    const Histogram hc = histogram(compareValues, bins);
    const std::string gtName = "ground truth (" + gtModeName(gtParams.mode) + ")";
    const std::string compareName = compareMode ? "ground truth (" + gtModeName(*compareMode) + ")" : std::string();
    if (!outDir.empty()) {
        std::vector<HistogramSeries> series = {{"raw", hr, seriesColor(0)}};
        if (withGt)
            series.push_back({project ? std::string("ground truth") : gtName, hg, seriesColor(1)});
        if (compareMode)
            series.push_back({compareName, hc, seriesColor(2)});
        const QDir dir(QString::fromStdString(outDir));
        const auto file = [&dir](const char* name) { return dir.filePath(QString::fromLatin1(name)).toStdString(); };
        const std::string title = "Curvature gradient: " + rec->info().path;
        writeHistogramCsv(file("cg_histogram.csv"), series);
        writeHistogramSvg(file("cg_histogram.svg"), title, series);
        writeHistogramPng(file("cg_histogram.png"), title, series);
    }
    if (a.has("json")) {
        QJsonObject o;
        o["file"] = QString::fromStdString(rec->info().path);
        o["frames"] = frames;
        o["failed_frames"] = failures;
        QJsonObject h;
        h["raw"] = histogramToJson(hr);
        if (withGt)
            h["gt"] = histogramToJson(hg);
        if (compareMode) {
            h["compare"] = histogramToJson(hc);
            o["compare_mode"] = QString::fromStdString(gtModeName(*compareMode));
        }
        o["histograms"] = h;
        o["metric_threshold_relative"] = mp.thresholdRelative;
        o["metric"] = curvatureDefinitionToJson(mp);
        o["gt_params_source"] = project ? "review project" : "options";
        if (needGt && !project)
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
        if (compareMode)
            show(gtModeName(*compareMode).c_str(), hc);
    }
    return failures ? int(ErrorCode::InvalidInput) : 0;
}

} // namespace tofmpi::cli
