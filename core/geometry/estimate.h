#pragma once
/// @file estimate.h
/// Intrinsics estimated from 3D points that belong to known pixels (the ADI XYZ plane, or an
/// organized PCD): per axis a linear least-squares fit of u = fx * X/Z + cx, v = fy * Y/Z + cy.

#include "geometry/camera.h"
#include "geometry/cloud.h"

#include <opencv2/core/mat.hpp>

#include <optional>

namespace tofmpi {

struct IntrinsicsEstimate {
    Intrinsics K;
    std::size_t samples = 0;
    double rmsPixels = 0; ///< residual of the fit, pixels
};

/// From an organized cloud (any unit; NaN / z <= 0 skipped). Needs >= 100 valid points that
/// span the image, or returns nullopt.
std::optional<IntrinsicsEstimate> estimateIntrinsics(const PointCloud& cloud);
/// From an ADI XYZ plane (CV_16SC3, mm). Same rules.
std::optional<IntrinsicsEstimate> estimateIntrinsicsFromXyz(const cv::Mat& xyz);

/// Decides from an XYZ plane and the matching depth (mm) whether the depth is radial or Z: the
/// kind whose residual |D - f(XYZ)| has the smaller median. nullopt if too few pixels.
std::optional<DepthKind> detectDepthKind(const cv::Mat& xyz, const cv::Mat& depthMm);

} // namespace tofmpi
