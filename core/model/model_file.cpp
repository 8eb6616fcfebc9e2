#include "model/model_file.h"

#include "common/error.h"
#include "common/files.h"
#include "model/model_metadata.h"
#include "tofmpi/version.h"

#include <QJsonDocument>

#include <map>
#include <optional>
#include <sstream>

namespace tofmpi {

namespace {
constexpr const char* kMetaKey = "tofmpi_metadata";
constexpr const char* kFormat = "tofmpi-fpn";
constexpr std::int64_t kMaxModelBytes = std::int64_t(2) << 30;
/// 0.08 -> "8 %", 0.025 -> "2.5 %".
std::string percentText(double fraction)
{
    std::ostringstream t;
    t << fraction * 100 << " %";
    return t.str();
}
} // namespace

void saveModel(const std::string& path, Fpn& model, ModelInfo info)
{
    info.toolVersion = TOFMPI_VERSION;
    QJsonObject meta;
    meta["format"] = kFormat;
    // Version 1 files are the reference head's on depth, 2 the residual head's, 3 a depth+ab
    // model's, 4 a residual head with another bound than 2 % (which an older tofmpi would run
    // with 2 %, wrongly), 5 the first depth-guided head (refused since), 6 the depth-guided head
    // of fpn.h: a reader refuses a version it does not know ("written by a newer tofmpi").
    const bool residual = info.fpn.head == OutputHead::Residual;
    meta["version"] = info.fpn.isGuided()        ? 6
                      : info.fpn.hasNewBound()   ? 4
                      : info.input == ModelInput::DepthAb ? 3
                      : residual                 ? 2
                                                 : 1;
    meta["architecture"] = "fpn-resnet";
    meta["backbone"] = info.fpn.backbone;
    meta["head"] = QString::fromStdString(outputHeadName(info.fpn.head));
    meta["normalization"] = QString::fromStdString(info.normalization);
    meta["input"] = QString::fromStdString(modelInputName(info.input));
    if (residual)
        meta["residual_scale"] = info.fpn.residualScale;
    if (info.fpn.isGuided())
        meta["upsampling"] = QString::fromStdString(upsamplingName(info.fpn.upsampling));
    meta["training"] = info.training;
    meta["tool_version"] = QString::fromStdString(info.toolVersion);
    meta["parameters"] = double(parameterCount(*model));
    std::ostringstream out;
    try {
        torch::serialize::OutputArchive archive;
        model->save(archive);
        archive.write(kMetaKey, c10::IValue(QJsonDocument(meta).toJson(QJsonDocument::Compact).toStdString()));
        archive.save_to(out);
    } catch (const c10::Error& e) {
        throwOutputError(path, std::string("cannot serialize the model: ") + e.what_without_backtrace());
    }
    const std::string bytes = out.str();
    writeFileAtomically(path, QByteArray(bytes.data(), qsizetype(bytes.size())));
}

namespace {
/// The model inside a training checkpoint (`tofmpi train` writes OUT.ckpt and OUT.epochN.ckpt),
/// so that intermediate epochs can be evaluated and run like model files.
LoadedModel loadCheckpointModel(const std::string& path, torch::serialize::InputArchive& archive,
                                const std::string& metaText)
{
    const ModelMetadata meta = parseCheckpointMetadata(metaText, path);
    LoadedModel m;
    m.info.fpn.backbone = meta.backbone;
    m.info.fpn.head = parseOutputHead(meta.head);
    m.info.fpn.residualScale = meta.residualScale;
    m.info.fpn.upsampling = meta.upsampling;
    m.info.input = meta.input;
    m.info.training = meta.training;
    m.model = Fpn(m.info.fpn);
    try {
        torch::serialize::InputArchive weights;
        archive.read("model", weights);
        m.model->load(weights);
    } catch (const c10::Error& e) {
        throwInputError(path, "the checkpoint's weights do not fit a resnet" + std::to_string(m.info.fpn.backbone) +
                                  " FPN: " + e.what_without_backtrace());
    }
    m.model->eval();
    return m;
}

/// The model of a tofmpi model file (or training checkpoint); std::nullopt when `path` is not one at all (no torch
/// archive, or one without tofmpi metadata). A tofmpi model that does not load is an error.
std::optional<LoadedModel> loadIfTofmpiModel(const std::string& path, std::string* notOurs)
{
    const QByteArray bytes = readWholeFile(path, kMaxModelBytes);
    torch::serialize::InputArchive archive;
    try {
        archive.load_from(bytes.constData(), std::size_t(bytes.size()), torch::Device(torch::kCPU));
    } catch (const c10::Error&) {
        *notOurs = "not a tofmpi model file (not a torch archive written by 'tofmpi train')";
        return std::nullopt;
    }
    c10::IValue metaValue;
    if (archive.try_read("tofmpi_checkpoint", metaValue) && metaValue.isString())
        return loadCheckpointModel(path, archive, metaValue.toStringRef());
    if (!archive.try_read(kMetaKey, metaValue) || !metaValue.isString()) {
        *notOurs = "a torch archive without tofmpi metadata: not a tofmpi model file";
        return std::nullopt;
    }
    const ModelMetadata meta = parseModelMetadata(metaValue.toStringRef(), path, ModelInfo::kFormatVersion);
    LoadedModel m;
    m.info.fpn.backbone = meta.backbone;
    m.info.fpn.head = parseOutputHead(meta.head);
    m.info.fpn.residualScale = meta.residualScale;
    m.info.fpn.upsampling = meta.upsampling;
    m.info.normalization = meta.normalization;
    m.info.input = meta.input;
    m.info.training = meta.training;
    m.info.toolVersion = meta.toolVersion;
    m.model = Fpn(m.info.fpn);
    try {
        m.model->load(archive);
    } catch (const c10::Error& e) {
        throwInputError(path, "its weights do not fit a resnet" + std::to_string(m.info.fpn.backbone) +
                                  " FPN: " + e.what_without_backtrace());
    }
    m.model->eval();
    return m;
}
} // namespace

LoadedModel loadModel(const std::string& path)
{
    std::string notOurs;
    std::optional<LoadedModel> m = loadIfTofmpiModel(path, &notOurs);
    if (!m)
        throwInputError(path, notOurs);
    return std::move(*m);
}

void loadStateDict(Fpn& model, const std::string& path)
{
    const QByteArray bytes = readWholeFile(path, kMaxModelBytes);
    c10::IValue value;
    try {
        value = torch::pickle_load(std::vector<char>(bytes.begin(), bytes.end()));
    } catch (const c10::Error& e) {
        throwInputError(path, std::string("not a PyTorch state dict (torch.save file): ") + e.what_without_backtrace());
    }
    if (!value.isGenericDict())
        throwInputError(path, "holds no dict of tensors (a PyTorch state dict)");
    c10::Dict<c10::IValue, c10::IValue> dict = value.toGenericDict();
    for (const char* key : {"model", "state_dict", "model_state_dict"})
        if (dict.contains(key) && dict.at(key).isGenericDict()) {
            dict = dict.at(key).toGenericDict();
            break;
        }
    std::map<std::string, torch::Tensor> tensors;
    for (const auto& item : dict) {
        if (!item.key().isString() || !item.value().isTensor())
            continue;
        std::string name = item.key().toStringRef();
        if (name.rfind("module.", 0) == 0)
            name = name.substr(7);
        tensors[name] = item.value().toTensor();
    }
    torch::NoGradGuard ng;
    std::size_t used = 0;
    auto copy = [&](const std::string& name, torch::Tensor& target) {
        const auto it = tensors.find(name);
        if (it == tensors.end())
            throwInputError(path, "has no '" + name + "' (not a resnet" + std::to_string(model->config().backbone) +
                                      " I2D FPN state dict?)");
        if (it->second.sizes() != target.sizes())
            throwInputError(path, "'" + name + "' has the shape " + c10::str(it->second.sizes()) + ", the model " +
                                      c10::str(target.sizes()) + " (another backbone?)");
        target.copy_(it->second.to(target.dtype()));
        ++used;
    };
    for (auto& p : model->named_parameters())
        copy(p.key(), p.value());
    for (auto& b : model->named_buffers())
        copy(b.key(), b.value());
    if (used < tensors.size())
        for (const auto& [name, t] : tensors) {
            const auto params = model->named_parameters();
            const auto buffers = model->named_buffers();
            if (!params.contains(name) && !buffers.contains(name))
                throwInputError(path, "has '" + name + "', which the resnet" + std::to_string(model->config().backbone) +
                                          " FPN does not (another architecture or backbone?)");
        }
    model->eval();
}

CorrectionModel CorrectionModel::load(const std::string& path, const torch::Device& device)
{
    CorrectionModel m;
    m.device_ = device;
    std::string notOurs;
    if (std::optional<LoadedModel> own = loadIfTofmpiModel(path, &notOurs)) {
        m.fpn_ = own->model;
        m.fpn_->to(device);
        useChannelsLast(*m.fpn_);
        m.info_ = own->info;
        return m;
    }
    try {
        m.script_ = std::make_shared<torch::jit::Module>(torch::jit::load(path, device));
        m.script_->eval();
    } catch (const c10::Error&) {
        throwInputError(path, "neither a tofmpi model file (tofmpi train) nor a TorchScript file "
                              "(torch.jit.trace / torch.jit.script, e.g. app/tools/tofmpi-fpn.py to-torchscript)");
    }
    m.info_.normalization = "input-max";
    m.info_.fpn.backbone = 0;
    return m;
}

std::string inferencePrecisionName(InferencePrecision p) { return p == InferencePrecision::BFloat16 ? "bf16" : "fp32"; }

InferencePrecision parseInferencePrecision(const std::string& text)
{
    if (text == "fp32")
        return InferencePrecision::Float32;
    if (text == "bf16")
        return InferencePrecision::BFloat16;
    throwUsageError("--precision must be fp32 or bf16, not '" + text + "'");
}

void CorrectionModel::setPrecision(InferencePrecision precision)
{
    if (precision == precision_)
        return;
    if (precision == InferencePrecision::Float32) {
        low_ = nullptr;
        precision_ = precision;
        return;
    }
    if (!fpn_)
        throwUsageError("bf16 inference needs a tofmpi model, not a TorchScript file");
    if (info_.fpn.head != OutputHead::Residual)
        throwUsageError("bf16 inference needs a residual-head model: the reference head outputs the depth itself, "
                        "which bfloat16 would round by up to 0.4% (20 mm at 5 m)");
    if (!device_.is_cpu())
        throwUsageError("bf16 inference is for the CPU; on CUDA the model runs in float");
    if (!cpuHasNativeBFloat16())
        throwUsageError("bf16 inference needs a CPU with native bfloat16 (avx512_bf16); on this one it would be "
                        "slower than fp32");
    low_ = bfloat16Copy(fpn_);
    precision_ = precision;
}

torch::Tensor CorrectionModel::forward(const torch::Tensor& x)
{
    if (low_)
        return low_->forward(x.contiguous(torch::MemoryFormat::ChannelsLast)).contiguous();
    if (fpn_)
        return fpn_->forward(x.to(device_).contiguous(torch::MemoryFormat::ChannelsLast)).to(torch::kCPU).contiguous();
    TORCH_CHECK(x.dim() == 4 && x.size(1) == 3, "the model takes [B, 3, H, W] input");
    const std::int64_t h = x.size(2), w = x.size(3);
    const std::int64_t ph = (32 - h % 32) % 32, pw = (32 - w % 32) % 32;
    namespace F = torch::nn::functional;
    const auto in = (ph || pw) ? F::pad(x, F::PadFuncOptions({0, pw, 0, ph}).mode(torch::kReplicate)) : x;
    auto out = script_->forward({in.to(device_)}).toTensor().to(torch::kCPU);
    if (out.dim() != 4 || out.size(1) != 1)
        throw Error(ErrorCode::InvalidInput, "the TorchScript model returned " + c10::str(out.sizes()) +
                                                 ", not [B, 1, H, W]");
    return out.slice(2, 0, h).slice(3, 0, w);
}

std::string CorrectionModel::description() const
{
    if (!fpn_)
        return "TorchScript";
    const std::string kind = info_.training.contains("checkpoint_epoch")
                                 ? "tofmpi checkpoint, epoch " + std::to_string(info_.training["checkpoint_epoch"].toInt())
                                 : std::string("tofmpi model");
    const std::string head = info_.fpn.head == OutputHead::Residual
                                 ? ", residual head +-" + percentText(info_.fpn.residualScale) +
                                       (info_.fpn.isGuided() ? ", depth-guided" : "")
                                 : "";
    const std::string input = info_.input == ModelInput::DepthAb ? ", depth+ab input" : "";
    const std::string low = precision_ == InferencePrecision::BFloat16 ? ", bf16" : "";
    return "resnet" + std::to_string(info_.fpn.backbone) + " FPN (" + kind + head + input + low + ")";
}

} // namespace tofmpi
