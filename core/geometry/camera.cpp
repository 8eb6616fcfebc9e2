#include "geometry/camera.h"

#include "common/error.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

namespace tofmpi {

bool Distortion::isZero() const
{
    return model == DistortionModel::None ||
           std::all_of(coeffs.begin(), coeffs.end(), [](double c) { return c == 0.0; });
}

bool Intrinsics::valid() const
{
    return std::isfinite(fx) && std::isfinite(fy) && std::isfinite(cx) && std::isfinite(cy) &&
           fx > 0 && fy > 0;
}

CameraModel CameraModel::scaledTo(int newWidth, int newHeight) const
{
    CameraModel out = *this;
    if (width <= 0 || height <= 0 || (newWidth == width && newHeight == height))
        return out;
    const double sx = double(newWidth) / width, sy = double(newHeight) / height;
    out.width = newWidth;
    out.height = newHeight;
    out.K.fx = K.fx * sx;
    out.K.fy = K.fy * sy;
    out.K.cx = (K.cx + 0.5) * sx - 0.5;
    out.K.cy = (K.cy + 0.5) * sy - 0.5;
    return out;
}

bool CameraModel::sameGeometry(const CameraModel& o) const
{
    return width == o.width && height == o.height && K.fx == o.K.fx && K.fy == o.K.fy &&
           K.cx == o.K.cx && K.cy == o.K.cy && depthKind == o.depthKind &&
           usesDistortion() == o.usesDistortion() &&
           (!usesDistortion() || (distortion.model == o.distortion.model &&
                                  distortion.coeffs == o.distortion.coeffs));
}

std::string distortionModelName(DistortionModel m)
{
    switch (m) {
    case DistortionModel::None: return "none";
    case DistortionModel::BrownConrady: return "brown";
    case DistortionModel::Rational: return "rational";
    }
    return "none";
}

std::string depthKindName(DepthKind k) { return k == DepthKind::Radial ? "radial" : "z"; }

std::string intrinsicsSourceName(IntrinsicsSource s)
{
    switch (s) {
    case IntrinsicsSource::None: return "none";
    case IntrinsicsSource::Preset: return "preset";
    case IntrinsicsSource::Estimated: return "estimated";
    case IntrinsicsSource::Header: return "header";
    case IntrinsicsSource::Sidecar: return "sidecar";
    case IntrinsicsSource::User: return "user";
    }
    return "none";
}

static std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

DepthKind parseDepthKind(const std::string& text)
{
    const std::string t = lower(text);
    if (t == "z")
        return DepthKind::Z;
    if (t == "radial")
        return DepthKind::Radial;
    throwUsageError("unknown depth kind '" + text + "' (expected z or radial)");
}

DistortionModel parseDistortionModel(const std::string& text)
{
    const std::string t = lower(text);
    if (t == "none")
        return DistortionModel::None;
    if (t == "brown" || t == "brown-conrady" || t == "plumb_bob")
        return DistortionModel::BrownConrady;
    if (t == "rational")
        return DistortionModel::Rational;
    throwUsageError("unknown distortion model '" + text + "' (expected none, brown or rational)");
}

void validateCamera(const CameraModel& cam, const std::string& context)
{
    std::ostringstream why;
    if (cam.width <= 0 || cam.height <= 0)
        why << "camera size " << cam.width << "x" << cam.height << " is not positive";
    else if (!std::isfinite(cam.K.fx) || !std::isfinite(cam.K.fy) || cam.K.fx <= 0 ||
             cam.K.fy <= 0)
        why << "focal lengths fx=" << cam.K.fx << " fy=" << cam.K.fy
            << " must be finite and positive";
    else if (!std::isfinite(cam.K.cx) || !std::isfinite(cam.K.cy))
        why << "principal point cx=" << cam.K.cx << " cy=" << cam.K.cy << " is not finite";
    else if (std::any_of(cam.distortion.coeffs.begin(), cam.distortion.coeffs.end(),
                         [](double c) { return !std::isfinite(c); }))
        why << "distortion coefficients are not finite";
    const std::string w = why.str();
    if (!w.empty())
        throwInputError(context, "invalid intrinsics: " + w);
}

} // namespace tofmpi
