#pragma once
/// @file scene_score.h
/// How close a ground truth comes to a rendered scene's truth (tests/support/scene.h): the
/// floor's depth RMS against the exact geometry, its coverage, the other surfaces changed, and
/// the best a planar floor can do where multipath displaces all of it.

#include "groundtruth/groundtruth.h"
#include "support/scene.h"

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

namespace tofmpi::test {

struct Score {
    double gtRms = 0, rawRms = 0, covered = 0, otherChanged = 0, deskChanged = 0;
};

/// The point (camera coordinates, m) of pixel `i` of a rendered scene's depth image `depth`.
Eigen::Vector3d pointOf(const SceneFrame& s, const cv::Mat& depth, int i);

/// The true height above the floor (m) of pixel `i` of a rendered scene.
double heightAboveFloor(const SceneFrame& s, int i);

/// The ground truth `r` of scene `s`: the floor's depth RMS (mm) against the exact geometry,
/// over the floor pixels rectified (and the raw depth's over the same pixels), the share of the
/// floor rectified, of the other surfaces changed, and of the desk's top (above 2 cm) changed.
/// `noiseRelative`: the scene's depth noise (sigma / range). A pixel of another surface counts
/// only where that surface stands out of the floor by more than its own noise: the first
/// millimetres of a wall or a box side are the floor to any measurement (at pitch 50 the walls
/// are a few hundred pixels along the image's top rows, and those within their noise of the
/// floor were up to 4.4 % of them).
Score score(const GroundTruthResult& r, const SceneFrame& s, double noiseRelative = SceneParams().noiseRelative);

/// The best any planar floor that rests on the floor's least displaced part can do: the depth
/// RMS (mm, over the pixels `score` uses) of the plane with the true orientation through the
/// floor window (the engine's refinement window, width / 25 pixels) that multipath displaces
/// least, measured on scene `sp` rendered again without noise. Where the whole floor carries
/// multipath, no window is on the true floor, and this is more than zero. NaN when no window
/// is mostly floor.
double bestPlanarFloorRms(const SceneParams& sp, const GroundTruthResult& r, const SceneFrame& s);

} // namespace tofmpi::test
