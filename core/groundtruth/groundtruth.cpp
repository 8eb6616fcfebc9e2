#include "groundtruth/groundtruth.h"

#include "common/error.h"
#include "groundtruth/floor_axis.h"
#include "groundtruth/pcl_plane.h"
#include "groundtruth/physical_gt.h"
#include "groundtruth/ransac.h"
#include "groundtruth/rectify.h"
#include "groundtruth/robust.h"

#include <QJsonArray>

#include <iomanip>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace tofmpi {

namespace {

struct StageOutcome {
    bool found = false;
    Plane plane;
    std::vector<std::uint32_t> inliers;
    int iterations = 0;
};

/// `band`, when given, holds the points near the estimated floor: hypotheses come from them
/// (robust and plain modes; the reference mode fits the whole cloud).
StageOutcome fitStage(const PointSet& pts, const GroundTruthParams& p, double threshold, double angle,
                      std::uint64_t seed, int refineRounds, const CancelCheck& cancelled,
                      const RawVector<std::uint32_t>* band = nullptr, bool wantInliers = true)
{
    StageOutcome s;
    if (p.mode == GtMode::Reference) {
        // PCL on the whole cloud, as the reference code (the reference mode is never banded).
        auto r = pclPerpendicularPlane(pts, threshold, p.axis, angle, p.maxIterations, p.probability, seed);
        s.found = r.found;
        s.plane = r.plane;
        s.inliers = std::move(r.inliers);
        s.iterations = r.iterations;
    } else {
        RansacSettings rs;
        rs.threshold = threshold;
        rs.maxAngleDeg = angle;
        rs.axis = p.axis;
        rs.maxIterations = p.maxIterations;
        rs.probability = p.probability;
        rs.seed = seed;
        rs.refineRounds = refineRounds;
        rs.cancelled = cancelled;
        rs.sampleFrom = band;
        rs.inliersWanted = wantInliers;
        auto r = ransacPlane(pts, rs);
        s.found = r.found;
        s.plane = r.plane;
        s.inliers = std::move(r.inliers);
        s.iterations = r.iterations;
    }
    s.plane = s.plane.towardsCamera();
    return s;
}

[[noreturn]] void noFloor(const std::string& ctx, const std::string& why)
{
    throw NoFloorError(ctx + ": " + why);
}

[[noreturn]] void noPlane(const std::string& ctx, const char* stage, double threshold, double angle,
                          const GroundTruthParams& p, std::size_t best)
{
    std::ostringstream os;
    os << "no floor: no " << stage << " plane within " << angle << " deg of the axis (" << p.axis.x() << ", "
       << p.axis.y() << ", " << p.axis.z() << ") has " << p.minInliers << " points within " << threshold
       << " m (best " << best << "); check the axis (--axis), the angles and the thresholds";
    noFloor(ctx, os.str());
}

/// The axis of the stages, and (auto, recording) the points near the floor to fit among.
struct AxisChoice {
    Eigen::Vector3d axis;
    AxisReport report;
    bool banded = false;
    RawVector<std::uint32_t> band;
    std::vector<std::uint8_t> cellOk; ///< floor-like local normals near the floor (when banded)
    std::vector<VerticalPlane> walls;  ///< the located floor's walls (floor_axis.h)
    Plane floor;                       ///< the located floor (the estimate's), when banded
};

/// The points of `in` whose cell of `layout` is ok (branch-free).
RawVector<std::uint32_t> keepInOkCells(const std::vector<std::uint32_t>& in, const PointSet& pts,
                                       const BlockLayout& layout, const std::vector<std::uint8_t>& ok)
{
    RawVector<std::uint32_t> kept(in.size() + 1);
    const std::uint32_t* cellOf = layout.cellOfPixel.data();
    const std::uint32_t* P = pts.pixel.data();
    const std::uint8_t* good = ok.data();
    std::uint32_t* o = kept.data();
    std::size_t k = 0;
    for (std::uint32_t i : in) {
        o[k] = i;
        k += std::size_t(good[cellOf[P[i]]] != 0);
    }
    kept.resize(k);
    return kept;
}

AxisChoice chooseAxis(const PointSet& pts, const GroundTruthParams& p, std::size_t need, const std::string& ctx,
                      std::vector<std::string>& warnings)
{
    AxisChoice c;
    AxisReport& a = c.report;
    FloorEstimate own;
    if (p.axisSource == AxisSource::Auto || p.axisSource == AxisSource::Recording) {
        own = estimateFloor(pts, {Eigen::Vector3d::Zero(), need});
        a.frameEstimated = own.found;
        a.framePitchDeg = own.pitchDeg;
        a.frameRollDeg = own.rollDeg;
    }
    FloorEstimate used;
    switch (p.axisSource) {
    case AxisSource::Auto:
        if (!own.found)
            noFloor(ctx, own.failure);
        used = own;
        a.source = "auto-frame";
        break;
    case AxisSource::Recording:
        used = estimateFloor(pts, {p.axis, need});
        if (!used.found && own.found) {
            double pitch = 0, roll = 0;
            pitchRollOfAxis(p.axis, pitch, roll);
            std::ostringstream os;
            os.setf(std::ios::fixed);
            os.precision(1);
            os << "no floor along the recording's axis (pitch " << pitch << ", roll " << roll
               << " deg): this frame's own floor axis (pitch " << own.pitchDeg << ", roll " << own.rollDeg
               << " deg) differs by " << std::acos(std::clamp(own.axis.dot(upwardAxis(p.axis)), -1.0, 1.0)) * 180 / M_PI
               << " deg; give the frame its own axis (auto)";
            noFloor(ctx, os.str());
        }
        if (!used.found)
            noFloor(ctx, used.failure);
        a.source = "auto-recording";
        break;
    case AxisSource::Camera:
        a.source = "camera";
        c.axis = Eigen::Vector3d(0, -1, 0);
        break;
    case AxisSource::User:
        a.source = "user";
        c.axis = upwardAxis(p.axis);
        // The user's axis is kept; the floor along it is located when it can be (else the
        // largest plane within the angles is taken, as without the estimator). The reference
        // mode takes the largest plane, as the reference code did.
        if (p.mode != GtMode::Reference)
            used = estimateFloor(pts, {c.axis, need});
        break;
    }
    if (used.found) {
        c.axis = used.axis;
        c.walls = used.walls;
        c.floor = used.floor;
        for (const HorizontalPlane& h : used.planes)
            if (h.heightM < used.floor.d - 0.1)
                a.otherPlaneHeightsM.push_back(used.floor.d - h.heightM);
    }
    // The reference mode reproduces the reference code: PCL on the whole cloud, only the axis
    // may differ. The other modes fit among the points near the located floor.
    if (used.found && p.mode != GtMode::Reference) {
        c.banded = true;
        // Hypotheses only from floor-like points near the floor: a desk or box top 15 cm or more
        // above it is never one, nor a plane tilted into the walls' feet (at grazing views the
        // loose band holds more wall than floor).
        const double nearM = std::max(0.15, 1.5 * p.looseThresholdM);
        const auto layout = blockLayoutFor(pts.width, pts.height, std::max(2, p.normalWindow / 2));
        const std::vector<std::uint32_t> near = planeInliers(pts, used.floor, nearM);
        c.cellOk = blockNormalsAgree(pts, near, *layout, c.axis, p.normalAngleDeg);
        c.band = keepInOkCells(near, pts, *layout, c.cellOk);
    }
    a.vector = c.axis;
    pitchRollOfAxis(a.vector, a.pitchDeg, a.rollDeg);
    if (a.frameEstimated) {
        a.frameDisagreementDeg = std::acos(std::clamp(own.axis.dot(a.vector), -1.0, 1.0)) * 180.0 / M_PI;
        if (p.axisSource == AxisSource::Recording && a.frameDisagreementDeg > kFrameAxisToleranceDeg) {
            std::ostringstream os;
            os.setf(std::ios::fixed);
            os.precision(1);
            os << "this frame's own floor axis (pitch " << own.pitchDeg << ", roll " << own.rollDeg
               << " deg) differs by " << a.frameDisagreementDeg << " deg from the recording's (pitch "
               << a.pitchDeg << ", roll " << a.rollDeg << " deg)";
            warnings.push_back(os.str());
        }
    }
    return c;
}

template <typename Indices>
cv::Mat maskOf(const PointSet& pts, const Indices& idx)
{
    cv::Mat m = cv::Mat::zeros(pts.height, pts.width, CV_8UC1);
    for (std::uint32_t i : idx)
        m.at<std::uint8_t>(int(pts.pixel[i])) = 255;
    return m;
}

} // namespace

std::string engineLibraryVersions()
{
    std::ostringstream os;
    os << "Eigen " << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "." << EIGEN_MINOR_VERSION
       << ", OpenCV " << CV_VERSION << ", " << pclVersion();
    return os.str();
}

GroundTruthResult computeGroundTruth(const Frame& frame, const GroundTruthParams& given,
                                     const CancelCheck& cancelled)
{
    auto checkpoint = [&cancelled] {
        if (cancelled && cancelled())
            throw Cancelled();
    };
    if (given.mode == GtMode::Physical)
        return computePhysicalGroundTruth(frame, given, cancelled);
    const auto t0 = std::chrono::steady_clock::now();
    given.validate();
    const std::string ctx = frameContext(frame);
    if (frame.depth.empty())
        throwInputError(ctx, "has no depth image");
    GroundTruthResult r;
    r.params = given;
    r.seed = given.seed;
    GroundTruthParams p = given; // with the axis the stages use
    r.libraries = engineLibraryVersions();

    const auto rays = rayTableFor(frame.camera);
    const PointSet pts = PointSet::fromFrame(frame);
    r.validPoints = pts.size();
    const std::size_t need = std::size_t(std::max(3, p.minInliers));
    if (pts.size() < need)
        throwInputError(ctx, "has only " + std::to_string(pts.size()) + " valid points; at least " +
                                 std::to_string(need) + " are needed for a floor");
    r.noiseRelative = estimateRelativeNoise(frame.depth);
    AxisChoice axis = chooseAxis(pts, given, need, ctx, r.warnings);
    p.axis = axis.axis;
    r.axis = axis.report;
    const RawVector<std::uint32_t>* band = axis.banded ? &axis.band : nullptr;
    checkpoint();

    // Stage 1: the loose plane.
    // Plain mode refines each stage by least squares and recounts (as optimizeCoefficients);
    // the robust mode needs no precise loose plane and refines the tight plane further below.
    const bool robust = p.mode == GtMode::Robust;
    const int lsRounds = robust ? 0 : 1;
    const int tightLs = 1;
    // Robust mode with the floor located: the loose inliers are needed only as a mask, a count
    // and, normal-filtered, the candidates of stage 2, all made in one pass below.
    const bool fused = robust && band != nullptr;
    StageOutcome loose =
        fitStage(pts, p, p.looseThresholdM, p.looseAngleDeg, p.seed, lsRounds, cancelled, band, !fused);
    if (!loose.found)
        noPlane(ctx, "loose", p.looseThresholdM, p.looseAngleDeg, p, 0);
    checkpoint();

    // Robust mode: keep only loose inliers whose local surface faces like the floor (drops the
    // bottom of walls and the sides of boxes that the loose band reaches).
    RawVector<std::uint32_t> candidates;
    std::size_t looseCount = loose.inliers.size();
    const auto layoutPtr = blockLayoutFor(pts.width, pts.height, p.normalWindow); // refinement grid
    const auto normalLayoutPtr = blockLayoutFor(pts.width, pts.height, std::max(2, p.normalWindow / 2));
    const BlockLayout& layout = *layoutPtr;
    const BlockLayout& normalLayout = *normalLayoutPtr; // local normals
    // Local normals per block of loose inliers, used for stage 2 and for the final selection.
    std::vector<std::uint8_t> blockOk;
    auto normalFilter = [&](const std::vector<std::uint32_t>& in) {
        return keepInOkCells(in, pts, normalLayout, blockOk);
    };
    if (fused) {
        // With the floor located, the local normals near it were judged already (against the
        // floor axis, on the same blocks): the loose inliers lie among those points.
        blockOk = std::move(axis.cellOk);
        candidates = bandInOkCells(pts, loose.plane, p.looseThresholdM, normalLayout, blockOk, nullptr,
                                   &r.looseMask, &looseCount);
        r.droppedByNormals = looseCount - candidates.size();
    } else {
        r.looseMask = maskOf(pts, loose.inliers);
        candidates.assign(loose.inliers.begin(), loose.inliers.end());
        if (robust) {
            blockOk = blockNormalsAgree(pts, loose.inliers, normalLayout, loose.plane.normal, p.normalAngleDeg);
            RawVector<std::uint32_t> kept = normalFilter(loose.inliers);
            r.droppedByNormals = candidates.size() - kept.size();
            candidates = std::move(kept);
        }
    }
    if (looseCount < need)
        noPlane(ctx, "loose", p.looseThresholdM, p.looseAngleDeg, p, looseCount);
    if (robust && candidates.size() >= 3) {
        // The robust mode's hypothesis is not refined by least squares (its inliers are only a
        // mask and the candidates of stage 2); the plane compared with the tight one is, on an
        // even sample of at most ~50k of them (as stage 2's hypothesis). On a narrow or noisy
        // floor an unrefined hypothesis can lean 5 deg within the loose band.
        const float* X = pts.x.data();
        const float* Y = pts.y.data();
        const float* Z = pts.z.data();
        const std::size_t stride = std::max<std::size_t>(1, candidates.size() / 50000);
        Moments m;
        for (std::size_t k = 0; k < candidates.size(); k += stride) {
            const std::uint32_t i = candidates[k];
            m.add(X[i], Y[i], Z[i]);
        }
        Plane refined;
        if (m.plane(loose.plane, refined))
            loose.plane = refined;
    }
    r.loose = {loose.plane, looseCount, loose.iterations, loose.plane.angleToAxisDeg(p.axis)};

    // Stage 2: the tight plane, on the (filtered) loose inliers or on the whole cloud.
    StageOutcome tight;
    if (p.tightOnLooseInliers && robust) {
        // The robust mode refines the plane on every candidate afterwards, so the hypothesis is
        // found on an even subsample (at most ~50k points) and the inliers counted on all.
        const std::size_t stride = std::max<std::size_t>(1, candidates.size() / 50000);
        std::vector<std::uint32_t> picked;
        picked.reserve(candidates.size() / stride + 1);
        for (std::size_t k = 0; k < candidates.size(); k += stride)
            picked.push_back(candidates[k]);
        const StageOutcome onSample =
            fitStage(pts.subset(picked), p, p.tightThresholdM, p.tightAngleDeg, p.seed + 1, tightLs, cancelled);
        tight = onSample;
        if (onSample.found)
            tight.inliers = planeInliers(pts, candidates, onSample.plane, p.tightThresholdM);
    } else if (p.tightOnLooseInliers) {
        const PointSet sub = pts.subset(candidates);
        tight = fitStage(sub, p, p.tightThresholdM, p.tightAngleDeg, p.seed + 1, tightLs, cancelled);
        for (auto& i : tight.inliers)
            i = candidates[i];
    } else {
        tight = fitStage(pts, p, p.tightThresholdM, p.tightAngleDeg, p.seed + 1, lsRounds, cancelled, band);
    }
    if (!tight.found || tight.inliers.size() < need)
        noPlane(ctx, "tight", p.tightThresholdM, p.tightAngleDeg, p, tight.inliers.size());
    checkpoint();
    Plane floor = tight.plane;
    r.refinementPoints = tight.inliers.size();
    if (robust && r.noiseRelative > 0) {
        const int windowPx = p.refineWindow > 0 ? p.refineWindow : std::max(5, pts.width / 25);
        const int windowBlocks = std::max(1, int(std::lround(double(windowPx) / layout.block))) | 1;
        const BlockGrid grid(pts, tight.inliers, layout);
        auto refined = refinePlaneSpatial(grid, floor, r.noiseRelative, windowBlocks, p.refineRejectSigma, need);
        // Displaced: too little of the tight inliers on the envelope, or too much of the floor
        // beyond its noise (groundtruth.h).
        auto keptShareOf = [&](const SpatialRefineOutcome& o) {
            return double(o.keptPoints) / double(tight.inliers.size());
        };
        auto isDisplaced = [&](const SpatialRefineOutcome& o) {
            return keptShareOf(o) < kMinRefinementShare || o.displacedShare > kMaxDisplacedShare;
        };
        bool displaced = isDisplaced(refined);
        SpatialRefineOutcome judged = refined; // the fit the warning quotes
        // Where multipath displaces much of the floor (a level camera sees it at grazing
        // angles, and every part of it near some wall or box), the floor cannot fix its own
        // orientation well. Walls are plumb: the normals of the walls standing on it fix it
        // (judged against the refined floor: the tight plane leans further). Two walls, seen
        // head-on and far above the floor's multipath, fix it completely and are used whenever
        // they qualify; one wall leaves a tilt to the floor and is used only when the floor is
        // displaced. (On the 840 development frames, before the walls were refitted on all
        // their points, two walls changed 38 floors that were not displaced by more than 0.2 mm,
        // 30 of them for the better, and made no frame the worst.)
        // A floor that is not displaced is trusted to within a quarter of a degree: walls may
        // correct it by no more (kWallCorrectionUndisplacedDeg). Seen from the walls' floor it
        // may turn out displaced after all: then it warns.
        std::vector<Eigen::Vector3d> walls;
        if (refined.rounds > 0) {
            refitWalls(pts, axis.floor, axis.walls);
            walls = plumbWallNormals(axis.walls, refined.plane.normal,
                                     displaced ? kWallCorrectionDeg : kWallCorrectionUndisplacedDeg);
        }
        if (!displaced && walls.size() < 2)
            walls.clear();
        if (!walls.empty()) {
            const auto held = refinePlaneSpatial(grid, floor, r.noiseRelative, windowBlocks, p.refineRejectSigma,
                                                 need, walls);
            if (held.rounds > 0) {
                refined = held;
                r.axis.walls = int(walls.size());
                if (!displaced && isDisplaced(held)) {
                    displaced = true;
                    judged = held;
                }
            }
        }
        floor = refined.plane.towardsCamera();
        r.refinementPoints = refined.keptPoints;
        if (displaced) {
            std::ostringstream os;
            os << "the MPI-aware refinement rests on " << int(std::lround(100.0 * keptShareOf(judged)))
               << "% of the tight inliers, and multipath displaces " << int(std::lround(100.0 * judged.displacedShare))
               << "% of the floor beyond the noise: ";
            if (r.axis.walls == 0)
                os << "the floor plane may be off by a few millimetres; ";
            else
                os << "the floor's orientation is taken from " << r.axis.walls
                   << (r.axis.walls == 1 ? " wall, assumed plumb" : " walls, assumed plumb") << "; ";
            os << "check the ground truth before accepting the frame";
            r.warnings.push_back(os.str());
        }
    } else if (robust) {
        r.warnings.push_back("the depth noise could not be estimated; the tight plane is a plain "
                             "least-squares fit");
    }
    r.tightMask = maskOf(pts, tight.inliers);
    r.tight = {floor, tight.inliers.size(), tight.iterations, floor.angleToAxisDeg(p.axis)};
    r.normalsAngleDeg = Plane::angleBetweenDeg(loose.plane, floor);
    r.normalsAgree = r.normalsAngleDeg <= p.maxNormalDisagreementDeg;
    if (!r.normalsAgree) {
        double lp, lr, tp, tr;
        pitchRollOfAxis(loose.plane.normal, lp, lr);
        pitchRollOfAxis(floor.normal, tp, tr);
        std::ostringstream os;
        os.setf(std::ios::fixed);
        os.precision(1);
        os << "the loose and tight normals differ by " << r.normalsAngleDeg << " deg (limit "
           << p.maxNormalDisagreementDeg << "; loose plane " << std::setprecision(2) << loose.plane.d
           << " m away, facing pitch " << std::setprecision(1) << lp << " roll " << lr << " deg; tight plane "
           << std::setprecision(2) << floor.d << " m, pitch " << std::setprecision(1) << tp << " roll " << tr
           << "): the stages may have found different planes, or the floor is not planar within the loose "
              "threshold";
        // The reference mode reproduces the reference code, which went on: a loud warning there.
        if (p.mode != GtMode::Reference)
            noFloor(ctx, "no floor: " + os.str());
        r.warnings.push_back(os.str());
    }
    // A floor is below the camera: the plane's camera-facing normal points up.
    if (floor.normal.dot(upwardAxis(p.axis)) < 0)
        noFloor(ctx, "no floor: the plane found is above the camera (a ceiling or the underside of "
                     "something), not a floor below it");
    r.axis.floorHeightM = floor.d;
    if (robust && looseCount > 0 && r.droppedByNormals > looseCount / 2) {
        std::ostringstream os;
        os << "no floor: the plane found is mostly wall: " << (100 * r.droppedByNormals / looseCount)
           << "% of its loose inliers face another way";
        noFloor(ctx, os.str());
    }

    checkpoint();
    // The pixels to rectify.
    RawVector<std::uint32_t> floorPoints;
    if (robust) {
        // The loose band around the final plane, normal-filtered, connected to the tight inliers.
        // One-sided: multipath only lengthens ranges, so floor lies on or beyond its plane, never
        // more than the noise in front of it; what stands above that (the feet of walls, boxes
        // and desk legs) is not floor. The noise in front is measured on these points: the lower
        // quartile of their positive residuals is 0.3186 sigma (the feet of walls and objects
        // are the upper tail and do not move it), and it is at least the frame's noise estimate
        // times the camera height (the perpendicular noise). Measured, because depth whose
        // noise is correlated over pixels (registered to another camera, filtered) hides it
        // from the frame's estimate.
        // With the floor located, only points near it are floor: the band is taken among the
        // located floor's points (within 0.15 m of it, or 1.5 loose thresholds, in cells that
        // face like it), not over the whole cloud again.
        RawVector<float> residual;
        const RawVector<std::uint32_t> floorBand =
            fused ? bandAmong(pts, *band, floor, p.looseThresholdM, residual)
                  : bandInOkCells(pts, floor, p.looseThresholdM, normalLayout, blockOk, &residual);
        std::vector<float> front; // an even sample of at most ~32k: enough for a quartile
        const std::size_t step = std::max<std::size_t>(1, floorBand.size() / 65536);
        for (std::size_t k = 0; k < floorBand.size(); k += step)
            if (residual[k] > 0)
                front.push_back(residual[k]);
        double sigmaFront = r.noiseRelative * floor.d;
        if (front.size() >= 100) {
            std::nth_element(front.begin(), front.begin() + long(front.size() / 4), front.end());
            sigmaFront = std::max(sigmaFront, double(front[front.size() / 4]) / 0.3186);
        }
        const float nearSide = float(std::min(p.looseThresholdM, std::max(0.004, 4.0 * sigmaFront)));
        floorPoints.resize(floorBand.size() + 1);
        std::size_t kept = 0;
        for (std::size_t k = 0; k < floorBand.size(); ++k) { // branch-free, as the band
            floorPoints[kept] = floorBand[k];
            kept += std::size_t(residual[k] <= nearSide);
        }
        floorPoints.resize(kept);
        // The feet of walls and boxes stand within the floor's noise of it, and their own
        // multipath moves them beyond it; but up their image column the height above the floor
        // rises, by millimetres a pixel, where the floor stays level (or falls, into the
        // multipath of a foot ahead). Band points whose column rises significantly are dropped.
        r.droppedAtFeet = dropRisingColumns(pts, floor, floorPoints, sigmaFront, kFootRiseSigma);
        r.floorMask = maskOf(pts, floorPoints);
        r.droppedByConnectivity = keepComponentsWithSeeds(r.floorMask, pts, tight.inliers, 0.01);
    } else {
        floorPoints.assign(loose.inliers.begin(), loose.inliers.end());
        r.floorMask = r.looseMask.clone();
    }

    rectify(frame, *rays, pts, floorPoints, floor, p.projection, r);
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

QJsonObject groundTruthSummary(const GroundTruthResult& r)
{
    auto plane = [](const FittedPlane& f) {
        QJsonObject o = planeToJson(f.plane);
        o["inliers"] = double(f.inliers);
        o["iterations"] = f.iterations;
        o["angle_to_axis_deg"] = f.angleToAxisDeg;
        return o;
    };
    QJsonObject o;
    QJsonObject axis;
    axis["vector"] = QJsonArray{r.axis.vector.x(), r.axis.vector.y(), r.axis.vector.z()};
    axis["pitch_deg"] = r.axis.pitchDeg;
    axis["roll_deg"] = r.axis.rollDeg;
    axis["source"] = QString::fromStdString(r.axis.source);
    axis["floor_height_m"] = r.axis.floorHeightM;
    axis["walls"] = r.axis.walls;
    if (r.axis.frameEstimated) {
        axis["frame_pitch_deg"] = r.axis.framePitchDeg;
        axis["frame_roll_deg"] = r.axis.frameRollDeg;
        axis["frame_disagreement_deg"] = r.axis.frameDisagreementDeg;
    }
    QJsonArray others;
    for (double h : r.axis.otherPlaneHeightsM)
        others.append(h);
    axis["planes_above_floor_m"] = others;
    o["axis"] = axis;
    o["loose"] = plane(r.loose);
    o["tight"] = plane(r.tight);
    o["normals_angle_deg"] = r.normalsAngleDeg;
    o["normals_agree"] = r.normalsAgree;
    o["valid_points"] = double(r.validPoints);
    o["floor_pixels"] = double(r.floorPixels);
    o["changed_pixels"] = double(r.changedPixels);
    o["dropped_by_normals"] = double(r.droppedByNormals);
    o["dropped_by_connectivity"] = double(r.droppedByConnectivity);
    o["dropped_at_feet"] = double(r.droppedAtFeet);
    o["refinement_points"] = double(r.refinementPoints);
    o["floor_rms_before_mm"] = r.floorRmsBeforeMm;
    o["floor_rms_after_mm"] = r.floorRmsAfterMm;
    o["fill_rate"] = r.fillRate;
    o["noise_relative"] = r.noiseRelative;
    o["ms"] = r.ms;
    o["seed"] = QString::number(r.seed);
    o["libraries"] = QString::fromStdString(r.libraries);
    o["params"] = paramsToJson(r.params);
    if (r.mpi.used) {
        QJsonObject mpi;
        mpi["scale"] = r.mpi.scale;
        mpi["scale_photometric"] = r.mpi.scalePhotometric;
        mpi["scale_flattest"] = r.mpi.scaleFlattest;
        mpi["iterations"] = r.mpi.iterations;
        mpi["converged"] = r.mpi.converged;
        mpi["last_change_mm"] = r.mpi.lastChangeMm;
        mpi["modelled_pixels"] = double(r.mpi.modelledPixels);
        QJsonArray surfaces;
        for (const MpiSurface& s : r.mpi.surfaces) {
            QJsonObject o = planeToJson(s.plane);
            o["kind"] = QString::fromStdString(s.kind);
            o["pixels"] = double(s.pixels);
            o["albedo"] = s.albedo;
            o["albedo_spread"] = s.albedoSpread;
            o["flatness_raw_mm"] = s.flatnessRawMm;
            o["flatness_mm"] = s.flatnessMm;
            o["median_bias_mm"] = s.medianBiasMm;
            o["changed"] = s.changed;
            surfaces.append(o);
        }
        mpi["surfaces"] = surfaces;
        o["physical"] = mpi;
    }
    QJsonArray w;
    for (const auto& s : r.warnings)
        w.append(QString::fromStdString(s));
    o["warnings"] = w;
    return o;
}

} // namespace tofmpi
