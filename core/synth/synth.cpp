#include "synth/synth.h"

#include "common/error.h"
#include "common/files.h"
#include "geometry/sidecar.h"
#include "io/adi_bin_writer.h"
#include "tofmpi/version.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <opencv2/core.hpp>

#include <cmath>

namespace tofmpi {

namespace {

void require(bool ok, const std::string& what)
{
    if (!ok)
        throwUsageError("synth: " + what);
}

bool finite(std::initializer_list<double> v)
{
    for (double x : v)
        if (!std::isfinite(x))
            return false;
    return true;
}

} // namespace

const char* mpiModelName(MpiModel m)
{
    return m == MpiModel::Physical ? "physical" : "heuristic";
}

MpiModel parseMpiModel(const std::string& s)
{
    if (s == "heuristic")
        return MpiModel::Heuristic;
    if (s == "physical")
        return MpiModel::Physical;
    throwUsageError("--mpi-model must be heuristic or physical, not '" + s + "'");
}

void SynthParams::validate() const
{
    require(finite({hfovDeg, cameraHeightM, pitchDeg, pitchSweepDeg, yawSweepDeg, walkM, roomWidthM,
                    wallDistanceM, roomHeightM, mpiAmplitudeMm, mpiDecayM, mpiWallFactor,
                    noiseRelative, holeFraction, maxRangeM}),
            "parameters must be finite numbers");
    require(frames >= 1 && frames <= 100000, "frames must be 1..100000");
    require(width >= 16 && width <= 4096 && height >= 16 && height <= 4096,
            "width and height must be 16..4096");
    require(hfovDeg > 5 && hfovDeg < 170, "field of view must be 5..170 deg");
    if (sensor.valid()) {
        validateCamera(sensor, "the synthetic sensor's camera");
        require(sensor.width == width && sensor.height == height, "the sensor camera's size must be the frames' size");
        require(sensor.depthKind == depthKind, "the sensor camera's depth kind must be the frames' depth kind");
        require(!(writeXyz && sensor.usesDistortion()), "the XYZ plane is written for pinhole cameras only");
    }
    require(cameraHeightM > 0.05 && cameraHeightM < roomHeightM - 0.05,
            "camera height must be inside the room (0.05 m .. room height - 0.05 m)");
    require(std::abs(pitchDeg) + std::abs(pitchSweepDeg) / 2 < 89, "pitch must stay within +-89 deg");
    require(std::abs(yawSweepDeg) < 120, "yaw sweep must be below 120 deg");
    require(roomWidthM > 0.5 && roomWidthM < 100, "room width must be 0.5..100 m");
    require(wallDistanceM > walkM + 0.3 && wallDistanceM < 100,
            "wall distance must exceed the walk by 0.3 m and be below 100 m");
    require(roomHeightM > 0.5 && roomHeightM < 50, "room height must be 0.5..50 m");
    require(boxes >= 0 && boxes <= 20, "boxes must be 0..20");
    require(mpiAmplitudeMm >= 0 && mpiAmplitudeMm <= 1000, "MPI amplitude must be 0..1000 mm");
    require(mpiDecayM > 0 && mpiDecayM <= 10, "MPI decay must be 0..10 m");
    require(mpiWallFactor >= 0 && mpiWallFactor <= 2, "MPI wall factor must be 0..2");
    require(noiseRelative >= 0 && noiseRelative <= 0.2, "relative noise must be 0..0.2");
    require(holeFraction >= 0 && holeFraction < 1, "hole fraction must be 0..1");
    require(holeBlobs >= 0 && holeBlobs <= 1000, "hole blobs must be 0..1000");
    require(maxRangeM > 0.1 && maxRangeM <= 65, "max range must be 0.1..65 m");
    if (mpiModel == MpiModel::Physical)
        physical.validate();
}

CameraModel SynthParams::camera() const
{
    if (sensor.valid())
        return sensor;
    CameraModel c;
    c.width = width;
    c.height = height;
    c.K.fx = c.K.fy = (width / 2.0) / std::tan(hfovDeg * M_PI / 360.0);
    c.K.cx = (width - 1) / 2.0;
    c.K.cy = (height - 1) / 2.0;
    c.depthKind = depthKind;
    c.source = IntrinsicsSource::Sidecar;
    c.sourceDetail = "tofmpi synth";
    return c;
}

SynthOutput synthesizeRecording(const std::string& path, const SynthParams& p,
                                const std::function<void(int, int)>& progress)
{
    p.validate();
    if (path.empty())
        throwUsageError("synth: no output file given");
    SynthOutput out;
    out.recording = path;
    out.cameraJson = cameraSidecarPath(path);
    out.truthJson = path + ".truth.json";
    out.truthBin = path + ".truth.bin";
    const CameraModel cam = p.camera();

    AdiBinWriter rec(path), truth(out.truthBin);
    QJsonArray framesJson;
    const double fps = 10.0;
    for (int k = 0; k < p.frames; ++k) {
        const SynthFrame f = renderSynthFrame(p, k);
        AdiBinMetadata m;
        m.outputConfiguration = p.writeAb ? 3 : 0;
        m.frameNumber = std::uint32_t(k + 1);
        m.imagerMode = 2;
        m.numberOfPhases = 9;
        m.numberOfFrequencies = 3;
        const double ts = k / fps;
        m.elapsedTimeSeconds = std::uint32_t(ts);
        m.elapsedTimeFractional = std::uint32_t((ts - std::floor(ts)) * 4294967296.0);
        m.sensorTemperature = 38;
        m.laserTemperature = 41;
        cv::Mat xyz;
        if (p.writeXyz) {
            xyz.create(p.height, p.width, CV_16SC3);
            for (int v = 0; v < p.height; ++v)
                for (int u = 0; u < p.width; ++u) {
                    const double x = (u - cam.K.cx) / cam.K.fx, y = (v - cam.K.cy) / cam.K.fy;
                    double z = f.depth.at<std::uint16_t>(v, u);
                    if (p.depthKind == DepthKind::Radial)
                        z /= std::sqrt(1 + x * x + y * y);
                    xyz.at<cv::Vec3s>(v, u) = cv::Vec3s(cv::saturate_cast<short>(x * z),
                                                        cv::saturate_cast<short>(y * z),
                                                        cv::saturate_cast<short>(z));
                }
        }
        rec.writeFrame(m, f.depth, p.writeAb ? f.ab : cv::Mat(), cv::Mat(), xyz);
        // The physical model's truth also holds its noise-free MPI bias (mm along the ray) in
        // the confidence plane.
        truth.writeFrame(m, f.trueDepth, f.labels, p.mpiModel == MpiModel::Physical ? f.mpiMm : cv::Mat());

        QJsonObject fj;
        fj["index"] = k;
        fj["pitch_deg"] = f.pitchDeg;
        fj["yaw_deg"] = f.yawDeg;
        fj["position_m"] = QJsonArray{f.positionM.x(), f.positionM.y(), f.positionM.z()};
        QJsonObject plane;
        plane["normal"] = QJsonArray{f.floor.normal.x(), f.floor.normal.y(), f.floor.normal.z()};
        plane["d"] = f.floor.d;
        fj["floor_plane"] = plane;
        fj["floor_pixels"] = cv::countNonZero(f.labels == LabelFloor);
        double mpiMax = 0;
        cv::minMaxLoc(f.mpiMm, nullptr, &mpiMax);
        fj["mpi_max_mm"] = mpiMax;
        if (p.mpiModel == MpiModel::Physical) {
            std::vector<float> b;
            for (int i = 0; i < int(f.labels.total()); ++i)
                if (f.labels.at<std::uint16_t>(i) == LabelFloor)
                    b.push_back(f.mpiMm.at<float>(i));
            if (!b.empty()) {
                std::nth_element(b.begin(), b.begin() + long(b.size() / 2), b.end());
                fj["floor_mpi_median_mm"] = b[b.size() / 2];
            }
            QJsonObject albedo;
            albedo["floor"] = f.floorAlbedo;
            albedo["walls"] = f.wallAlbedo;
            albedo["ceiling"] = f.ceilingAlbedo;
            albedo["boxes"] = f.boxAlbedo;
            fj["albedo"] = albedo;
        }
        framesJson.append(fj);
        if (progress)
            progress(k + 1, p.frames);
    }
    QJsonObject params;
    params["frames"] = p.frames;
    params["seed"] = QString::number(p.seed);
    params["width"] = p.width;
    params["height"] = p.height;
    params["hfov_deg"] = p.hfovDeg;
    params["depth_kind"] = QString::fromStdString(depthKindName(p.depthKind));
    params["camera_height_m"] = p.cameraHeightM;
    params["pitch_deg"] = p.pitchDeg;
    params["pitch_sweep_deg"] = p.pitchSweepDeg;
    params["yaw_sweep_deg"] = p.yawSweepDeg;
    params["walk_m"] = p.walkM;
    params["room_width_m"] = p.roomWidthM;
    params["wall_distance_m"] = p.wallDistanceM;
    params["room_height_m"] = p.roomHeightM;
    params["boxes"] = p.boxes;
    params["mpi_model"] = mpiModelName(p.mpiModel);
    if (p.mpiModel == MpiModel::Physical) {
        QJsonObject ph;
        ph["floor_albedo"] = p.physical.floorAlbedo;
        ph["wall_albedo"] = p.physical.wallAlbedo;
        ph["ceiling_albedo"] = p.physical.ceilingAlbedo;
        ph["box_albedo"] = p.physical.boxAlbedo;
        ph["albedo_jitter"] = p.physical.albedoJitter;
        ph["pulse_ns"] = p.physical.pulseNs;
        ph["patch_step"] = p.physical.patchStep;
        ph["receiver_step"] = p.physical.receiverStep;
        ph["noise_at_1m_m"] = p.physical.noiseAtOneMetreM;
        ph["min_signal"] = p.physical.minSignal;
        params["physical"] = ph;
    }
    params["mpi_amplitude_mm"] = p.mpiAmplitudeMm;
    params["mpi_decay_m"] = p.mpiDecayM;
    params["mpi_wall_factor"] = p.mpiWallFactor;
    params["noise_relative"] = p.noiseRelative;
    params["hole_fraction"] = p.holeFraction;
    params["hole_blobs"] = p.holeBlobs;
    params["max_range_m"] = p.maxRangeM;
    QJsonObject doc;
    doc["generator"] = "tofmpi synth";
    doc["tool_version"] = TOFMPI_VERSION;
    doc["params"] = params;
    doc["camera"] = cameraToJson(cam);
    std::string truthBin = "true depth (same depth kind, mm) in the depth plane; surface label in the AB plane: "
                           "0 none, 1 floor, 2 back wall, 3 left wall, 4 right wall, 5 ceiling, 6 rear wall, "
                           "10+k box k";
    if (p.mpiModel == MpiModel::Physical)
        truthBin += "; the noise-free MPI bias (mm along the ray, float) in the confidence plane";
    doc["truth_bin"] = QString::fromStdString(truthBin);
    doc["floor_plane_convention"] = "camera coordinates (x right, y down, z forward, metres); "
                                    "n . p + d = 0; n points towards the camera";
    doc["frames"] = framesJson;

    writeCameraJson(out.cameraJson, cam);
    writeFileAtomically(out.truthJson, QJsonDocument(doc).toJson(QJsonDocument::Indented));
    truth.finish();
    rec.finish();
    out.frames = p.frames;
    return out;
}

} // namespace tofmpi
