// Camera model, presets, depth <-> cloud round trips, undistortion, intrinsics estimation,
// camera JSON and frame ranges.

#include "common/error.h"
#include "common/frame_range.h"
#include "geometry/cloud.h"
#include "geometry/estimate.h"
#include "geometry/presets.h"
#include "geometry/sidecar.h"
#include "support/test_support.h"

#include <QTemporaryDir>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <random>

using namespace tofmpi;

namespace {

CameraModel vga(DepthKind kind)
{
    CameraModel c;
    c.width = 640;
    c.height = 480;
    c.K = {391.933, 388.347, 344.485, 239.732};
    c.depthKind = kind;
    return c;
}

cv::Mat randomDepth(int w, int h, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> d(0, 9000);
    cv::Mat m(h, w, CV_16UC1);
    for (int i = 0; i < w * h; ++i)
        m.at<std::uint16_t>(i) = std::uint16_t(i % 17 == 0 ? 0 : d(rng));
    return m;
}

} // namespace

class TestGeometry : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void presetsHaveTheDocumentedValues()
    {
        const auto& q = cameraPreset("adsd3500-512").camera;
        QCOMPARE(q.width, 512);
        QCOMPARE(q.K.fx, 252.548);
        QCOMPARE(q.K.cy, 258.876);
        QCOMPARE(q.depthKind, DepthKind::Radial);
        const auto& full = cameraPreset("ADSD3500-1024").camera;
        QCOMPARE(full.K.cx, 512.240);
        const auto& e = cameraPreset("ad96tof1-eeprom").camera;
        QCOMPARE(e.K.fx, 391.933);
        QCOMPARE(e.distortion.coeffs[0], -0.184856);
        QCOMPARE(e.distortion.coeffs[4], 0.012445);
        QVERIFY(!e.undistort);
        QCOMPARE(e.depthKind, DepthKind::Z);
        const auto& pico = cameraPreset("pico-zense").camera;
        QCOMPARE(pico.K.fx, 460.58518931365654);
        QCOMPARE(pico.height, 360);
        QVERIFY(presetForSize(640, 360).has_value());
        QVERIFY(!presetForSize(100, 100).has_value());
        QVERIFY_THROWS_EXCEPTION(Error, cameraPreset("no-such-camera"));
    }

    void zDepthRoundTripIsExact()
    {
        const CameraModel cam = vga(DepthKind::Z);
        const cv::Mat d16 = randomDepth(640, 480, 1);
        const PointCloud c = depthToCloud(d16, cam);
        QCOMPARE(c.width, 640);
        QCOMPARE(c.height, 480);
        QCOMPARE(c.points.size(), std::size_t(640 * 480));
        // Pixel index = point index; pinhole X = Z (u - cx) / fx.
        const int u = 17, v = 301;
        const float z = d16.at<std::uint16_t>(v, u) * 1e-3f;
        QVERIFY(z > 0);
        const auto& p = c.points[std::size_t(v) * 640 + u];
        QVERIFY(std::abs(p.z() - z) < 1e-6f);
        QVERIFY(std::abs(p.x() - float(z * (u - cam.K.cx) / cam.K.fx)) < 1e-6f);
        QVERIFY(std::abs(p.y() - float(z * (v - cam.K.cy) / cam.K.fy)) < 1e-6f);
        QVERIFY(std::isnan(c.points[0].z())); // pixel 0 has depth 0
        const cv::Mat back = cloudToDepth(c, cam);
        int mismatches = 0;
        for (int i = 0; i < 640 * 480; ++i) {
            const float a = back.at<float>(i);
            const int want = d16.at<std::uint16_t>(i);
            if (int(std::lround(a)) != want || std::abs(a - want) > 1e-3f)
                ++mismatches;
        }
        QCOMPARE(mismatches, 0);
    }

    void radialRoundTripWithRationalDistortionIsExact()
    {
        CameraModel cam = cameraPreset("adsd3500-512").camera;
        cam.distortion.model = DistortionModel::Rational;
        cam.distortion.coeffs = {0.236964, -0.018077, 0.001736, 0.573845, -0.004489, 0.001644, 0, 0};
        const cv::Mat d16 = randomDepth(512, 512, 2);
        const PointCloud c = depthToCloud(d16, cam);
        // Radial: |P| equals the measured distance.
        for (int i : {1000, 54321, 200000}) {
            const auto& p = c.points[std::size_t(i)];
            QVERIFY(std::abs(p.norm() * 1e3f - d16.at<std::uint16_t>(i)) < 2e-3f * std::max(1.0f, p.norm()));
        }
        const cv::Mat back = cloudToDepth(c, cam);
        int mismatches = 0;
        for (int i = 0; i < 512 * 512; ++i)
            if (std::lround(back.at<float>(i)) != d16.at<std::uint16_t>(i))
                ++mismatches;
        QCOMPARE(mismatches, 0);
    }

    void undistortedRaysProjectBackToTheirPixels()
    {
        CameraModel cam = vga(DepthKind::Z);
        cam.distortion.model = DistortionModel::BrownConrady;
        cam.distortion.coeffs = {-0.184856, 0.038974, -0.000363, -0.000302, 0.012445, 0, 0, 0};
        const RayTable rays(cam);
        std::vector<cv::Point3d> obj;
        std::vector<cv::Point2d> want;
        for (int v = 40; v < 480; v += 97)
            for (int u = 40; u < 640; u += 101) {
                const std::size_t i = std::size_t(v) * 640 + u;
                obj.emplace_back(rays.x()[i], rays.y()[i], 1.0);
                want.emplace_back(u, v);
            }
        std::vector<cv::Point2d> got;
        const cv::Matx33d K(cam.K.fx, 0, cam.K.cx, 0, cam.K.fy, cam.K.cy, 0, 0, 1);
        cv::Mat D(1, 5, CV_64F, cam.distortion.coeffs.data());
        cv::projectPoints(obj, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D, got);
        for (std::size_t k = 0; k < got.size(); ++k)
            QVERIFY2(cv::norm(got[k] - want[k]) < 0.02, qPrintable(QString("pixel %1,%2 -> %3,%4")
                                                                    .arg(want[k].x).arg(want[k].y)
                                                                    .arg(got[k].x).arg(got[k].y)));
        // Without undistortion the coefficients are metadata only: rays are pinhole.
        cam.undistort = false;
        const RayTable pin(cam);
        QVERIFY(std::abs(pin.x()[0] - float((0 - cam.K.cx) / cam.K.fx)) < 1e-6f);
    }

    void depthSizeMismatchIsAnError()
    {
        const CameraModel cam = vga(DepthKind::Z);
        const cv::Mat small = cv::Mat::zeros(10, 10, CV_32FC1);
        QVERIFY_THROWS_EXCEPTION(Error, depthToCloud(small, cam));
        CameraModel bad = cam;
        bad.K.fx = std::numeric_limits<double>::quiet_NaN();
        QVERIFY_THROWS_EXCEPTION(Error, depthToCloud(cv::Mat::zeros(480, 640, CV_32FC1), bad));
        bad.K.fx = 0;
        QVERIFY_THROWS_EXCEPTION(Error, validateCamera(bad, "x"));
    }

    void nanAndZeroDepthBecomeNan()
    {
        const CameraModel cam = vga(DepthKind::Z);
        cv::Mat d(480, 640, CV_32FC1, cv::Scalar(1000));
        d.at<float>(0) = 0;
        d.at<float>(1) = std::numeric_limits<float>::quiet_NaN();
        d.at<float>(2) = -5;
        d.at<float>(3) = std::numeric_limits<float>::infinity();
        const PointCloud c = depthToCloud(d, cam);
        for (int i = 0; i < 4; ++i)
            QVERIFY(!PointCloud::isValid(c.points[std::size_t(i)]));
        QCOMPARE(c.validCount(), std::size_t(640 * 480 - 4));
    }

    void intrinsicsAreEstimatedFromPoints()
    {
        const CameraModel cam = vga(DepthKind::Z);
        const PointCloud c = depthToCloud(randomDepth(640, 480, 3), cam);
        const auto e = estimateIntrinsics(c);
        QVERIFY(e.has_value());
        QVERIFY(std::abs(e->K.fx - cam.K.fx) < 1e-2);
        QVERIFY(std::abs(e->K.fy - cam.K.fy) < 1e-2);
        QVERIFY(std::abs(e->K.cx - cam.K.cx) < 1e-2);
        QVERIFY(std::abs(e->K.cy - cam.K.cy) < 1e-2);
        QVERIFY(e->rmsPixels < 0.01);
        PointCloud empty = c;
        for (auto& p : empty.points)
            p.z() = std::numeric_limits<float>::quiet_NaN();
        QVERIFY(!estimateIntrinsics(empty).has_value());
    }

    void depthKindIsDetectedFromXyz()
    {
        const CameraModel cam = cameraPreset("adsd3500-512").camera; // radial
        const cv::Mat d16 = randomDepth(512, 512, 4);
        const PointCloud c = depthToCloud(d16, cam);
        cv::Mat xyz(512, 512, CV_16SC3);
        for (int i = 0; i < 512 * 512; ++i) {
            const auto& p = c.points[std::size_t(i)];
            xyz.at<cv::Vec3s>(i) = PointCloud::isValid(p)
                                       ? cv::Vec3s(short(std::lround(p.x() * 1e3)), short(std::lround(p.y() * 1e3)),
                                                   short(std::lround(p.z() * 1e3)))
                                       : cv::Vec3s(0, 0, 0);
        }
        QCOMPARE(detectDepthKind(xyz, d16).value(), DepthKind::Radial);
        cv::Mat zDepth(512, 512, CV_32FC1);
        for (int i = 0; i < 512 * 512; ++i)
            zDepth.at<float>(i) = xyz.at<cv::Vec3s>(i)[2];
        QCOMPARE(detectDepthKind(xyz, zDepth).value(), DepthKind::Z);
        const auto e = estimateIntrinsicsFromXyz(xyz);
        QVERIFY(e.has_value());
        QVERIFY(std::abs(e->K.fx - cam.K.fx) < 0.5);
        QVERIFY(std::abs(e->K.cx - cam.K.cx) < 0.5);
    }

    void cameraJsonRoundTripsAndRejectsBadFiles()
    {
        QTemporaryDir dir;
        CameraModel cam = cameraPreset("ad96tof1-eeprom").camera;
        cam.undistort = true;
        const std::string file = dir.filePath("cam.json").toStdString();
        writeCameraJson(file, cam);
        bool hasKind = false;
        const CameraModel back = readCameraJson(file, &hasKind);
        QVERIFY(hasKind);
        QVERIFY(back.sameGeometry(cam));
        QCOMPARE(back.distortion.coeffs[2], cam.distortion.coeffs[2]);
        QCOMPARE(back.source, IntrinsicsSource::Sidecar);
        const std::string rec = dir.filePath("r.bin").toStdString();
        QVERIFY(!readCameraSidecar(rec).has_value());
        test::writeBytes(cameraSidecarPath(rec), R"({"fx": 500, "fy": 500, "cx": 10})");
        try {
            readCameraSidecar(rec);
            QFAIL("missing cy accepted");
        } catch (const Error& e) {
            QVERIFY(QString(e.what()).contains("cy"));
            QVERIFY(QString(e.what()).contains("r.bin.camera.json"));
            QCOMPARE(e.code(), ErrorCode::InvalidInput);
        }
        test::writeBytes(cameraSidecarPath(rec), "{not json");
        QVERIFY_THROWS_EXCEPTION(Error, readCameraSidecar(rec));
        test::writeBytes(cameraSidecarPath(rec), R"({"fx": -1, "fy": 500, "cx": 10, "cy": 10})");
        QVERIFY_THROWS_EXCEPTION(Error, readCameraSidecar(rec));
    }

    void scaledIntrinsicsKeepPixelCentres()
    {
        const CameraModel full = cameraPreset("adsd3500-1024").camera;
        const CameraModel half = full.scaledTo(512, 512);
        QCOMPARE(half.K.fx, full.K.fx / 2);
        QCOMPARE(half.K.cx, (full.K.cx + 0.5) / 2 - 0.5);
    }

    void frameRangesParse()
    {
        auto r = parseFrameRange("3-9", 20);
        QCOMPARE(r.first, 3);
        QCOMPARE(r.last, 9);
        r = parseFrameRange("5-", 20);
        QCOMPARE(r.last, 19);
        r = parseFrameRange("-4", 20);
        QCOMPARE(r.first, 0);
        QCOMPARE(parseFrameRange("7", 20).count(), 1);
        QCOMPARE(parseFrameRange("all", 20).count(), 20);
        for (const char* bad : {"9-3", "x", "1-2-3", "20", "-", "-1-", "99999999999"})
            QVERIFY_THROWS_EXCEPTION(Error, parseFrameRange(bad, 20));
    }
};

QTEST_GUILESS_MAIN(TestGeometry)
#include "test_geometry.moc"
