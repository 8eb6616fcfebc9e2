// The physical mode's result (physical_gt.h): the surfaces refitted on their corrected
// points, the floor rectified onto its corrected plane, the other surfaces corrected where that
// flattened them, and what the model could not explain.

#include "groundtruth/physical_scene.h"

#include "geometry/cloud.h"
#include "groundtruth/rectify.h"
#include "groundtruth/robust.h"

#include <Eigen/Eigenvalues>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace tofmpi {

namespace {

/// RMS distance of the points of `m` to their own least-squares plane (metres): the root of the
/// covariance's smallest eigenvalue.
double flatness(const Moments& m)
{
    if (m.count() < 3)
        return 0;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m.covariance(), Eigen::EigenvaluesOnly);
    return std::sqrt(std::max(0.0, es.eigenvalues()(0)));
}

std::string pct(double share)
{
    return std::to_string(int(std::lround(100 * share))) + "%";
}

std::string mm(double metres)
{
    std::ostringstream os;
    os.setf(std::ios::fixed);
    os.precision(1);
    os << metres * 1e3 << " mm";
    return os.str();
}

} // namespace

GroundTruthResult finishPhysical(const Frame& frame, const RayTable& rays, const PixelRays& px, const Scene& sc,
                                 const std::vector<int>& label, const std::vector<float>& rangeRaw,
                                 const std::vector<float>& bias, double scale, int rounds, bool converged,
                                 double lastChangeM, GroundTruthResult r, std::chrono::steady_clock::time_point started)
{
    const int W = frame.width(), H = frame.height();
    const std::size_t np = std::size_t(W) * std::size_t(H), K = sc.planes.size();
    const std::size_t floorK = std::size_t(sc.floor);
    auto corrected = [&](std::size_t i) { return double(rangeRaw[i]) - double(bias[i]); };
    auto pointOf = [&](std::size_t i, double range) { return Eigen::Vector3d(px.dir[i].cast<double>() * range); };

    // Each surface refitted on its pixels' corrected points: all, then those within 3 RMS.
    std::vector<Plane> planes = sc.planes;
    std::vector<double> rms(K, 1.0);
    for (int round = 0; round < 2; ++round) {
        std::vector<Moments> mo(K);
        for (std::size_t i = 0; i < np; ++i) {
            if (label[i] < 0)
                continue;
            const std::size_t k = std::size_t(label[i]);
            const Eigen::Vector3d q = pointOf(i, corrected(i));
            if (round == 0 || std::abs(planes[k].distance(q)) <= std::max(0.005, 3 * rms[k]))
                mo[k].add(q.x(), q.y(), q.z());
        }
        for (std::size_t k = 0; k < K; ++k) {
            Plane p;
            if (mo[k].plane(planes[k], p)) {
                planes[k] = p.towardsCamera();
                rms[k] = std::max(1e-4, flatness(mo[k]));
            }
        }
    }

    // Shot noise: sigma = c / sqrt(AB), c from the floor's residuals along the rays.
    std::vector<double> scaled, floorAb;
    for (std::size_t i = 0; i < np; ++i) {
        if (label[i] != int(floorK))
            continue;
        const double t = rayToPlane(px.dir[i], planes[floorK]);
        const double e = t > 0 ? std::abs(corrected(i) - t) : 1e9;
        const double a = frame.ab.at<std::uint16_t>(int(i));
        if (a > 0 && e < 0.06) {
            scaled.push_back(e * std::sqrt(a));
            floorAb.push_back(a);
        }
    }
    const double c = 1.4826 * medianOf(scaled), typicalAb = std::max(1.0, medianOf(floorAb));
    auto sigmaAt = [&](std::size_t i) {
        const double a = frame.ab.at<std::uint16_t>(int(i));
        return c / std::sqrt(a > 0 ? a : typicalAb);
    };

    // The floor's expected flatness from the noise alone.
    double noise2 = 0;
    std::size_t floorCount = 0;
    for (std::size_t i = 0; i < np; ++i)
        if (label[i] == int(floorK)) {
            noise2 += sigmaAt(i) * sigmaAt(i);
            ++floorCount;
        }
    const double floorNoise = floorCount ? std::sqrt(noise2 / double(floorCount)) : 0.0;

    // The surfaces: flatness before and after, bias, albedo. The floor and the others that
    // the correction flattened are corrected.
    MpiEstimate est;
    est.used = true;
    est.scale = scale;
    est.iterations = rounds;
    est.converged = converged;
    est.lastChangeMm = lastChangeM * 1e3;
    std::vector<Moments> before(K), after(K);
    std::vector<std::vector<double>> biases(K);
    for (std::size_t i = 0; i < np; ++i) {
        if (label[i] < 0)
            continue;
        const std::size_t k = std::size_t(label[i]);
        const Eigen::Vector3d a = pointOf(i, rangeRaw[i]), b = pointOf(i, corrected(i));
        before[k].add(a.x(), a.y(), a.z());
        after[k].add(b.x(), b.y(), b.z());
        biases[k].push_back(bias[i] * 1e3);
        ++est.modelledPixels;
    }
    std::vector<std::size_t> order(K);
    for (std::size_t k = 0; k < K; ++k)
        order[k] = k;
    std::stable_partition(order.begin(), order.end(), [&](std::size_t k) { return k == floorK; });
    std::vector<std::uint8_t> correct(K, 0);
    for (const std::size_t k : order) {
        MpiSurface s;
        s.kind = k == floorK ? "floor"
                 : std::abs(planes[k].normal.dot(planes[floorK].normal)) < std::sin(20 * M_PI / 180) ? "wall"
                                                                                                   : "other";
        s.plane = planes[k];
        s.pixels = std::size_t(before[k].count());
        s.albedo = sc.albedo[k] * scale;
        s.albedoSpread = sc.spread[k];
        s.flatnessRawMm = flatness(before[k]) * 1e3;
        s.flatnessMm = flatness(after[k]) * 1e3;
        s.medianBiasMm = medianOf(biases[k]);
        s.changed = k == floorK || (s.pixels > 0 && s.flatnessMm < s.flatnessRawMm);
        correct[k] = s.changed ? 1 : 0;
        est.surfaces.push_back(s);
    }

    cv::Mat biasMm = cv::Mat::zeros(H, W, CV_32FC1);
    for (std::size_t i = 0; i < np; ++i)
        if (label[i] >= 0)
            biasMm.at<float>(int(i)) = float(bias[i] * 1e3 / px.rangePerDepth[i]);
    const PointSet pts = PointSet::fromFrame(frame);
    if (est.surfaces.front().medianBiasMm < 1.0) {
        // Almost no multipath that the model explains: the robust mode's result stands (its
        // refinement handles local bends that are not one-bounce multipath).
        r.mpi = std::move(est);
        r.mpiBiasMm = biasMm;
        std::ostringstream os;
        os.setf(std::ios::fixed);
        os.precision(2);
        os << "the physical model explains almost no multipath on the floor (median " << r.mpi.surfaces.front().medianBiasMm
           << " mm): the result is the robust mode's";
        r.warnings.push_back(os.str());
        r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
        return r;
    }

    // The floor: its pixels within 4 sigma of its corrected plane, refitted on them once more,
    // rectified onto that plane.
    Plane floor = planes[floorK];
    cv::Mat mask;
    for (int round = 0; round < 2; ++round) {
        mask = cv::Mat::zeros(H, W, CV_8UC1);
        Moments mo;
        for (std::size_t i = 0; i < np; ++i) {
            if (label[i] != int(floorK))
                continue;
            const double t = rayToPlane(px.dir[i], floor);
            if (t > 0 && std::abs(corrected(i) - t) <= std::max(0.002, 4 * sigmaAt(i))) {
                mask.at<std::uint8_t>(int(i)) = 255;
                const Eigen::Vector3d q = pointOf(i, corrected(i));
                mo.add(q.x(), q.y(), q.z());
            }
        }
        Plane p;
        if (round == 0 && mo.plane(floor, p))
            floor = p.towardsCamera();
    }
    est.surfaces.front().plane = floor;
    RawVector<std::uint32_t> floorPoints;
    for (std::size_t k = 0; k < pts.size(); ++k)
        if (mask.at<std::uint8_t>(int(pts.pixel[k])))
            floorPoints.push_back(std::uint32_t(k));
    r.floorMask = mask;
    r.warnings.clear(); // the robust mode's, about the raw floor's multipath
    rectify(frame, rays, pts, floorPoints, floor, ProjectionMode::Ray, r);
    r.mpi = std::move(est);
    r.mpiBiasMm = biasMm;

    // The other surfaces that the correction flattened: their depth minus the bias.
    std::uint16_t* g = r.depth.ptr<std::uint16_t>(0);
    std::uint8_t* ch = r.changed.ptr<std::uint8_t>(0);
    float* corr = r.correctionMm.ptr<float>(0);
    for (std::size_t i = 0; i < np; ++i) {
        if (label[i] < 0 || std::size_t(label[i]) == floorK || !correct[std::size_t(label[i])] || mask.at<std::uint8_t>(int(i)))
            continue;
        const double depth = corrected(i) * 1e3 / px.rangePerDepth[i];
        if (!(depth > 0.5 && depth < 65535.5))
            continue;
        const std::uint16_t v = std::uint16_t(depth + 0.5);
        if (v != g[i]) {
            r.changedPixels += ch[i] ? 0 : 1;
            g[i] = v;
            ch[i] = 255;
            corr[i] = float(v) - frame.depth.at<float>(int(i));
        }
    }

    // The floor's plane in the result.
    r.tightMask = cv::Mat::zeros(H, W, CV_8UC1);
    std::size_t tightCount = 0;
    for (std::size_t i = 0; i < np; ++i)
        if (mask.at<std::uint8_t>(int(i)) && std::abs(corrected(i) - rayToPlane(px.dir[i], floor)) <= r.params.tightThresholdM) {
            r.tightMask.at<std::uint8_t>(int(i)) = 255;
            ++tightCount;
        }
    r.tight = {floor, tightCount, 0, floor.angleToAxisDeg(r.axis.vector)};
    r.refinementPoints = floorPoints.size();
    r.normalsAngleDeg = Plane::angleBetweenDeg(r.loose.plane, floor);
    r.normalsAgree = r.normalsAngleDeg <= r.params.maxNormalDisagreementDeg;
    r.axis.floorHeightM = floor.d;

    // What the model does not explain.
    const MpiSurface& f = r.mpi.surfaces.front();
    const std::size_t valid = pts.size();
    if (f.flatnessMm > 1.5 * floorNoise * 1e3 + 2.0) {
        std::ostringstream os;
        os.setf(std::ios::fixed);
        os.precision(1);
        os << "the multipath model does not explain the floor: its corrected points are " << f.flatnessMm
           << " mm RMS from their plane (noise alone " << floorNoise * 1e3 << " mm, raw " << f.flatnessRawMm
           << " mm); the estimated bias may be wrong";
        r.warnings.push_back(os.str());
    }
    if (scale >= 1.47)
        r.warnings.push_back("the fitted albedo scale is at its bound (1.5): more multipath than one bounce on the "
                             "surfaces found explains; the estimated bias may be too small");
    for (const MpiSurface& s : r.mpi.surfaces)
        if ((s.kind == "floor" || double(s.pixels) > 0.05 * double(valid)) && s.albedoSpread > 0.35) {
            r.warnings.push_back("the albedo estimate of a " + s.kind + " varies by " + pct(s.albedoSpread) +
                                 " over it (texture, saturated AB or normals off): the estimated multipath may "
                                 "be off");
            break;
        }
    if (!converged)
        r.warnings.push_back("the multipath estimate did not settle in " + std::to_string(rounds) +
                             " rounds (last change " + mm(lastChangeM) + ")");
    if (valid > 0 && double(r.mpi.modelledPixels) < 0.7 * double(valid))
        r.warnings.push_back(pct(1 - double(r.mpi.modelledPixels) / double(valid)) +
                             " of the valid pixels are on no surface found: their light is left out of the "
                             "multipath estimate");
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    return r;
}

} // namespace tofmpi
