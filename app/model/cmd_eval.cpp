// tofmpi eval: a correction model on held-out synthetic frames (against the exact geometry) or
// on a dataset's test split (against its ground truth); per-frame CSV and JSON, histograms.

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "batch/batch_run.h"
#include "model_options.h"

#include "common/error.h"
#include "common/files.h"
#include "metrics/histogram_plot.h"
#include "model/compare.h"
#include "model/evaluate.h"
#include "model/model_file.h"
#include "review/model_scan.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace tofmpi::cli {

namespace {

std::string csvNumber(double v)
{
    if (!std::isfinite(v))
        return {};
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", v);
    return buf;
}

std::string csvText(const std::string& s)
{
    std::string out = "\"";
    for (char c : s)
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

/// The frames of every model: with several models each row starts with the model's file.
void writeFramesCsv(const std::string& path, const std::vector<EvaluationReport>& reports,
                    const std::vector<std::string>& names)
{
    std::ostringstream out;
    const bool several = reports.size() > 1;
    if (several)
        out << "model,";
    out << "index,name,pixels,raw_rms_mm,ground_truth_rms_mm,corrected_rms_mm,physical_ground_truth_rms_mm,"
           "raw_wall_rms_mm,corrected_wall_rms_mm,raw_all_rms_mm,corrected_all_rms_mm,"
           "raw_cg,ground_truth_cg,corrected_cg,inference_ms,error\n";
    for (std::size_t k = 0; k < reports.size(); ++k)
    for (const FrameEvaluation& e : reports[k].frames)
        out << (several ? csvText(names[k]) + "," : std::string()) << e.index << ',' << csvText(e.name) << ',' << e.pixels << ',' << csvNumber(e.rawRmsMm) << ','
            << csvNumber(e.groundTruthRmsMm) << ',' << csvNumber(e.correctedRmsMm) << ','
            << csvNumber(e.physicalGroundTruthRmsMm) << ',' << csvNumber(e.rawWallRmsMm) << ','
            << csvNumber(e.correctedWallRmsMm) << ',' << csvNumber(e.rawAllRmsMm)
            << ',' << csvNumber(e.correctedAllRmsMm) << ',' << csvNumber(e.rawCg) << ','
            << csvNumber(e.groundTruthCg) << ',' << csvNumber(e.correctedCg) << ',' << csvNumber(e.inferenceMs)
            << ',' << (e.error.empty() ? std::string() : csvText(e.error)) << '\n';
    const std::string s = out.str();
    writeFileAtomically(path, QByteArray(s.data(), qsizetype(s.size())));
}

void writeComparisonCsv(const std::string& path, const std::vector<PairedComparison>& pairs)
{
    std::ostringstream out;
    out << "model_a,model_b,frames,wins_a,wins_b,ties,mean_corrected_rms_a_mm,mean_corrected_rms_b_mm,"
           "mean_difference_mm,ci95_low_mm,ci95_high_mm\n";
    for (const PairedComparison& c : pairs)
        out << csvText(c.a) << ',' << csvText(c.b) << ',' << c.frames << ',' << c.winsA << ',' << c.winsB << ','
            << c.ties << ',' << csvNumber(c.meanA) << ',' << csvNumber(c.meanB) << ',' << csvNumber(c.meanDifferenceMm)
            << ',' << csvNumber(c.ciLowMm) << ',' << csvNumber(c.ciHighMm) << '\n';
    const std::string s = out.str();
    writeFileAtomically(path, QByteArray(s.data(), qsizetype(s.size())));
}

/// Warns when synthetic evaluation frames are the model's own training frames.
bool overlapsTraining(const CorrectionModel& m, const EvalParams& p)
{
    const QJsonObject data = m.info().training.value("dataset").toObject();
    return p.synthetic > 0 && data.value("source").toString() == "synthetic" &&
           data.value("seed").toString() == QString::number(p.seed) && data.value("width").toInt() == p.width &&
           data.value("height").toInt() == p.height &&
           data.value("mpi_model").toString("heuristic") == QLatin1String(mpiModelName(p.mpiModel));
}

} // namespace

int runEvalReview(const Args& a, std::vector<CorrectionModel>& models, const std::vector<std::string>& names,
                  const std::vector<std::string>& fingerprints);

int runEval(const std::vector<std::string>& argv)
{
    Args a("tofmpi eval",
           "Evaluates a correction model on frames it was not trained on. With --synthetic N it renders\n"
           "N synthetic frames from --seed (another seed than the training's) and measures the floor's\n"
           "RMS error against the exact geometry for the raw depth, the engine's ground truth and the\n"
           "correction. With --dataset DIR it uses the test split of a reference-layout dataset and\n"
           "measures raw and corrected against the ground truth. Both report the curvature gradient\n"
           "of raw, ground truth and corrected, with histograms, measured on one pixel set: the\n"
           "ground truth's floor (the engine's floor pixels, or the dataset ground truth's rectified\n"
           "plane), each in its least-squares plane. Given --model more than once, every model runs on\n"
           "the same frames and each pair is compared frame by frame: the wins of each (a tie within\n"
           "0.01 mm) and the mean difference of their corrected floor RMS with a bootstrap 95 %\n"
           "interval (10000 resamples of the frames); the JSON then holds \"models\" and \"comparisons\",\n"
           "eval.csv a model column, and --out adds comparison.csv.\n"
           "With --review FILE it measures each model on a reviewed recording instead: per frame, the\n"
           "RMS of the correction against the frame's ground truth (made with the frame's parameters in\n"
           "its review project) on the floor, beside the raw depth's, and over every pixel. They are\n"
           "kept in the project (the studio's Model column); frames measured before with the same model\n"
           "file and parameters are not measured again (--rescan: all).");
    addModelOptions(a);
    a.option("synthetic", "N", "evaluate on N synthetic frames")
        .option("size", "WxH", "size of the synthetic frames", "320x240")
        .option("seed", "S", "seed of the synthetic scenes (the training's default is 1)", "1000")
        .option("mpi-model", "heuristic|physical", "multipath of the synthetic frames (see tofmpi train)", "heuristic")
        .option("dataset", "DIR", "evaluate on DIR/combined_ddd/test against DIR/depth_gt/test")
        .option("bins", "N", "histogram bins over [0, 1]", "10")
        .option("region", "floor|largest-plane", "pixels of the curvature gradient: the ground truth's floor, or "
                "each image's largest plane", "floor")
        .option("metric", "least-squares|reference", "plane of the curvature gradient's coordinates (see metrics)",
                "least-squares")
        .option("out", "DIR", "write eval.csv, eval.json and cg_histogram.{csv,svg,png} there")
        .option("review", "FILE", "measure on the frames of this reviewed recording (see above)")
        .option("project", "PROJECT", "with --review: its review project (default FILE.tofmpi.json)")
        .option("frames", "A-B", "with --review: the frames (N, A-B, A-, -B or all)", "all")
        .flag("rescan", "with --review: measure every frame again")
        .flag("json", "print the report as JSON")
        .flag("quiet", "no progress");
    addOpenOptions(a);
    a.epilog(exitCodesHelp());
    if (!a.parse(argv))
        return 0;
    if (!a.has("model"))
        throwUsageError("tofmpi eval: --model MODEL is required");
    if (a.has("review")) {
        // The files hashed before they are loaded (a file rewritten meanwhile is not mistaken for them).
        std::vector<std::string> fingerprints;
        for (const std::string& name : a.all("model"))
            fingerprints.push_back(modelFingerprint(name));
        std::vector<CorrectionModel> models = loadModelOptions(a);
        return runEvalReview(a, models, a.all("model"), fingerprints);
    }
    for (const char* option : {"project", "frames", "rescan"})
        if (a.has(option))
            throwUsageError(std::string("tofmpi eval: --") + option + " goes with --review");
    EvalParams p;
    if (a.has("synthetic"))
        p.synthetic = int(a.integer("synthetic", 1, 1000000));
    if (a.has("dataset"))
        p.dataset = a.str("dataset");
    parseSizeOption(a, p.width, p.height);
    p.seed = std::uint64_t(a.integer("seed", 0, (1ll << 62)));
    p.mpiModel = parseMpiModel(a.str("mpi-model"));
    p.bins = int(a.integer("bins", 1, 1000));
    setMetricOptions(p.curvature, a.str("metric"), a.str("region"), a.has("region"), "tofmpi eval");
    p.validate();
    const std::string outDir = a.has("out") ? a.str("out") : std::string();
    if (!outDir.empty())
        ensureDirectory(outDir);
    std::vector<CorrectionModel> models = loadModelOptions(a);
    const std::vector<std::string> names = a.all("model");
    const bool quiet = a.has("quiet");
    std::vector<CorrectionModel*> pointers;
    std::vector<bool> overlaps;
    for (std::size_t k = 0; k < models.size(); ++k) {
        pointers.push_back(&models[k]);
        overlaps.push_back(overlapsTraining(models[k], p));
        if (overlaps.back())
            std::cerr << "warning: " << names[k] << ": seed " << p.seed
                      << " and this size are the model's training frames; pass another --seed to hold frames out\n";
    }
    // Every synthetic frame is made and its ground truths computed once (a dataset pair read once);
    // each model runs on it.
    ProgressMeter meter(models.size() > 1 ? "eval of " + std::to_string(models.size()) + " models" : std::string("eval"),
                        quiet);
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<EvaluationReport> reports = evaluateModels(pointers, p, [&](int done, int total) {
        meter.update(done, total, 0, 0, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    });
    meter.finish();
    std::vector<QJsonObject> jsons;
    int failed = 0;
    for (std::size_t k = 0; k < models.size(); ++k) {
        const EvaluationReport& r = reports[k];
        for (const FrameEvaluation& e : r.frames)
            if (!e.error.empty())
                std::cerr << "error: " << (models.size() > 1 ? names[k] + ": " : std::string()) << "frame " << e.index
                          << ": " << e.error << "\n";
        QJsonObject json = r.toJson();
        json["model_file"] = QString::fromStdString(names[k]);
        json["overlaps_training"] = bool(overlaps[k]);
        json["device"] = QString::fromStdString(models[k].device().str());
        jsons.push_back(json);
        failed = std::max(failed, r.failed);
    }
    // Every pair, compared on the frames both measured.
    std::vector<PairedComparison> pairs;
    for (std::size_t i = 0; i < reports.size(); ++i)
        for (std::size_t j = i + 1; j < reports.size(); ++j)
            pairs.push_back(comparePaired(reports[i], reports[j], names[i], names[j], 10000, p.seed));
    QJsonObject json;
    if (reports.size() == 1) {
        json = jsons[0];
    } else {
        QJsonArray list, cmp;
        for (const QJsonObject& o : jsons)
            list.append(o);
        for (const PairedComparison& c : pairs)
            cmp.append(c.toJson());
        json["models"] = list;
        json["comparisons"] = cmp;
    }
    std::vector<HistogramSeries> series = {{"raw", reports[0].rawCg, seriesColor(0)},
                                           {"ground truth", reports[0].groundTruthCg, seriesColor(1)}};
    for (std::size_t k = 0; k < reports.size(); ++k)
        series.push_back({reports.size() == 1 ? std::string("corrected") : "corrected: " + names[k],
                          reports[k].correctedCg, seriesColor(int(k) + 2)});
    if (!outDir.empty()) {
        const QDir dir(QString::fromStdString(outDir));
        const auto file = [&dir](const char* name) { return dir.filePath(QString::fromLatin1(name)).toStdString(); };
        writeFramesCsv(file("eval.csv"), reports, names);
        if (!pairs.empty())
            writeComparisonCsv(file("comparison.csv"), pairs);
        writeFileAtomically(file("eval.json"), QJsonDocument(json).toJson(QJsonDocument::Indented));
        writeHistogramCsv(file("cg_histogram.csv"), series);
        const std::string title = "Curvature gradient: " + reports[0].source;
        writeHistogramSvg(file("cg_histogram.svg"), title, series);
        writeHistogramPng(file("cg_histogram.png"), title, series);
    }
    if (a.has("json")) {
        std::cout << QJsonDocument(json).toJson(QJsonDocument::Indented).constData();
    } else {
        for (std::size_t k = 0; k < reports.size(); ++k) {
            const EvaluationReport& r = reports[k];
            std::printf("%s, model %s%s\n", r.source.c_str(), r.model.c_str(),
                        reports.size() > 1 ? (" (" + names[k] + ")").c_str() : "");
            std::printf("RMS against the %s, mean over %d frames:\n", r.reference.c_str(),
                        int(r.frames.size()) - r.failed);
            std::printf("  raw          %8.3f mm\n", r.meanRawRmsMm);
            if (std::isfinite(r.meanGroundTruthRmsMm))
                std::printf("  ground truth %8.3f mm (robust mode)\n", r.meanGroundTruthRmsMm);
            if (std::isfinite(r.meanPhysicalGroundTruthRmsMm))
                std::printf("  ground truth %8.3f mm (physical mode)\n", r.meanPhysicalGroundTruthRmsMm);
            std::printf("  corrected    %8.3f mm  (%+.1f %% vs raw)\n", r.meanCorrectedRmsMm, -100.0 * r.reduction);
            if (std::isfinite(r.meanRawWallRmsMm))
                std::printf("walls: raw %.3f mm, corrected %.3f mm\n", r.meanRawWallRmsMm, r.meanCorrectedWallRmsMm);
            std::printf("curvature gradient mean (std): raw %.4f (%.4f), ground truth %.4f (%.4f), corrected %.4f (%.4f)\n",
                        r.rawCg.mean, r.rawCg.stddev, r.groundTruthCg.mean, r.groundTruthCg.stddev, r.correctedCg.mean,
                        r.correctedCg.stddev);
            std::printf("inference %.1f ms a frame; %d frame(s) failed\n", r.meanInferenceMs, r.failed);
        }
        for (const PairedComparison& c : pairs)
            std::printf("%s vs %s on %d frames: wins %d : %d (%d ties within %.2f mm); corrected RMS %.3f vs %.3f mm, "
                        "mean difference %+.3f mm, bootstrap 95%% interval [%+.3f, %+.3f]\n",
                        c.a.c_str(), c.b.c_str(), c.frames, c.winsA, c.winsB, c.ties, PairedComparison::kTieMm, c.meanA,
                        c.meanB, c.meanDifferenceMm, c.ciLowMm, c.ciHighMm);
    }
    return failed ? kExitSomeItemsFailed : 0;
}

} // namespace tofmpi::cli
