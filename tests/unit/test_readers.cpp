// Readers on the shared recordings (../shared/data/adi and ../shared/data/real): frame counts,
// sizes, intrinsics, pixel values equal to the source bytes, and the truncated file.

#include "common/error.h"
#include "io/recording.h"
#include "support/test_support.h"

#include <opencv2/core.hpp>

#include <cstring>

using namespace tofmpi;
using tofmpi::test::readBytes;
using tofmpi::test::sharedPath;

namespace {

std::uint16_t u16At(const QByteArray& b, qsizetype off)
{
    std::uint16_t v;
    std::memcpy(&v, b.constData() + off, 2);
    return v;
}

constexpr qsizetype kQmpFrame = 128 + 512 * 512 * (2 + 2 + 6);

} // namespace

class TestReaders : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void adiBinThreeFrames()
    {
        TOFMPI_REQUIRE_SHARED("data/adi/adsd3500_qmp_3frames.bin");
        const std::string path = sharedPath("data/adi/adsd3500_qmp_3frames.bin");
        QCOMPARE(detectFormat(path), Format::AdiBin);
        const auto rec = openRecording(path);
        const RecordingInfo& info = rec->info();
        QCOMPARE(info.frames, 3);
        QCOMPARE(info.width, 512);
        QCOMPARE(info.height, 512);
        QCOMPARE(info.planes, (std::vector<std::string>{"depth", "ab", "xyz"}));
        QVERIFY(info.warnings.empty());
        QCOMPARE(info.camera.depthKind, DepthKind::Radial);
        // No intrinsics in the format: estimated from the XYZ plane, close to the nominal QMP.
        QCOMPARE(info.camera.source, IntrinsicsSource::Estimated);
        QVERIFY(std::abs(info.camera.K.fx - 252.548) < 0.1);
        QVERIFY(std::abs(info.camera.K.fy - 252.655) < 0.1);
        QVERIFY(std::abs(info.camera.K.cx - 256.120) < 0.1);
        QVERIFY(std::abs(info.camera.K.cy - 258.876) < 0.1);

        const QByteArray bytes = readBytes(path);
        QCOMPARE(bytes.size(), 3 * kQmpFrame);
        for (int k = 0; k < 3; ++k) {
            const Frame f = rec->readFrame(k);
            const qsizetype base = k * kQmpFrame;
            QCOMPARE(f.meta.byteOffset, std::uint64_t(base));
            QCOMPARE(f.meta.frameNumber, std::uint32_t(k + 1));
            QVERIFY(f.meta.hasTemperatures);
            QCOMPARE(f.meta.sensorTemperatureC, 38);
            QCOMPARE(f.meta.laserTemperatureC, 41);
            QCOMPARE(f.camera.source, IntrinsicsSource::Estimated);
            int bad = 0;
            for (int i = 0; i < 512 * 512; i += 7) {
                bad += f.depth.at<float>(i) != float(u16At(bytes, base + 128 + 2 * i));
                bad += f.ab.at<std::uint16_t>(i) != u16At(bytes, base + 128 + 512 * 512 * 2 + 2 * i);
                std::int16_t xyz[3];
                std::memcpy(xyz, bytes.constData() + base + 128 + 512 * 512 * 4 + 6 * i, 6);
                const cv::Vec3s got = f.xyz.at<cv::Vec3s>(i);
                bad += got[0] != xyz[0] || got[1] != xyz[1] || got[2] != xyz[2];
            }
            QCOMPARE(bad, 0);
            // The SDK zeroes AB pixels 0-17 (the embedded metadata).
            for (int i = 0; i < 18; ++i)
                QCOMPARE(f.ab.at<std::uint16_t>(i), std::uint16_t(0));
        }
        // Frame 0 is the real frame of data/real.
        TOFMPI_REQUIRE_SHARED("data/real/adsd3500_qmp_512x512_depth.u16");
        const QByteArray real = readBytes(sharedPath("data/real/adsd3500_qmp_512x512_depth.u16"));
        const Frame f0 = rec->readFrame(0);
        int diff = 0;
        for (int i = 0; i < 512 * 512; ++i)
            diff += f0.depth.at<float>(i) != float(u16At(real, 2 * i));
        QCOMPARE(diff, 0);
        // Random access in any order gives the same frames.
        const Frame again = rec->readFrame(2);
        const Frame again0 = rec->readFrame(0);
        QCOMPARE(cv::norm(again0.depth, f0.depth, cv::NORM_INF), 0.0);
        QVERIFY(cv::norm(again.depth, f0.depth, cv::NORM_INF) > 0);
        QVERIFY_THROWS_EXCEPTION(Error, rec->readFrame(3));
        QVERIFY_THROWS_EXCEPTION(Error, rec->readFrame(-1));
    }

    void truncatedBinOpensWholeFramesAndWarns()
    {
        TOFMPI_REQUIRE_SHARED("data/adi/adsd3500_truncated.bin");
        const std::string path = sharedPath("data/adi/adsd3500_truncated.bin");
        const auto rec = openRecording(path);
        QCOMPARE(rec->frameCount(), 2);
        QCOMPARE(int(rec->info().warnings.size()), 1);
        const QString w = QString::fromStdString(rec->info().warnings[0]);
        QVERIFY2(w.contains("adsd3500_truncated.bin"), qPrintable(w));
        QVERIFY2(w.contains("frame 2"), qPrintable(w));
        QVERIFY2(w.contains("byte offset " + QString::number(2 * kQmpFrame)), qPrintable(w));
        QVERIFY2(w.contains("truncated"), qPrintable(w));
        QCOMPARE(rec->readFrame(1).depth.cols, 512);
    }

    void aditofDemoV3()
    {
        TOFMPI_REQUIRE_SHARED("data/adi/ad96tof1_synthetic_2frames");
        const std::string path = sharedPath("data/adi/ad96tof1_synthetic_2frames");
        QCOMPARE(detectFormat(path), Format::AditofA1b);
        const auto rec = openRecording(path);
        const RecordingInfo& info = rec->info();
        QCOMPARE(info.frames, 2);
        QCOMPARE(info.width, 640);
        QCOMPARE(info.height, 480);
        QCOMPARE(info.planes, (std::vector<std::string>{"depth", "ir"}));
        QCOMPARE(info.camera.source, IntrinsicsSource::Header);
        QCOMPARE(info.camera.depthKind, DepthKind::Z);
        QVERIFY(!info.camera.undistort);
        QVERIFY(std::abs(info.camera.K.fx - 391.933) < 1e-3);
        QVERIFY(std::abs(info.camera.K.fy - 388.347) < 1e-3);
        QVERIFY(std::abs(info.camera.K.cx - 344.485) < 1e-3);
        QVERIFY(std::abs(info.camera.K.cy - 239.732) < 1e-3);
        QVERIFY(std::abs(info.camera.distortion.coeffs[0] + 0.184856) < 1e-6);
        QCOMPARE(info.header.at("max_depth_mm"), std::string("4500"));
        const QByteArray bytes = readBytes(path);
        const qsizetype frame = 640 * 480 * 4;
        for (int k = 0; k < 2; ++k) {
            const Frame f = rec->readFrame(k);
            int bad = 0;
            for (int i = 0; i < 640 * 480; i += 5) {
                bad += f.depth.at<float>(i) != float(u16At(bytes, 86 + k * frame + 2 * i));
                bad += f.ab.at<std::uint16_t>(i) != u16At(bytes, 86 + k * frame + 640 * 480 * 2 + 2 * i);
            }
            QCOMPARE(bad, 0);
        }
    }

    void realHeaderlessDepthPlane()
    {
        TOFMPI_REQUIRE_SHARED("data/real/adsd3500_qmp_512x512_depth.u16");
        const std::string path = sharedPath("data/real/adsd3500_qmp_512x512_depth.u16");
        QCOMPARE(detectFormat(path), Format::RawPlane);
        const auto rec = openRecording(path);
        QCOMPARE(rec->frameCount(), 1);
        QCOMPARE(rec->info().camera.source, IntrinsicsSource::Preset);
        QCOMPARE(rec->info().camera.K.fx, 252.548);
        QCOMPARE(rec->info().camera.depthKind, DepthKind::Radial);
        const Frame f = rec->readFrame(0);
        double mn, mx;
        cv::minMaxLoc(f.depth, &mn, &mx);
        QCOMPARE(mn, 0.0);
        QCOMPARE(mx, 3629.0);
        // The AB plane, forced as type ab with explicit size.
        OpenOptions o;
        o.format = Format::RawPlane;
        o.rawType = RawPlaneType::Ab;
        o.width = 512;
        o.height = 512;
        const auto ab = openRecording(sharedPath("data/real/adsd3500_qmp_512x512_ab.u16"), o);
        cv::minMaxLoc(ab->readFrame(0).ab, &mn, &mx);
        QCOMPARE(mn, 11.0);
        QCOMPARE(mx, 2706.0);
    }

    void paperPcd()
    {
        TOFMPI_REQUIRE_SHARED("data/real/paper_fpn_output_640x360.pcd");
        const std::string path = sharedPath("data/real/paper_fpn_output_640x360.pcd");
        QCOMPARE(detectFormat(path), Format::Pcd);
        const auto rec = openRecording(path);
        QCOMPARE(rec->info().width, 640);
        QCOMPARE(rec->info().height, 360);
        QCOMPARE(int(rec->info().warnings.size()), 1); // size assumed from the point count
        const Frame f = rec->readFrame(0);
        const PointCloud c = frameCloud(f);
        QCOMPARE(c.points.size(), std::size_t(230400));
        QCOMPARE(c.validCount(), std::size_t(230400 - 23998));
        double zmin = 1e9, zmax = 0;
        for (const auto& p : c.points)
            if (PointCloud::isValid(p)) {
                zmin = std::min(zmin, double(p.z()));
                zmax = std::max(zmax, double(p.z()));
            }
        QVERIFY(std::abs(zmin - 0.446) < 0.001);
        QVERIFY(std::abs(zmax - 1.0) < 1e-6);
        // The cloud was back-projected with the reference intrinsics: estimation recovers them.
        const CameraModel& cam = rec->info().camera;
        QCOMPARE(cam.source, IntrinsicsSource::Estimated);
        QVERIFY(std::abs(cam.K.fx - 460.58518931365654) < 0.01);
        QVERIFY(std::abs(cam.K.fy - 460.2679961517268) < 0.01);
        QVERIFY(std::abs(cam.K.cx - 334.0805877590529) < 0.01);
        QVERIFY(std::abs(cam.K.cy - 169.80766383231037) < 0.01);
        // Explicit size: same frame, no warning; a wrong size is an error naming the file.
        OpenOptions o;
        o.width = 640;
        o.height = 360;
        QVERIFY(openRecording(path, o)->info().warnings.empty());
        o.height = 361;
        try {
            openRecording(path, o);
            QFAIL("wrong size accepted");
        } catch (const Error& e) {
            QVERIFY(QString(e.what()).contains("paper_fpn_output_640x360.pcd"));
        }
    }
};

QTEST_GUILESS_MAIN(TestReaders)
#include "test_readers.moc"
