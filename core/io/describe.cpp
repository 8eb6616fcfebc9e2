#include "io/describe.h"

#include "geometry/sidecar.h"
#include "io/depth_stats.h"

#include <QJsonArray>

namespace tofmpi {

QJsonObject describeRecording(const Recording& rec)
{
    const RecordingInfo& info = rec.info();
    QJsonObject o;
    o["path"] = QString::fromStdString(info.path);
    o["bytes"] = double(info.bytes);
    o["format"] = QString::fromStdString(formatName(info.format));
    o["format_detail"] = QString::fromStdString(info.formatDetail);
    o["frames"] = info.frames;
    o["width"] = info.width;
    o["height"] = info.height;
    QJsonArray planes;
    for (const auto& p : info.planes)
        planes.append(QString::fromStdString(p));
    o["planes"] = planes;
    o["depth_kind"] = QString::fromStdString(depthKindName(info.camera.depthKind));
    QJsonObject cam = cameraToJson(info.camera);
    cam.remove("width");
    cam.remove("height");
    cam.remove("depth_kind");
    o["intrinsics"] = cam;
    QJsonObject header;
    for (const auto& [k, v] : info.header)
        header[QString::fromStdString(k)] = QString::fromStdString(v);
    o["header"] = header;
    QJsonArray warnings;
    for (const auto& w : info.warnings)
        warnings.append(QString::fromStdString(w));
    o["warnings"] = warnings;
    if (info.frames > 0) {
        const Frame f = rec.readFrame(0);
        const DepthStats s = depthStats(f.depth);
        QJsonObject st;
        st["valid_fraction"] = s.validFraction();
        st["valid_pixels"] = double(s.valid);
        st["min_mm"] = s.minMm;
        st["max_mm"] = s.maxMm;
        st["mean_mm"] = s.meanMm;
        st["median_mm"] = s.medianMm;
        st["std_mm"] = s.stdMm;
        st["frame_number"] = double(f.meta.frameNumber);
        st["timestamp_s"] = f.meta.timestampS;
        if (f.meta.hasTemperatures) {
            st["sensor_temperature_c"] = f.meta.sensorTemperatureC;
            st["laser_temperature_c"] = f.meta.laserTemperatureC;
        }
        o["first_frame"] = st;
    }
    return o;
}

} // namespace tofmpi
