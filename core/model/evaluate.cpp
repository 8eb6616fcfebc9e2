#include "model/evaluate.h"

#include "geometry/cloud.h"
#include "metrics/frame_curvature.h"

#include "common/error.h"
#include "geometry/camera.h"
#include "groundtruth/groundtruth.h"
#include "io/frame.h"
#include "model/inference.h"
#include "model/model_file.h"
#include "model/training.h"
#include "synth/synth.h"

#include <QJsonArray>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

namespace tofmpi {

void EvalParams::validate() const
{
    if (synthetic < 0 || synthetic > 1000000)
        throwUsageError("the number of synthetic frames must be 1..1000000");
    if ((synthetic > 0) == !dataset.empty())
        throwUsageError("evaluate on --synthetic N frames or on a --dataset DIR, one of the two");
    if (bins < 1 || bins > 1000)
        throwUsageError("--bins must be 1..1000");
    if (synthetic > 0 && (width < 32 || height < 32 || width > 4096 || height > 4096))
        throwUsageError("synthetic frames must be 32..4096 pixels wide and high");
    curvature.validate();
}

namespace {

struct Rms {
    double sum = 0;
    std::size_t n = 0;
    void add(double d) { sum += d * d, ++n; }
    double value() const { return n ? std::sqrt(sum / double(n)) : FrameEvaluation::kNone; }
};

float at(const cv::Mat& m, int v, int u)
{
    return m.type() == CV_32FC1 ? m.at<float>(v, u) : float(m.at<std::uint16_t>(v, u));
}

/// The three curvature gradients of a frame (on one pixel set, see frame_curvature.h); a frame
/// without them (no plane, too few pixels) keeps none, left out of the histograms.
template <typename Measure>
void curvaturesOf(FrameEvaluation& e, Measure&& measure)
{
    try {
        const FrameCurvature c = measure();
        e.rawCg = c.raw.curvatureGradient, e.groundTruthCg = c.groundTruth.curvatureGradient,
        e.correctedCg = c.corrected.curvatureGradient;
        e.cgPixels = c.raw.inliers;
    } catch (const Error& err) {
        if (err.code() != ErrorCode::InvalidInput)
            throw;
        e.cgError = err.what();
    }
}

template <typename Fn>
double timed(Fn&& fn)
{
    const auto t = std::chrono::steady_clock::now();
    fn();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

FrameEvaluation failedFrame(int index, const std::string& name, const Error& err)
{
    FrameEvaluation e;
    e.index = index;
    e.name = name;
    e.error = err.what();
    return e;
}

/// One synthetic frame for every model: the frame is rendered and its ground truths made once.
std::vector<FrameEvaluation> evaluateSynthetic(const std::vector<CorrectionModel*>& models, const SynthParams& scene,
                                               int index, const CurvatureParams& cp)
{
    FrameEvaluation shared;
    shared.index = index;
    shared.name = "synthetic " + std::to_string(index);
    const SyntheticFrame s = syntheticFrame(scene, index);
    const SynthFrame& sf = s.rendered;
    const Frame& frame = s.frame;
    const std::string context = "synthetic frame " + std::to_string(index);
    const GroundTruthResult gt = computeGroundTruth(frame, s.groundTruth);
    GroundTruthResult physical;
    bool withPhysical = scene.mpiModel == MpiModel::Physical;
    if (withPhysical) {
        GroundTruthParams pp = s.groundTruth;
        setGtMode(pp, GtMode::Physical);
        try {
            physical = computeGroundTruth(frame, pp);
        } catch (const Error& err) { // the frame is still measured, without the physical mode
            if (err.code() != ErrorCode::InvalidInput)
                throw;
            withPhysical = false;
            shared.physicalError = err.what();
        }
    }
    std::vector<FrameEvaluation> out;
    for (CorrectionModel* model : models) {
        FrameEvaluation e = shared;
        try {
            cv::Mat corrected;
            e.inferenceMs = timed([&] { corrected = correctFrame(*model, frame); });
            Rms raw, truth, phys, cor, wallRaw, wallCor;
            for (int v = 0; v < frame.depth.rows; ++v)
                for (int u = 0; u < frame.depth.cols; ++u) {
                    const double t = sf.trueDepthF.at<float>(v, u), r = at(frame.depth, v, u);
                    const double g = at(gt.depth, v, u), c = corrected.at<float>(v, u);
                    const std::uint16_t label = sf.labels.at<std::uint16_t>(v, u);
                    if (!(t > 0) || !(r > 0) || !(c > 0))
                        continue;
                    const bool wall = label == LabelBackWall || label == LabelLeftWall || label == LabelRightWall ||
                                      label == LabelRearWall;
                    if (wall)
                        wallRaw.add(r - t), wallCor.add(c - t);
                    if (label != LabelFloor || !(g > 0))
                        continue;
                    const double ph = withPhysical ? at(physical.depth, v, u) : 0.0;
                    if (withPhysical && !(ph > 0))
                        continue;
                    raw.add(r - t), truth.add(g - t), cor.add(c - t);
                    if (withPhysical)
                        phys.add(ph - t);
                }
            if (raw.n == 0)
                throwInputError(context, "has no valid floor pixel");
            e.pixels = raw.n;
            e.rawRmsMm = raw.value(), e.groundTruthRmsMm = truth.value(), e.correctedRmsMm = cor.value();
            e.physicalGroundTruthRmsMm = phys.value();
            e.rawWallRmsMm = wallRaw.value(), e.correctedWallRmsMm = wallCor.value();
            e.wallPixels = wallRaw.n;
            curvaturesOf(e, [&] { return frameCurvature(frame, &gt, &corrected, cp); });
        } catch (const Error& err) {
            e = failedFrame(shared.index, shared.name, err);
        }
        out.push_back(std::move(e));
    }
    return out;
}

/// A dataset pair as read, with what does not depend on a model: its clouds and its floor.
struct DatasetPair {
    cv::Mat depth, gt, ab;
    std::string abError; ///< why a depth+ab model has no AB here (empty: it has)
    std::shared_ptr<const RayTable> rays;
    PointSet rawPts, gtPts;
    cv::Mat floorMask;      ///< the ground truth's rectified plane (region Floor, least squares)
    std::string floorError; ///< why it has none
};

/// One dataset pair for one model.
FrameEvaluation evaluatePair(CorrectionModel& model, const DatasetPair& pair, const DatasetFiles& files, int index,
                             const CurvatureParams& cp)
{
    FrameEvaluation e;
    e.index = index;
    e.name = files.name;
    if (model.input() == ModelInput::DepthAb && !pair.abError.empty())
        throw Error(ErrorCode::InvalidInput, pair.abError);
    const cv::Mat& depth = pair.depth;
    cv::Mat corrected;
    e.inferenceMs = timed([&] {
        corrected = correctDepth(model, depth, model.input() == ModelInput::DepthAb ? pair.ab : cv::Mat(), files.input);
    });
    Rms changedRaw, changedCor, allRaw, allCor;
    for (int v = 0; v < depth.rows; ++v)
        for (int u = 0; u < depth.cols; ++u) {
            const double r = depth.at<std::uint16_t>(v, u), g = pair.gt.at<std::uint16_t>(v, u),
                         c = corrected.at<float>(v, u);
            if (!(r > 0) || !(g > 0))
                continue;
            allRaw.add(r - g), allCor.add(c - g);
            if (r != g)
                changedRaw.add(r - g), changedCor.add(c - g);
        }
    if (allRaw.n == 0)
        throwInputError(files.input, "has no pixel valid in both the depth and the ground truth");
    e.pixels = changedRaw.n;
    e.rawRmsMm = changedRaw.value(), e.correctedRmsMm = changedCor.value();
    e.rawAllRmsMm = allRaw.value(), e.correctedAllRmsMm = allCor.value();
    if (!pair.floorError.empty()) {
        e.cgError = pair.floorError;
        return e;
    }
    const PointSet corPts = PointSet::fromDepth(corrected, *pair.rays);
    curvaturesOf(e, [&] {
        const auto r = curvatureGradients({&pair.rawPts, &pair.gtPts, &corPts}, pair.floorMask, cp,
                                          {files.input + " raw", files.groundTruth, files.input + " corrected"});
        return FrameCurvature{r[0], r[1], r[2]};
    });
    return e;
}

/// One dataset pair for every model: read once (its AB once, when a model takes it), its clouds
/// and its floor found once.
std::vector<FrameEvaluation> evaluatePairs(const std::vector<CorrectionModel*>& models, const DatasetFiles& files,
                                           const CameraModel& camera, int index, const CurvatureParams& cp)
{
    DatasetPair pair;
    const bool needsAb = std::any_of(models.begin(), models.end(),
                                     [](const CorrectionModel* m) { return m->input() == ModelInput::DepthAb; });
    if (needsAb) {
        try {
            readDatasetPair(files, camera, pair.depth, pair.gt, &pair.ab);
        } catch (const Error& err) { // the depth models still run on it
            if (err.code() != ErrorCode::InvalidInput)
                throw;
            pair.abError = err.what();
            readDatasetPair(files, camera, pair.depth, pair.gt, nullptr);
        }
    } else {
        readDatasetPair(files, camera, pair.depth, pair.gt, nullptr);
    }
    pair.rays = rayTableFor(camera);
    pair.rawPts = PointSet::fromDepth(pair.depth, *pair.rays);
    pair.gtPts = PointSet::fromDepth(pair.gt, *pair.rays);
    // The dataset holds no floor mask: the floor is the ground truth's rectified plane, the
    // pixels within 2 mm of its largest plane (its depth is rounded to 1 mm along the ray).
    pair.floorMask = cv::Mat::zeros(pair.depth.size(), CV_8UC1);
    if (cp.region == MetricRegion::Floor && cp.definition == CurvatureDefinition::LeastSquares) {
        CurvatureParams find = cp;
        find.thresholdM = 0.002;
        std::vector<std::uint32_t> onPlane;
        try {
            curvatureGradient(pair.gtPts, find, files.groundTruth, &onPlane);
            std::uint8_t* m = pair.floorMask.ptr<std::uint8_t>(0);
            for (const std::uint32_t i : onPlane)
                m[pair.gtPts.pixel[i]] = 255;
        } catch (const Error& err) {
            if (err.code() != ErrorCode::InvalidInput)
                throw;
            pair.floorError = err.what();
        }
    }
    std::vector<FrameEvaluation> out;
    for (CorrectionModel* model : models) {
        try {
            out.push_back(evaluatePair(*model, pair, files, index, cp));
        } catch (const Error& err) {
            out.push_back(failedFrame(index, files.name, err));
        }
    }
    return out;
}

QJsonValue number(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue();
}

/// Means and histograms of a report's frames.
void summarize(EvaluationReport& r, int bins)
{
    std::vector<double> rawCg, gtCg, corCg;
    double rawSum = 0, gtSum = 0, corSum = 0, msSum = 0, physSum = 0, wallRawSum = 0, wallCorSum = 0;
    int ok = 0, withGt = 0, withPhys = 0, withWalls = 0;
    r.failed = 0;
    for (const FrameEvaluation& e : r.frames) {
        if (!e.error.empty()) {
            ++r.failed;
            continue;
        }
        rawCg.push_back(e.rawCg), gtCg.push_back(e.groundTruthCg), corCg.push_back(e.correctedCg);
        msSum += e.inferenceMs;
        if (std::isfinite(e.rawRmsMm) && std::isfinite(e.correctedRmsMm)) {
            rawSum += e.rawRmsMm, corSum += e.correctedRmsMm, ++ok;
            if (std::isfinite(e.groundTruthRmsMm))
                gtSum += e.groundTruthRmsMm, ++withGt;
            if (std::isfinite(e.physicalGroundTruthRmsMm))
                physSum += e.physicalGroundTruthRmsMm, ++withPhys;
            if (std::isfinite(e.rawWallRmsMm) && std::isfinite(e.correctedWallRmsMm))
                wallRawSum += e.rawWallRmsMm, wallCorSum += e.correctedWallRmsMm, ++withWalls;
        }
    }
    if (ok > 0) {
        r.meanRawRmsMm = rawSum / ok, r.meanCorrectedRmsMm = corSum / ok;
        r.reduction = r.meanRawRmsMm > 0 ? 1.0 - r.meanCorrectedRmsMm / r.meanRawRmsMm : 0.0;
    }
    r.meanGroundTruthRmsMm = withGt ? gtSum / withGt : FrameEvaluation::kNone;
    r.meanPhysicalGroundTruthRmsMm = withPhys ? physSum / withPhys : FrameEvaluation::kNone;
    r.meanRawWallRmsMm = withWalls ? wallRawSum / withWalls : FrameEvaluation::kNone;
    r.meanCorrectedWallRmsMm = withWalls ? wallCorSum / withWalls : FrameEvaluation::kNone;
    const int done = int(r.frames.size()) - r.failed;
    r.meanInferenceMs = done ? msSum / done : 0;
    r.rawCg = histogram(rawCg, bins), r.groundTruthCg = histogram(gtCg, bins);
    r.correctedCg = histogram(corCg, bins);
}

} // namespace

std::vector<EvaluationReport> evaluateModels(const std::vector<CorrectionModel*>& models, const EvalParams& p,
                                             const std::function<void(int, int)>& progress)
{
    p.validate();
    if (models.empty())
        throwUsageError("no model to evaluate");
    std::vector<EvaluationReport> reports(models.size());
    std::vector<SynthParams> scenes;
    std::vector<DatasetFiles> files;
    CameraModel camera;
    std::string source, reference;
    if (p.synthetic > 0) {
        SyntheticSetParams set;
        set.count = p.synthetic;
        set.width = p.width;
        set.height = p.height;
        set.seed = p.seed;
        set.mpiModel = p.mpiModel;
        scenes = syntheticScenes(set);
        source = std::to_string(p.synthetic) + " synthetic " + std::to_string(p.width) + "x" +
                 std::to_string(p.height) + " frames (" + mpiModelName(p.mpiModel) + " multipath), seed " +
                 std::to_string(p.seed);
        reference = "synthetic truth (floor pixels)";
    } else {
        camera = readDatasetCamera(p.dataset);
        files = listReferenceSplit(p.dataset, "test");
        if (files.empty())
            throwInputError(p.dataset, "combined_ddd/test has no PNG to evaluate on");
        source = p.dataset + " (test split, " + std::to_string(files.size()) + " frames)";
        reference = "ground truth (rectified pixels)";
    }
    for (std::size_t k = 0; k < models.size(); ++k) {
        reports[k].model = models[k]->description();
        reports[k].curvature = p.curvature;
        reports[k].source = source;
        reports[k].reference = reference;
    }
    const int total = p.synthetic > 0 ? p.synthetic : int(files.size());
    for (int i = 0; i < total; ++i) {
        std::vector<FrameEvaluation> frame;
        try {
            frame = p.synthetic > 0 ? evaluateSynthetic(models, scenes[std::size_t(i)], i, p.curvature)
                                    : evaluatePairs(models, files[std::size_t(i)], camera, i, p.curvature);
        } catch (const Error& err) { // the frame itself (its rendering, reading or ground truth)
            frame.assign(models.size(),
                         failedFrame(i, p.synthetic > 0 ? "synthetic " + std::to_string(i) : files[std::size_t(i)].name, err));
        }
        for (std::size_t k = 0; k < models.size(); ++k)
            reports[k].frames.push_back(std::move(frame[k]));
        if (progress)
            progress(i + 1, total);
    }
    for (EvaluationReport& r : reports)
        summarize(r, p.bins);
    return reports;
}

EvaluationReport evaluateModel(CorrectionModel& model, const EvalParams& p,
                               const std::function<void(int, int)>& progress)
{
    return evaluateModels({&model}, p, progress).front();
}

QJsonObject EvaluationReport::toJson() const
{
    QJsonObject o;
    o["source"] = QString::fromStdString(source);
    o["reference"] = QString::fromStdString(reference);
    o["model"] = QString::fromStdString(model);
    o["frames_total"] = int(frames.size());
    o["frames_failed"] = failed;
    o["mean_raw_rms_mm"] = number(meanRawRmsMm);
    o["mean_ground_truth_rms_mm"] = number(meanGroundTruthRmsMm);
    o["mean_corrected_rms_mm"] = number(meanCorrectedRmsMm);
    o["mean_physical_ground_truth_rms_mm"] = number(meanPhysicalGroundTruthRmsMm);
    o["mean_raw_wall_rms_mm"] = number(meanRawWallRmsMm);
    o["mean_corrected_wall_rms_mm"] = number(meanCorrectedWallRmsMm);
    o["rms_reduction"] = number(reduction);
    o["mean_inference_ms"] = number(meanInferenceMs);
    o["raw_curvature_gradient"] = histogramToJson(rawCg);
    o["ground_truth_curvature_gradient"] = histogramToJson(groundTruthCg);
    o["corrected_curvature_gradient"] = histogramToJson(correctedCg);
    o["curvature_metric"] = curvatureDefinitionToJson(curvature);
    QJsonArray list;
    for (const FrameEvaluation& e : frames) {
        QJsonObject f;
        f["index"] = e.index;
        f["name"] = QString::fromStdString(e.name);
        if (!e.error.empty()) {
            f["error"] = QString::fromStdString(e.error);
        } else {
            f["pixels"] = double(e.pixels);
            f["raw_rms_mm"] = number(e.rawRmsMm);
            f["ground_truth_rms_mm"] = number(e.groundTruthRmsMm);
            f["corrected_rms_mm"] = number(e.correctedRmsMm);
            if (std::isfinite(e.physicalGroundTruthRmsMm))
                f["physical_ground_truth_rms_mm"] = number(e.physicalGroundTruthRmsMm);
            if (!e.physicalError.empty())
                f["physical_error"] = QString::fromStdString(e.physicalError);
            if (std::isfinite(e.rawWallRmsMm)) {
                f["raw_wall_rms_mm"] = number(e.rawWallRmsMm);
                f["corrected_wall_rms_mm"] = number(e.correctedWallRmsMm);
                f["wall_pixels"] = double(e.wallPixels);
            }
            if (std::isfinite(e.rawAllRmsMm)) {
                f["raw_all_rms_mm"] = number(e.rawAllRmsMm);
                f["corrected_all_rms_mm"] = number(e.correctedAllRmsMm);
            }
            f["raw_cg"] = number(e.rawCg);
            f["ground_truth_cg"] = number(e.groundTruthCg);
            f["corrected_cg"] = number(e.correctedCg);
            f["cg_pixels"] = double(e.cgPixels);
            if (!e.cgError.empty())
                f["cg_error"] = QString::fromStdString(e.cgError);
            f["inference_ms"] = number(e.inferenceMs);
        }
        list.append(f);
    }
    o["frames"] = list;
    return o;
}

} // namespace tofmpi
