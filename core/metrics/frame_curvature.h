#pragma once
/// @file frame_curvature.h
/// The curvature gradient of one frame's raw depth, its ground truth and a correction, measured
/// together as the tools do (`metrics`, `eval`, the studio's histograms): by default on the
/// ground truth's floor pixels valid in every image, each in its least-squares plane (see
/// curvature.h), so that the three are compared on one pixel set.

#include "metrics/curvature.h"

#include <opencv2/core/mat.hpp>

#include <string>
#include <vector>

namespace tofmpi {

struct Frame;
struct GroundTruthResult;

/// The images' results; those of images not given stay default.
struct FrameCurvature {
    CurvatureResult raw, groundTruth, corrected;
};

/// The metric of `frame` (its own points for PCD sources), of `groundTruth`'s depth when given
/// and of `corrected` (depth in mm, the frame's size) when given. Region Floor needs the ground
/// truth (its floorMask is the region) and throws Error(Usage) without it. Errors name the
/// frame and the image (raw, ground truth, corrected).
FrameCurvature frameCurvature(const Frame& frame, const GroundTruthResult* groundTruth, const cv::Mat* corrected,
                              const CurvatureParams& params);

/// The same with several corrections (one per model) measured together: one pixel set, valid in
/// the raw depth, the ground truth and every correction; `corrected` of the result holds the
/// last one, `correctedAll` each in order.
struct FrameCurvatures : FrameCurvature {
    std::vector<CurvatureResult> correctedAll;
};
FrameCurvatures frameCurvatures(const Frame& frame, const GroundTruthResult* groundTruth,
                                const std::vector<cv::Mat>& corrected, const CurvatureParams& params);

/// JSON of the metric's definition for reports: {"definition", "region", "plane"} where
/// "plane" says in words which plane the coordinates are taken in.
QJsonObject curvatureDefinitionToJson(const CurvatureParams& params);

} // namespace tofmpi
