#include "metrics/frame_curvature.h"

#include "common/error.h"
#include "geometry/cloud.h"
#include "groundtruth/groundtruth.h"
#include "io/frame.h"

namespace tofmpi {

FrameCurvatures frameCurvatures(const Frame& frame, const GroundTruthResult* gt, const std::vector<cv::Mat>& corrected,
                                const CurvatureParams& p)
{
    p.validate();
    const bool floorRegion = p.region == MetricRegion::Floor && p.definition == CurvatureDefinition::LeastSquares;
    if (floorRegion && !gt)
        throwUsageError("the curvature metric's floor region needs the frame's ground truth");
    const std::string ctx = frameContext(frame);
    const auto rays = rayTableFor(frame.camera);
    std::vector<PointSet> sets;
    sets.reserve(2 + corrected.size());
    std::vector<std::string> names;
    sets.push_back(PointSet::fromFrame(frame));
    names.push_back(ctx + ", raw depth");
    if (gt) {
        sets.push_back(PointSet::fromDepth(gt->depth, *rays));
        names.push_back(ctx + ", ground truth");
    }
    for (std::size_t i = 0; i < corrected.size(); ++i) {
        sets.push_back(PointSet::fromDepth(corrected[i], *rays));
        names.push_back(ctx + ", corrected depth" + (corrected.size() > 1 ? " " + std::to_string(i + 1) : ""));
    }
    std::vector<const PointSet*> clouds;
    for (const PointSet& s : sets)
        clouds.push_back(&s);
    const std::vector<CurvatureResult> r = curvatureGradients(clouds, gt ? gt->floorMask : cv::Mat(), p, names);
    FrameCurvatures out;
    out.raw = r[0];
    if (gt)
        out.groundTruth = r[1];
    out.correctedAll.assign(r.begin() + (gt ? 2 : 1), r.end());
    if (!corrected.empty())
        out.corrected = r.back();
    return out;
}

FrameCurvature frameCurvature(const Frame& frame, const GroundTruthResult* gt, const cv::Mat* corrected,
                              const CurvatureParams& p)
{
    return frameCurvatures(frame, gt, corrected ? std::vector<cv::Mat>{*corrected} : std::vector<cv::Mat>{}, p);
}

QJsonObject curvatureDefinitionToJson(const CurvatureParams& p)
{
    QJsonObject o;
    const bool reference = p.definition == CurvatureDefinition::Reference;
    const MetricRegion region = reference ? MetricRegion::LargestPlane : p.region;
    o["definition"] = curvatureDefinitionName(p.definition);
    o["region"] = metricRegionName(region);
    if (reference)
        o["plane"] = "point2plane.py: Open3D-style RANSAC at 0.175 of the largest coordinate of the cloud's third "
                     "point, 100 iterations; the least-squares plane of the best hypothesis' inliers";
    else if (region == MetricRegion::Floor)
        o["plane"] = "the least-squares plane of the ground truth's floor pixels that are valid in every image "
                     "measured (one pixel set for raw, ground truth and corrected)";
    else
        o["plane"] = "the least-squares plane of its own inliers: RANSAC support, refitted and reselected within "
                     "the threshold until the inlier set repeats";
    return o;
}

} // namespace tofmpi
