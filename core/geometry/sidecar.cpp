#include "geometry/sidecar.h"

#include "common/error.h"
#include "common/files.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>

#include <cmath>
#include <cstring>

namespace tofmpi {

namespace {
const char* const kCoeffNames[8] = {"k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6"};

double number(const QJsonObject& o, const char* key, const std::string& ctx, bool required,
              double fallback = 0)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined()) {
        if (required)
            throwInputError(ctx, std::string("camera JSON lacks the number '") + key + "'");
        return fallback;
    }
    if (!v.isDouble() || !std::isfinite(v.toDouble()))
        throwInputError(ctx, std::string("camera JSON key '") + key + "' is not a finite number");
    return v.toDouble();
}
} // namespace

std::string cameraSidecarPath(const std::string& recordingPath)
{
    const QFileInfo fi(QString::fromStdString(recordingPath));
    if (fi.isDir())
        return (fi.absoluteFilePath() + "/camera.json").toStdString();
    return recordingPath + ".camera.json";
}

QJsonObject cameraToJson(const CameraModel& c)
{
    QJsonObject o;
    o["width"] = c.width;
    o["height"] = c.height;
    o["fx"] = c.K.fx;
    o["fy"] = c.K.fy;
    o["cx"] = c.K.cx;
    o["cy"] = c.K.cy;
    o["depth_kind"] = QString::fromStdString(depthKindName(c.depthKind));
    QJsonObject d;
    d["model"] = QString::fromStdString(distortionModelName(c.distortion.model));
    const int n = c.distortion.model == DistortionModel::Rational ? 8
                  : c.distortion.model == DistortionModel::BrownConrady ? 5
                                                                         : 0;
    for (int i = 0; i < n; ++i)
        d[kCoeffNames[i]] = c.distortion.coeffs[std::size_t(i)];
    o["distortion"] = d;
    o["undistort"] = c.undistort;
    o["source"] = QString::fromStdString(intrinsicsSourceName(c.source));
    if (!c.sourceDetail.empty())
        o["source_detail"] = QString::fromStdString(c.sourceDetail);
    return o;
}

CameraModel cameraFromJson(const QJsonObject& o, const std::string& ctx)
{
    CameraModel c;
    // Sizes are checked before the cast (found by fuzzing: a huge width cast to int is undefined).
    for (const char* key : {"width", "height"}) {
        const double v = number(o, key, ctx, false, 0);
        if (!(v >= 0 && v <= 65535 && v == std::floor(v)))
            throwInputError(ctx, std::string("camera JSON ") + key + " must be a whole number 0..65535");
        (std::strcmp(key, "width") == 0 ? c.width : c.height) = int(v);
    }
    c.K.fx = number(o, "fx", ctx, true);
    c.K.fy = number(o, "fy", ctx, true);
    c.K.cx = number(o, "cx", ctx, true);
    c.K.cy = number(o, "cy", ctx, true);
    if (!(c.K.fx > 0) || !(c.K.fy > 0))
        throwInputError(ctx, "camera JSON focal lengths fx, fy must be positive");
    if (c.width < 0 || c.height < 0 || c.width > 65535 || c.height > 65535)
        throwInputError(ctx, "camera JSON width/height out of range");
    const QJsonValue kind = o.value("depth_kind");
    if (!kind.isUndefined()) {
        if (!kind.isString())
            throwInputError(ctx, "camera JSON key 'depth_kind' must be \"z\" or \"radial\"");
        try {
            c.depthKind = parseDepthKind(kind.toString().toStdString());
        } catch (const Error& e) {
            throwInputError(ctx, e.what());
        }
    }
    const QJsonValue dist = o.value("distortion");
    if (dist.isObject()) {
        const QJsonObject d = dist.toObject();
        try {
            c.distortion.model = parseDistortionModel(d.value("model").toString("none").toStdString());
        } catch (const Error& e) {
            throwInputError(ctx, e.what());
        }
        for (int i = 0; i < 8; ++i)
            c.distortion.coeffs[std::size_t(i)] = number(d, kCoeffNames[i], ctx, false, 0);
        if (c.distortion.model == DistortionModel::BrownConrady)
            for (int i = 5; i < 8; ++i)
                c.distortion.coeffs[std::size_t(i)] = 0;
    } else if (!dist.isUndefined()) {
        throwInputError(ctx, "camera JSON key 'distortion' must be an object");
    }
    c.undistort = o.value("undistort").toBool(true);
    return c;
}

CameraModel readCameraJson(const std::string& file, bool* hasDepthKind)
{
    const QByteArray bytes = readWholeFile(file, 1 << 20);
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &err);
    if (doc.isNull() || !doc.isObject())
        throwInputError(file, "not a JSON object (" + err.errorString().toStdString() + " at byte " +
                                  std::to_string(err.offset) + ")");
    CameraModel c = cameraFromJson(doc.object(), file);
    if (hasDepthKind)
        *hasDepthKind = doc.object().contains("depth_kind");
    c.source = IntrinsicsSource::Sidecar;
    c.sourceDetail = file;
    return c;
}

std::optional<CameraModel> readCameraSidecar(const std::string& recordingPath, bool* hasDepthKind)
{
    const std::string path = cameraSidecarPath(recordingPath);
    if (!QFileInfo::exists(QString::fromStdString(path)))
        return std::nullopt;
    return readCameraJson(path, hasDepthKind);
}

void writeCameraJson(const std::string& file, const CameraModel& camera)
{
    QJsonObject o = cameraToJson(camera);
    o.remove("source");
    o.remove("source_detail");
    writeFileAtomically(file, QJsonDocument(o).toJson(QJsonDocument::Indented));
}

} // namespace tofmpi
