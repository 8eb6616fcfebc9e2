#include "model/model_file.h"

#include "common/error.h"
#include "common/files.h"
#include "tofmpi/version.h"

#include <QJsonDocument>

#include <sstream>

namespace tofmpi {

namespace {
constexpr const char* kMetaKey = "tofmpi_metadata";
constexpr const char* kFormat = "tofmpi-fpn";
constexpr std::int64_t kMaxModelBytes = std::int64_t(2) << 30;
} // namespace

void saveModel(const std::string& path, Fpn& model, ModelInfo info)
{
    info.toolVersion = TOFMPI_VERSION;
    QJsonObject meta;
    meta["format"] = kFormat;
    meta["version"] = ModelInfo::kFormatVersion;
    meta["architecture"] = "fpn-resnet";
    meta["backbone"] = info.fpn.backbone;
    meta["normalization"] = QString::fromStdString(info.normalization);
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

LoadedModel loadModel(const std::string& path)
{
    const QByteArray bytes = readWholeFile(path, kMaxModelBytes);
    torch::serialize::InputArchive archive;
    try {
        archive.load_from(bytes.constData(), std::size_t(bytes.size()));
    } catch (const c10::Error&) {
        throwInputError(path, "not a tofmpi model file (not a torch archive written by 'tofmpi train')");
    }
    c10::IValue metaValue;
    if (!archive.try_read(kMetaKey, metaValue) || !metaValue.isString())
        throwInputError(path, "a torch archive without tofmpi metadata: not a tofmpi model file");
    QJsonParseError err{};
    const QJsonObject meta = QJsonDocument::fromJson(QByteArray::fromStdString(metaValue.toStringRef()), &err).object();
    if (err.error != QJsonParseError::NoError || meta.value("format").toString() != QLatin1String(kFormat))
        throwInputError(path, "its metadata is not that of a tofmpi FPN model");
    const int version = meta.value("version").toInt(-1);
    if (version < 1)
        throwInputError(path, "its metadata has no valid format version");
    if (version > ModelInfo::kFormatVersion)
        throwInputError(path, "written by a newer tofmpi (model format " + std::to_string(version) +
                                  "); this tofmpi reads format " + std::to_string(ModelInfo::kFormatVersion));
    if (meta.value("architecture").toString() != QLatin1String("fpn-resnet"))
        throwInputError(path, "architecture '" + meta.value("architecture").toString().toStdString() +
                                  "' is not the FPN this tofmpi builds (fpn-resnet)");
    LoadedModel m;
    m.info.fpn.backbone = meta.value("backbone").toInt(-1);
    m.info.normalization = meta.value("normalization").toString().toStdString();
    m.info.training = meta.value("training").toObject();
    m.info.toolVersion = meta.value("tool_version").toString().toStdString();
    if (m.info.normalization != "input-max")
        throwInputError(path, "normalization '" + m.info.normalization + "' is not supported (input-max)");
    try {
        m.info.fpn.validate();
    } catch (const Error& e) {
        throwInputError(path, std::string("its metadata names an unsupported backbone: ") + e.what());
    }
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

} // namespace tofmpi
