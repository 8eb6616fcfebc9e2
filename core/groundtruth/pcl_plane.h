#pragma once
/// @file pcl_plane.h
/// PCL's perpendicular-plane RANSAC as the reference code runs it through SACSegmentation
/// (SACMODEL_PERPENDICULAR_PLANE, SAC_RANSAC, optimizeCoefficients = true): RANSAC, least-
/// squares optimisation of the coefficients, then the inliers selected again with the
/// optimised plane. PCL's generators are re-seeded with our seed for reproducibility.

#include "groundtruth/plane.h"

#include <cstdint>
#include <vector>

namespace tofmpi {

struct PclPlaneOutcome {
    bool found = false;
    Plane plane;
    std::vector<std::uint32_t> inliers; ///< indices into the point set
    int iterations = 0;
};

PclPlaneOutcome pclPerpendicularPlane(const PointSet& pts, double threshold, const Eigen::Vector3d& axis,
                                      double angleDeg, int maxIterations, double probability,
                                      std::uint64_t seed);

/// "PCL x.y.z"
std::string pclVersion();

} // namespace tofmpi
