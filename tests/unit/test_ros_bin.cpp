// ADI ROS `.bin` files written by the tool's writer (as read_rosbags lays them out): versions 1
// to 4, the camera info's K and D of 16, 8 and 5 coefficients, per-frame timestamps, the planes
// of each version, detection among the other `.bin` formats, and damage named with the file, the
// frame and the byte offset.

#include "common/error.h"
#include "io/reader_table.h"
#include "io/recording.h"
#include "io/ros_bin.h"
#include "support/test_support.h"

#include <QTemporaryDir>

#include <opencv2/core.hpp>

#include <cstring>

using namespace tofmpi;
using tofmpi::test::errorOf;
using tofmpi::test::maxDiff;
using tofmpi::test::anyContainsAll;

namespace {

constexpr int kW = 96, kH = 64;

RosBinHeader headerOf(std::uint32_t version, std::vector<double> D)
{
    RosBinHeader h;
    h.width = kW;
    h.height = kH;
    h.version = version;
    h.K = {80.5, 0, 47.25, 0, 81.0, 31.5, 0, 0, 1};
    h.D = std::move(D);
    h.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    h.P = {80.5, 0, 47.25, 0, 0, 81.0, 31.5, 0, 0, 0, 1, 0};
    return h;
}

RosBinFrame frameOf(int k, std::uint32_t version)
{
    RosBinFrame f;
    f.depth.create(kH, kW, CV_16UC1);
    f.ab.create(kH, kW, CV_16UC1);
    for (int i = 0; i < kW * kH; ++i) {
        f.depth.at<std::uint16_t>(i) = std::uint16_t(1000 + (i * 3 + k) % 2000);
        f.ab.at<std::uint16_t>(i) = std::uint16_t((i * 7 + k) % 900);
    }
    if (version >= 3)
        f.confidence = cv::Mat(kH, kW, CV_16UC1, cv::Scalar(10 + k));
    if (version >= 4)
        f.xyz = cv::Mat(kH, kW, CV_16SC3, cv::Scalar(-5, 7, 1000 + k));
    f.stampNs = 1700000000000000000LL + std::int64_t(k) * 33333333;
    return f;
}

} // namespace

class TestRosBin : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string f(const std::string& name) const { return dir_.filePath(QString::fromStdString(name)).toStdString(); }

private Q_SLOTS:
    void everyVersion()
    {
        const std::vector<double> rational = {-0.2, 0.05, 0.001, -0.002, 0.01, 0.1, 0.02, 0.003};
        std::vector<double> v1(8, 0.0);
        v1.insert(v1.end(), rational.begin(), rational.end());
        const struct {
            std::uint32_t version;
            std::vector<double> D;
            DistortionModel model;
        } cases[] = {{1, v1, DistortionModel::Rational},
                     {2, rational, DistortionModel::Rational},
                     {3, {-0.2, 0.05, 0.001, -0.002, 0.01}, DistortionModel::BrownConrady},
                     {4, {}, DistortionModel::None}};
        for (const auto& c : cases) {
            const std::string path = f("v" + std::to_string(c.version) + ".bin");
            std::vector<RosBinFrame> frames;
            for (int k = 0; k < 3; ++k)
                frames.push_back(frameOf(k, c.version));
            writeRosBin(path, headerOf(c.version, c.D), frames);
            QCOMPARE(detectFormat(path), Format::RosBin);
            const auto rec = openRecording(path);
            const RecordingInfo& info = rec->info();
            QCOMPARE(rec->frameCount(), 3);
            QCOMPARE(info.width, kW);
            QCOMPARE(info.height, kH);
            QVERIFY2(info.warnings.empty(), info.warnings.empty() ? "" : info.warnings[0].c_str());
            QCOMPARE(info.header.at("version"), std::to_string(c.version));
            QCOMPARE(info.camera.source, IntrinsicsSource::Header);
            QCOMPARE(info.camera.depthKind, DepthKind::Radial);
            QCOMPARE(info.camera.K.fx, 80.5);
            QCOMPARE(info.camera.K.fy, 81.0);
            QCOMPARE(info.camera.K.cx, 47.25);
            QCOMPARE(info.camera.K.cy, 31.5);
            QCOMPARE(info.camera.distortion.model, c.model);
            if (c.model != DistortionModel::None) {
                QCOMPARE(info.camera.distortion.coeffs[0], -0.2);
                QCOMPARE(info.camera.distortion.coeffs[3], -0.002); // p2
            }
            if (c.model == DistortionModel::Rational)
                QCOMPARE(info.camera.distortion.coeffs[7], 0.003); // k6
            QCOMPARE(info.planes.size(), std::size_t(c.version >= 4 ? 4 : c.version >= 3 ? 3 : 2));
            for (int k : {2, 0, 1}) {
                const Frame fr = rec->readFrame(k);
                QCOMPARE(maxDiff(fr.depth, frames[std::size_t(k)].depth), 0.0);
                QCOMPARE(maxDiff(fr.ab, frames[std::size_t(k)].ab), 0.0);
                QVERIFY(std::abs(fr.meta.timestampS - double(frames[std::size_t(k)].stampNs) * 1e-9) < 1e-6);
                QCOMPARE(fr.confidence.empty(), c.version < 3);
                if (c.version >= 3)
                    QCOMPARE(maxDiff(fr.confidence, frames[std::size_t(k)].confidence), 0.0);
                QCOMPARE(fr.xyz.empty(), c.version < 4);
                if (c.version >= 4)
                    QCOMPARE(maxDiff(fr.xyz, frames[std::size_t(k)].xyz), 0.0);
            }
        }
    }

    void damageIsNamed()
    {
        const QByteArray good = test::readBytes(f("v2.bin"));
        const std::uint64_t first = 280 + 8 * 8, frame = 2 * (8 + kW * kH * 2);
        ErrorCode code{};
        // A cut tail: the whole frames open; the header's count disagrees.
        test::writeBytes(f("cut.bin"), good.left(qsizetype(first + 2 * frame + 100)));
        auto rec = openRecording(f("cut.bin"));
        QCOMPARE(rec->frameCount(), 2);
        QVERIFY(anyContainsAll(rec->info().warnings, {"cut.bin", "frame 2", std::to_string(first + 2 * frame), "100 trailing"}));
        QVERIFY(anyContainsAll(rec->info().warnings, {"cut.bin", "header says 3 frames", "holds 2"}));
        // Less than one frame.
        test::writeBytes(f("short.bin"), good.left(qsizetype(first + 10)));
        OpenOptions forced;
        forced.format = Format::RosBin;
        std::string e = errorOf([&] { openRecording(f("short.bin"), forced); }, &code);
        QCOMPARE(code, ErrorCode::InvalidInput);
        QVERIFY2(e.find("short.bin") != std::string::npos && e.find("frame 0") != std::string::npos &&
                     e.find(std::to_string(first)) != std::string::npos,
                 e.c_str());
        // A first-frame position that does not follow the camera info; an unknown version.
        QByteArray b = good;
        const std::uint32_t pos = 999;
        std::memcpy(b.data() + 20, &pos, 4);
        test::writeBytes(f("pos.bin"), b);
        e = errorOf([&] { openRecording(f("pos.bin"), forced); }, &code);
        QVERIFY2(e.find("pos.bin") != std::string::npos && e.find("first-frame position 999 at byte offset 20") != std::string::npos,
                 e.c_str());
        b = good;
        b[16] = 7;
        test::writeBytes(f("version.bin"), b);
        e = errorOf([&] { openRecording(f("version.bin"), forced); }, &code);
        QVERIFY2(e.find("version 7 at byte offset 16") != std::string::npos, e.c_str());
        // Timestamps of a pair that differ: that frame is damaged, the others read.
        b = good;
        b[qsizetype(first + frame + 8 + kW * kH * 2)] ^= 0x55;
        test::writeBytes(f("stamp.bin"), b);
        rec = openRecording(f("stamp.bin"));
        QCOMPARE(maxDiff(rec->readFrame(2).depth, frameOf(2, 2).depth), 0.0);
        e = errorOf([&] { rec->readFrame(1); }, &code);
        QCOMPARE(code, ErrorCode::InvalidInput);
        QVERIFY2(e.find("stamp.bin") != std::string::npos && e.find("frame 1") != std::string::npos &&
                     e.find("byte offset " + std::to_string(first + frame)) != std::string::npos &&
                     e.find("timestamps differ") != std::string::npos,
                 e.c_str());
    }
};

QTEST_GUILESS_MAIN(TestRosBin)
#include "test_ros_bin.moc"
