#include "metrics/frame_curvature.h"

#include "common/error.h"
#include "geometry/cloud.h"
#include "groundtruth/groundtruth.h"
#include "io/frame.h"

namespace tofmpi {

FrameCurvature frameCurvature(const Frame& frame, const GroundTruthResult* gt, const cv::Mat* corrected,
                              const CurvatureParams& p)
{
    p.validate();
    const bool floorRegion = p.region == MetricRegion::Floor && p.definition == CurvatureDefinition::LeastSquares;
    if (floorRegion && !gt)
        throwUsageError("the curvature metric's floor region needs the frame's ground truth");
    const std::string ctx = frameContext(frame);
    const PointSet raw = PointSet::fromFrame(frame);
    const auto rays = rayTableFor(frame.camera);
    PointSet truth, fixed;
    std::vector<const PointSet*> clouds{&raw};
    std::vector<std::string> names{ctx + ", raw depth"};
    if (gt) {
        truth = PointSet::fromDepth(gt->depth, *rays);
        clouds.push_back(&truth);
        names.push_back(ctx + ", ground truth");
    }
    if (corrected) {
        fixed = PointSet::fromDepth(*corrected, *rays);
        clouds.push_back(&fixed);
        names.push_back(ctx + ", corrected depth");
    }
    const std::vector<CurvatureResult> r =
        curvatureGradients(clouds, gt ? gt->floorMask : cv::Mat(), p, names);
    FrameCurvature out;
    out.raw = r[0];
    if (gt)
        out.groundTruth = r[1];
    if (corrected)
        out.corrected = r.back();
    return out;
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
