#include "model/inference.h"

#include "common/error.h"
#include "model/model_file.h"

#include <opencv2/core.hpp>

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

NormalizedDepth normalizeDepth(const cv::Mat& depthMm, const std::string& context)
{
    if (depthMm.empty() || (depthMm.type() != CV_32FC1 && depthMm.type() != CV_16UC1))
        throwInputError(context, "the model needs a one-channel depth image");
    const cv::Mat f = asFloat(depthMm);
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
cv::Mat correctWith(Forward&& forward, const cv::Mat& depthMm, const std::string& context)
{
    const NormalizedDepth n = normalizeDepth(depthMm, context);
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
                       context);
}

cv::Mat correctDepth(CorrectionModel& model, const cv::Mat& depthMm, const std::string& context)
{
    return correctWith([&](const torch::Tensor& x) { return model.forward(x); }, depthMm, context);
}

} // namespace tofmpi
