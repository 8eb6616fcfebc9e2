#include "model/fpn.h"

#include "common/error.h"

#include <sstream>

namespace tofmpi {

namespace nn = torch::nn;
namespace F = torch::nn::functional;

std::string outputHeadName(OutputHead h) { return h == OutputHead::Reference ? "reference" : "residual"; }

OutputHead parseOutputHead(const std::string& text)
{
    if (text == "reference")
        return OutputHead::Reference;
    if (text == "residual")
        return OutputHead::Residual;
    throwUsageError("the output head must be 'reference' or 'residual' (got '" + text + "')");
}

void FpnConfig::validate() const
{
    if (backbone != 18 && backbone != 34 && backbone != 50 && backbone != 101)
        throwUsageError("backbone must be resnet18, resnet34, resnet50 or resnet101 (got " +
                        std::to_string(backbone) + ")");
    if (!(residualScale > 0 && residualScale <= kMaxResidualScale)) { // NaN fails too
        std::ostringstream m;
        m << "residual-scale must be in (0, " << kMaxResidualScale << "] (got " << residualScale << ")";
        throwUsageError(m.str());
    }
}

namespace {

nn::Conv2d conv(int in, int out, int k, int stride = 1, int pad = 0, bool bias = true)
{
    return nn::Conv2d(nn::Conv2dOptions(in, out, k).stride(stride).padding(pad).bias(bias));
}

/// ResNet basic block (ResNet-18/34).
class BasicBlockImpl : public nn::Module {
public:
    BasicBlockImpl(int in, int out, int stride)
    {
        conv1 = register_module("conv1", conv(in, out, 3, stride, 1, false));
        bn1 = register_module("bn1", nn::BatchNorm2d(out));
        conv2 = register_module("conv2", conv(out, out, 3, 1, 1, false));
        bn2 = register_module("bn2", nn::BatchNorm2d(out));
        if (stride != 1 || in != out)
            downsample = register_module("downsample", nn::Sequential(conv(in, out, 1, stride, 0, false),
                                                                      nn::BatchNorm2d(out)));
    }
    torch::Tensor forward(const torch::Tensor& x)
    {
        auto y = torch::relu(bn1(conv1(x)));
        y = bn2(conv2(y));
        return torch::relu(y + (downsample ? downsample->forward(x) : x));
    }
    nn::Conv2d conv1{nullptr}, conv2{nullptr};
    nn::BatchNorm2d bn1{nullptr}, bn2{nullptr};
    nn::Sequential downsample{nullptr};
};
TORCH_MODULE(BasicBlock);

/// ResNet bottleneck block (ResNet-50/101), stride on the 3x3 conv as torchvision.
class BottleneckImpl : public nn::Module {
public:
    BottleneckImpl(int in, int width, int stride)
    {
        const int out = width * 4;
        conv1 = register_module("conv1", conv(in, width, 1, 1, 0, false));
        bn1 = register_module("bn1", nn::BatchNorm2d(width));
        conv2 = register_module("conv2", conv(width, width, 3, stride, 1, false));
        bn2 = register_module("bn2", nn::BatchNorm2d(width));
        conv3 = register_module("conv3", conv(width, out, 1, 1, 0, false));
        bn3 = register_module("bn3", nn::BatchNorm2d(out));
        if (stride != 1 || in != out)
            downsample = register_module("downsample", nn::Sequential(conv(in, out, 1, stride, 0, false),
                                                                      nn::BatchNorm2d(out)));
    }
    torch::Tensor forward(const torch::Tensor& x)
    {
        auto y = torch::relu(bn1(conv1(x)));
        y = torch::relu(bn2(conv2(y)));
        y = bn3(conv3(y));
        return torch::relu(y + (downsample ? downsample->forward(x) : x));
    }
    nn::Conv2d conv1{nullptr}, conv2{nullptr}, conv3{nullptr};
    nn::BatchNorm2d bn1{nullptr}, bn2{nullptr}, bn3{nullptr};
    nn::Sequential downsample{nullptr};
};
TORCH_MODULE(Bottleneck);

/// A Sequential with a concrete forward, so that it can sit inside another Sequential.
class StageImpl : public nn::SequentialImpl {
public:
    using nn::SequentialImpl::SequentialImpl;
    torch::Tensor forward(torch::Tensor x) { return nn::SequentialImpl::forward(x); }
};
TORCH_MODULE(Stage);

/// One ResNet stage of `blocks` blocks; returns its output channels through `channels`.
Stage stage(bool bottleneck, int& channels, int width, int blocks, int stride)
{
    Stage s;
    for (int i = 0; i < blocks; ++i) {
        const int st = i == 0 ? stride : 1;
        if (bottleneck) {
            s->push_back(Bottleneck(channels, width, st));
            channels = width * 4;
        } else {
            s->push_back(BasicBlock(channels, width, st));
            channels = width;
        }
    }
    return s;
}

/// A Sequential holding `inner` as its element 0 (nn::Sequential(inner) would copy it).
nn::Sequential wrapped(Stage inner)
{
    nn::Sequential outer;
    outer->push_back(inner);
    return outer;
}

nn::Sequential aggregation()
{
    return nn::Sequential(conv(256, 256, 3, 1, 1), nn::ReLU(), conv(256, 128, 3, 1, 1), nn::ReLU());
}

nn::Sequential upShuffle(int r)
{
    return nn::Sequential(conv(128, 128 * r * r, 3, 1, 1), nn::PixelShuffle(r), nn::ReLU());
}

torch::Tensor resizeTo(const torch::Tensor& x, const torch::Tensor& like)
{
    return F::interpolate(x, F::InterpolateFuncOptions()
                                 .size(std::vector<std::int64_t>{like.size(2), like.size(3)})
                                 .mode(torch::kBilinear)
                                 .align_corners(false));
}

} // namespace

FpnImpl::FpnImpl(const FpnConfig& config) : config_(config)
{
    config_.validate();
    const bool bottleneck = config_.backbone >= 50;
    std::vector<int> blocks;
    switch (config_.backbone) {
    case 18: blocks = {2, 2, 2, 2}; break;
    case 34: blocks = {3, 4, 6, 3}; break;
    case 50: blocks = {3, 4, 6, 3}; break;
    default: blocks = {3, 4, 23, 3}; break;
    }
    layer0 = register_module("layer0", nn::Sequential(conv(3, 64, 7, 2, 3, false), nn::BatchNorm2d(64),
                                                      nn::ReLU(),
                                                      nn::MaxPool2d(nn::MaxPool2dOptions(3).stride(2).padding(1))));
    // Each stage is wrapped once more (nn.Sequential(resnet.layerN) in the reference), so that
    // the parameter names are the reference state dict's ("layer1.0.0.conv1.weight").
    int channels = 64;
    layer1 = register_module("layer1", wrapped(stage(bottleneck, channels, 64, blocks[0], 1)));
    const int c2 = channels;
    layer2 = register_module("layer2", wrapped(stage(bottleneck, channels, 128, blocks[1], 2)));
    const int c3 = channels;
    layer3 = register_module("layer3", wrapped(stage(bottleneck, channels, 256, blocks[2], 2)));
    const int c4 = channels;
    layer4 = register_module("layer4", wrapped(stage(bottleneck, channels, 512, blocks[3], 2)));
    const int c5 = channels;

    toplayer = register_module("toplayer", conv(c5, 256, 1));
    latlayer1 = register_module("latlayer1", conv(c4, 256, 1));
    latlayer2 = register_module("latlayer2", conv(c3, 256, 1));
    latlayer3 = register_module("latlayer3", conv(c2, 256, 1));
    smooth1 = register_module("smooth1", conv(256, 256, 3, 1, 1));
    smooth2 = register_module("smooth2", conv(256, 256, 3, 1, 1));
    smooth3 = register_module("smooth3", conv(256, 256, 3, 1, 1));
    agg1 = register_module("agg1", aggregation());
    agg2 = register_module("agg2", aggregation());
    agg3 = register_module("agg3", aggregation());
    agg4 = register_module("agg4", aggregation());
    up1 = register_module("up1", upShuffle(8));
    up2 = register_module("up2", upShuffle(4));
    up3 = register_module("up3", upShuffle(2));
    predict1 = register_module("predict1", nn::Sequential(conv(512, 128, 3, 1, 1), nn::ReLU()));
    if (config_.head == OutputHead::Reference) {
        predict2 = register_module("predict2", nn::Sequential(conv(128, 1, 3, 1, 1), nn::Sigmoid()));
        return;
    }
    // Residual head: the last convolutions start at zero, so the first output is the input.
    auto last = conv(128, 1, 3, 1, 1);
    auto lastRefine = conv(16, 1, 3, 1, 1);
    {
        torch::NoGradGuard ng;
        last->weight.zero_(), last->bias.zero_();
        lastRefine->weight.zero_(), lastRefine->bias.zero_();
    }
    predict2 = register_module("predict2", nn::Sequential(last));
    const int refineInputs = config_.isGuided() ? 6 : 4; // the guided head's sees the gradient too
    refine = register_module("refine", nn::Sequential(conv(refineInputs, 16, 3, 1, 1), nn::ReLU(),
                                                      conv(16, 16, 3, 1, 1), nn::ReLU(), lastRefine));
}

torch::Tensor FpnImpl::forwardPadded(const torch::Tensor& input)
{
    // A bfloat16 copy (toBFloat16) runs the network in its weights' type; the input depth, its
    // local detail and the residual sum stay in the input's (float), so that the depth passed
    // through is not rounded to bfloat16's 8 bits.
    const torch::Dtype net = layer0->parameters().front().scalar_type();
    const torch::Tensor x = input.to(net);
    const auto c1 = layer0->forward(x);
    const auto c2 = layer1->forward(c1);
    const auto c3 = layer2->forward(c2);
    const auto c4 = layer3->forward(c3);
    const auto c5 = layer4->forward(c4);

    auto upAdd = [](const torch::Tensor& top, const torch::Tensor& lateral) {
        return resizeTo(top, lateral) + lateral;
    };
    const auto p5 = toplayer(c5);
    const auto p4 = smooth1(upAdd(p5, latlayer1(c4)));
    const auto p3 = smooth2(upAdd(p4, latlayer2(c3)));
    const auto p2 = smooth3(upAdd(p3, latlayer3(c2)));

    const auto d5 = up1->forward(agg1->forward(p5));
    const auto d4 = up2->forward(agg2->forward(p4));
    const auto d3 = up3->forward(agg3->forward(p3));
    const auto d2 = agg4->forward(p2);
    const auto cat = torch::cat({resizeTo(d5, d2), resizeTo(d4, d2), resizeTo(d3, d2), d2}, 1);
    const auto out = predict2->forward(predict1->forward(cat));
    auto bilinear = [](const torch::Tensor& t) {
        return F::interpolate(t, F::InterpolateFuncOptions()
                                     .size(std::vector<std::int64_t>{t.size(2) * 4, t.size(3) * 4})
                                     .mode(torch::kBilinear)
                                     .align_corners(false));
    };
    if (config_.head == OutputHead::Reference)
        return bilinear(out).to(input.scalar_type());
    const auto depth = input.slice(1, 0, 1);
    // The guided upsampling's weights are computed in the input's type (float): bfloat16's
    // 8 bits would round the depth differences it weighs.
    const bool guided = config_.isGuided();
    const DepthGradient gradient = guided ? relativeGradient(depth) : DepthGradient{};
    const auto up = guided ? depthGuidedUpsample(out.to(input.scalar_type()), depth, gradient).to(net) : bilinear(out);
    const auto valid = (depth > 0).to(depth.dtype());
    // The local detail the refinement sees: depth minus its 3x3 and 5x5 means over valid
    // pixels, in units of kDetailScale (about the sensor noise), so that it can learn to smooth
    // the noise on surfaces and to keep the edges.
    auto detail = [&](int k) {
        const auto w = torch::ones({1, 1, k, k}, depth.options()) / double(k * k);
        const auto opts = F::Conv2dFuncOptions().padding(k / 2);
        const auto mean = F::conv2d(depth * valid, w, opts) / F::conv2d(valid, w, opts).clamp_min(1e-6);
        return (mean - depth) * valid / FpnConfig::kDetailScale;
    };
    // tanh bounds the correction to +-residualScale (8 %: 400 mm at 5 m), so that one bad step
    // cannot throw the output far off (the loss grows with the cube of the error).
    const auto near3 = detail(3), near5 = detail(5);
    if (!guided) {
        const auto fine = refine->forward(torch::cat({near3.to(net), near5.to(net), up, valid.to(net)}, 1));
        return depth + config_.residualScale * torch::tanh((up + fine).to(input.scalar_type()));
    }
    // Depth-guided: the refinement, a local denoiser, sees the detail bounded to
    // +-kDetailBound and acts only where the depth is smooth within 2 pixels. Across a depth step the
    // unbounded detail is hundreds of units, and the bilinear head's refinement there moved
    // wall pixels beside a box by 45-150 mm RMS where their raw error was 9-15 mm (README).
    const double bound = FpnConfig::kDetailBound;
    auto bounded = [&](const torch::Tensor& t) { return (bound * torch::tanh(t / bound)).to(net); };
    // The gate takes the largest step measure over the refinement's own 7x7 field (its three
    // 3x3 convolutions): gated by the pixel's own 5x5 window alone, pixels 3-5 away from a box's
    // edge still took in the step's saturated detail, 122-223 mm RMS at 320x240 (README).
    const auto step = F::max_pool2d(torch::max(near3.abs(), near5.abs()) / bound,
                                    F::MaxPool2dFuncOptions(7).stride(1).padding(3));
    const auto smooth = torch::exp(-step * step);
    // It also sees the relative gradient (bounded to +-kGradientBound), which tells a wall's foot
    // from the floor beside it where the detail (a kink, not a step) cannot.
    auto boundedGradient = [](const torch::Tensor& t) {
        return FpnConfig::kGradientBound * torch::tanh(t / FpnConfig::kGradientBound);
    };
    const auto fine = refine->forward(torch::cat({bounded(near3), bounded(near5), up, valid.to(net),
                                                  boundedGradient(gradient.gx).to(net),
                                                  boundedGradient(gradient.gy).to(net)},
                                                 1));
    return depth + config_.residualScale * torch::tanh(up.to(input.scalar_type()) + fine.to(input.scalar_type()) * smooth);
}

torch::Tensor FpnImpl::forward(const torch::Tensor& x)
{
    TORCH_CHECK(x.dim() == 4 && x.size(1) == 3, "the FPN takes [B, 3, H, W] input");
    const std::int64_t h = x.size(2), w = x.size(3);
    const std::int64_t ph = (32 - h % 32) % 32, pw = (32 - w % 32) % 32;
    if (ph == 0 && pw == 0)
        return forwardPadded(x);
    const auto padded = F::pad(x, F::PadFuncOptions({0, pw, 0, ph}).mode(torch::kReplicate));
    return forwardPadded(padded).slice(2, 0, h).slice(3, 0, w);
}

DepthGradient relativeGradient(const torch::Tensor& depth)
{
    TORCH_CHECK(depth.dim() == 4 && depth.size(1) == 1, "relativeGradient: the depth must be [B, 1, H, W]");
    const auto valid = (depth > 0).to(depth.dtype());
    const auto ones = torch::ones({1, 1, 3, 3}, depth.options());
    const auto pad1 = F::Conv2dFuncOptions().padding(1);
    const auto allValid = F::conv2d(valid, ones, pad1) > 8.5;
    const auto hi = F::max_pool2d(depth, F::MaxPool2dFuncOptions(3).stride(1).padding(1));
    const auto lo = -F::max_pool2d(-depth, F::MaxPool2dFuncOptions(3).stride(1).padding(1));
    const auto reliable = (allValid & ((hi - lo) < 2 * kGuideSigma * depth)).to(depth.dtype());
    const auto sx = torch::tensor({-1.f, 0.f, 1.f, -2.f, 0.f, 2.f, -1.f, 0.f, 1.f}, depth.options()).view({1, 1, 3, 3}) / 8;
    const auto sy = sx.transpose(2, 3).contiguous();
    const auto inv = reliable / (kGradientSigma * depth.clamp_min(1e-6));
    return {F::conv2d(depth, sx, pad1) * inv, F::conv2d(depth, sy, pad1) * inv, reliable};
}

torch::Tensor depthGuidedUpsample(const torch::Tensor& coarse, const torch::Tensor& depth)
{
    return depthGuidedUpsample(coarse, depth, relativeGradient(depth));
}

torch::Tensor depthGuidedUpsample(const torch::Tensor& coarse, const torch::Tensor& depth,
                                  const DepthGradient& gradient)
{
    TORCH_CHECK(gradient.gx.defined() && gradient.gy.defined() && gradient.reliable.defined() &&
                    gradient.gx.sizes() == depth.sizes() && gradient.gy.sizes() == depth.sizes() &&
                    gradient.reliable.sizes() == depth.sizes(),
                "depthGuidedUpsample: the gradient must be the depth's relativeGradient");
    TORCH_CHECK(coarse.dim() == 4 && depth.dim() == 4 && depth.size(1) == 1 && depth.size(0) == coarse.size(0) &&
                    depth.size(2) == 4 * coarse.size(2) && depth.size(3) == 4 * coarse.size(3),
                "depthGuidedUpsample: the depth must be [B, 1, 4h, 4w] for a [B, C, h, w] input");
    const std::int64_t b = coarse.size(0), c = coarse.size(1), h = coarse.size(2), w = coarse.size(3);
    const auto valid = (depth > 0).to(depth.dtype());
    const auto cellCount = F::avg_pool2d(valid, F::AvgPool2dFuncOptions(4));
    const auto cellDepth = F::avg_pool2d(depth * valid, F::AvgPool2dFuncOptions(4)) / cellCount.clamp_min(1e-6);
    // Each cell's 3x3 neighbourhood, zero (and invalid) beyond the image, repeated over its 4x4 pixels.
    auto neighbours = [&](const torch::Tensor& t, std::int64_t channels) {
        const auto u = F::unfold(t, F::UnfoldFuncOptions({3, 3}).padding(1)).view({b, channels, 9, h, w});
        return u.repeat_interleave(4, 3).repeat_interleave(4, 4);
    };
    const auto nc = neighbours(coarse, c);                                   // [B, C, 9, H, W]
    const auto nd = neighbours(cellDepth, 1).squeeze(1);                     // [B, 9, H, W]
    const auto nv = neighbours((cellCount > 0).to(depth.dtype()), 1).squeeze(1);
    // Bilinear (align_corners false) as tent weights: pixel row 4i + a, the centre of cell
    // i + k (k = -1, 0, 1) at 4(i + k) + 1.5.
    const auto a = torch::arange(4, depth.options()) - 1.5;
    const auto k = torch::arange(-1, 2, depth.options()) * 4;
    const auto tent = (1 - (a.view({1, 4}) - k.view({3, 1})).abs() / 4).clamp_min(0); // [3 (k), 4 (a)]
    const auto tent2 = (tent.view({3, 1, 4, 1}) * tent.view({1, 3, 1, 4})).reshape({9, 4, 4});
    const auto spatial = tent2.repeat({1, h, w}).unsqueeze(0);               // [1, 9, H, W]
    // A concave corner (a wall's foot on the floor) has no depth step, but the two surfaces'
    // depth gradients differ: a pixel weighs a cell also by how far its own gradient is from
    // the cell's mean, where both are known (its 3x3 window valid and without a step).
    const auto cellReliable = F::avg_pool2d(gradient.reliable, F::AvgPool2dFuncOptions(4));
    auto cellMean = [&](const torch::Tensor& t) {
        return neighbours(F::avg_pool2d(t, F::AvgPool2dFuncOptions(4)) / cellReliable.clamp_min(1e-6), 1).squeeze(1);
    };
    const auto dg = (gradient.gx - cellMean(gradient.gx)).square() + (gradient.gy - cellMean(gradient.gy)).square();
    const auto known = neighbours((cellReliable > 0).to(depth.dtype()), 1).squeeze(1) * gradient.reliable;
    const auto rel = (depth - nd) / (kGuideSigma * depth).clamp_min(1e-6);
    const auto similar = torch::where(depth > 0, torch::exp(-rel * rel), torch::ones_like(rel)) *
                         (1 - known + known * torch::exp(-dg));
    const auto weight = spatial * (nv * similar + 1e-4);                     // [B, 9, H, W]
    return (nc * weight.unsqueeze(1)).sum(2) / weight.sum(1, true);
}

torch::Device modelDevice(const std::string& name)
{
    const bool cuda = torch::cuda::is_available();
    if (name == "auto")
        return cuda ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU);
    if (name == "cpu")
        return torch::Device(torch::kCPU);
    if (name == "cuda") {
        if (!cuda)
            throwUsageError("--device cuda: this libtorch has no CUDA, or no GPU is present (use cpu or auto)");
        return torch::Device(torch::kCUDA);
    }
    throwUsageError("--device must be auto, cpu or cuda, not '" + name + "'");
}

torch::Device deviceOf(torch::nn::Module& module)
{
    const auto params = module.parameters();
    return params.empty() ? torch::Device(torch::kCPU) : params.front().device();
}

void useChannelsLast(torch::nn::Module& module)
{
    torch::NoGradGuard ng;
    for (auto& p : module.parameters())
        if (p.dim() == 4)
            p.set_data(p.contiguous(torch::MemoryFormat::ChannelsLast));
}

Fpn bfloat16Copy(Fpn& model)
{
    Fpn copy(model->config());
    {
        torch::NoGradGuard ng;
        const auto params = model->named_parameters(), buffers = model->named_buffers();
        for (auto& p : copy->named_parameters())
            p.value().copy_(params[p.key()]);
        for (auto& b : copy->named_buffers())
            b.value().copy_(buffers[b.key()]);
    }
    copy->to(deviceOf(*model), torch::kBFloat16);
    copy->eval();
    useChannelsLast(*copy);
    return copy;
}

bool cpuHasNativeBFloat16()
{
#if defined(__x86_64__) && defined(__GNUC__)
    return __builtin_cpu_supports("avx512bf16");
#else
    return false;
#endif
}

std::int64_t parameterCount(torch::nn::Module& module)
{
    std::int64_t n = 0;
    for (const auto& p : module.parameters())
        n += p.numel();
    return n;
}

} // namespace tofmpi
