// ROS 1 bags: written by the reference writer (Debian's python3-rosbag, lz4 chunks) and by the
// tool's own writer (librosbag-storage: uncompressed, bz2, lz4): the paper camera's aditof_roscpp
// topics, the ADTF31xx driver's, 32FC1 depth, several depth topics, false colour, an organized
// point cloud, messages out of time order, and damage.

#include "common/error.h"
#include "io/reader_table.h"
#include "io/recording.h"
#include "io/ros_messages.h"
#include "io/topic_recording.h"
#include "support/ros1_bag_writer.h"
#include "support/test_support.h"

#include <QProcess>
#include <QTemporaryDir>

#include <opencv2/core.hpp>

#include <cmath>
#include <cstring>

using namespace tofmpi;
using tofmpi::test::BagCompression;
using tofmpi::test::errorOf;
using tofmpi::test::maxDiff;
using tofmpi::test::Ros1BagWriter;

namespace {

constexpr int kW = 40, kH = 30;
constexpr std::int64_t kT0 = 1700000000LL * 1000000000LL;

std::vector<std::uint8_t> infoBytes(const std::string& model, std::vector<double> D, RosEncoding enc = RosEncoding::Ros1)
{
    RosCameraInfo ci;
    ci.header.stampNs = kT0;
    ci.width = kW;
    ci.height = kH;
    ci.distortionModel = model;
    ci.D = std::move(D);
    ci.K = {35.5, 0, 19.5, 0, 36.0, 14.75, 0, 0, 1};
    ci.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    ci.P = {35.5, 0, 19.5, 0, 0, 36.0, 14.75, 0, 0, 0, 1, 0};
    return encodeRosCameraInfo(ci, enc);
}

cv::Mat depthMm(int k)
{
    cv::Mat d(kH, kW, CV_16UC1);
    for (int v = 0; v < kH; ++v)
        for (int u = 0; u < kW; ++u)
            d.at<std::uint16_t>(v, u) = std::uint16_t(1500 + 5 * v + u + 20 * k);
    return d;
}

} // namespace

class TestRos1Bag : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string f(const std::string& name) const { return dir_.filePath(QString::fromStdString(name)).toStdString(); }

private Q_SLOTS:
    void referenceWriterBag()
    {
        // Written by python3-rosbag: the reference for the format, lz4 chunks.
        const std::string path = f("reference.bag");
        QProcess p;
        p.start("/usr/bin/python3", {TOFMPI_TEST_SCRIPTS "/write_reference_bag.py", QString::fromStdString(path), "5",
                                     "32", "24"});
        QVERIFY(p.waitForFinished(60000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        QCOMPARE(detectFormat(path), Format::Ros1Bag);
        const auto rec = openRecording(path);
        const RecordingInfo& info = rec->info();
        QCOMPARE(rec->frameCount(), 5);
        QCOMPARE(info.width, 32);
        QCOMPARE(info.height, 24);
        QCOMPARE(info.header.at("depth_topic"), std::string("/aditof_roscpp/aditof_depth (mono16)"));
        QCOMPARE(info.header.at("camera_info_topic"), std::string("/aditof_roscpp/aditof_camera_info"));
        QCOMPARE(info.header.at("ab_topic"), std::string("/aditof_roscpp/aditof_ir"));
        // aditof_roscpp publishes Z depth, already undistorted: D is kept but not applied.
        QCOMPARE(info.camera.source, IntrinsicsSource::Header);
        QCOMPARE(info.camera.depthKind, DepthKind::Z);
        QCOMPARE(info.camera.distortion.model, DistortionModel::BrownConrady);
        QVERIFY(!info.camera.undistort);
        QCOMPARE(info.camera.K.fx, 70.5);
        QCOMPARE(info.camera.K.cy, 12.25);
        for (int k = 0; k < 5; ++k) { // in time order, though frame 1 was written first
            const Frame fr = rec->readFrame(k);
            QVERIFY(std::abs(fr.meta.timestampS - (1700000000.0 + k / 30.0)) < 1e-6);
            QCOMPARE(fr.depth.at<float>(0, 0), float(1000 + 10 * k));
            QCOMPARE(fr.depth.at<float>(23, 31), float(1000 + 7 * 23 + 31 + 10 * k));
            QCOMPARE(fr.ab.at<std::uint16_t>(5, 9), std::uint16_t((3 * 9 + 5 + k) % 4096));
        }
    }

    void ownWriterEveryCompression()
    {
        for (BagCompression c : {BagCompression::None, BagCompression::Bz2, BagCompression::Lz4}) {
            const std::string path = f("adtf" + std::to_string(int(c)) + ".bag");
            {
                Ros1BagWriter w(path, c);
                w.write("/cam1/camera_info", "sensor_msgs/CameraInfo", kT0,
                        infoBytes("rational_polynomial", {-0.1, 0.02, 0.001, 0.002, 0.0, 0.05, 0.01, 0.001}));
                for (int k = 0; k < 4; ++k) {
                    const std::int64_t t = kT0 + k * 100000000LL;
                    w.write("/cam1/depth_image", "sensor_msgs/Image", t, tofmpi::test::imageMessage(depthMm(k), "16UC1", t));
                    const cv::Mat ab(kH, kW, CV_16UC1, cv::Scalar(100 + k));
                    w.write("/cam1/ab_image", "sensor_msgs/Image", t, tofmpi::test::imageMessage(ab, "mono16", t));
                }
                w.close();
            }
            const auto rec = openRecording(path);
            QCOMPARE(rec->frameCount(), 4);
            // The ADTF31xx driver: radial depth, rational distortion applied.
            QCOMPARE(rec->info().camera.depthKind, DepthKind::Radial);
            QCOMPARE(rec->info().camera.distortion.model, DistortionModel::Rational);
            QVERIFY(rec->info().camera.undistort);
            QCOMPARE(rec->info().camera.distortion.coeffs[5], 0.05);
            for (int k : {3, 1}) {
                const Frame fr = rec->readFrame(k);
                QCOMPARE(maxDiff(fr.depth, depthMm(k)), 0.0);
                QCOMPARE(fr.ab.at<std::uint16_t>(2, 2), std::uint16_t(100 + k));
            }
        }
    }

    void metresSeveralTopicsFalseColourAndClouds()
    {
        // 32FC1 in metres (NaN = no return), in a namespace of its own.
        {
            Ros1BagWriter w(f("metres.bag"));
            cv::Mat m(kH, kW, CV_32FC1, cv::Scalar(1.25f));
            m.at<float>(3, 4) = std::numeric_limits<float>::quiet_NaN();
            w.write("/camera/depth/image_raw", "sensor_msgs/Image", kT0, tofmpi::test::imageMessage(m, "32FC1", kT0));
            w.close();
        }
        Frame fr = openRecording(f("metres.bag"))->readFrame(0);
        QCOMPARE(fr.depth.at<float>(0, 0), 1250.0f);
        QCOMPARE(fr.depth.at<float>(3, 4), 0.0f);

        // Two cameras: the choice is the user's.
        {
            Ros1BagWriter w(f("two.bag"));
            for (const char* cam : {"/cam1", "/cam2"}) {
                w.write(std::string(cam) + "/camera_info", "sensor_msgs/CameraInfo", kT0, infoBytes("plumb_bob", {}));
                w.write(std::string(cam) + "/depth_image", "sensor_msgs/Image", kT0,
                        tofmpi::test::imageMessage(depthMm(cam[4] - '0'), "mono16", kT0));
            }
            w.close();
        }
        ErrorCode code{};
        std::string e = errorOf([&] { openRecording(f("two.bag")); }, &code);
        QCOMPARE(code, ErrorCode::InvalidInput);
        QVERIFY2(e.find("two.bag") != std::string::npos && e.find("/cam1/depth_image") != std::string::npos &&
                     e.find("/cam2/depth_image") != std::string::npos && e.find("--topic") != std::string::npos,
                 e.c_str());
        QCOMPARE(depthTopicCandidates(f("two.bag")).size(), std::size_t(2));
        OpenOptions o;
        o.topic = "/cam2/depth_image";
        const auto two = openRecording(f("two.bag"), o);
        QCOMPARE(maxDiff(two->readFrame(0).depth, depthMm(2)), 0.0);
        QCOMPARE(two->info().header.at("camera_info_topic"), std::string("/cam2/camera_info"));
        o.topic = "/cam3/depth_image";
        e = errorOf([&] { openRecording(f("two.bag"), o); }, &code);
        QVERIFY2(e.find("no topic /cam3/depth_image") != std::string::npos && e.find("/cam1/camera_info") != std::string::npos,
                 e.c_str());

        // aditof_roscpp's default: false colour.
        {
            Ros1BagWriter w(f("rgba.bag"));
            const cv::Mat rgba(kH, kW, CV_8UC4, cv::Scalar(10, 20, 30, 255));
            w.write("/aditof_roscpp/aditof_depth", "sensor_msgs/Image", kT0, tofmpi::test::imageMessage(rgba, "rgba8", kT0));
            w.close();
        }
        e = errorOf([&] { openRecording(f("rgba.bag")); }, &code);
        QCOMPARE(code, ErrorCode::InvalidInput);
        QVERIFY2(e.find("rgba8") != std::string::npos && e.find("false colour") != std::string::npos &&
                     e.find("MONO16") != std::string::npos,
                 e.c_str());

        // Only an organized cloud (aditof_roscpp's x, y, z float32 + u16 intensity, 14 bytes).
        {
            std::vector<std::uint8_t> data(std::size_t(kW) * kH * 14);
            for (int v = 0; v < kH; ++v)
                for (int u = 0; u < kW; ++u) {
                    const float z = 2.0f, x = z * (u - 19.5f) / 35.5f, y = z * (v - 14.75f) / 36.0f;
                    std::uint8_t* p = data.data() + (std::size_t(v) * kW + u) * 14;
                    std::memcpy(p, &x, 4);
                    std::memcpy(p + 4, &y, 4);
                    std::memcpy(p + 8, &z, 4);
                }
            RosPointCloud2 c;
            c.header.stampNs = kT0;
            c.height = kH;
            c.width = kW;
            c.fields = {{"x", 0, 1, 7}, {"y", 4, 1, 7}, {"z", 8, 1, 7}, {"intensity", 12, 1, 4}};
            c.pointStep = 14;
            c.rowStep = 14 * kW;
            c.data = data.data();
            c.dataBytes = data.size();
            Ros1BagWriter w(f("cloud.bag"));
            w.write("/aditof_roscpp/aditof_pcloud", "sensor_msgs/PointCloud2", kT0, encodeRosPointCloud2(c, RosEncoding::Ros1));
            w.close();
        }
        const auto cloud = openRecording(f("cloud.bag"));
        fr = cloud->readFrame(0);
        QCOMPARE(fr.depth.at<float>(10, 10), 2000.0f);
        QVERIFY(!fr.points.empty());
        QCOMPARE(cloud->info().camera.source, IntrinsicsSource::Estimated);
        QVERIFY(std::abs(cloud->info().camera.K.fx - 35.5) < 0.05);
    }

    void damage()
    {
        ErrorCode code{};
        // Cut: the index at the end is gone.
        const QByteArray b = test::readBytes(f("adtf2.bag"));
        test::writeBytes(f("cut.bag"), b.left(b.size() / 2));
        std::string e = errorOf([&] { openRecording(f("cut.bag")); }, &code);
        QCOMPARE(code, ErrorCode::InvalidInput);
        QVERIFY2(e.find("cut.bag") != std::string::npos, e.c_str());
        // A depth message whose data is shorter than its size says.
        {
            Ros1BagWriter w(f("short.bag"));
            std::vector<std::uint8_t> m = tofmpi::test::imageMessage(depthMm(0), "mono16", kT0);
            m.resize(m.size() - 100);
            const std::uint32_t len = std::uint32_t(kW * kH * 2 - 100);
            std::memcpy(m.data() + m.size() - len - 4, &len, 4);
            w.write("/cam1/depth_image", "sensor_msgs/Image", kT0, tofmpi::test::imageMessage(depthMm(0), "mono16", kT0));
            w.write("/cam1/depth_image", "sensor_msgs/Image", kT0 + 1000, m);
            w.close();
        }
        const auto rec = openRecording(f("short.bag"));
        QCOMPARE(rec->frameCount(), 2);
        e = errorOf([&] { rec->readFrame(1); }, &code);
        QCOMPARE(code, ErrorCode::InvalidInput);
        QVERIFY2(e.find("short.bag") != std::string::npos && e.find("/cam1/depth_image") != std::string::npos &&
                     e.find("message 1") != std::string::npos && e.find("too small") != std::string::npos,
                 e.c_str());
    }
};

QTEST_GUILESS_MAIN(TestRos1Bag)
#include "test_ros1_bag.moc"
