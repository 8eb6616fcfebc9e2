#include "model/loss.h"

#include "common/error.h"

#include <cmath>

namespace tofmpi {

std::string lossVariantName(LossVariant v)
{
    switch (v) {
    case LossVariant::Paper: return "paper";
    case LossVariant::Reference: return "reference";
    case LossVariant::L1: return "l1";
    case LossVariant::Relative: return "relative";
    case LossVariant::PixelRelative: return "pixel-relative";
    }
    return "paper";
}

LossVariant parseLossVariant(const std::string& text)
{
    if (text == "paper")
        return LossVariant::Paper;
    if (text == "reference")
        return LossVariant::Reference;
    if (text == "l1")
        return LossVariant::L1;
    if (text == "relative")
        return LossVariant::Relative;
    if (text == "pixel-relative")
        return LossVariant::PixelRelative;
    throwUsageError("loss variant must be 'paper', 'reference', 'l1', 'relative' or 'pixel-relative' (got '" + text +
                    "')");
}

void LossParams::validate() const
{
    if (!std::isfinite(scale) || scale <= 0)
        throwUsageError("the loss scale s must be a positive number");
}

RayTensors RayTensors::from(const RayTable& rays)
{
    const auto opts = torch::TensorOptions().dtype(torch::kFloat32);
    const std::int64_t h = rays.height(), w = rays.width();
    RayTensors t;
    t.x = torch::from_blob(const_cast<float*>(rays.x().data()), {h, w}, opts).clone();
    t.y = torch::from_blob(const_cast<float*>(rays.y().data()), {h, w}, opts).clone();
    t.s = torch::from_blob(const_cast<float*>(rays.s().data()), {h, w}, opts).clone();
    return t;
}

torch::Tensor planarLoss(const torch::Tensor& pred, const torch::Tensor& gt, const RayTensors& rays,
                         const LossParams& params, const torch::Tensor& raw)
{
    params.validate();
    const bool relative = params.needsRaw();
    if (relative && (!raw.defined() || raw.sizes() != pred.sizes()))
        throwUsageError("the relative loss needs the raw depth, of the prediction's size");
    TORCH_CHECK(pred.sizes() == gt.sizes() && pred.dim() == 4 && pred.size(1) == 1,
                "planarLoss: prediction and ground truth must both be [B, 1, H, W]");
    TORCH_CHECK(rays.x.size(0) == pred.size(2) && rays.x.size(1) == pred.size(3),
                "planarLoss: the camera rays do not match the image size");
    const auto rx = rays.x.to(pred.device()), ry = rays.y.to(pred.device()), rs = rays.s.to(pred.device());
    std::vector<torch::Tensor> losses;
    for (std::int64_t b = 0; b < pred.size(0); ++b) {
        const auto p = pred[b][0], g = gt[b][0];
        const auto mask = (p > 0).logical_and(g > 0);
        const auto n = mask.sum();
        if (n.item<std::int64_t>() == 0) {
            losses.push_back(pred.sum() * 0); // keeps the graph; contributes nothing
            continue;
        }
        const auto zp = (p * rs).masked_select(mask), zg = (g * rs).masked_select(mask);
        const auto xs = rx.masked_select(mask), ys = ry.masked_select(mask);
        if (params.variant == LossVariant::L1 || relative) {
            // The points' 3D distance, |dz| * |(x, y, 1)|, in % of the frame's maximum depth.
            const auto norm = (xs * xs + ys * ys + 1).sqrt();
            const auto dist = (zg - zp).abs() * norm;
            if (!relative) {
                losses.push_back(100.0 * dist.mean());
                continue;
            }
            // The raw depth's own distance, a constant of the sample (no gradient).
            const auto rawDist = (zg - (raw[b][0].detach() * rs).masked_select(mask)).abs() * norm;
            if (params.variant == LossVariant::Relative)
                losses.push_back(dist.mean() / (rawDist.mean() + LossParams::kRelativeFloor));
            else
                losses.push_back((dist / (rawDist + LossParams::kPixelRelativeFloor)).mean());
            continue;
        }
        auto lx = ((xs * zg - xs * zp).pow(2)).mean();
        auto ly = ((ys * zg - ys * zp).pow(2)).mean();
        auto lz = ((zg - zp).pow(2)).mean();
        // Square roots of means that can be exactly 0 (a window the correction leaves exactly
        // right, as a residual head's first step on a crop without floor) are taken of the mean
        // plus 1e-20, whose gradient is finite; the values change by at most 1e-10.
        const auto safeSqrt = [](const torch::Tensor& t) { return (t + 1e-20).sqrt(); };
        const auto rmseLog = safeSqrt((torch::log(zg.clamp_min(1e-7)) - torch::log(zp.clamp_min(1e-7))).pow(2).mean());
        torch::Tensor bracket;
        if (params.variant == LossVariant::Reference) {
            lx = safeSqrt(lx);
            ly = safeSqrt(ly);
            lz = safeSqrt(lz);
            bracket = (10.0 * (3.0 - lx.exp() - ly.exp() - lz.exp())).abs();
        } else {
            bracket = (3.0 - lx.exp() - ly.exp() - lz.exp()).abs();
        }
        losses.push_back(params.scale * rmseLog * bracket);
    }
    return torch::stack(losses).mean();
}

} // namespace tofmpi
