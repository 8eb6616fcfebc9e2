#include "review/model_scan.h"

#include "common/error.h"
#include "groundtruth/groundtruth.h"
#include "io/frame.h"
#include "io/recording.h"

#include <chrono>
#include <cmath>
#include <exception>

namespace tofmpi {

std::string modelFingerprint(const std::string& modelPath)
{
    return hashRecordingFile(modelPath).hex.substr(0, 16);
}

std::string modelErrorKey(const std::string& fingerprint, bool bfloat16)
{
    return bfloat16 ? fingerprint + ":bf16" : fingerprint;
}

const ModelError* modelErrorOf(const ReviewProject& project, int index, const std::string& model)
{
    if (model.empty())
        return nullptr;
    for (const ModelError& e : project.frame(index).modelErrors)
        if (e.model == model)
            return &e;
    return nullptr;
}

const ModelError* currentModelError(const ReviewProject& project, int index, const std::string& model)
{
    const ModelError* e = modelErrorOf(project, index, model);
    return e && !e->paramsHash.empty() && e->paramsHash == project.paramsFingerprintFor(index) ? e : nullptr;
}

std::vector<QualityScanItem> modelScanItems(const ReviewProject& project, const std::string& model, bool all)
{
    std::vector<QualityScanItem> items;
    for (int i = 0; i < project.frameCount(); ++i)
        if (all || !currentModelError(project, i, model))
            items.push_back({i, project.paramsFor(i)});
    return items;
}

ModelError measureModelError(const Frame& frame, const GroundTruthResult& gt, const cv::Mat& corrected,
                             const std::string& model)
{
    ModelError e;
    e.model = model;
    e.paramsHash = paramsFingerprint(gt.params);
    const cv::Mat& raw = frame.depth;
    if (corrected.type() != CV_32FC1 || corrected.size() != raw.size() || gt.depth.size() != raw.size() ||
        gt.depth.type() != CV_16UC1 || gt.floorMask.size() != raw.size()) {
        e.error = frameContext(frame) + ": the correction is " + std::to_string(corrected.cols) + "x" +
                  std::to_string(corrected.rows) + " (type " + std::to_string(corrected.type()) + "), the frame " +
                  std::to_string(raw.cols) + "x" + std::to_string(raw.rows) + "; not measured";
        return e;
    }
    double floorSum = 0, rawSum = 0, allSum = 0;
    for (int y = 0; y < raw.rows; ++y) {
        const float* c = corrected.ptr<float>(y);
        const float* r = raw.ptr<float>(y);
        const std::uint16_t* g = gt.depth.ptr<std::uint16_t>(y);
        const std::uint8_t* floor = gt.floorMask.ptr<std::uint8_t>(y);
        for (int x = 0; x < raw.cols; ++x) {
            if (g[x] == 0 || !(c[x] > 0) || !std::isfinite(c[x]))
                continue;
            const double d = double(c[x]) - double(g[x]);
            allSum += d * d;
            ++e.pixels;
            if (floor[x] && r[x] > 0) {
                const double dr = double(r[x]) - double(g[x]);
                floorSum += d * d;
                rawSum += dr * dr;
                ++e.floorPixels;
            }
        }
    }
    if (e.floorPixels == 0) {
        e.error = frameContext(frame) + ": no floor pixel is valid in both the ground truth and the correction";
        return e;
    }
    e.floorRmsMm = std::sqrt(floorSum / double(e.floorPixels));
    e.rawFloorRmsMm = std::sqrt(rawSum / double(e.floorPixels));
    e.rmsMm = std::sqrt(allSum / double(e.pixels));
    e.valid = true;
    return e;
}

void ModelScanParams::validate(int frameCount) const
{
    if (model.empty())
        throwUsageError("model scan: the model's fingerprint is empty");
    for (const QualityScanItem& item : items) {
        if (item.frame < 0 || item.frame >= frameCount)
            throwUsageError("model scan: frame " + std::to_string(item.frame) + " is not in the recording (" +
                            std::to_string(frameCount) + " frames)");
        item.params.validate();
    }
}

namespace {
ModelError frameModelError(const Recording& recording, const QualityScanItem& item, const std::string& model,
                           const FrameCorrector& correct, const CancelCheck& cancelled)
{
    const std::string where = recording.info().path + ": frame " + std::to_string(item.frame);
    auto failed = [&](const std::string& why) {
        ModelError e;
        e.model = model;
        e.paramsHash = paramsFingerprint(item.params);
        e.error = why.find(where) == std::string::npos ? where + ": " + why : why;
        return e;
    };
    try {
        const Frame frame = recording.readFrame(item.frame);
        const GroundTruthResult gt = computeGroundTruth(frame, item.params, cancelled);
        if (cancelled && cancelled())
            throw Cancelled();
        const auto t0 = std::chrono::steady_clock::now();
        const cv::Mat corrected = correct(frame);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        ModelError e = measureModelError(frame, gt, corrected, model);
        e.ms = ms;
        return e;
    } catch (const Cancelled&) {
        throw;
    } catch (const NoFloorError& e) {
        return failed(std::string("no ground truth to compare with: ") + e.what());
    } catch (const std::exception& e) {
        return failed(e.what());
    }
}
} // namespace

ModelScanReport scanModelErrors(const Recording& recording, const ModelScanParams& p, const FrameCorrector& correct,
                                const std::function<void(int, const ModelError&)>& done,
                                const CancelCheck& cancelled)
{
    p.validate(recording.frameCount());
    if (!correct)
        throwUsageError("model scan: no model to run");
    const auto t0 = std::chrono::steady_clock::now();
    ModelScanReport report;
    for (const QualityScanItem& item : p.items) {
        if (cancelled && cancelled()) {
            report.cancelled = true;
            break;
        }
        ModelError e;
        try {
            e = frameModelError(recording, item, p.model, correct, cancelled);
        } catch (const Cancelled&) {
            report.cancelled = true;
            break;
        }
        (e.valid ? report.measured : report.failed) += 1;
        if (done)
            done(item.frame, e);
    }
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return report;
}

} // namespace tofmpi
