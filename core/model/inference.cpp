#include "model/inference.h"

#include "common/error.h"
#include "io/frame.h"
#include "model/model_file.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace tofmpi {

namespace {
cv::Mat asFloat(const cv::Mat& depthMm)
{
    cv::Mat f;
    if (depthMm.type() == CV_32FC1)
        f = depthMm.clone();
    else
        depthMm.convertTo(f, CV_32FC1);
    // NaN, infinite and negative values are invalid.
    for (int v = 0; v < f.rows; ++v) {
        float* row = f.ptr<float>(v);
        for (int u = 0; u < f.cols; ++u)
            if (!(row[u] > 0) || !std::isfinite(row[u]))
                row[u] = 0;
    }
    return f;
}
} // namespace

torch::Tensor normalizeLike(const cv::Mat& depthMm, float scaleMm)
{
    const cv::Mat f = asFloat(depthMm);
    return torch::from_blob(const_cast<float*>(f.ptr<float>()), {1, 1, f.rows, f.cols}, torch::kFloat32)
               .clone() /
           scaleMm;
}

namespace {
/// normalizeDepth of a depth already made float with invalid pixels 0 (asFloat).
NormalizedDepth normalizeFloat(const cv::Mat& f, const std::string& context)
{
    double maxValue = 0;
    cv::minMaxLoc(f, nullptr, &maxValue);
    if (!(maxValue > 0))
        throwInputError(context, "has no valid depth pixel to correct");
    NormalizedDepth n;
    n.scaleMm = float(maxValue);
    const auto d = torch::from_blob(const_cast<float*>(f.ptr<float>()), {1, 1, f.rows, f.cols}, torch::kFloat32)
                       .clone() /
                   n.scaleMm;
    n.mask = (d > 0).to(torch::kFloat32);
    n.input = d.expand({1, 3, f.rows, f.cols}).contiguous();
    return n;
}

void checkDepthType(const cv::Mat& depthMm, const std::string& context)
{
    if (depthMm.empty() || (depthMm.type() != CV_32FC1 && depthMm.type() != CV_16UC1))
        throwInputError(context, "the model needs a one-channel depth image");
}
} // namespace

NormalizedDepth normalizeDepth(const cv::Mat& depthMm, const std::string& context)
{
    checkDepthType(depthMm, context);
    return normalizeFloat(asFloat(depthMm), context);
}

NormalizedDepth normalizeInput(const cv::Mat& depthMm, const cv::Mat& ab, ModelInput input,
                               const std::string& context)
{
    checkDepthType(depthMm, context);
    const cv::Mat depth = asFloat(depthMm); // once, for the depth channels and the AB's d^2
    NormalizedDepth n = normalizeFloat(depth, context);
    if (input == ModelInput::Depth)
        return n;
    if (ab.empty())
        throwInputError(context, "has no AB image, and the model takes depth+ab (trained with --input depth+ab)");
    if (ab.size() != depthMm.size() || (ab.type() != CV_16UC1 && ab.type() != CV_32FC1))
        throwInputError(context, "its AB image is not a one-channel image of the depth's size");
    cv::Mat a(depth.size(), CV_32FC1);
    std::vector<float> valid;
    valid.reserve(depth.total());
    for (int v = 0; v < depth.rows; ++v) {
        const float* d = depth.ptr<float>(v);
        float* out = a.ptr<float>(v);
        for (int u = 0; u < depth.cols; ++u) {
            const double b = ab.type() == CV_16UC1 ? double(ab.at<std::uint16_t>(v, u)) : double(ab.at<float>(v, u));
            const double r = d[u] / n.scaleMm; // normalized: the percentile removes the units
            out[u] = d[u] > 0 && b > 0 && std::isfinite(b) ? float(b * r * r) : 0.0f;
            if (out[u] > 0)
                valid.push_back(out[u]);
        }
    }
    if (valid.empty())
        throwInputError(context, "its AB image is 0 wherever the depth is valid: the depth+ab model has no AB to see");
    const std::size_t k = std::min(valid.size() - 1, std::size_t(0.99 * double(valid.size())));
    std::nth_element(valid.begin(), valid.begin() + long(k), valid.end());
    const float q99 = valid[k];
    a /= q99;
    cv::min(a, 1.0, a);
    const auto channel =
        torch::from_blob(a.ptr<float>(), {1, 1, a.rows, a.cols}, torch::kFloat32).clone();
    n.input = torch::cat({n.input.slice(1, 0, 2), channel}, 1).contiguous();
    return n;
}

void flushDenormals() { at::globalContext().setFlushDenormal(true); }

torch::Tensor forwardSingle(const std::function<torch::Tensor(const torch::Tensor&)>& forward, const torch::Tensor& x)
{
    const std::int64_t cells = ((x.size(2) + 31) / 32) * ((x.size(3) + 31) / 32);
    if (x.size(0) != 1 || cells * 128 > 20480)
        return forward(x);
    return forward(torch::cat({x, x}, 0)).slice(0, 0, 1);
}

namespace {
template <typename Forward>
cv::Mat correctWith(Forward&& forward, const cv::Mat& depthMm, const cv::Mat& ab, ModelInput input,
                    const std::string& context)
{
    const NormalizedDepth n = normalizeInput(depthMm, ab, input, context);
    flushDenormals(); // see inference.h
    torch::InferenceMode guard;
    const torch::Tensor y = forwardSingle(forward, n.input);
    const torch::Tensor out = (y * n.mask * n.scaleMm).to(torch::kFloat32).contiguous();
    cv::Mat result(depthMm.rows, depthMm.cols, CV_32FC1);
    std::memcpy(result.ptr<float>(), out.data_ptr<float>(), result.total() * sizeof(float));
    return result;
}
} // namespace

cv::Mat correctDepth(Fpn& model, const cv::Mat& depthMm, const std::string& context)
{
    model->eval();
    const torch::Device device = deviceOf(*model);
    return correctWith([&](const torch::Tensor& x) { return model->forward(x.to(device)).to(torch::kCPU); }, depthMm,
                       cv::Mat(), ModelInput::Depth, context);
}

cv::Mat correctDepth(CorrectionModel& model, const cv::Mat& depthMm, const cv::Mat& ab, const std::string& context)
{
    return correctWith([&](const torch::Tensor& x) { return model.forward(x); }, depthMm, ab, model.input(), context);
}

cv::Mat correctFrame(CorrectionModel& model, const Frame& frame)
{
    return correctDepth(model, frame.depth, frame.ab, frameContext(frame));
}

} // namespace tofmpi
