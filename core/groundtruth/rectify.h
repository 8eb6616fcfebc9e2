#pragma once
/// @file rectify.h
/// Moving the floor pixels onto the tight plane and writing the ground-truth depth image.

#include "groundtruth/groundtruth.h"

namespace tofmpi {

/// Fills r.depth, r.changed, r.correctionMm and the floor statistics from r.floorMask.
///  - Ray: each floor pixel gets the depth where its own camera ray meets `floor` (every pixel
///    keeps its index: no holes, no collisions).
///  - OrthogonalTruncating: the reference code - floor points projected orthogonally onto the
///    plane, then every point re-projected with (int) truncation, clamping at the right/bottom
///    edge, mirroring negative pixels, no z-buffer (projected floor first, the rest after).
/// `floorPoints` (indices into pts) are the candidates; those whose pixel is set in
/// r.floorMask are moved.
void rectify(const Frame& frame, const RayTable& rays, const PointSet& pts,
             const RawVector<std::uint32_t>& floorPoints, const Plane& floor, ProjectionMode mode,
             GroundTruthResult& r);

} // namespace tofmpi
