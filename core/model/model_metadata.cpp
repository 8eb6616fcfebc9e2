#include "model/model_metadata.h"

#include "common/error.h"

#include <QJsonDocument>

namespace tofmpi {

std::string modelInputName(ModelInput input) { return input == ModelInput::DepthAb ? "depth+ab" : "depth"; }

ModelInput parseModelInput(const std::string& text)
{
    if (text == "depth")
        return ModelInput::Depth;
    if (text == "depth+ab")
        return ModelInput::DepthAb;
    throwUsageError("unknown model input '" + text + "' (depth or depth+ab)");
}

std::string upsamplingName(Upsampling u) { return u == Upsampling::DepthGuided ? "depth-guided" : "bilinear"; }

Upsampling parseUpsampling(const std::string& text)
{
    if (text == "bilinear")
        return Upsampling::Bilinear;
    if (text == "depth-guided")
        return Upsampling::DepthGuided;
    throwUsageError("unknown upsampling '" + text + "' (bilinear or depth-guided)");
}

namespace {
QJsonObject parseObject(const std::string& text, const std::string& path, const char* what)
{
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(text), &err);
    if (err.error != QJsonParseError::NoError || !doc.isObject())
        throwInputError(path, std::string("its ") + what + " metadata is not a JSON object (" +
                                  err.errorString().toStdString() + ")");
    return doc.object();
}

int checkedBackbone(const QJsonObject& meta, const std::string& path, const char* what)
{
    const int b = meta.value("backbone").toInt(-1);
    if (b != 18 && b != 34 && b != 50 && b != 101)
        throwInputError(path, std::string("the ") + what + " names an unsupported backbone (" +
                                  (meta.contains("backbone") ? std::to_string(b) : std::string("none")) +
                                  "; resnet18, 34, 50 or 101)");
    return b;
}

std::string checkedHead(const QJsonObject& meta, const std::string& path, const char* what)
{
    const QJsonValue v = meta.value("head");
    if (v.isUndefined())
        return "reference"; // files written before the residual head existed
    const std::string h = v.toString().toStdString();
    if (h != "reference" && h != "residual")
        throwInputError(path, std::string("the ") + what + " names an unknown output head ('" + h +
                                  "'; reference or residual)");
    return h;
}

ModelInput checkedInput(const QJsonObject& meta, const std::string& path, const char* what)
{
    const QJsonValue v = meta.value("input");
    if (v.isUndefined())
        return ModelInput::Depth; // files written before the AB input existed
    const std::string text = v.toString().toStdString();
    if (text != "depth" && text != "depth+ab")
        throwInputError(path, std::string("the ") + what + " names an unknown input ('" + text +
                                  "'; depth or depth+ab)");
    return parseModelInput(text);
}
double checkedResidualScale(const QJsonObject& meta, const std::string& path, const char* what)
{
    const QJsonValue v = meta.value("residual_scale");
    if (v.isUndefined())
        return kLegacyResidualScale; // files written before the bound was an option
    const double s = v.toDouble(-1);
    if (!v.isDouble() || !(s > 0 && s <= kMaxResidualScale))
        throwInputError(path, std::string("the ") + what + " names an invalid residual scale (" +
                                  (v.isDouble() ? QString::number(s).toStdString() : std::string("not a number")) +
                                  "; in (0, 0.5])");
    return s;
}
// Model format 5 and tofmpi-checkpoint-3 held the first depth-guided head: its refinement gated
// by the pixel's own 5x5 window and its upsampling guided by depth alone. Run with today's head
// its weights would give other numbers, quietly; they are refused instead.
constexpr int kFirstGuidedModelVersion = 5;
const char* const kFirstGuidedRefusal =
    "its depth-guided head is an earlier one (model format 5, checkpoint format 3) that this tofmpi "
    "no longer runs; train it again with --upsampling depth-guided";

Upsampling checkedUpsampling(const QJsonObject& meta, const std::string& path, const char* what)
{
    const QJsonValue v = meta.value("upsampling");
    if (v.isUndefined())
        return Upsampling::Bilinear; // files written before it was an option
    const std::string text = v.toString().toStdString();
    if (text != "bilinear" && text != "depth-guided")
        throwInputError(path, std::string("the ") + what + " names an unknown upsampling ('" + text +
                                  "'; bilinear or depth-guided)");
    return parseUpsampling(text);
}
} // namespace

ModelMetadata parseModelMetadata(const std::string& text, const std::string& path, int maxVersion)
{
    const QJsonObject meta = parseObject(text, path, "model");
    if (meta.value("format").toString() != QLatin1String("tofmpi-fpn"))
        throwInputError(path, "its metadata is not that of a tofmpi FPN model");
    ModelMetadata m;
    m.version = meta.value("version").toInt(-1);
    if (m.version < 1)
        throwInputError(path, "its metadata has no valid format version");
    if (m.version > maxVersion)
        throwInputError(path, "written by a newer tofmpi (model format " + std::to_string(m.version) +
                                  "); this tofmpi reads format " + std::to_string(maxVersion));
    if (meta.value("architecture").toString() != QLatin1String("fpn-resnet"))
        throwInputError(path, "architecture '" + meta.value("architecture").toString().toStdString() +
                                  "' is not the FPN this tofmpi builds (fpn-resnet)");
    m.backbone = checkedBackbone(meta, path, "metadata");
    m.head = checkedHead(meta, path, "metadata");
    m.input = checkedInput(meta, path, "metadata");
    m.residualScale = checkedResidualScale(meta, path, "metadata");
    m.upsampling = checkedUpsampling(meta, path, "metadata");
    if (m.version == kFirstGuidedModelVersion && m.upsampling == Upsampling::DepthGuided)
        throwInputError(path, kFirstGuidedRefusal);
    m.normalization = meta.value("normalization").toString().toStdString();
    if (m.normalization != "input-max")
        throwInputError(path, "normalization '" + m.normalization + "' is not supported (input-max)");
    m.training = meta.value("training").toObject();
    m.toolVersion = meta.value("tool_version").toString().toStdString();
    return m;
}

ModelMetadata parseCheckpointMetadata(const std::string& text, const std::string& path)
{
    const QJsonObject meta = parseObject(text, path, "checkpoint");
    const QString format = meta.value("format").toString();
    if (format == QLatin1String("tofmpi-checkpoint-3"))
        throwInputError(path, kFirstGuidedRefusal);
    if (format != QLatin1String("tofmpi-checkpoint") && format != QLatin1String("tofmpi-checkpoint-2") &&
        format != QLatin1String("tofmpi-checkpoint-4"))
        throwInputError(path, "its checkpoint metadata is not that of a tofmpi training checkpoint");
    ModelMetadata m;
    m.checkpoint = true;
    m.backbone = checkedBackbone(meta, path, "checkpoint");
    m.head = checkedHead(meta, path, "checkpoint");
    m.input = checkedInput(meta, path, "checkpoint");
    m.residualScale = checkedResidualScale(meta, path, "checkpoint");
    m.upsampling = checkedUpsampling(meta, path, "checkpoint");
    m.epochsDone = meta.value("epochs_done").toInt(-1);
    if (m.epochsDone < 0)
        throwInputError(path, "the checkpoint has no valid epoch count");
    m.training["dataset"] = meta.value("dataset");
    m.training["checkpoint_epoch"] = m.epochsDone;
    return m;
}

} // namespace tofmpi
