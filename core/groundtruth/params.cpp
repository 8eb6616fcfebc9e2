#include "groundtruth/params.h"

#include "common/error.h"

#include <QJsonArray>
#include <QJsonObject>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

namespace tofmpi {

namespace {
std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

void check(bool ok, const std::string& what)
{
    if (!ok)
        throwUsageError("ground truth: " + what);
}
} // namespace

void GroundTruthParams::validate() const
{
    auto finite = [](double v) { return std::isfinite(v); };
    check(finite(looseThresholdM) && looseThresholdM > 0 && looseThresholdM <= 10,
          "loose threshold must be a number in (0, 10] m");
    check(finite(tightThresholdM) && tightThresholdM > 0 && tightThresholdM <= 10,
          "tight threshold must be a number in (0, 10] m");
    check(finite(looseAngleDeg) && looseAngleDeg > 0 && looseAngleDeg < 90,
          "loose angle must be in (0, 90) deg");
    check(finite(tightAngleDeg) && tightAngleDeg > 0 && tightAngleDeg < 90,
          "tight angle must be in (0, 90) deg");
    check(axis.allFinite() && axis.norm() > 1e-9, "plane axis must be a finite, non-zero vector");
    check(maxIterations >= 1 && maxIterations <= 1000000, "iterations must be 1..1000000");
    check(finite(probability) && probability > 0 && probability < 1,
          "success probability must be in (0, 1)");
    check(minInliers >= 3, "minimum inliers must be at least 3");
    check(finite(maxNormalDisagreementDeg) && maxNormalDisagreementDeg >= 0 &&
              maxNormalDisagreementDeg <= 90,
          "normal disagreement limit must be in [0, 90] deg");
    check(finite(normalAngleDeg) && normalAngleDeg > 0 && normalAngleDeg <= 90,
          "normal filter angle must be in (0, 90] deg");
    check(normalWindow >= 2 && normalWindow <= 64, "normal block must be 2..64 px");
    check(refineWindow == 0 || (refineWindow >= 2 && refineWindow <= 512),
          "refinement window must be 0 (auto) or 2..512 px");
    check(finite(refineRejectSigma) && refineRejectSigma > 0 && refineRejectSigma <= 100,
          "refinement rejection must be in (0, 100] sigma");
}

GroundTruthParams groundTruthPreset(const std::string& name)
{
    const std::string n = lower(name);
    GroundTruthParams p;
    if (n == "paper")
        return p;
    if (n == "reference") {
        p.looseThresholdM = 0.13;
        p.looseAngleDeg = 20;
        p.tightThresholdM = 0.03;
        p.tightAngleDeg = 23;
        p.maxIterations = 1000;
        p.mode = GtMode::Reference;
        p.tightOnLooseInliers = false;
        p.projection = ProjectionMode::OrthogonalTruncating;
        p.maxNormalDisagreementDeg = 10;
        p.axisSource = AxisSource::Camera;
        return p;
    }
    throwUsageError("unknown ground-truth preset '" + name + "' (known: paper, reference)");
}

std::vector<std::string> groundTruthPresetNames() { return {"paper", "reference"}; }

Eigen::Vector3d axisFromPitch(double pitchDeg)
{
    const double t = pitchDeg * M_PI / 180.0;
    return {0.0, -std::cos(t), -std::sin(t)};
}

std::string axisSourceName(AxisSource s)
{
    switch (s) {
    case AxisSource::Auto: return "auto";
    case AxisSource::Camera: return "camera";
    case AxisSource::User: return "user";
    case AxisSource::Recording: return "recording";
    }
    return "auto";
}

AxisSource parseAxisSource(const std::string& text)
{
    const std::string t = lower(text);
    if (t == "auto")
        return AxisSource::Auto;
    if (t == "camera")
        return AxisSource::Camera;
    if (t == "user")
        return AxisSource::User;
    if (t == "recording")
        return AxisSource::Recording;
    throwUsageError("unknown floor axis source '" + text + "' (expected auto, camera, user or recording)");
}

void setGtMode(GroundTruthParams& p, GtMode mode)
{
    p.mode = mode;
    p.tightOnLooseInliers = mode != GtMode::Reference;
    p.projection = mode == GtMode::Reference ? ProjectionMode::OrthogonalTruncating : ProjectionMode::Ray;
}

std::string gtModeName(GtMode m)
{
    switch (m) {
    case GtMode::Robust: return "robust";
    case GtMode::Plain: return "plain";
    case GtMode::Reference: return "reference";
    case GtMode::Physical: return "physical";
    }
    return "robust";
}

GtMode parseGtMode(const std::string& text)
{
    const std::string t = lower(text);
    if (t == "robust")
        return GtMode::Robust;
    if (t == "plain")
        return GtMode::Plain;
    if (t == "reference")
        return GtMode::Reference;
    if (t == "physical")
        return GtMode::Physical;
    throwUsageError("unknown ground-truth mode '" + text + "' (expected robust, plain, reference or physical)");
}

std::string projectionName(ProjectionMode m)
{
    return m == ProjectionMode::Ray ? "ray" : "orthogonal";
}

ProjectionMode parseProjection(const std::string& text)
{
    const std::string t = lower(text);
    if (t == "ray")
        return ProjectionMode::Ray;
    if (t == "orthogonal" || t == "reference")
        return ProjectionMode::OrthogonalTruncating;
    throwUsageError("unknown projection '" + text + "' (expected ray or orthogonal)");
}

QJsonObject paramsToJson(const GroundTruthParams& p)
{
    QJsonObject o;
    o["loose_threshold_m"] = p.looseThresholdM;
    o["loose_angle_deg"] = p.looseAngleDeg;
    o["tight_threshold_m"] = p.tightThresholdM;
    o["tight_angle_deg"] = p.tightAngleDeg;
    o["axis"] = QJsonArray{p.axis.x(), p.axis.y(), p.axis.z()};
    o["axis_source"] = QString::fromStdString(axisSourceName(p.axisSource));
    o["iterations"] = p.maxIterations;
    o["probability"] = p.probability;
    o["seed"] = QString::number(p.seed);
    o["min_inliers"] = p.minInliers;
    o["mode"] = QString::fromStdString(gtModeName(p.mode));
    o["tight_on_loose_inliers"] = p.tightOnLooseInliers;
    o["projection"] = QString::fromStdString(projectionName(p.projection));
    o["max_normal_disagreement_deg"] = p.maxNormalDisagreementDeg;
    o["normal_angle_deg"] = p.normalAngleDeg;
    o["normal_window"] = p.normalWindow;
    o["refine_window"] = p.refineWindow;
    o["refine_reject_sigma"] = p.refineRejectSigma;
    return o;
}

GroundTruthParams paramsFromJson(const QJsonObject& o, const std::string& context)
{
    GroundTruthParams p;
    auto num = [&](const char* key, double& out) {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            return;
        if (!v.isDouble())
            throwInputError(context, std::string("ground-truth parameter '") + key + "' is not a number");
        out = v.toDouble();
    };
    auto integer = [&](const char* key, int& out) {
        double v = out;
        num(key, v);
        if (v != std::floor(v) || std::abs(v) > 1e9)
            throwInputError(context, std::string("ground-truth parameter '") + key + "' is not an integer");
        out = int(v);
    };
    try {
        num("loose_threshold_m", p.looseThresholdM);
        num("loose_angle_deg", p.looseAngleDeg);
        num("tight_threshold_m", p.tightThresholdM);
        num("tight_angle_deg", p.tightAngleDeg);
        const QJsonArray axis = o.value("axis").toArray();
        if (axis.size() == 3)
            p.axis = {axis[0].toDouble(), axis[1].toDouble(), axis[2].toDouble()};
        else if (o.contains("axis"))
            throwInputError(context, "ground-truth parameter 'axis' must be 3 numbers");
        // Files from before the axis source (tofmpi 0.1) hold the axis they used: keep it.
        if (o.contains("axis_source"))
            p.axisSource = parseAxisSource(o.value("axis_source").toString().toStdString());
        else if (o.contains("axis"))
            p.axisSource = AxisSource::User;
        integer("iterations", p.maxIterations);
        num("probability", p.probability);
        if (o.contains("seed")) {
            // A string (exact for any 64-bit seed) or a number that is a whole, non-negative
            // integer a double holds exactly (found by fuzzing: casting 1e30 or -1 is undefined).
            bool ok = false;
            p.seed = o.value("seed").toString().toULongLong(&ok);
            if (!ok) {
                const double d = o.value("seed").toDouble(-1);
                if (!(d >= 0 && d <= 9007199254740992.0 && d == std::floor(d)))
                    throwInputError(context, "ground-truth parameter 'seed' is not a non-negative integer "
                                             "(a number up to 2^53, or a string)");
                p.seed = std::uint64_t(d);
            }
        }
        integer("min_inliers", p.minInliers);
        if (o.contains("mode"))
            p.mode = parseGtMode(o.value("mode").toString().toStdString());
        p.tightOnLooseInliers = o.value("tight_on_loose_inliers").toBool(p.tightOnLooseInliers);
        if (o.contains("projection"))
            p.projection = parseProjection(o.value("projection").toString().toStdString());
        num("max_normal_disagreement_deg", p.maxNormalDisagreementDeg);
        num("normal_angle_deg", p.normalAngleDeg);
        integer("normal_window", p.normalWindow);
        integer("refine_window", p.refineWindow);
        num("refine_reject_sigma", p.refineRejectSigma);
        p.validate();
    } catch (const Error& e) {
        if (e.code() == ErrorCode::Usage)
            throwInputError(context, e.what());
        throw;
    }
    return p;
}

} // namespace tofmpi
