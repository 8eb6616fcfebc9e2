#include "geometry/presets.h"

#include "common/error.h"

#include <algorithm>
#include <cctype>

namespace tofmpi {

namespace {

CameraModel make(int w, int h, Intrinsics k, DepthKind kind, const std::string& name,
                 Distortion d = {}, bool undistort = true)
{
    CameraModel c;
    c.width = w;
    c.height = h;
    c.K = k;
    c.distortion = d;
    c.undistort = undistort;
    c.depthKind = kind;
    c.source = IntrinsicsSource::Preset;
    c.sourceDetail = name;
    return c;
}

std::vector<CameraPreset> buildPresets()
{
    std::vector<CameraPreset> p;
    // ADSD3500 nominal values (ADI sample calibration for the module family). The sample's
    // distortion coefficients are not published for this file, and the XYZ planes of the
    // shared recordings fit a pure pinhole, so the nominal presets carry no distortion.
    p.push_back({"adsd3500-1024", "ADSD3500 / ADTF3175 1024x1024 nominal, radial depth",
                 make(1024, 1024, {505.096, 505.309, 512.240, 517.751}, DepthKind::Radial,
                      "adsd3500-1024")});
    p.push_back({"adsd3500-512", "ADSD3500 / ADTF3175 512x512 (QMP) nominal, radial depth",
                 make(512, 512, {252.548, 252.655, 256.120, 258.876}, DepthKind::Radial,
                      "adsd3500-512")});
    Distortion eeprom;
    eeprom.model = DistortionModel::BrownConrady;
    eeprom.coeffs = {-0.184856, 0.038974, -0.000363, -0.000302, 0.012445, 0, 0, 0};
    // aditof-demo depth is Z and (from SDK v3.1) already undistorted: coefficients are kept
    // as metadata, back-projection is pinhole.
    p.push_back({"ad96tof1-eeprom", "AD-96TOF1-EBZ 640x480 (EEPROM dump), Z depth",
                 make(640, 480, {391.933, 388.347, 344.485, 239.732}, DepthKind::Z,
                      "ad96tof1-eeprom", eeprom, false)});
    p.push_back({"pico-zense", "Pico Zense 640x360 of the paper's reference code, Z depth",
                 make(640, 360,
                      {460.58518931365654, 460.2679961517268, 334.0805877590529,
                       169.80766383231037},
                      DepthKind::Z, "pico-zense")});
    return p;
}

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

} // namespace

const std::vector<CameraPreset>& cameraPresets()
{
    static const std::vector<CameraPreset> presets = buildPresets();
    return presets;
}

const CameraPreset& cameraPreset(const std::string& name)
{
    const std::string n = lower(name);
    std::string names;
    for (const auto& p : cameraPresets()) {
        if (p.name == n)
            return p;
        names += (names.empty() ? "" : ", ") + p.name;
    }
    throwUsageError("unknown camera preset '" + name + "' (known: " + names + ")");
}

std::optional<CameraPreset> presetForSize(int width, int height)
{
    std::optional<CameraPreset> found;
    for (const auto& p : cameraPresets()) {
        if (p.camera.width == width && p.camera.height == height) {
            if (found)
                return std::nullopt;
            found = p;
        }
    }
    return found;
}

} // namespace tofmpi
