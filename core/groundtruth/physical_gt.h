#pragma once
/// @file physical_gt.h
/// The physical ground-truth mode (`--mode physical`): the true floor, with the multipath
/// removed instead of only flattened.
///
/// 1. The robust mode locates the floor (its axis, its plane, its checks).
/// 2. On a grid of bins (about 160 across): the scene's dominant planes among the bins' points
///    (floor, walls, box faces; RANSAC one after another), each bin's surface (the plane nearest
///    along its ray, grown from bin to bin), and each surface's albedo up to one scale from the
///    AB image and the direct falloff: AB r^2 / cos(n, -ray) / (1 + indirect share).
/// 3. The one-bounce bias of every bin with the simulator's transport (synth/physical.h) at
///    scale 1: as the multipath of a pulse inside its window is linear in the albedos of the
///    lit patches, the bias at scale s is s n / (1 + s m) with n and m of that one run.
/// 4. The scale (the albedo of the brightest large surface, 0..1.5) from the AB image: on each
///    large surface AB r^2 / cos = albedo (1 + s m), a regression on m, the surfaces weighted by
///    their precision. The scale that makes the corrected surfaces flattest (the least capped
///    squared distance to their own least-squares planes) is the check, and the fallback when
///    no surface is large enough (it was measured to be much less precise: planes' flatness
///    barely changes with the scale, as most of the bias is a tilt and an offset).
/// 5. The bias removed, the planes found again on the corrected points, and 2-4 repeated until
///    the floor's bias changes by less than 3 mm (75th percentile) and the scale by 2%. From
///    the third round the scale is averaged with the last round's. Boxes occlude: behind each
///    smaller face along an axis of the room a slab 10 cm deep, the faces of one object merged
///    into one box (without them the transport overestimated the floor's bias by 16-24%).
/// The floor pixels (corrected range within 4 sigma of the corrected floor plane, sigma from
/// the AB image's shot noise) are rectified onto that plane; the other surfaces' pixels keep
/// their depth minus the estimated bias where that flattened them. What the model cannot
/// explain (a floor still bent, an albedo that varies over its surface, a scale at its bound,
/// no convergence, much of the frame on no surface) is a warning in the result.
///
/// Assumptions: one bounce, a co-located source lighting the camera's field of view (so the lit
/// surfaces are the ones seen), every return inside the first gate; light from what is not on a
/// found plane is left out.

#include "common/cancel.h"
#include "groundtruth/groundtruth.h"

namespace tofmpi {

/// Called by computeGroundTruth for GtMode::Physical (same contract; needs the AB image).
GroundTruthResult computePhysicalGroundTruth(const Frame& frame, const GroundTruthParams& params,
                                             const CancelCheck& cancelled);

} // namespace tofmpi
