// `.adcam` recordings written by the tool's own writer (as libaditof's recorder lays them out):
// every header variant, the intrinsics with binning, crop and rational distortion, the frame
// header in the AB plane, recordings never stopped, rotated frames (flagged, and unflagged in an
// older header), half-size records of older SDKs, u16 confidence, and damage reported with the
// file, frame and byte offset.

#include "common/error.h"
#include "geometry/cloud.h"
#include "io/adcam.h"
#include "io/recording.h"
#include "support/test_support.h"

#include <QTemporaryDir>

#include <opencv2/core.hpp>

#include <cmath>
#include <cstring>

using namespace tofmpi;
using tofmpi::test::errorOf;
using tofmpi::test::maxDiff;
using tofmpi::test::anyContainsAll;

namespace {

/// A mode-3 (512 x 512 of a 1024 x 1024 sensor binned 2 x 2) header with depth, AB, confidence
/// and the frame header in AB.
AdcamHeader qmpHeader(std::uint32_t size, int width = 512, int height = 512)
{
    AdcamHeader h;
    h.size = size;
    h.frameRate = 10;
    h.metadataInAb = 1;
    h.dealias.nRows = 1024;
    h.dealias.nCols = 1024;
    h.dealias.nFreqs = 3;
    h.dealias.rowBinFactor = 2;
    h.dealias.colBinFactor = 2;
    h.dealias.nSensorRows = 1024;
    h.dealias.nSensorCols = 1024;
    // fx fy cx cy codx cody k1 k2 k3 k4 k5 k6 p2 p1
    h.dealias.intrinsics = {1010.f, 1012.f, 514.f, 508.f, 0.f, 0.f, -0.12f, 0.03f, 0.001f, 0.01f, -0.002f, 0.0005f,
                            0.0007f, -0.0004f};
    h.mode = 3;
    h.modeNumber = 3;
    h.width = std::uint32_t(width);
    h.height = std::uint32_t(height);
    h.frameContent = {"depth", "ab", "conf", "xyz", "metadata"};
    h.numberOfFrequencies = 3;
    h.numberOfPhases = 3;
    h.baseResolutionWidth = 512;
    h.baseResolutionHeight = 512;
    for (const char* t : {"depth", "ab", "conf", "xyz", "metadata"})
        h.dataDetails.push_back({t, std::uint32_t(width), std::uint32_t(height), 2, 1, std::uint32_t(width * height * 2)});
    if (size == kAdcamHeaderH3) {
        h.rgbdCalibrationValid = 1;
        h.rgbdCalibration[0] = 505.f;
    }
    return h;
}

cv::Mat depthOf(int w, int h, int k)
{
    cv::Mat d(h, w, CV_16UC1);
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u)
            d.at<std::uint16_t>(v, u) = std::uint16_t(1200 + 3 * v + u / 2 + 10 * k);
    d.at<std::uint16_t>(h / 3, w / 3) = 0;
    return d;
}

cv::Mat abOf(int w, int h, int k)
{
    cv::Mat a(h, w, CV_16UC1);
    for (int i = 0; i < w * h; ++i)
        a.at<std::uint16_t>(i) = std::uint16_t((i * 13 + k) % 3000);
    return a;
}

cv::Mat confOf(int w, int h, int k)
{
    cv::Mat c(h, w, CV_32FC1);
    for (int i = 0; i < w * h; ++i)
        c.at<float>(i) = float((i + k) % 255);
    return c;
}

AdiBinMetadata metaOf(int k)
{
    AdiBinMetadata m;
    m.width = 512;
    m.height = 512;
    m.frameNumber = std::uint32_t(100 + k);
    m.elapsedTimeSeconds = 7;
    m.elapsedTimeFractional = 1u << 31; // 0.5 s
    m.sensorTemperature = 41;
    m.laserTemperature = 44 + k;
    m.imagerMode = 3;
    return m;
}

/// Turned 90 deg clockwise, as libaditof's rotateEntireToFiBuffer: dst[c*H + (H-1-r)] = src[r*W + c].
cv::Mat turned(const cv::Mat& m)
{
    cv::Mat t;
    cv::rotate(m, t, cv::ROTATE_90_CLOCKWISE);
    return t;
}

} // namespace

class TestAdcam : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string f(const std::string& name) const { return dir_.filePath(QString::fromStdString(name)).toStdString(); }

private Q_SLOTS:
    void everyHeaderVariant()
    {
        for (std::uint32_t size : {kAdcamHeaderH1, kAdcamHeaderH2, kAdcamHeaderH3}) {
            const std::string path = f("v" + std::to_string(size) + ".adcam");
            {
                AdcamWriter w(path, qmpHeader(size));
                for (int k = 0; k < 3; ++k)
                    w.writeFrame(depthOf(512, 512, k), abOf(512, 512, k), confOf(512, 512, k), metaOf(k));
                w.finish();
            }
            QCOMPARE(detectFormat(path), Format::Adcam);
            const auto rec = openRecording(path);
            const RecordingInfo& info = rec->info();
            QCOMPARE(rec->frameCount(), 3);
            QCOMPARE(info.width, 512);
            QCOMPARE(info.header.at("header_bytes"), std::to_string(size));
            QCOMPARE(info.planes, (std::vector<std::string>{"depth", "ab", "confidence"}));
            QVERIFY2(info.warnings.empty(), info.warnings.empty() ? "" : info.warnings[0].c_str());
            // Intrinsics: binned 2 x 2, rational distortion with p1/p2 from the file's p2, p1 order.
            const CameraModel& c = info.camera;
            QCOMPARE(c.source, IntrinsicsSource::Header);
            QCOMPARE(c.depthKind, DepthKind::Radial);
            QVERIFY(std::abs(c.K.fx - 505.0) < 1e-4 && std::abs(c.K.fy - 506.0) < 1e-4);
            QVERIFY(std::abs(c.K.cx - 257.0) < 1e-4 && std::abs(c.K.cy - 254.0) < 1e-4);
            QCOMPARE(c.distortion.model, DistortionModel::Rational);
            QVERIFY(std::abs(c.distortion.coeffs[2] - -0.0004) < 1e-7); // p1
            QVERIFY(std::abs(c.distortion.coeffs[3] - 0.0007) < 1e-7);  // p2
            QVERIFY(std::abs(c.distortion.coeffs[4] - 0.001) < 1e-7);   // k3
            for (int k = 0; k < 3; ++k) {
                const int i = (k + 2) % 3; // any order
                const Frame fr = rec->readFrame(i);
                QCOMPARE(maxDiff(fr.depth, depthOf(512, 512, i)), 0.0);
                QCOMPARE(maxDiff(fr.confidence, confOf(512, 512, i)), 0.0);
                // The frame header from the AB plane; its 64 pixels masked, the rest as written.
                QCOMPARE(fr.meta.frameNumber, std::uint32_t(100 + i));
                QVERIFY(std::abs(fr.meta.timestampS - 7.5) < 1e-9);
                QVERIFY(fr.meta.hasTemperatures);
                QCOMPARE(fr.meta.laserTemperatureC, 44 + i);
                const cv::Mat ab = abOf(512, 512, i);
                QCOMPARE(cv::countNonZero(fr.ab(cv::Rect(0, 0, 64, 1))), 0);
                QCOMPARE(maxDiff(fr.ab(cv::Rect(64, 0, 448, 1)), ab(cv::Rect(64, 0, 448, 1))), 0.0);
                QCOMPARE(maxDiff(fr.ab(cv::Rect(0, 1, 512, 511)), ab(cv::Rect(0, 1, 512, 511))), 0.0);
                QCOMPARE(fr.meta.byteOffset, std::uint64_t(8 + size) + std::uint64_t(i) * (8 + 512 * 512 * 8));
            }
            QCOMPARE(info.header.at("frames_in_header"), std::string("3"));
            if (size == kAdcamHeaderH3)
                QCOMPARE(info.header.at("rgbd_calibration"), std::string("valid"));
        }
    }

    void neverStoppedAndHalfRecords()
    {
        {
            AdcamWriter w(f("open.adcam"), qmpHeader(kAdcamHeaderH2));
            for (int k = 0; k < 4; ++k)
                w.writeFrame(depthOf(512, 512, k), abOf(512, 512, k), confOf(512, 512, k), metaOf(k));
            w.abandon(); // the recorder was killed: the frame count stays 0
        }
        auto rec = openRecording(f("open.adcam"));
        QCOMPARE(rec->frameCount(), 4);
        QVERIFY(rec->info().header.at("frames_in_header").find("not stopped") != std::string::npos);
        QCOMPARE(maxDiff(rec->readFrame(3).depth, depthOf(512, 512, 3)), 0.0);

        // An SDK before 2025-11-27 wrote half of each frame: depth and AB, no confidence.
        {
            AdcamWriter w(f("half.adcam"), qmpHeader(kAdcamHeaderH1));
            for (int k = 0; k < 2; ++k)
                w.writeFrame(depthOf(512, 512, k), abOf(512, 512, k), confOf(512, 512, k), metaOf(k), 512 * 512 * 4);
            w.finish();
        }
        rec = openRecording(f("half.adcam"));
        QCOMPARE(rec->frameCount(), 2);
        QCOMPARE(rec->info().planes, (std::vector<std::string>{"depth", "ab"}));
        QVERIFY(anyContainsAll(rec->info().warnings, {"half.adcam", "only depth and AB are read"}));
        const Frame fr = rec->readFrame(1);
        QVERIFY(fr.confidence.empty());
        QCOMPARE(maxDiff(fr.depth, depthOf(512, 512, 1)), 0.0);

        // Confidence as u16 in the first half (the open-source depth compute).
        {
            AdcamHeader h = qmpHeader(kAdcamHeaderH2);
            h.metadataInAb = 0;
            AdcamWriter w(f("u16conf.adcam"), h);
            cv::Mat c16(512, 512, CV_16UC1);
            for (int i = 0; i < 512 * 512; ++i)
                c16.at<std::uint16_t>(i) = std::uint16_t(i % 200 + 1);
            w.writeFrame(depthOf(512, 512, 0), abOf(512, 512, 0), c16);
            w.finish();
            rec = openRecording(f("u16conf.adcam"));
            QCOMPARE(rec->info().header.at("confidence_encoding"), std::string("u16 in the first half"));
            QCOMPARE(maxDiff(rec->readFrame(0).confidence, c16), 0.0);
            QCOMPARE(maxDiff(rec->readFrame(0).ab, abOf(512, 512, 0)), 0.0); // nothing masked
        }
    }

    void rotatedFramesKeepTheGeometry()
    {
        // A 512 wide x 640 high sensor image (ADTF3066), stored turned clockwise: 640 x 512.
        AdcamHeader sensor = qmpHeader(kAdcamHeaderH2, 512, 640);
        const cv::Mat depth = depthOf(512, 640, 0), ab = abOf(512, 640, 0);
        {
            AdcamWriter w(f("flat.adcam"), sensor);
            w.writeFrame(depth, ab);
            w.finish();
        }
        AdcamHeader turnedHeader = qmpHeader(kAdcamHeaderH2, 640, 512);
        turnedHeader.rotationEnabled = 1;
        {
            AdcamWriter w(f("turned.adcam"), turnedHeader);
            w.writeFrame(turned(depth), turned(ab));
            w.finish();
        }
        // An older 664-byte header: frames turned, its size not, no flag; the image tells.
        {
            AdcamWriter w(f("unflagged.adcam"), qmpHeader(kAdcamHeaderH1, 512, 640));
            w.writeFrame(turned(depth), turned(ab));
            w.finish();
        }
        const auto flat = openRecording(f("flat.adcam"));
        const PointCloud ref = depthToCloud(flat->readFrame(0).depth, flat->info().camera);
        for (const char* name : {"turned.adcam", "unflagged.adcam"}) {
            const auto rec = openRecording(f(name));
            QCOMPARE(rec->info().width, 640);
            QCOMPARE(rec->info().height, 512);
            QVERIFY(rec->info().header.at("rotation").find("turned") != std::string::npos);
            QCOMPARE(std::string(name) == "unflagged.adcam", anyContainsAll(rec->info().warnings, {"no rotation flag"}));
            const Frame fr = rec->readFrame(0);
            QCOMPARE(maxDiff(fr.depth, turned(depth)), 0.0);
            // The same points: sensor pixel (u, v) is stored at (H - 1 - v, u), and its point turns
            // with the camera (x' = -y, y' = x), distortion included.
            const PointCloud pc = depthToCloud(fr.depth, fr.camera);
            double worst = 0;
            for (int v = 0; v < 640; v += 7)
                for (int u = 0; u < 512; u += 5) {
                    const Eigen::Vector3f p = ref.points[std::size_t(v) * 512 + std::size_t(u)];
                    const Eigen::Vector3f q = pc.points[std::size_t(u) * 640 + std::size_t(640 - 1 - v)];
                    if (!PointCloud::isValid(p))
                        continue;
                    worst = std::max<double>(worst, (Eigen::Vector3f(-p.y(), p.x(), p.z()) - q).norm());
                }
            qInfo("%s: largest distance between the turned and the sensor's points %.3g m", name, worst);
            QVERIFY(worst < 1e-4);
        }
    }

    void damageIsNamed()
    {
        const std::string good = f("v668.adcam");
        const QByteArray bytes = test::readBytes(good);
        const qsizetype header = 8 + 668, frame = 8 + 512 * 512 * 8;
        ErrorCode code{};
        // A bad tag at frame 2: two frames, named with the offset.
        QByteArray b = bytes;
        std::memset(b.data() + header + 2 * frame, 0x12, 4);
        test::writeBytes(f("tag.adcam"), b);
        auto rec = openRecording(f("tag.adcam"));
        QCOMPARE(rec->frameCount(), 2);
        QVERIFY(anyContainsAll(rec->info().warnings, {"tag.adcam", "frame 2", std::to_string(header + 2 * frame).c_str(),
                                                "12121212 is not FFFFFFFF"}));
        // A cut last record.
        test::writeBytes(f("cut.adcam"), bytes.left(bytes.size() - 1000));
        rec = openRecording(f("cut.adcam"));
        QCOMPARE(rec->frameCount(), 2);
        QVERIFY(anyContainsAll(rec->info().warnings, {"cut.adcam", "frame 2", "truncated record"}));
        // A record too small for a depth plane in the middle: the others read, that one fails.
        {
            AdcamWriter w(f("small.adcam"), qmpHeader(kAdcamHeaderH2));
            w.writeFrame(depthOf(512, 512, 0), abOf(512, 512, 0), confOf(512, 512, 0), metaOf(0));
            w.writeFrame(depthOf(512, 512, 1), abOf(512, 512, 1), confOf(512, 512, 1), metaOf(1), 1000);
            w.writeFrame(depthOf(512, 512, 2), abOf(512, 512, 2), confOf(512, 512, 2), metaOf(2));
            w.finish();
        }
        rec = openRecording(f("small.adcam"));
        QCOMPARE(rec->frameCount(), 3);
        QVERIFY(anyContainsAll(rec->info().warnings, {"small.adcam", "frame 1 at byte offset"}));
        QCOMPARE(maxDiff(rec->readFrame(2).depth, depthOf(512, 512, 2)), 0.0);
        std::string e = errorOf([&] { rec->readFrame(1); }, &code);
        QCOMPARE(code, ErrorCode::InvalidInput);
        QVERIFY2(e.find("small.adcam") != std::string::npos && e.find("frame 1") != std::string::npos &&
                     e.find("byte offset " + std::to_string(header + frame)) != std::string::npos &&
                     e.find("1000 bytes") != std::string::npos,
                 e.c_str());
        // An unknown header size, a version other than 1, a first record cut short.
        b = bytes;
        const std::uint32_t odd = 700;
        std::memcpy(b.data() + 4, &odd, 4);
        test::writeBytes(f("size.adcam"), b);
        OpenOptions forced;
        forced.format = Format::Adcam;
        e = errorOf([&] { openRecording(f("size.adcam"), forced); }, &code);
        QCOMPARE(code, ErrorCode::InvalidInput);
        QVERIFY2(e.find("size.adcam") != std::string::npos && e.find("700") != std::string::npos &&
                     e.find("664, 668 or 832") != std::string::npos,
                 e.c_str());
        b = bytes;
        b[12] = 2;
        test::writeBytes(f("version.adcam"), b);
        e = errorOf([&] { openRecording(f("version.adcam"), forced); }, &code);
        QVERIFY2(e.find("formatVersion is 2") != std::string::npos, e.c_str());
        test::writeBytes(f("first.adcam"), bytes.left(header + 5000));
        e = errorOf([&] { openRecording(f("first.adcam")); }, &code);
        QCOMPARE(code, ErrorCode::InvalidInput);
        QVERIFY2(e.find("first.adcam") != std::string::npos && e.find("frame 0") != std::string::npos &&
                     e.find("truncated record") != std::string::npos,
                 e.c_str());
    }
};

QTEST_GUILESS_MAIN(TestAdcam)
#include "test_adcam.moc"
