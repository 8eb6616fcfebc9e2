// Every reader on files written by the test itself: aditof-demo variants, ToF SDK .bin with
// changing metadata and damage, headerless planes, PNG folders, PCD flavours; detection and
// forced formats; clear errors for corrupt input.

#include "common/error.h"
#include "geometry/sidecar.h"
#include "io/adi_bin_writer.h"
#include "io/cloud_files.h"
#include "io/pcd.h"
#include "io/reader_table.h"
#include "io/recording.h"
#include "support/test_support.h"

#include <QDir>
#include <QTemporaryDir>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstring>
#include <limits>

using namespace tofmpi;
using tofmpi::test::errorOf;

namespace {

template <typename T>
void put(QByteArray& b, T v)
{
    b.append(reinterpret_cast<const char*>(&v), sizeof v);
}

cv::Mat ramp(int w, int h, int offset)
{
    cv::Mat m(h, w, CV_16UC1);
    for (int i = 0; i < w * h; ++i)
        m.at<std::uint16_t>(i) = std::uint16_t(300 + (i * 7 + offset) % 4000);
    return m;
}

void appendPlane(QByteArray& b, const cv::Mat& m)
{
    b.append(reinterpret_cast<const char*>(m.data), qsizetype(m.total() * m.elemSize()));
}

QByteArray a1Header(bool a1b, float fx)
{
    QByteArray h;
    put<std::uint8_t>(h, 1);
    put<std::uint32_t>(h, 480);
    put<std::uint32_t>(h, 640);
    if (a1b) {
        put<std::uint32_t>(h, 0);
        put<std::uint32_t>(h, 0);
        put<std::uint8_t>(h, 0);
    }
    put<std::uint32_t>(h, 30);  // fps
    put<float>(h, 1.0f);        // gain
    put<float>(h, 0.0f);        // offset
    put<std::int32_t>(h, 12);   // bit count
    put<std::int32_t>(h, 300);  // min depth
    put<std::int32_t>(h, 3000); // max depth
    put<float>(h, 0.0056f);
    put<float>(h, 0.0056f);
    for (float v : {fx, fx - 1, 320.5f, 240.5f, -0.1f, 0.01f, 0.001f, 0.002f, 0.003f})
        put<float>(h, v);
    return h;
}

} // namespace

class TestFormats : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string path(const char* name) const { return dir_.filePath(name).toStdString(); }

private Q_SLOTS:
    /// 16-bit depth: nearest millimetre, 0 for <= 0 and NaN, 65535 from 65534.5 up (the
    /// vectorized path and the scalar tail give the same values).
    void depthToU16Rounds()
    {
        const std::vector<float> special = {0.f, -1.f, 0.49f, 0.5f, 0.51f, 1.5f, 2.4999f, 1234.5f,
                                            65534.49f, 65534.5f, 65535.f, 70000.f, 1e30f,
                                            std::numeric_limits<float>::infinity(),
                                            -std::numeric_limits<float>::infinity(),
                                            std::numeric_limits<float>::quiet_NaN(), -0.f, 3.f};
        cv::Mat d(3, 37, CV_32FC1);
        cv::RNG rng(5);
        for (int i = 0; i < int(d.total()); ++i)
            d.at<float>(i) = i < int(special.size()) ? special[std::size_t(i)] : float(rng.uniform(-10.0, 70000.0));
        const cv::Mat u = tofmpi::depthToU16(d);
        QCOMPARE(u.type(), CV_16UC1);
        for (int i = 0; i < int(d.total()); ++i) {
            const float v = d.at<float>(i);
            const int want = v > 0 ? (v < 65534.5f ? int(v + 0.5f) : 65535) : 0;
            QVERIFY2(u.at<std::uint16_t>(i) == want,
                     qPrintable(QString("%1 -> %2, expected %3").arg(double(v)).arg(u.at<std::uint16_t>(i)).arg(want)));
        }
    }

    void aditofA0DepthAndIr()
    {
        QByteArray b;
        put<std::uint32_t>(b, 960);
        put<std::uint32_t>(b, 640);
        put<std::uint32_t>(b, 10);
        for (int k = 0; k < 3; ++k) {
            appendPlane(b, ramp(640, 480, k));
            appendPlane(b, ramp(640, 480, 1000 + k));
        }
        test::writeBytes(path("a0"), b);
        QCOMPARE(detectFormat(path("a0")), Format::AditofA0);
        const auto rec = openRecording(path("a0"));
        QCOMPARE(rec->frameCount(), 3);
        QCOMPARE(rec->info().height, 480);
        QCOMPARE(rec->info().camera.source, IntrinsicsSource::Preset); // ad96tof1-eeprom by size
        QCOMPARE(rec->info().camera.K.fx, 391.933);
        const Frame f = rec->readFrame(2);
        QCOMPARE(cv::norm(f.depth, cv::Mat_<float>(ramp(640, 480, 2)), cv::NORM_INF), 0.0);
        QCOMPARE(cv::norm(f.ab, ramp(640, 480, 1002), cv::NORM_INF), 0.0);
    }

    void aditofA0DepthOnly()
    {
        QByteArray b;
        put<std::uint32_t>(b, 480);
        put<std::uint32_t>(b, 640);
        put<std::uint32_t>(b, 10);
        for (int k = 0; k < 2; ++k)
            appendPlane(b, ramp(640, 480, k));
        test::writeBytes(path("a0d"), b);
        QCOMPARE(detectFormat(path("a0d")), Format::AditofA0Depth);
        const auto rec = openRecording(path("a0d"));
        QCOMPARE(rec->frameCount(), 2);
        QCOMPARE(rec->info().planes, std::vector<std::string>{"depth"});
        QCOMPARE(cv::norm(rec->readFrame(1).depth, cv::Mat_<float>(ramp(640, 480, 1)), cv::NORM_INF), 0.0);
    }

    void aditofA1aAndTruncatedA1b()
    {
        QByteArray b = a1Header(false, 400.0f);
        QCOMPARE(b.size(), 77);
        for (int k = 0; k < 2; ++k)
            appendPlane(b, ramp(640, 480, k));
        test::writeBytes(path("a1a"), b);
        QCOMPARE(detectFormat(path("a1a")), Format::AditofA1a);
        const auto rec = openRecording(path("a1a"));
        QCOMPARE(rec->frameCount(), 2);
        QCOMPARE(rec->info().camera.source, IntrinsicsSource::Header);
        QVERIFY(std::abs(rec->info().camera.K.fx - 400.0) < 1e-6);
        QVERIFY(std::abs(rec->info().camera.K.fy - 399.0) < 1e-6);

        QByteArray c = a1Header(true, 390.0f);
        QCOMPARE(c.size(), 86);
        for (int k = 0; k < 2; ++k) {
            appendPlane(c, ramp(640, 480, k));
            appendPlane(c, ramp(640, 480, 50 + k));
        }
        c.chop(1000); // cut in the middle of frame 1
        test::writeBytes(path("a1b_cut"), c);
        QCOMPARE(detectFormat(path("a1b_cut")), Format::AditofA1b);
        const auto cut = openRecording(path("a1b_cut"));
        QCOMPARE(cut->frameCount(), 1);
        QCOMPARE(int(cut->info().warnings.size()), 1);
        const QString w = QString::fromStdString(cut->info().warnings[0]);
        QVERIFY2(w.contains("frame 1") && w.contains("byte offset " + QString::number(86 + 640 * 480 * 4)),
                 qPrintable(w));
        // Cut inside the first frame: an error that names the file, frame 0 and the offset.
        c.truncate(86 + 5000);
        test::writeBytes(path("a1b_cut0"), c);
        OpenOptions o;
        o.format = Format::AditofA1b;
        const std::string e = errorOf([&] { openRecording(path("a1b_cut0"), o); });
        QVERIFY2(QString::fromStdString(e).contains("a1b_cut0: frame 0 at byte offset 86"), e.c_str());
    }

    void adiBinWithChangingMetadataAndAllPlanes()
    {
        {
            AdiBinWriter w(path("multi.bin"));
            AdiBinMetadata m;
            cv::Mat conf(64, 32, CV_32FC1, cv::Scalar(0.25f));
            cv::Mat xyz(64, 32, CV_16SC3, cv::Scalar(1, -2, 3));
            m.frameNumber = 1;
            w.writeFrame(m, ramp(32, 64, 0), ramp(32, 64, 9), conf, xyz);
            m.frameNumber = 2;
            w.writeFrame(m, ramp(32, 64, 1)); // depth only now
            m.frameNumber = 3;
            w.writeFrame(m, ramp(64, 32, 2), ramp(64, 32, 3)); // size changes
            w.finish();
        }
        OpenOptions o;
        o.camera = CameraModel{};
        o.camera->K = {50, 50, 16, 32};
        QCOMPARE(detectFormat(path("multi.bin")), Format::AdiBin);
        const auto rec = openRecording(path("multi.bin"), o);
        QCOMPARE(rec->frameCount(), 3);
        QCOMPARE(rec->info().planes, (std::vector<std::string>{"depth", "ab", "confidence", "xyz"}));
        QCOMPARE(rec->info().camera.source, IntrinsicsSource::User);
        const Frame f0 = rec->readFrame(0);
        QCOMPARE(f0.confidence.at<float>(5), 0.25f);
        QCOMPARE(f0.xyz.at<cv::Vec3s>(7), cv::Vec3s(1, -2, 3));
        QCOMPARE(cv::norm(f0.ab, ramp(32, 64, 9), cv::NORM_INF), 0.0);
        const Frame f1 = rec->readFrame(1);
        QVERIFY(f1.ab.empty() && f1.xyz.empty());
        QCOMPARE(cv::norm(f1.depth, cv::Mat_<float>(ramp(32, 64, 1)), cv::NORM_INF), 0.0);
        const Frame f2 = rec->readFrame(2);
        QCOMPARE(f2.depth.cols, 64);
        QCOMPARE(f2.depth.rows, 32);
        QCOMPARE(f2.camera.width, 64); // camera follows the frame's own size
        QCOMPARE(cv::norm(f2.ab, ramp(64, 32, 3), cv::NORM_INF), 0.0);
        QVERIFY(!rec->info().warnings.empty()); // sizes change
    }

    void adiBinDamage()
    {
        {
            AdiBinWriter w(path("damaged.bin"));
            for (int k = 0; k < 3; ++k) {
                AdiBinMetadata m;
                m.frameNumber = std::uint32_t(k + 1);
                w.writeFrame(m, ramp(512, 512, k), ramp(512, 512, k + 5));
            }
            w.finish();
        }
        QByteArray b = test::readBytes(path("damaged.bin"));
        const qsizetype frame = 128 + 512 * 512 * 4;
        QCOMPARE(b.size(), 3 * frame);
        // Corrupt the metadata of frame 1 (width 0): frame 0 opens, with a warning.
        QByteArray c = b;
        c[int(frame)] = 0;
        c[int(frame) + 1] = 0;
        test::writeBytes(path("corrupt1.bin"), c);
        OpenOptions o;
        o.format = Format::AdiBin;
        const auto rec = openRecording(path("corrupt1.bin"), o);
        QCOMPARE(rec->frameCount(), 1);
        const QString w = QString::fromStdString(rec->info().warnings.at(0));
        QVERIFY2(w.contains("frame 1 at byte offset " + QString::number(frame)) && w.contains("invalid metadata"),
                 qPrintable(w));
        // Corrupt frame 0: an error naming file, frame and offset.
        c = b;
        c[6] = char(200); // bitsInAb
        test::writeBytes(path("corrupt0.bin"), c);
        const std::string e = errorOf([&] { openRecording(path("corrupt0.bin"), o); });
        QVERIFY2(QString::fromStdString(e).contains("corrupt0.bin: frame 0 at byte offset 0"), e.c_str());
        // Fewer than 128 bytes left after whole frames.
        c = b;
        c.append(QByteArray(60, '\0'));
        test::writeBytes(path("tail.bin"), c);
        const auto tail = openRecording(path("tail.bin"), o);
        QCOMPARE(tail->frameCount(), 3);
        QVERIFY(QString::fromStdString(tail->info().warnings.at(0)).contains("frame 3"));
        // Empty file and a folder are errors.
        test::writeBytes(path("empty.bin"), {});
        QVERIFY(!errorOf([&] { openRecording(path("empty.bin")); }).empty());
        QVERIFY(!errorOf([&] { openRecording(path("empty.bin"), o); }).empty());
        QVERIFY(!errorOf([&] { openRecording(path("missing.bin")); }).empty());
    }

    void headerlessPlanes()
    {
        QByteArray b;
        for (int k = 0; k < 4; ++k)
            appendPlane(b, ramp(320, 256, k));
        test::writeBytes(path("planes.raw"), b);
        OpenOptions o;
        o.format = Format::RawPlane;
        o.width = 320;
        o.height = 256;
        const auto rec = openRecording(path("planes.raw"), o);
        QCOMPARE(rec->frameCount(), 4);
        QCOMPARE(cv::norm(rec->readFrame(3).depth, cv::Mat_<float>(ramp(320, 256, 3)), cv::NORM_INF), 0.0);
        QCOMPARE(rec->info().camera.source, IntrinsicsSource::Preset); // generic, with a warning
        QVERIFY(!rec->info().warnings.empty());
        // Trailing bytes are reported.
        b.append("xyz");
        test::writeBytes(path("planes_tail.raw"), b);
        const auto tail = openRecording(path("planes_tail.raw"), o);
        QCOMPARE(tail->frameCount(), 4);
        // Without a size: error asking for --width/--height.
        OpenOptions noSize;
        noSize.format = Format::RawPlane;
        const std::string e = errorOf([&] { openRecording(path("planes_tail.raw"), noSize); });
        QVERIFY2(QString::fromStdString(e).contains("--width"), e.c_str());
        // Plane bigger than the file.
        o.width = 4000;
        o.height = 4000;
        QVERIFY(!errorOf([&] { openRecording(path("planes.raw"), o); }).empty());
        // XYZ planes give points and depth.
        cv::Mat xyz(32, 32, CV_16SC3, cv::Scalar(10, 20, 900));
        QByteArray x;
        appendPlane(x, xyz);
        test::writeBytes(path("xyz.raw"), x);
        OpenOptions ox;
        ox.format = Format::RawPlane;
        ox.rawType = RawPlaneType::Xyz;
        ox.width = ox.height = 32;
        const Frame fx = openRecording(path("xyz.raw"), ox)->readFrame(0);
        QCOMPARE(fx.depth.at<float>(100), 900.0f);
    }

    void pngFolders()
    {
        QDir d(dir_.path());
        d.mkdir("png1");
        d.mkdir("png3");
        for (int k : {10, 2, 1}) { // numeric order 1, 2, 10
            cv::imwrite(dir_.filePath(QString("png1/f%1.png").arg(k)).toStdString(), ramp(64, 48, k));
            std::vector<cv::Mat> ch(3, ramp(64, 48, k));
            cv::Mat c3;
            cv::merge(ch, c3);
            cv::imwrite(dir_.filePath(QString("png3/%1.png").arg(k, 5, 10, QChar('0'))).toStdString(), c3);
        }
        const auto r1 = openRecording(dir_.filePath("png1").toStdString());
        QCOMPARE(r1->info().format, Format::PngFolder);
        QCOMPARE(r1->frameCount(), 3);
        QCOMPARE(r1->info().camera.depthKind, DepthKind::Z);
        QCOMPARE(cv::norm(r1->readFrame(2).depth, cv::Mat_<float>(ramp(64, 48, 10)), cv::NORM_INF), 0.0);
        QCOMPARE(cv::norm(r1->readFrame(1).depth, cv::Mat_<float>(ramp(64, 48, 2)), cv::NORM_INF), 0.0);
        const auto r3 = openRecording(dir_.filePath("png3").toStdString());
        QCOMPARE(r3->info().header.at("channels"), std::string("3"));
        QCOMPARE(cv::norm(r3->readFrame(0).depth, cv::Mat_<float>(ramp(64, 48, 1)), cv::NORM_INF), 0.0);
        // A single PNG file is a one-frame recording; camera.json in the folder is used.
        CameraModel cam;
        cam.K = {60, 61, 31.5, 23.5};
        writeCameraJson(dir_.filePath("png1/camera.json").toStdString(), cam);
        const auto withCam = openRecording(dir_.filePath("png1").toStdString());
        QCOMPARE(withCam->info().camera.source, IntrinsicsSource::Sidecar);
        QCOMPARE(withCam->info().camera.K.fy, 61.0);
        const auto single = openRecording(dir_.filePath("png1/f2.png").toStdString());
        QCOMPARE(single->frameCount(), 1);
        // A frame of another size and an 8-bit PNG are errors naming the file.
        cv::imwrite(dir_.filePath("png1/f3.png").toStdString(), ramp(32, 48, 0));
        const auto mixed = openRecording(dir_.filePath("png1").toStdString());
        const std::string e = errorOf([&] { mixed->readFrame(2); });
        QVERIFY2(QString::fromStdString(e).contains("f3.png"), e.c_str());
        cv::imwrite(dir_.filePath("gray8.png").toStdString(), cv::Mat(8, 8, CV_8UC1, cv::Scalar(5)));
        const std::string e8 = errorOf([&] { openRecording(dir_.filePath("gray8.png").toStdString()); });
        QVERIFY2(QString::fromStdString(e8).contains("16-bit"), e8.c_str());
        test::writeBytes(path("broken.png"), QByteArray("\x89PNG\r\n\x1a\n garbage", 17));
        QVERIFY(!errorOf([&] { openRecording(path("broken.png")); }).empty());
    }

    void pcdFlavours()
    {
        // Organized ascii PCD with an extra field.
        QByteArray a = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\n"
                       "COUNT 1 1 1 1\nWIDTH 3\nHEIGHT 2\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 6\nDATA ascii\n";
        for (int i = 0; i < 6; ++i)
            a += QByteArray::number(0.1 * (i % 3 - 1)) + " " + QByteArray::number(0.1 * (i / 3)) + " " +
                 (i == 4 ? QByteArray("nan") : QByteArray::number(1.0 + i)) + " 7\n";
        test::writeBytes(path("a.pcd"), a);
        const auto ra = openRecording(path("a.pcd"));
        QCOMPARE(ra->info().width, 3);
        QCOMPARE(ra->info().height, 2);
        const Frame fa = ra->readFrame(0);
        QCOMPARE(fa.depth.at<float>(0, 2), 3000.0f);
        QCOMPARE(fa.depth.at<float>(1, 1), 0.0f);
        QVERIFY(std::isnan(fa.points.at<cv::Vec3f>(1, 1)[0]));

        // binary_compressed: LZF literal runs plus one back-reference, field-major layout.
        const int n = 4;
        std::vector<float> soa = {1, 2, 3, 4, /*y*/ 5, 6, 7, 8, /*z*/ 2, 2, 2, 2};
        QByteArray raw(reinterpret_cast<const char*>(soa.data()), qsizetype(soa.size() * 4));
        QByteArray lzf;
        lzf.append(char(31));             // 32 literal bytes (x and y)
        lzf.append(raw.left(32));
        lzf.append(char(0x03));           // 4 literal bytes: z[0]
        lzf.append(raw.mid(32, 4));
        lzf.append(char(0xE0));           // back-reference, length field 7 = extended
        lzf.append(char(3));              // 7 + 3 + 2 = 12 bytes: z[1..3]
        lzf.append(char(3));              // from 3 + 1 = 4 bytes back
        QByteArray c = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 2\n"
                       "POINTS 4\nDATA binary_compressed\n";
        put<std::uint32_t>(c, std::uint32_t(lzf.size()));
        put<std::uint32_t>(c, std::uint32_t(raw.size()));
        c += lzf;
        test::writeBytes(path("c.pcd"), c);
        const Frame fc = openRecording(path("c.pcd"))->readFrame(0);
        QCOMPARE(fc.points.at<cv::Vec3f>(1, 1), cv::Vec3f(4, 8, 2));
        QCOMPARE(fc.depth.at<float>(0, 1), 2000.0f);
        QCOMPARE(n, 4);

        // Our own writer reads back, with a unit scale.
        PointCloud cloud;
        cloud.width = 4;
        cloud.height = 3;
        for (int i = 0; i < 12; ++i)
            cloud.points.emplace_back(0.01f * i, -0.02f * i, 1.5f + 0.001f * i);
        writePcd(path("w.pcd"), cloud);
        OpenOptions mm;
        mm.pcdUnitMetres = 0.001;
        const Frame fw = openRecording(path("w.pcd"), mm)->readFrame(0);
        QVERIFY(std::abs(fw.points.at<cv::Vec3f>(11)[2] - 1.511e-3f) < 1e-9f);

        // Damage: truncated binary data, bad header, corrupt LZF.
        QByteArray t = test::readBytes(path("w.pcd"));
        t.chop(20);
        test::writeBytes(path("t.pcd"), t);
        const std::string e = errorOf([&] { openRecording(path("t.pcd")); });
        QVERIFY2(QString::fromStdString(e).contains("t.pcd") && e.find("point 10") != std::string::npos, e.c_str());
        test::writeBytes(path("h.pcd"), "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 1\n"
                                        "HEIGHT 1\nPOINTS 1\nDATA binary\n12345678");
        QVERIFY(QString::fromStdString(errorOf([&] { openRecording(path("h.pcd")); })).contains("x, y and z"));
        QByteArray bad = c;
        bad[bad.size() - 1] = char(60); // back-reference before the start
        test::writeBytes(path("bad.pcd"), bad);
        QVERIFY(QString::fromStdString(errorOf([&] { openRecording(path("bad.pcd")); })).contains("corrupt"));
    }

    void unknownContentIsAClearError()
    {
        test::writeBytes(path("noise.dat"), QByteArray(1001, 'q'));
        const std::string e = errorOf([&] { openRecording(path("noise.dat")); });
        QVERIFY2(QString::fromStdString(e).contains("unknown recording format") &&
                     QString::fromStdString(e).contains("noise.dat"),
                 e.c_str());
        QVERIFY_THROWS_EXCEPTION(Error, parseFormat("mp4"));
        QCOMPARE(parseFormat("bin"), Format::AdiBin);
        QCOMPARE(parseFormat("auto"), Format::Auto);
        QDir().mkpath(QString::fromStdString(path("empty-folder")));
        const std::string f = errorOf([&] { openRecording(path("empty-folder")); });
        QVERIFY2(QString::fromStdString(f).contains("folder holds no recording"), f.c_str());
    }

    /// One table of readers: names round-trip, every entry sniffs and opens, and what people read
    /// (the README's table, --format's list, the File > Open patterns) is made from it.
    void readerTableIsTheOneList()
    {
        QVERIFY(readerTable().size() >= 8);
        for (const ReaderEntry& e : readerTable()) {
            QCOMPARE(parseFormat(e.name), e.format);
            QCOMPARE(formatName(e.format), std::string(e.name));
            QVERIFY(e.sniff && e.open && !e.extensions.empty());
            QVERIFY2(formatNames().find(e.name) != std::string::npos, e.name);
            QVERIFY2(formatListText().find(e.name) != std::string::npos, e.name);
            for (const char* x : e.extensions)
                QVERIFY2(recordingFilePatterns().find(x) != std::string::npos, x);
            // No sniffer claims bytes that are nobody's.
            const QByteArray noise(1001, 'q');
            SniffInput in;
            in.path = "noise.dat";
            in.data = reinterpret_cast<const std::uint8_t*>(noise.constData());
            in.size = std::uint64_t(noise.size());
            QCOMPARE(e.sniff(in), int(kSniffNo));
        }
        QVERIFY_THROWS_EXCEPTION(Error, readerEntry(Format::Auto));
        const QByteArray readme = test::readBytes(QT_TESTCASE_SOURCEDIR "/../README.md");
        QVERIFY2(readme.contains(QByteArray::fromStdString(formatTableMarkdown())),
                 ("README.md's format table is not the reader table's; it should read:\n" + formatTableMarkdown()).c_str());
    }
};

QTEST_GUILESS_MAIN(TestFormats)
#include "test_formats.moc"
