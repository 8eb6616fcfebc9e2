// Bad input, one table row each: every row runs the real `tofmpi` on a broken file or a bad
// option and checks the documented exit code, an "error:" line naming the file (or option) and
// the problem, that the program ended normally (no crash, no "internal error"), and that no
// output was left behind.

#include "io/adcam.h"
#include "io/fsf.h"
#include "io/ros_bin.h"
#include "io/ros_messages.h"
#include "support/ros1_bag_writer.h"
#include "review/project.h"
#include "support/test_support.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <opencv2/core.hpp>

#include <cstring>
#include <unistd.h>

using namespace tofmpi;

using tofmpi::test::filesUnder;

namespace {

struct Run {
    bool normalExit = false;
    int code = -1;
    QString out, err;
};

Run runCli(const QStringList& args, const QString& cwd)
{
    QProcess p;
    p.setWorkingDirectory(cwd);
    p.start(TOFMPI_CLI, args);
    if (!p.waitForFinished(120000))
        return {};
    return {p.exitStatus() == QProcess::NormalExit, p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

template <typename T>
void put(QByteArray& b, T v)
{
    b.append(reinterpret_cast<const char*>(&v), sizeof v);
}

/// An aditof-demo v2.0.1 (A1a) header claiming width x height.
QByteArray a1aHeader(std::uint32_t width, std::uint32_t height)
{
    QByteArray h;
    put<std::uint8_t>(h, 1);
    put<std::uint32_t>(h, height);
    put<std::uint32_t>(h, width);
    put<std::uint32_t>(h, 30);
    put<float>(h, 1.0f);
    put<float>(h, 0.0f);
    for (std::int32_t v : {12, 300, 3000})
        put<std::int32_t>(h, v);
    for (float v : {0.0056f, 0.0056f, 500.f, 500.f, 320.f, 240.f, 0.f, 0.f, 0.f, 0.f, 0.f})
        put<float>(h, v);
    return h;
}

} // namespace

class TestBadInput : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    QString f(const QString& name) const { return dir_.filePath(name); }
    void write(const QString& name, const QByteArray& bytes) const { test::writeBytes(f(name).toStdString(), bytes); }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        const Run r = runCli({"synth", "--out", f("s.bin"), "--frames", "3", "--width", "160", "--height", "120",
                              "--quiet"},
                             dir_.path());
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QByteArray s = test::readBytes(f("s.bin").toStdString());
        write("empty.bin", {});
        write("cut.bin", s.left(100));
        write("trunc.bin", s.left(128 + 160 * 120 * 2 / 2)); // half of the first frame
        write("huge.bin", a1aHeader(100000, 100000) + QByteArray(4000, '\0'));
        write("big.bin", a1aHeader(4000, 4000) + QByteArray(4000, '\0'));
        write("gif.png", QByteArray("GIF89a") + QByteArray(100, '\0'));
        write("bad.pcd", "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                         "WIDTH 1000000\nHEIGHT 1000000\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1000000000000\nDATA binary\n");
        write("small.raw", QByteArray(5000, '\x10'));
        write("nancam.bin", s);
        write("nancam.bin.camera.json", R"({"fx": NaN, "fy": 500, "cx": 80, "cy": 60})");
        write("zerocam.bin", s);
        write("zerocam.bin.camera.json", R"({"fx": 0, "fy": 0, "cx": 80, "cy": 60})");
        write("corrupt.tofmpi.json", R"({"format": "tofmpi-review", "version": 1, "frames": [ {"index": )");
        write("model.tofmpi", QByteArray(2000, '\x42'));
        write("params.json", R"({"loose_threshold_m": -3})");
        // .adcam: a header of an unknown size, a first frame record cut short.
        {
            AdcamHeader h;
            h.width = 64;
            h.height = 48;
            h.frameContent = {"depth", "ab"};
            AdcamWriter w(f("good.adcam").toStdString(), h);
            w.writeFrame(cv::Mat(48, 64, CV_16UC1, cv::Scalar(1500)), cv::Mat(48, 64, CV_16UC1, cv::Scalar(9)));
            w.finish();
            QByteArray a = test::readBytes(f("good.adcam").toStdString());
            write("cutframe.adcam", a.left(a.size() - 100));
            const std::uint32_t odd = 700;
            std::memcpy(a.data() + 4, &odd, 4);
            write("oddheader.adcam", a);
        }
        // ROS .bin: a first-frame position that does not follow the camera info.
        {
            RosBinHeader h;
            h.width = 64;
            h.height = 48;
            h.K = {50, 0, 32, 0, 50, 24, 0, 0, 1};
            RosBinFrame fr;
            fr.depth = cv::Mat(48, 64, CV_16UC1, cv::Scalar(1500));
            writeRosBin(f("ros.bin").toStdString(), h, {fr});
            QByteArray a = test::readBytes(f("ros.bin").toStdString());
            const std::uint32_t pos = 999;
            std::memcpy(a.data() + 20, &pos, 4);
            write("rospos.bin", a);
        }
        // FSF: raw captures only (data_collect); a frame table entry past the end of the file.
        {
            FsfFileSpec raw;
            raw.streams = {{FsfStreamType::RawNorm, FsfChannel::S16, 48, 64, std::string(128, '\0'), ""}};
            writeFsf(f("raw.fsf").toStdString(), raw, {{{cv::Mat(48, 64, CV_16SC1, cv::Scalar(7))}, 0}});
            FsfFileSpec xyz;
            xyz.streams = {{FsfStreamType::Radial, FsfChannel::U16, 48, 64, "", "DEPTH"}};
            writeFsf(f("xyz.fsf").toStdString(), xyz, {{{cv::Mat(48, 64, CV_16UC1, cv::Scalar(1500))}, 0}});
            QByteArray a = test::readBytes(f("xyz.fsf").toStdString());
            const std::uint64_t far = 1u << 30;
            std::memcpy(a.data() + a.size() - 8, &far, 8);
            write("badtable.fsf", a);
        }
        // The ToF viewer's .raw: 300 frames requested, half a frame recorded.
        {
            QByteArray v(12, '\0');
            const std::uint32_t hdr[3] = {256, 320, 300};
            std::memcpy(v.data(), hdr, 12);
            write("short.raw", v + QByteArray(320 * 256 * 2, '\x05'));
        }
        // ROS 1 bags: depth in false colour; two depth topics.
        {
            const cv::Mat rgba(24, 32, CV_8UC4, cv::Scalar(1, 2, 3, 255)), depth(24, 32, CV_16UC1, cv::Scalar(1500));
            test::Ros1BagWriter a(f("rgba.bag").toStdString());
            a.write("/aditof_roscpp/aditof_depth", "sensor_msgs/Image", 1000, test::imageMessage(rgba, "rgba8", 1000));
            a.close();
            test::Ros1BagWriter b(f("two.bag").toStdString());
            b.write("/cam1/depth_image", "sensor_msgs/Image", 1000, test::imageMessage(depth, "mono16", 1000));
            b.write("/cam2/depth_image", "sensor_msgs/Image", 1000, test::imageMessage(depth, "mono16", 1000));
            b.close();
        }
        // rosbag2: a folder whose metadata names a missing storage file; an MCAP without records.
        QDir().mkpath(f("ros2"));
        write("ros2/metadata.yaml", "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n"
                                    "  relative_file_paths:\n    - gone_0.db3\n");
        write("empty.mcap", QByteArray("\x89MCAP0\r\n", 8) + QByteArray(40, '\x01'));
        QDir().mkpath(f("unreadable"));
        // A recording whose depth is all invalid (every pixel beyond the sensor range).
        const Run z = runCli({"synth", "--out", f("dark.bin"), "--frames", "1", "--width", "160", "--height", "120",
                              "--max-range", "0.2", "--quiet"},
                             dir_.path());
        QVERIFY2(z.code == 0, qPrintable(z.err));
        // A project whose recording changed since it was made.
        write("changed.bin", s);
        ReviewProject p = ReviewProject::openOrCreate(f("changed.bin").toStdString(), 3);
        p.setDecision(0, FrameStatus::Accepted);
        write("changed.bin", s.left(s.size() / 3 * 2));
        // A shard manifest that names a project outside its folder.
        QDir().mkpath(f("escape"));
        QJsonObject identity{{"command", "batch-gt"}};
        identity["params"] = QJsonObject{};
        identity["recordings"] = QJsonArray{QJsonObject{{"recording", f("s.bin")}, {"frames", 3},
                                                        {"project", f("escape/../outside.tofmpi.json")}}};
        QJsonObject m{{"format", "tofmpi-manifest"}, {"version", 1}, {"command", "batch-gt"},
                      {"identity", identity}, {"entries", QJsonArray{}}, {"csv_columns", QJsonArray{"id"}}};
        write("escape/manifest.shard-1-of-1.json", QJsonDocument(m).toJson());
        // Unreadable: without permission for a normal user; root reads anything, so a folder
        // stands in where a file is read.
        write("locked.bin", s);
        QFile(f("locked.bin")).setPermissions(QFileDevice::WriteOwner);
    }

    void badInput_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("code");
        QTest::addColumn<QStringList>("message"); // all must be in stderr
        QTest::addColumn<QString>("noOutput");    // a folder that must hold no file afterwards

        const QString out = "out";
        QTest::newRow("empty file") << QStringList{"info", "empty.bin"} << 3 << QStringList{"empty.bin", "empty"} << "";
        QTest::newRow("truncated before a whole frame")
            << QStringList{"export", "trunc.bin", "--format", "adi-bin", "--to", out} << 3
            << QStringList{"trunc.bin", "truncated"} << out;
        QTest::newRow("too short to be any format") << QStringList{"gt", "cut.bin", "--out", out} << 3
                                                    << QStringList{"cut.bin", "unknown recording format"} << out;
        QTest::newRow("header claiming a huge size") << QStringList{"info", "huge.bin", "--format", "aditof-a1a"} << 3
                                                     << QStringList{"huge.bin", "implausible size"} << "";
        QTest::newRow("header claiming more than the file holds")
            << QStringList{"export", "big.bin", "--format", "aditof-a1a", "--to", out} << 3
            << QStringList{"big.bin", "the frame needs 32000000 bytes"} << out;
        QTest::newRow("wrong magic (PNG)") << QStringList{"info", "gif.png", "--format", "png"} << 3
                                           << QStringList{"gif.png", "not a PNG file"} << "";
        QTest::newRow("PCD header with an absurd count") << QStringList{"info", "bad.pcd"} << 3
                                                         << QStringList{"bad.pcd", "POINTS"} << "";
        QTest::newRow("width x height mismatch")
            << QStringList{"info", "small.raw", "--format", "raw", "--width", "100", "--height", "100"} << 3
            << QStringList{"small.raw", "100x100", "needs 20000"} << "";
        QTest::newRow("interleaved dump of no known size") << QStringList{"info", "small.raw", "--format", "interleaved"}
                                                           << 3 << QStringList{"small.raw", "not a whole number of frames"}
                                                           << "";
        QTest::newRow("interleaved dump smaller than a frame")
            << QStringList{"export", "small.raw", "--format", "interleaved", "--width", "100", "--height", "100", "--to", out}
            << 3 << QStringList{"small.raw", "100x100", "needs 50000"} << out;
        QTest::newRow("unknown interleaved packing")
            << QStringList{"info", "small.raw", "--format", "interleaved", "--packing", "9-9-9"} << 2
            << QStringList{"9-9-9", "16-8-16"} << "";
        QTest::newRow(".adcam header of an unknown size") << QStringList{"info", "oddheader.adcam"} << 3
                                                         << QStringList{"oddheader.adcam", "700", "664, 668 or 832"} << "";
        QTest::newRow(".adcam first frame cut short")
            << QStringList{"gt", "cutframe.adcam", "--out", out} << 3
            << QStringList{"cutframe.adcam", "frame 0 at byte offset 676", "truncated record"} << out;
        QTest::newRow("ROS .bin with a misplaced first frame")
            << QStringList{"info", "rospos.bin", "--format", "ros-bin"} << 3
            << QStringList{"rospos.bin", "first-frame position 999 at byte offset 20"} << "";
        QTest::newRow("FSF of raw captures only") << QStringList{"gt", "raw.fsf", "--out", out} << 3
                                                  << QStringList{"raw.fsf", "no depth stream", "RAW_NORM", "_XYZ.fsf"} << out;
        QTest::newRow("FSF frame table pointing past the end")
            << QStringList{"export", "badtable.fsf", "--to", out} << 3
            << QStringList{"badtable.fsf", "frame 0 at byte offset 1073741824", "frame table"} << out;
        QTest::newRow("ToF viewer .raw cut inside its first frame")
            << QStringList{"info", "short.raw", "--format", "viewer-raw"} << 3
            << QStringList{"short.raw", "frame 0 at byte offset 12", "truncated"} << "";
        QTest::newRow("bag with false-colour depth") << QStringList{"gt", "rgba.bag", "--out", out} << 3
                                                     << QStringList{"rgba.bag", "rgba8", "false colour", "MONO16"} << out;
        QTest::newRow("bag with two depth topics")
            << QStringList{"export", "two.bag", "--to", out} << 3
            << QStringList{"two.bag", "/cam1/depth_image", "/cam2/depth_image", "--topic"} << out;
        QTest::newRow("bag without the topic asked for")
            << QStringList{"info", "two.bag", "--topic", "/cam9/depth_image"} << 3
            << QStringList{"two.bag", "no topic /cam9/depth_image"} << "";
        QTest::newRow("rosbag2 folder missing its storage file") << QStringList{"gt", "ros2", "--out", out} << 3
                                                                 << QStringList{"metadata.yaml", "gone_0.db3", "missing"}
                                                                 << out;
        QTest::newRow("MCAP without a depth topic") << QStringList{"info", "empty.mcap"} << 3
                                                    << QStringList{"empty.mcap", "no depth topic"} << "";
        QTest::newRow("NaN intrinsics option") << QStringList{"info", "s.bin", "--intrinsics", "nan,500,80,60"} << 2
                                               << QStringList{"--intrinsics", "nan"} << "";
        QTest::newRow("zero intrinsics option") << QStringList{"info", "s.bin", "--intrinsics", "0,0,80,60"} << 2
                                                << QStringList{"--intrinsics", "positive"} << "";
        QTest::newRow("NaN intrinsics in the sidecar") << QStringList{"info", "nancam.bin"} << 3
                                                       << QStringList{"nancam.bin.camera.json"} << "";
        QTest::newRow("zero intrinsics in the sidecar") << QStringList{"gt", "zerocam.bin", "--out", out} << 3
                                                        << QStringList{"zerocam.bin.camera.json", "positive"} << out;
        QTest::newRow("negative threshold") << QStringList{"gt", "s.bin", "--loose-threshold", "-1", "--out", out} << 2
                                            << QStringList{"loose threshold"} << out;
        QTest::newRow("NaN threshold") << QStringList{"gt", "s.bin", "--tight-threshold", "nan"} << 2
                                       << QStringList{"--tight-threshold", "nan"} << "";
        QTest::newRow("absurd angle") << QStringList{"gt", "s.bin", "--tight-angle", "95"} << 2
                                      << QStringList{"tight angle", "(0, 90)"} << "";
        QTest::newRow("zero axis") << QStringList{"gt", "s.bin", "--axis", "0,0,0"} << 2 << QStringList{"axis"} << "";
        QTest::newRow("unknown multipath model") << QStringList{"synth", "--out", out + "/m.bin", "--mpi-model", "ray"} << 2
                                                 << QStringList{"--mpi-model", "ray"} << out;
        QTest::newRow("physical albedo above 1")
            << QStringList{"synth", "--out", out + "/a.bin", "--mpi-model", "physical", "--wall-albedo", "1.5"} << 2
            << QStringList{"albedos", "(0, 1]"} << out;
        QTest::newRow("unknown metric region") << QStringList{"metrics", "s.bin", "--region", "walls"} << 2
                                               << QStringList{"--region", "walls"} << "";
        QTest::newRow("empty frame range") << QStringList{"export", "s.bin", "--frames", "5-2", "--to", out} << 2
                                           << QStringList{"5-2", "empty"} << out;
        QTest::newRow("no valid depth") << QStringList{"gt", "dark.bin", "--out", out} << 3
                                        << QStringList{"dark.bin", "frame 0"} << out;
        QTest::newRow("missing file") << QStringList{"gt", "missing.bin", "--out", out} << 3
                                      << QStringList{"missing.bin", "no such file"} << out;
        QTest::newRow("unreadable file")
            << (::geteuid() == 0 ? QStringList{"batch-gt", "s.bin", "--out", out, "--params", "unreadable"}
                                 : QStringList{"info", "locked.bin"})
            << 3 << QStringList{::geteuid() == 0 ? "unreadable" : "locked.bin"} << out;
        QTest::newRow("unwritable output folder") << QStringList{"batch-gt", "s.bin", "--out", "/proc/tofmpi-out"} << 4
                                                  << QStringList{"/proc/tofmpi-out", "cannot create"} << "";
        QTest::newRow("output folder is a file") << QStringList{"export", "s.bin", "--to", "s.bin/sub"} << 4
                                                 << QStringList{"s.bin"} << "";
        QTest::newRow("output path escaping the output folder") << QStringList{"merge", "escape"} << 3
                                                                << QStringList{"outside.tofmpi.json", "not in the output folder"}
                                                                << "";
        QTest::newRow("corrupt project file") << QStringList{"export-dataset", "corrupt.tofmpi.json", "--out", out} << 3
                                              << QStringList{"corrupt.tofmpi.json"} << out;
        QTest::newRow("project of a changed recording")
            << QStringList{"export-dataset", "changed.bin.tofmpi.json", "--out", out} << 3
            << QStringList{"changed.bin", "has changed"} << out;
        QTest::newRow("corrupt parameter file") << QStringList{"batch-gt", "s.bin", "--params", "params.json", "--out", out}
                                                << 3 << QStringList{"params.json", "loose threshold"} << out;
        QTest::newRow("bad acceptance rule") << QStringList{"batch-gt", "s.bin", "--accept-if", "fill >= 1", "--out", out}
                                             << 2 << QStringList{"--accept-if", "unknown quantity 'fill'"} << out;
        QTest::newRow("bad shard") << QStringList{"export-dataset", "changed.bin.tofmpi.json", "--shard", "0/2", "--out", out}
                                   << 2 << QStringList{"--shard 0/2"} << out;
#ifdef TOFMPI_MODEL_CLI
        QTest::newRow("corrupt model file")
            << QStringList{"predict", "s.bin", "--model", "model.tofmpi", "--out", out} << 3
            << QStringList{"model.tofmpi", "neither a tofmpi model file"} << out;
#endif
    }

    void badInput()
    {
        QFETCH(QStringList, args);
        QFETCH(int, code);
        QFETCH(QStringList, message);
        QFETCH(QString, noOutput);
        const Run r = runCli(args, dir_.path());
        QVERIFY2(r.normalExit, "the program crashed or hung");
        QVERIFY2(r.code == code, qPrintable(QString("exit %1, expected %2: %3").arg(r.code).arg(code).arg(r.err)));
        QVERIFY2(r.err.contains("error: "), qPrintable(r.err));
        QVERIFY2(!r.err.contains("internal error"), qPrintable(r.err));
        for (const QString& m : message)
            QVERIFY2(r.err.contains(m), qPrintable("'" + m + "' not in: " + r.err));
        if (!noOutput.isEmpty()) {
            const QStringList left = filesUnder(f(noOutput));
            QVERIFY2(left.isEmpty(), qPrintable("left behind: " + left.join(", ")));
            QDir(f(noOutput)).removeRecursively();
        }
        QVERIFY(!QFileInfo::exists(f("outside.tofmpi.json")));
    }
};

QTEST_GUILESS_MAIN(TestBadInput)
#include "test_bad_input.moc"
