#include "groundtruth/rectify.h"

#include "geometry/cloud.h"
#include "io/cloud_files.h"

#include <opencv2/core.hpp>

#include <cmath>

namespace tofmpi {

namespace {

void projectOrthogonalTruncating(const Frame& frame, const PointSet& pts, const Plane& floor,
                                 const cv::Mat& floorMask, cv::Mat& gt)
{
    const CameraModel& cam = frame.camera;
    const int W = gt.cols, H = gt.rows;
    cv::Mat acc(H, W, CV_32FC1, cv::Scalar(0));
    auto put = [&](const Eigen::Vector3d& q) {
        if (!(q.z() > 0))
            return;
        int u = int(q.x() * cam.K.fx / q.z() + cam.K.cx); // (int): truncation, as the reference
        int v = int(q.y() * cam.K.fy / q.z() + cam.K.cy);
        u = u < 0 ? -u : u; // negative pixels are mirrored
        v = v < 0 ? -v : v;
        u = std::min(u, W - 1);
        v = std::min(v, H - 1);
        const double value = cam.depthKind == DepthKind::Radial ? q.norm() : q.z();
        acc.at<float>(v, u) = float(value * 1e3); // last write wins: no z-buffer
    };
    const std::uint8_t* m = floorMask.ptr<std::uint8_t>(0);
    for (std::size_t i = 0; i < pts.size(); ++i)
        if (m[pts.pixel[i]]) {
            const Eigen::Vector3d p = pts.point(i);
            put(p - floor.distance(p) * floor.normal);
        }
    for (std::size_t i = 0; i < pts.size(); ++i)
        if (!m[pts.pixel[i]])
            put(pts.point(i));
    acc.convertTo(gt, CV_16U); // rounds and saturates, as convertTo(CV_16UC1) did
}

} // namespace

void rectify(const Frame& frame, const RayTable& rays, const PointSet& pts,
             const RawVector<std::uint32_t>& floorPoints, const Plane& floor, ProjectionMode mode,
             GroundTruthResult& r)
{
    cv::Mat raw = depthToU16(frame.depth);
    const std::uint8_t* m = r.floorMask.ptr<std::uint8_t>(0);
    const float* S = rays.s().data();
    const float* X = rays.x().data();
    const float* Y = rays.y().data();
    r.changed = cv::Mat::zeros(raw.size(), CV_8UC1);
    r.correctionMm = cv::Mat::zeros(raw.size(), CV_32FC1);
    std::uint8_t* ch = r.changed.ptr<std::uint8_t>(0);
    float* corr = r.correctionMm.ptr<float>(0);
    const std::uint16_t* a = raw.ptr<std::uint16_t>(0);
    double before = 0, after = 0;
    std::size_t floorPx = 0, filled = 0, changed = 0;

    if (mode == ProjectionMode::Ray) {
        // Each floor pixel: the depth where its own ray meets the plane. Pixels that change are
        // recorded before they are overwritten, so the raw image serves as the output.
        r.depth = raw;
        std::uint16_t* g = r.depth.ptr<std::uint16_t>(0);
        const double nx = floor.normal.x(), ny = floor.normal.y(), nz = floor.normal.z(), d = floor.d;
        cv::Mat rawF = frame.depth;
        if (rawF.type() != CV_32FC1)
            frame.depth.convertTo(rawF, CV_32F);
        const float* rf = rawF.ptr<float>(0);
        // In blocks: the arithmetic of a block on contiguous arrays (vectorized), then the
        // writes; four partial sums each, so that no addition waits for the one before.
        constexpr std::size_t kBlock = 256;
        double e0s[kBlock], dens[kBlock], scales[kBlock], mms[kBlock];
        std::uint32_t pix[kBlock];
        double sb[4] = {0, 0, 0, 0}, sa[4] = {0, 0, 0, 0};
        const std::uint32_t* P = pts.pixel.data();
        for (std::size_t k0 = 0; k0 < floorPoints.size(); k0 += kBlock) {
            std::size_t nb = 0;
            for (std::size_t j = k0; j < std::min(floorPoints.size(), k0 + kBlock); ++j) {
                const std::uint32_t i = P[floorPoints[j]];
                pix[nb] = i;
                const double den = nx * X[i] + ny * Y[i] + nz;
                // The raw point is the pixel's ray at its z: its residual is z den + d.
                e0s[nb] = double(rf[i] * 1e-3f * S[i]) * den + d;
                dens[nb] = den;
                scales[nb] = double(S[i]);
                nb += m[i] ? 1 : 0; // a pixel the connectivity filter dropped is overwritten
            }
            for (std::size_t j = 0; j < nb; ++j)
                mms[j] = -d * 1e3 / (dens[j] * scales[j]);
            floorPx += nb;
            for (std::size_t j = 0; j < nb; ++j) {
                sb[j & 3] += e0s[j] * e0s[j];
                const double den = dens[j], mm = mms[j];
                if (!(den < -1e-12) || !(mm > 0.5 && mm < 65535.5))
                    continue; // the ray does not meet the plane in front of the camera
                const std::uint32_t i = pix[j];
                const std::uint16_t v = std::uint16_t(mm + 0.5);
                const bool differs = v != g[i];
                g[i] = v;
                ++filled;
                // The rounded point lies on the same ray: its distance to the plane is linear in z.
                const double e1 = (double(v) - mm) * 1e-3 * S[i] * den;
                sa[j & 3] += e1 * e1;
                // Branch-free (about half the floor changes, in no pattern): unchanged pixels
                // get the zeros they already hold.
                ch[i] = differs ? 255 : 0;
                changed += differs ? 1 : 0;
                corr[i] = differs ? float(v) - rf[i] : 0.f;
            }
        }
        before = (sb[0] + sb[1]) + (sb[2] + sb[3]);
        after = (sa[0] + sa[1]) + (sa[2] + sa[3]);
    } else {
        r.depth = cv::Mat::zeros(raw.size(), CV_16UC1);
        projectOrthogonalTruncating(frame, pts, floor, r.floorMask, r.depth);
        const std::uint16_t* g = r.depth.ptr<std::uint16_t>(0);
        for (std::size_t i = 0; i < raw.total(); ++i)
            if (g[i] != a[i]) {
                ch[i] = 255;
                ++changed;
                if (g[i] && a[i])
                    corr[i] = float(g[i]) - float(a[i]);
            }
        for (std::uint32_t k : floorPoints) {
            const std::uint32_t i = pts.pixel[k];
            if (!m[i])
                continue;
            ++floorPx;
            const double e0 = floor.distance(pts.point(k));
            before += e0 * e0;
            if (g[i]) {
                ++filled;
                const double zq = g[i] * 1e-3 * S[i];
                const double e1 = floor.distance(Eigen::Vector3d(X[i] * zq, Y[i] * zq, zq));
                after += e1 * e1;
            }
        }
    }
    r.changedPixels = changed;
    r.floorPixels = floorPx;
    r.fillRate = floorPx ? double(filled) / double(floorPx) : 0;
    r.floorRmsBeforeMm = floorPx ? 1e3 * std::sqrt(before / double(floorPx)) : 0;
    r.floorRmsAfterMm = filled ? 1e3 * std::sqrt(after / double(filled)) : 0;
}

} // namespace tofmpi
