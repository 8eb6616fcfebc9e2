// ROS 2 recordings: CDR as the ROS 2 middleware lays it out (checked byte by byte on a small
// Image), rosbag2 folders with sqlite3 storage (one file, split files, zstd per message, opened by
// the folder, its metadata.yaml or the .db3), MCAP files (zstd, lz4 and plain chunks, with and
// without a summary, ROS 1 messages, a rosbag2 folder with mcap storage), and damage.

#include "common/error.h"
#include "io/mcap.h"
#include "io/recording.h"
#include "io/ros_messages.h"
#include "io/topic_recording.h"
#include "support/ros1_bag_writer.h"
#include "support/ros2_db3_writer.h"
#include "support/test_support.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <opencv2/core.hpp>


#include <cstring>

using namespace tofmpi;
using tofmpi::test::errorOf;
using tofmpi::test::maxDiff;

namespace {

constexpr int kW = 48, kH = 36;
constexpr std::int64_t kT0 = 1700000000LL * 1000000000LL;

cv::Mat depthMm(int k)
{
    cv::Mat d(kH, kW, CV_16UC1);
    for (int v = 0; v < kH; ++v)
        for (int u = 0; u < kW; ++u)
            d.at<std::uint16_t>(v, u) = std::uint16_t(1400 + 4 * v + u + 30 * k);
    return d;
}

std::vector<std::uint8_t> info(RosEncoding enc = RosEncoding::Cdr)
{
    RosCameraInfo ci;
    ci.header.stampNs = kT0;
    ci.width = kW;
    ci.height = kH;
    ci.distortionModel = "rational_polynomial";
    ci.D = {-0.1, 0.02, 0.001, 0.002, 0.0, 0.05, 0.01, 0.001};
    ci.K = {42.5, 0, 23.5, 0, 43.0, 17.25, 0, 0, 1};
    ci.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    return encodeRosCameraInfo(ci, enc);
}

using Msg = tofmpi::test::Ros2Message;
using tofmpi::test::writeRos2Db3;

/// The messages of an ADTF31xx camera: CameraInfo, then depth and AB of `frames` frames.
std::vector<Msg> cameraMessages(int frames, RosEncoding enc = RosEncoding::Cdr)
{
    std::vector<Msg> out = {{"/cam1/camera_info", kT0, info(enc)}};
    for (int k = 0; k < frames; ++k) {
        const std::int64_t t = kT0 + k * 100000000LL;
        out.push_back({"/cam1/depth_image", t, tofmpi::test::imageMessage(depthMm(k), "mono16", t, enc)});
        out.push_back({"/cam1/ab_image", t, tofmpi::test::imageMessage(cv::Mat(kH, kW, CV_16UC1, cv::Scalar(200 + k)), "mono16", t, enc)});
    }
    return out;
}



void writeMetadata(const QString& folder, const QString& storage, const QStringList& files, const QString& mode = "")
{
    QFile f(QDir(folder).filePath("metadata.yaml"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    QString y = "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: " + storage +
                "\n  duration:\n    nanoseconds: 400000000\n  relative_file_paths:\n";
    for (const QString& x : files)
        y += "    - " + x + "\n";
    y += "  compression_format: \"" + QString(mode.isEmpty() ? "" : "zstd") + "\"\n  compression_mode: \"" + mode + "\"\n";
    f.write(y.toUtf8());
}

void writeMcap(const std::string& path, const std::vector<Msg>& msgs, McapCompression c, std::size_t chunk,
               bool summary = true, const char* encoding = "cdr")
{
    McapWriter w(path, c, chunk, summary);
    std::map<std::string, std::uint16_t> ch;
    for (const Msg& m : msgs)
        if (!ch.count(m.topic))
            ch[m.topic] = w.addChannel(m.topic, tofmpi::test::imageOrCameraInfoType(m.topic), encoding);
    for (const Msg& m : msgs)
        w.write(ch[m.topic], std::uint64_t(m.timeNs), m.data);
    w.close();
}

/// The ADTF31xx camera of cameraMessages(n), as it must read back.
void checkCamera(const Recording& rec, int n)
{
    QCOMPARE(rec.frameCount(), n);
    QCOMPARE(rec.info().width, kW);
    QCOMPARE(rec.info().camera.source, IntrinsicsSource::Header);
    QCOMPARE(rec.info().camera.K.fx, 42.5);
    QCOMPARE(rec.info().camera.K.cy, 17.25);
    QCOMPARE(rec.info().camera.distortion.model, DistortionModel::Rational);
    QCOMPARE(rec.info().camera.depthKind, DepthKind::Radial);
    for (int k : {n - 1, 0}) {
        const Frame f = rec.readFrame(k);
        QCOMPARE(maxDiff(f.depth, depthMm(k)), 0.0);
        QCOMPARE(f.ab.at<std::uint16_t>(3, 3), std::uint16_t(200 + k));
        QVERIFY(std::abs(f.meta.timestampS - double(kT0 + k * 100000000LL) * 1e-9) < 1e-6);
    }
}

/// Messages held in memory, with topic counts that may claim more than the index holds (as a
/// damaged summary or metadata does).
class MemorySource : public MessageSource {
public:
    std::map<std::string, std::vector<Msg>> held;
    std::map<std::string, std::uint64_t> claimed;
    std::vector<TopicSummary> topics() const override
    {
        std::vector<TopicSummary> out;
        for (const auto& [name, n] : claimed)
            out.push_back({name, tofmpi::test::imageOrCameraInfoType(name), n});
        return out;
    }
    std::vector<MessageRef> index(const std::string& topic) const override
    {
        std::vector<MessageRef> out;
        const auto it = held.find(topic);
        for (std::size_t i = 0; it != held.end() && i < it->second.size(); ++i)
            out.push_back({it->second[i].timeNs, i, 0, 0});
        return out;
    }
    std::vector<std::uint8_t> read(const std::string& topic, const MessageRef& ref) const override
    {
        return held.at(topic).at(std::size_t(ref.a)).data;
    }
    RosEncoding encoding() const override { return RosEncoding::Cdr; }
    std::string describe() const override { return "memory"; }
};

} // namespace

class TestRos2Bag : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString d(const QString& name) const { return dir_.filePath(name); }

private Q_SLOTS:
    void cdrAsTheMiddlewareWritesIt()
    {
        // Header {sec 1, nanosec 2, "a"}, 1 x 2 mono16, step 4, data 01 02 03 04: CDR aligns each
        // primitive to its size from the end of the 4-byte encapsulation header; strings count
        // their NUL.
        const std::uint8_t px[4] = {1, 2, 3, 4};
        RosImage img;
        img.header.stampNs = 1000000002;
        img.header.frameId = "a";
        img.height = 1;
        img.width = 2;
        img.encoding = "mono16";
        img.step = 4;
        img.data = px;
        img.dataBytes = 4;
        const std::vector<std::uint8_t> expected = {0, 1, 0, 0,  1, 0, 0, 0,  2, 0, 0, 0,  2, 0, 0, 0,  'a', 0, 0, 0,
                                                    1, 0, 0, 0,  2, 0, 0, 0,  7, 0, 0, 0,  'm', 'o', 'n', 'o', '1', '6',
                                                    0, 0,        4, 0, 0, 0,  4, 0, 0, 0,  1, 2, 3, 4};
        QCOMPARE(encodeRosImage(img, RosEncoding::Cdr), expected);
        const RosImage back = decodeRosImage(expected.data(), expected.size(), RosEncoding::Cdr, "test");
        QCOMPARE(back.header.stampNs, std::int64_t(1000000002));
        QCOMPARE(back.header.frameId, std::string("a"));
        QCOMPARE(back.encoding, std::string("mono16"));
        QCOMPARE(back.step, 4u);
        QCOMPARE(int(back.data[3]), 4);
        // Cut anywhere: an error naming the offset, never a read past the end.
        for (std::size_t n = 0; n < expected.size(); ++n) {
            ErrorCode code{};
            const std::string e = errorOf([&] { decodeRosImage(expected.data(), n, RosEncoding::Cdr, "cut"); }, &code);
            QVERIFY2(code == ErrorCode::InvalidInput && e.find("cut: at byte") != std::string::npos, e.c_str());
        }
    }

    void rosbag2Sqlite()
    {
        QDir().mkpath(d("bag"));
        writeRos2Db3(d("bag/bag_0.db3").toStdString(), cameraMessages(4));
        writeMetadata(d("bag"), "sqlite3", {"bag_0.db3"});
        for (const QString& path : {d("bag"), d("bag/metadata.yaml"), d("bag/bag_0.db3")}) {
            QCOMPARE(detectFormat(path.toStdString()), Format::Ros2Bag);
            const auto rec = openRecording(path.toStdString());
            checkCamera(*rec, 4);
            QVERIFY(rec->info().formatDetail.find("sqlite3") != std::string::npos);
        }
        // Split in two files, and compressed message by message.
        QDir().mkpath(d("split"));
        auto all = cameraMessages(5);
        writeRos2Db3(d("split/s_0.db3").toStdString(), {all.begin(), all.begin() + 5}, true);
        writeRos2Db3(d("split/s_1.db3").toStdString(), {all.begin() + 5, all.end()}, true);
        writeMetadata(d("split"), "sqlite3", {"s_0.db3", "s_1.db3"}, "MESSAGE");
        checkCamera(*openRecording(d("split").toStdString()), 5);
        // Another serialization.
        writeRos2Db3(d("json.db3").toStdString(), cameraMessages(1), false, "json");
        ErrorCode code{};
        std::string e = errorOf([&] { openRecording(d("json.db3").toStdString()); }, &code);
        QVERIFY2(code == ErrorCode::InvalidInput && e.find("json.db3") != std::string::npos && e.find("'json'") != std::string::npos,
                 e.c_str());
        // A folder whose metadata names a missing file.
        QDir().mkpath(d("missing"));
        writeMetadata(d("missing"), "sqlite3", {"gone.db3"});
        e = errorOf([&] { openRecording(d("missing").toStdString()); }, &code);
        QVERIFY2(e.find("gone.db3") != std::string::npos && e.find("missing") != std::string::npos, e.c_str());
    }

    void mcapEveryCompression()
    {
        const auto msgs = cameraMessages(6);
        for (McapCompression c : {McapCompression::Zstd, McapCompression::Lz4, McapCompression::None}) {
            // Chunks of about two frames: messages spread over several chunks.
            const std::string path = d("c" + QString::number(int(c)) + ".mcap").toStdString();
            writeMcap(path, msgs, c, 2 * kW * kH * 2);
            QCOMPARE(detectFormat(path), Format::Mcap);
            const auto rec = openRecording(path);
            checkCamera(*rec, 6);
            // Read through the summary and the message indexes: 6 chunks, nothing scanned.
            QVERIFY2(rec->info().formatDetail.find("13 messages in 6 chunks") != std::string::npos &&
                         rec->info().formatDetail.find("read once") == std::string::npos,
                     rec->info().formatDetail.c_str());
        }
        // Without a summary (a recorder that was killed): scanned once, said so.
        writeMcap(d("open.mcap").toStdString(), msgs, McapCompression::Zstd, 2 * kW * kH * 2, false);
        auto rec = openRecording(d("open.mcap").toStdString());
        checkCamera(*rec, 6);
        QVERIFY2(rec->info().formatDetail.find("read once") != std::string::npos, rec->info().formatDetail.c_str());
        // Cut in the middle: the messages before the cut.
        const QByteArray b = test::readBytes(d("open.mcap").toStdString());
        test::writeBytes(d("cut.mcap").toStdString(), b.left(b.size() * 2 / 3));
        rec = openRecording(d("cut.mcap").toStdString());
        QVERIFY(rec->frameCount() >= 2 && rec->frameCount() < 6);
        QCOMPARE(maxDiff(rec->readFrame(1).depth, depthMm(1)), 0.0);
        // ROS 1 messages in MCAP.
        writeMcap(d("ros1.mcap").toStdString(), cameraMessages(3, RosEncoding::Ros1), McapCompression::Lz4, 1 << 20, true,
                  "ros1");
        checkCamera(*openRecording(d("ros1.mcap").toStdString()), 3);
        // A rosbag2 folder with mcap storage, split in two files.
        QDir().mkpath(d("mbag"));
        writeMcap(d("mbag/m_0.mcap").toStdString(), {msgs.begin(), msgs.begin() + 7}, McapCompression::Zstd, 1 << 20);
        writeMcap(d("mbag/m_1.mcap").toStdString(), {msgs.begin() + 7, msgs.end()}, McapCompression::Zstd, 1 << 20);
        writeMetadata(d("mbag"), "mcap", {"m_0.mcap", "m_1.mcap"});
        QCOMPARE(detectFormat(d("mbag").toStdString()), Format::Ros2Bag);
        rec = openRecording(d("mbag").toStdString());
        QVERIFY(!rec->info().header.at("camera_info_topic").empty());
        checkCamera(*rec, 6);
        // A damaged chunk (the first: opening reads its messages): an error naming its offset.
        QByteArray z = test::readBytes(d("c" + QString::number(int(McapCompression::Zstd)) + ".mcap").toStdString());
        const int chunk = z.indexOf("zstd");
        QVERIFY(chunk > 0);
        for (int i = chunk + 20; i < chunk + 60; ++i)
            z[i] = char(z[i] ^ 0x5a);
        test::writeBytes(d("bad.mcap").toStdString(), z);
        ErrorCode code{};
        const std::string e = errorOf([&] { openRecording(d("bad.mcap").toStdString())->readFrame(0); }, &code);
        QVERIFY2(code == ErrorCode::InvalidInput && e.find("bad.mcap") != std::string::npos &&
                     e.find("chunk at byte offset") != std::string::npos,
                 e.c_str());
    }
    void countsTheIndexLacks()
    {
        // A summary that counts CameraInfo and AB messages the storage does not hold (the fuzzer
        // found one): the depth opens, without that camera and AB, and the warning says why.
        auto src = std::make_shared<MemorySource>();
        for (const Msg& m : cameraMessages(3))
            if (m.topic == "/cam1/depth_image")
                src->held[m.topic].push_back(m);
        src->claimed = {{"/cam1/camera_info", 1}, {"/cam1/depth_image", 3}, {"/cam1/ab_image", 3}};
        const auto rec = openTopicRecording(src, "fake.mcap", Format::Mcap, OpenOptions{});
        QCOMPARE(rec->frameCount(), 3);
        QVERIFY(rec->info().camera.source != IntrinsicsSource::Header);
        QCOMPARE(rec->info().header.at("camera_info_topic"), std::string("none"));
        bool warned = false;
        for (const std::string& w : rec->info().warnings)
            warned = warned || (w.find("/cam1/camera_info") != std::string::npos && w.find("none can be read") != std::string::npos);
        QVERIFY(warned);
        const Frame f = rec->readFrame(2);
        QCOMPARE(maxDiff(f.depth, depthMm(2)), 0.0);
        QVERIFY(f.ab.empty());
        // The depth topic itself counted but empty: an error naming the file.
        src->held.clear();
        ErrorCode code{};
        const std::string e = errorOf([&] { openTopicRecording(src, "fake.mcap", Format::Mcap, OpenOptions{}); }, &code);
        QVERIFY2(code == ErrorCode::InvalidInput && e.find("fake.mcap") != std::string::npos, e.c_str());
    }
};

QTEST_GUILESS_MAIN(TestRos2Bag)
#include "test_ros2_bag.moc"
