#include "cli/commands.h"

#include "common/error.h"
#include "groundtruth/floor_axis.h"
#include "groundtruth/groundtruth.h"
#include "groundtruth/recording_axis.h"
#include "io/recording.h"
#include "review/project.h"

#include <QFileInfo>

#include <algorithm>
#include <optional>
#include <cstdio>

#include <cmath>


namespace tofmpi::cli {

void addGroundTruthOptions(Args& a)
{
    a.option("preset", "paper|reference", "ground-truth preset (see README)", "paper")
        .option("mode", "robust|plain|reference|physical", "engine (default: from the preset; physical: multipath removed, needs AB)")
        .option("loose-threshold", "M", "stage 1 inlier distance in metres")
        .option("loose-angle", "DEG", "stage 1: normal within this of the axis")
        .option("tight-threshold", "M", "stage 2 inlier distance in metres")
        .option("tight-angle", "DEG", "stage 2: normal within this of the axis")
        .option("axis", "auto|recording|camera|X,Y,Z",
                "floor axis: estimated from each frame, the consensus of the recording's frames (from its "
                "review project when it has one), the camera's -Y, or this normal in camera coordinates "
                "(default: auto; the reference preset: camera)")
        .option("axis-pitch", "DEG", "floor axis of a camera pitched down by DEG (instead of --axis)")
        .option("axis-roll", "DEG", "... and rolled by DEG, right side up positive (with or without --axis-pitch)")
        .option("iterations", "K", "RANSAC hypotheses per stage at most")
        .option("probability", "P", "RANSAC success probability (adaptive stop)")
        .option("seed", "S", "random seed", "1")
        .option("min-inliers", "N", "fewer tight inliers means no floor")
        .option("projection", "ray|orthogonal", "how floor pixels move onto the plane")
        .option("tight-on", "loose|all", "stage 2 on the loose inliers or the whole cloud");
}

bool groundTruthOptionsGiven(const Args& a)
{
    for (const char* name : {"preset", "mode", "loose-threshold", "loose-angle", "tight-threshold", "tight-angle", "axis",
                             "axis-pitch", "axis-roll", "iterations", "probability", "seed", "min-inliers", "projection",
                             "tight-on"})
        if (a.has(name))
            return true;
    return false;
}

GroundTruthParams groundTruthParamsFrom(const Args& a)
{
    GroundTruthParams p = groundTruthPreset(a.str("preset"));
    if (a.has("mode"))
        setGtMode(p, parseGtMode(a.str("mode"))); // its stage-2 input and projection, unless given below
    if (a.has("loose-threshold"))
        p.looseThresholdM = a.real("loose-threshold");
    if (a.has("loose-angle"))
        p.looseAngleDeg = a.real("loose-angle");
    if (a.has("tight-threshold"))
        p.tightThresholdM = a.real("tight-threshold");
    if (a.has("tight-angle"))
        p.tightAngleDeg = a.real("tight-angle");
    const bool pitchRoll = a.has("axis-pitch") || a.has("axis-roll");
    if (a.has("axis") && pitchRoll)
        throwUsageError("give either --axis or --axis-pitch/--axis-roll, not both");
    if (a.has("axis")) {
        const std::string t = a.str("axis");
        if (t == "auto" || t == "camera" || t == "recording") {
            p.axisSource = parseAxisSource(t);
        } else {
            const std::vector<double> v = a.numbers("axis");
            if (v.size() != 3)
                throwUsageError("--axis needs auto, recording, camera or 3 numbers X,Y,Z");
            p.axis = Eigen::Vector3d(v[0], v[1], v[2]);
            p.axisSource = AxisSource::User;
        }
    }
    if (pitchRoll) {
        const double pitch = a.has("axis-pitch") ? a.real("axis-pitch") : 0.0;
        const double roll = a.has("axis-roll") ? a.real("axis-roll") : 0.0;
        if (!(std::abs(pitch) < 90) || !(std::abs(roll) < 90))
            throwUsageError("--axis-pitch and --axis-roll must be within (-90, 90) deg");
        p.axis = axisFromPitchRoll(pitch, roll);
        p.axisSource = AxisSource::User;
    }
    if (a.has("iterations"))
        p.maxIterations = int(a.integer("iterations", 1, 1000000));
    if (a.has("probability"))
        p.probability = a.real("probability");
    p.seed = std::uint64_t(a.integer("seed", 0, (1ll << 62)));
    if (a.has("min-inliers"))
        p.minInliers = int(a.integer("min-inliers", 3, 1 << 30));
    if (a.has("projection"))
        p.projection = parseProjection(a.str("projection"));
    if (a.has("tight-on")) {
        const std::string t = a.str("tight-on");
        if (t != "loose" && t != "all")
            throwUsageError("--tight-on must be loose or all");
        p.tightOnLooseInliers = t == "loose";
    }
    p.validate();
    return p;
}

std::optional<ReviewProject> matchingReviewProject(const Recording& rec, std::string* mismatch)
{
    const std::string path = reviewProjectPathFor(rec.info().path);
    if (!QFileInfo::exists(QString::fromStdString(path)))
        return std::nullopt;
    ReviewProject project = ReviewProject::load(path);
    if (!project.verifyRecording(rec.frameCount()).matches) {
        if (mismatch)
            *mismatch = project.recordingCheck().message;
        return std::nullopt;
    }
    return project;
}

void resolveRecordingAxis(GroundTruthParams& p, const Recording& rec)
{
    if (p.axisSource != AxisSource::Recording)
        return;
    if (const std::optional<ReviewProject> project = matchingReviewProject(rec)) {
        if (project->recordingAxis()) {
            p.axis = project->recordingAxis()->axis;
            std::fprintf(stderr,
                         "floor axis of the recording (cached in its review project %s): pitch %.1f deg, roll %.1f deg\n",
                         project->path().c_str(), project->recordingAxis()->pitchDeg, project->recordingAxis()->rollDeg);
            return;
        }
        if (project->defaults().axisSource == AxisSource::Recording) {
            p.axis = project->defaults().axis;
            double pitch = 0, roll = 0;
            pitchRollOfAxis(p.axis, pitch, roll);
            std::fprintf(stderr, "floor axis of the recording (from its review project %s): pitch %.1f deg, roll %.1f deg\n",
                         project->path().c_str(), pitch, roll);
            return;
        }
    }
    RecordingAxisParams rp;
    rp.minSupport = std::size_t(std::max(3, p.minInliers));
    const RecordingAxis ra = estimateRecordingAxis(rec, rp);
    p.axis = ra.axis;
    std::fprintf(stderr,
                 "floor axis of the recording: pitch %.1f deg, roll %.1f deg (%zu of %d sampled frames with a floor, "
                 "spread %.2f deg, %zu disagree by more than %.0f deg)\n",
                 ra.pitchDeg, ra.rollDeg, ra.framesWithFloor.size(), ra.framesSampled, ra.spreadDeg,
                 ra.disagreeing.size(), kFrameAxisToleranceDeg);
}

} // namespace tofmpi::cli
