// The ToF viewer's recordings before .adcam: FSF files (written by the tool's writer as
// fsf_common.cpp's SaveFile lays them out) and the viewer's `.raw`. Streams found by type in any
// order, the viewer's X/Y/Z bug (files with only AB and RADIAL), Z depth, signed depth, raw-only
// files, a damaged or missing frame table, and the `.raw`'s AB-first order and early stops.

#include "common/error.h"
#include "io/fsf.h"
#include "io/reader_table.h"
#include "io/recording.h"
#include "support/test_support.h"

#include <QFile>
#include <QTemporaryDir>

#include <opencv2/core.hpp>

#include <cstring>

using namespace tofmpi;
using tofmpi::test::errorOf;
using tofmpi::test::maxDiff;

namespace {

constexpr int kW = 80, kH = 60;

cv::Mat plane(int type, int k, int scale, int offset)
{
    cv::Mat m(kH, kW, type);
    for (int i = 0; i < kW * kH; ++i) {
        const int v = offset + (i * scale + 31 * k) % 1500;
        if (type == CV_16UC1)
            m.at<std::uint16_t>(i) = std::uint16_t(v);
        else
            m.at<std::int16_t>(i) = std::int16_t(v);
    }
    return m;
}

std::vector<FsfFrame> viewerFrames(int n)
{
    std::vector<FsfFrame> frames;
    for (int k = 0; k < n; ++k) {
        FsfFrame f;
        f.timestamp = std::uint32_t(k);
        f.planes = {plane(CV_16UC1, k, 7, 40000), plane(CV_16SC1, k, 3, 800), plane(CV_16SC1, k, 5, -700),
                    plane(CV_16SC1, k, 11, -500), plane(CV_16SC1, k, 13, 700)};
        frames.push_back(f);
    }
    return frames;
}

std::string joined(const std::vector<std::string>& w)
{
    std::string s;
    for (const auto& x : w)
        s += x + "\n";
    return s;
}

bool hasWarning(const RecordingInfo& info, const std::vector<std::string>& parts)
{
    return tofmpi::test::anyContainsAll(info.warnings, parts);
}

void writeViewerRaw(const std::string& path, std::uint32_t w, std::uint32_t h, std::uint32_t requested, int frames,
                    std::size_t extra = 0)
{
    QByteArray b(12, '\0');
    const std::uint32_t hdr[3] = {h, w, requested};
    std::memcpy(b.data(), hdr, 12);
    for (int k = 0; k < frames; ++k)
        for (int p = 0; p < 2; ++p) // AB (p = 0) then depth
            for (std::uint32_t i = 0; i < w * h; ++i) {
                const std::uint16_t v = std::uint16_t(p == 0 ? 100 + (i + k) % 50 : 1000 + (i * 3 + k) % 2000);
                b.append(reinterpret_cast<const char*>(&v), 2);
            }
    b.append(QByteArray(qsizetype(extra), '\x01'));
    test::writeBytes(path, b);
}

OpenOptions fsfOptions()
{
    OpenOptions o;
    o.format = Format::Fsf;
    return o;
}

OpenOptions viewerRawOptions()
{
    OpenOptions o;
    o.format = Format::ViewerRaw;
    return o;
}

} // namespace

class TestFsf : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string f(const std::string& name) const { return dir_.filePath(QString::fromStdString(name)).toStdString(); }

private Q_SLOTS:
    void viewerFileRoundTrips()
    {
        const auto frames = viewerFrames(3);
        writeFsf(f("rec_XYZ.fsf"), fsfViewerXyzSpec(kH, kW), frames);
        QCOMPARE(detectFormat(f("rec_XYZ.fsf")), Format::Fsf);
        const auto rec = openRecording(f("rec_XYZ.fsf"));
        const RecordingInfo& info = rec->info();
        QCOMPARE(info.frames, 3);
        QCOMPARE(info.width, kW);
        QCOMPARE(info.height, kH);
        // FSF has no calibration: the only warning says so.
        QVERIFY2(info.warnings.size() == 1 && hasWarning(info, {"no intrinsics known for 80x60"}),
                 joined(info.warnings).c_str());
        QCOMPARE(info.planes, (std::vector<std::string>{"depth", "ab"}));
        QCOMPARE(info.header.at("optional_file_header"), std::string("ADI"));
        QVERIFY(info.header.at("streams").find("ACTIVE_BR u16 80x60; RADIAL s16 80x60; X s16") == 0);
        QVERIFY2(info.formatDetail.find("depth from RADIAL") != std::string::npos, info.formatDetail.c_str());
        QCOMPARE(info.camera.depthKind, DepthKind::Radial); // RADIAL, not the Z stream
        for (int k = 0; k < 3; ++k) {
            const Frame fr = rec->readFrame(k);
            QCOMPARE(maxDiff(fr.depth, frames[std::size_t(k)].planes[1]), 0.0);
            QCOMPARE(maxDiff(fr.ab, frames[std::size_t(k)].planes[0]), 0.0);
            QCOMPARE(fr.ab.type(), CV_16UC1);
            QCOMPARE(fr.meta.frameNumber, std::uint32_t(k));
        }
        // Frames sit where the table says: 48 + 5 x 36 + "ADI", then 5 records of 8 + header +
        // comment + data each.
        const std::uint64_t frameBytes = 5 * 8 + 3 + 2 + 5 + 1 + 1 + 1 + 5 * 2 * kW * kH;
        QCOMPARE(rec->readFrame(2).meta.byteOffset, 48 + 5 * 36 + 3 + 2 * frameBytes);
        QCOMPARE(std::stoull(info.header.at("frame_bytes")), frameBytes);

        // The table is the index: with entries 0 and 2 swapped, frame 0 is the third record.
        QByteArray b = test::readBytes(f("rec_XYZ.fsf"));
        const qsizetype table = b.size() - 3 * 8;
        QByteArray e0 = b.mid(table, 8), e2 = b.mid(table + 16, 8);
        b.replace(table, 8, e2);
        b.replace(table + 16, 8, e0);
        test::writeBytes(f("swapped.fsf"), b);
        const auto swapped = openRecording(f("swapped.fsf"));
        QCOMPARE(maxDiff(swapped->readFrame(0).depth, frames[2].planes[1]), 0.0);
        QCOMPARE(swapped->readFrame(0).meta.frameNumber, 2u);
        QCOMPARE(swapped->readFrame(0).meta.byteOffset, rec->readFrame(2).meta.byteOffset);
        QCOMPARE(maxDiff(swapped->readFrame(2).ab, frames[0].planes[0]), 0.0);
    }

    void streamsAreFoundByTypeNotOrder()
    {
        // The viewer's bug leaves X, Y and Z out: AB and RADIAL only, here in the other order,
        // with a confidence stream.
        FsfFileSpec s;
        s.streams = {{FsfStreamType::Radial, FsfChannel::U16, kH, kW, "", "DEPTH"},
                     {FsfStreamType::Conf, FsfChannel::U16, kH, kW, "", ""},
                     {FsfStreamType::ActiveBr, FsfChannel::U16, kH, kW, "ADI", "IR"}};
        FsfFrame fr;
        fr.planes = {plane(CV_16UC1, 0, 3, 900), plane(CV_16UC1, 0, 1, 5), plane(CV_16UC1, 0, 7, 20)};
        writeFsf(f("two.fsf"), s, {fr});
        const auto rec = openRecording(f("two.fsf"));
        QCOMPARE(rec->info().planes, (std::vector<std::string>{"depth", "ab", "confidence"}));
        const Frame got = rec->readFrame(0);
        QCOMPARE(maxDiff(got.depth, fr.planes[0]), 0.0);
        QCOMPARE(maxDiff(got.confidence, fr.planes[1]), 0.0);
        QCOMPARE(maxDiff(got.ab, fr.planes[2]), 0.0);
    }

    void zDepthAndSignedValues()
    {
        FsfFileSpec s;
        s.streams = {{FsfStreamType::Depth, FsfChannel::S16, kH, kW, "", "Z"},
                     {FsfStreamType::ActiveBr, FsfChannel::U16, kH / 2, kW, "", "IR"}}; // another size
        FsfFrame fr;
        cv::Mat z = plane(CV_16SC1, 0, 3, 900);
        z.at<std::int16_t>(0) = -40; // invalid
        fr.planes = {z, cv::Mat(kH / 2, kW, CV_16UC1, cv::Scalar(3))};
        writeFsf(f("z.fsf"), s, {fr});
        const auto rec = openRecording(f("z.fsf"));
        QCOMPARE(rec->info().camera.depthKind, DepthKind::Z);
        QVERIFY(hasWarning(rec->info(), {"stream 1", "not the depth's size"}));
        QCOMPARE(rec->info().planes, std::vector<std::string>{"depth"});
        const Frame got = rec->readFrame(0);
        QCOMPARE(got.depth.at<float>(0), 0.f);
        QCOMPARE(got.depth.at<float>(1), float(z.at<std::int16_t>(1)));
        QVERIFY(got.ab.empty());
        QVERIFY(!hasWarning(rec->info(), {"holds"}));

        // A depth stream whose header says it holds half its bytes (the viewer's X/Y/Z bug):
        // said, with the frame and offset.
        QByteArray b = test::readBytes(f("z.fsf"));
        std::uint64_t frame0 = 0;
        std::memcpy(&frame0, b.constData() + b.size() - 8, 8);
        const std::uint32_t half = kW * kH;
        std::memcpy(b.data() + frame0 + 4, &half, 4);
        test::writeBytes(f("halfz.fsf"), b);
        const auto cut = openRecording(f("halfz.fsf"));
        QVERIFY2(hasWarning(cut->info(), {"halfz.fsf: frame 0 at byte offset " + std::to_string(frame0),
                                          "holds 4800 of its 9600 bytes"}),
                 joined(cut->info().warnings).c_str());
    }

    void rawOnlyAndUnknownUnitsAreRefused()
    {
        FsfFileSpec raw;
        raw.optionalHeader = "DataCollectVersion=1.3.0;";
        raw.comment = "ADI Data Collect";
        raw.streams = {{FsfStreamType::RawNorm, FsfChannel::S16, kH, kW, std::string(128, '\0'), ""},
                       {FsfStreamType::CommonMode, FsfChannel::S16, kH, kW, std::string(128, '\0'), ""}};
        writeFsf(f("raw.fsf"), raw, {{{cv::Mat(kH, kW, CV_16SC1, cv::Scalar(1)), cv::Mat(kH, kW, CV_16SC1, cv::Scalar(2))}, 0}});
        std::string e = errorOf([&] { openRecording(f("raw.fsf")); });
        QVERIFY2(e.find("raw.fsf") != std::string::npos && e.find("no depth stream") != std::string::npos &&
                     e.find("RAW_NORM s16 80x60; COMMON_MODE") != std::string::npos,
                 e.c_str());
        FsfFileSpec fl;
        fl.streams = {{FsfStreamType::Radial, FsfChannel::F32, kH, kW, "", ""}};
        writeFsf(f("float.fsf"), fl, {{{cv::Mat(kH, kW, CV_32FC1, cv::Scalar(1.5))}, 0}});
        e = errorOf([&] { openRecording(f("float.fsf")); });
        QVERIFY2(e.find("float") != std::string::npos && e.find("no known unit") != std::string::npos, e.c_str());
        // The writer refuses a plane of the wrong type.
        QVERIFY(!errorOf([&] { writeFsf(f("x.fsf"), fl, {{{cv::Mat(kH, kW, CV_16UC1)}, 0}}); }).empty());
    }

    void damageIsNamed()
    {
        writeFsf(f("good.fsf"), fsfViewerXyzSpec(kH, kW), viewerFrames(3));
        const QByteArray good = test::readBytes(f("good.fsf"));
        auto patched = [&](const std::string& name, int offset, std::uint32_t value) {
            QByteArray b = good;
            std::memcpy(b.data() + offset, &value, 4);
            test::writeBytes(f(name), b);
            return errorOf([&] { openRecording(f(name)); });
        };
        std::string e = patched("v2.fsf", 8, 0x00010002); // major 2
        QVERIFY2(e.find("byte offset 8") != std::string::npos && e.find("version 2.1") != std::string::npos, e.c_str());
        e = patched("sh.fsf", 20, 9);
        QVERIFY2(e.find("byte offset 20") != std::string::npos && e.find("stream header size 9") != std::string::npos, e.c_str());
        e = patched("comp.fsf", 48 + 36 + 32, 2); // stream 1's compression
        QVERIFY2(e.find("byte offset 116") != std::string::npos && e.find("compression scheme 2") != std::string::npos,
                 e.c_str());
        e = patched("bpp.fsf", 48 + 12, 4);
        QVERIFY2(e.find("stream 0 (ACTIVE_BR)") != std::string::npos && e.find("4 bytes per pixel") != std::string::npos,
                 e.c_str());
        e = patched("none.fsf", 40, 0);
        QVERIFY2(e.find("no frames") != std::string::npos, e.c_str());
        QVERIFY(errorOf([&] { openRecording(f("good.fsf"), fsfOptions()); }).empty());

        // The third table entry points past the end: two frames open, with a warning.
        const int tableAt = good.size() - 24;
        QByteArray b = good;
        const std::uint64_t far = std::uint64_t(good.size()) + 5;
        std::memcpy(b.data() + tableAt + 16, &far, 8);
        test::writeBytes(f("entry.fsf"), b);
        auto rec = openRecording(f("entry.fsf"));
        QCOMPARE(rec->frameCount(), 2);
        QVERIFY(hasWarning(rec->info(), {"entry.fsf", "frame 2", std::to_string(far), "opened the 2 frames before it"}));
        // The file cut inside its table: the frames are all there, read contiguous.
        test::writeBytes(f("cuttable.fsf"), good.left(tableAt + 12));
        rec = openRecording(f("cuttable.fsf"));
        QCOMPARE(rec->frameCount(), 3);
        QVERIFY(hasWarning(rec->info(), {"frame offset table", "is not in the file", "3 contiguous frames"}));
        QCOMPARE(maxDiff(rec->readFrame(2).depth, viewerFrames(3)[2].planes[1]), 0.0);
        // Cut inside the last frame, the table gone: the frames before it, contiguous.
        test::writeBytes(f("cut.fsf"), good.left(tableAt - 100));
        rec = openRecording(f("cut.fsf"));
        QCOMPARE(rec->frameCount(), 2);
        QVERIFY(hasWarning(rec->info(), {"frame offset table", "is not in the file", "2 contiguous frames"}));
        QCOMPARE(maxDiff(rec->readFrame(1).depth, viewerFrames(2)[1].planes[1]), 0.0);
        // Not FSF at all.
        QByteArray other = good;
        other[5] = 'X';
        test::writeBytes(f("other.fsf"), other);
        errorOf([&] { QVERIFY(detectFormat(f("other.fsf")) != Format::Fsf); }); // another format, or none
        e = errorOf([&] { openRecording(f("other.fsf"), fsfOptions()); });
        QVERIFY2(e.find("not an FSF file") != std::string::npos, e.c_str());
    }

    void viewerRaw()
    {
        // Every requested frame: detected at any size; AB first in the file, depth second.
        writeViewerRaw(f("rec.raw"), 96, 72, 3, 3);
        QCOMPARE(detectFormat(f("rec.raw")), Format::ViewerRaw);
        auto rec = openRecording(f("rec.raw"));
        QCOMPARE(rec->frameCount(), 3);
        QCOMPARE(rec->info().width, 96);
        QCOMPARE(rec->info().height, 72);
        QCOMPARE(rec->info().camera.depthKind, DepthKind::Radial);
        QVERIFY2(rec->info().warnings.size() == 1 && hasWarning(rec->info(), {"no intrinsics known for 96x72"}),
                 joined(rec->info().warnings).c_str());
        Frame fr = rec->readFrame(2);
        QCOMPARE(fr.depth.at<float>(0, 5), float(1000 + (5 * 3 + 2) % 2000));
        QCOMPARE(int(fr.ab.at<std::uint16_t>(0, 5)), 100 + (5 + 2) % 50);
        QCOMPARE(fr.meta.byteOffset, std::uint64_t(12 + 2 * 4 * 96 * 72));
        // Stopped after 2 of 300 frames, a sensor size: detected, with a warning.
        writeViewerRaw(f("stopped.raw"), 320, 256, 300, 2);
        QCOMPARE(detectFormat(f("stopped.raw")), Format::ViewerRaw);
        rec = openRecording(f("stopped.raw"));
        QCOMPARE(rec->frameCount(), 2);
        QVERIFY(hasWarning(rec->info(), {"300 frames were requested, 2 were recorded"}));
        // A cut last frame: the whole ones, with a warning.
        writeViewerRaw(f("tail.raw"), 320, 256, 300, 2, 1000);
        rec = openRecording(f("tail.raw"));
        QCOMPARE(rec->frameCount(), 2);
        QVERIFY(hasWarning(rec->info(), {"tail.raw", "frame 2", "truncated"}));
        // Fewer frames than requested at a size no viewer sensor has: not guessed.
        writeViewerRaw(f("odd.raw"), 96, 72, 300, 2);
        errorOf([&] { QVERIFY(detectFormat(f("odd.raw")) != Format::ViewerRaw); }); // another format, or none
        QCOMPARE(openRecording(f("odd.raw"), viewerRawOptions())->frameCount(), 2);
        // The aditof-demo 12-byte header keeps its own files.
        QByteArray a0(12, '\0');
        const std::uint32_t hdr[3] = {480, 640, 30};
        std::memcpy(a0.data(), hdr, 12);
        test::writeBytes(f("demo.raw"), a0 + QByteArray(640 * 480 * 2 * 2, '\x03'));
        QCOMPARE(detectFormat(f("demo.raw")), Format::AditofA0Depth);
        // Nor is a cut aditof-demo file (its 640x480 is no viewer sensor's size) taken for a
        // viewer recording stopped early.
        test::writeBytes(f("demo_cut.raw"), a0 + QByteArray(640 * 480 * 2 * 45 + 100, '\x03'));
        errorOf([&] { QVERIFY(detectFormat(f("demo_cut.raw")) != Format::ViewerRaw); }); // another format, or none
    }
};

QTEST_GUILESS_MAIN(TestFsf)
#include "test_fsf.moc"
