// ADSD3500 interleaved dumps: every packing round-trips through the tool's writer and reader,
// the size comes from the file (an ambiguous size by the continuity of the image), the sample
// dumps' AB displacement is undone for their size and kept otherwise, damage is reported with
// the file, frame and offset; and the two real dumps open with the preset camera and their AB
// seam undone (test_floor_axis finds the mode-3 frame's floor strip through this reader).

#include "common/error.h"
#include "geometry/presets.h"
#include "io/interleaved.h"
#include "io/reader_table.h"
#include "io/recording.h"
#include "support/test_support.h"

#include <QTemporaryDir>

#include <opencv2/core.hpp>

#include <cmath>

using namespace tofmpi;
using tofmpi::test::errorOf;
using tofmpi::test::maxDiff;

namespace {

/// A smooth depth image (a tilted plane with a bump), confidence and AB of its own.
InterleavedFrame smoothFrame(int w, int h, int seed)
{
    InterleavedFrame f;
    f.depth.create(h, w, CV_16UC1);
    f.confidence.create(h, w, CV_8UC1);
    f.ab.create(h, w, CV_16UC1);
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u) {
            const double bump = 300 * std::exp(-((u - w / 3.0) * (u - w / 3.0) + (v - h / 2.0) * (v - h / 2.0)) /
                                               (0.02 * w * h));
            f.depth.at<std::uint16_t>(v, u) = std::uint16_t(1500 + 2 * v + u + bump + 40 * seed);
            f.confidence.at<std::uint8_t>(v, u) = std::uint8_t((u * 3 + v * 5 + seed) % 256);
            f.ab.at<std::uint16_t>(v, u) = std::uint16_t((u * 131 + v * 17 + seed * 7) % 4096);
        }
    f.depth.at<std::uint16_t>(h / 2, w / 2) = 0; // an invalid pixel
    return f;
}

/// The values a packing keeps of a plane.
cv::Mat kept(const cv::Mat& m, int bits)
{
    cv::Mat out;
    m.convertTo(out, CV_32F);
    const double top = std::pow(2.0, bits) - 1;
    for (int i = 0; i < int(out.total()); ++i)
        out.at<float>(i) = bits == 12 ? float(int(out.at<float>(i)) & 0x0fff)
                                      : bits == 4 ? float(int(out.at<float>(i)) & 0x0f)
                                                  : float(std::min<double>(out.at<float>(i), top));
    return out;
}

/// Mean |AB[x] - AB[x+1]| between columns x and x+1, over the rows.
double columnStep(const cv::Mat& ab, int x)
{
    double s = 0;
    for (int v = 0; v < ab.rows; ++v)
        s += std::abs(double(ab.at<std::uint16_t>(v, x)) - double(ab.at<std::uint16_t>(v, x + 1)));
    return s / ab.rows;
}

double medianColumnStep(const cv::Mat& ab)
{
    std::vector<double> s;
    for (int x = 0; x + 1 < ab.cols; ++x)
        s.push_back(columnStep(ab, x));
    std::nth_element(s.begin(), s.begin() + long(s.size() / 2), s.end());
    return s[s.size() / 2];
}

} // namespace

class TestInterleaved : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string f(const char* name) const { return dir_.filePath(name).toStdString(); }

private Q_SLOTS:
    void everyPackingRoundTrips()
    {
        for (const InterleavedPacking& p : interleavedPackings()) {
            const std::vector<InterleavedFrame> frames = {smoothFrame(64, 40, 1), smoothFrame(64, 40, 2),
                                                          smoothFrame(64, 40, 3)};
            const std::string path = f("packing.raw");
            writeInterleavedDump(path, frames, p);
            OpenOptions o;
            o.format = Format::Interleaved;
            o.width = 64;
            o.height = 40;
            o.interleavedPacking = p.name();
            const auto rec = openRecording(path, o);
            QCOMPARE(rec->frameCount(), 3);
            QCOMPARE(rec->info().camera.depthKind, DepthKind::Radial);
            for (int k = 0; k < 3; ++k) {
                const Frame fr = rec->readFrame(k);
                QCOMPARE(fr.meta.byteOffset, std::uint64_t(k) * 64 * 40 * p.bytesPerPixel());
                QVERIFY2(maxDiff(fr.depth, kept(frames[k].depth, p.depthBits)) == 0, p.name().c_str());
                QCOMPARE(fr.confidence.empty(), p.confidenceBits == 0);
                QCOMPARE(fr.ab.empty(), p.abBits == 0);
                if (p.confidenceBits)
                    QVERIFY2(maxDiff(fr.confidence, kept(frames[k].confidence, p.confidenceBits)) == 0, p.name().c_str());
                if (p.abBits)
                    QVERIFY2(maxDiff(fr.ab, kept(frames[k].ab, p.abBits)) == 0, p.name().c_str());
            }
        }
    }

    void sizeFromTheFileAndTheSampleShift()
    {
        // 512 x 512 at 5 bytes: the sample dumps' size, detected, its AB displacement undone.
        const std::vector<InterleavedFrame> two = {smoothFrame(512, 512, 1), smoothFrame(512, 512, 2)};
        writeInterleavedDump(f("qmp.bin"), two, {}, kSampleDumpAbShiftPx);
        QCOMPARE(detectFormat(f("qmp.bin")), Format::Interleaved);
        auto rec = openRecording(f("qmp.bin"));
        QCOMPARE(rec->frameCount(), 2);
        QCOMPARE(rec->info().width, 512);
        QCOMPARE(rec->info().camera.source, IntrinsicsSource::Preset);
        QVERIFY(rec->info().warnings.empty());
        QVERIFY(rec->info().header.at("ab_shift_px").rfind("32", 0) == 0);
        QCOMPARE(maxDiff(rec->readFrame(1).ab, two[1].ab), 0.0);
        QCOMPARE(maxDiff(rec->readFrame(1).depth, two[1].depth), 0.0);
        // Told not to undo it: the stored AB, displaced.
        OpenOptions none;
        none.abShiftPx = 0;
        QVERIFY(maxDiff(openRecording(f("qmp.bin"), none)->readFrame(0).ab, two[0].ab) > 0);

        // Another size: nothing is undone by default.
        writeInterleavedDump(f("small.bin"), {smoothFrame(320, 256, 4)});
        rec = openRecording(f("small.bin"));
        QCOMPARE(rec->info().format, Format::Interleaved);
        QCOMPARE(rec->info().width, 320);
        QCOMPARE(rec->info().height, 256);
        QVERIFY(rec->info().header.at("ab_shift_px").rfind("0", 0) == 0);
        QCOMPARE(maxDiff(rec->readFrame(0).ab, smoothFrame(320, 256, 4).ab), 0.0);
    }

    void anAmbiguousSizeIsSettledByTheImage()
    {
        // 5,242,880 bytes: one 1024 x 1024 frame or four 512 x 512 frames.
        writeInterleavedDump(f("mega.bin"), {smoothFrame(1024, 1024, 1)});
        auto rec = openRecording(f("mega.bin"));
        QCOMPARE(rec->info().width, 1024);
        QCOMPARE(rec->frameCount(), 1);
        QCOMPARE(rec->info().warnings.size(), std::size_t(1));
        QVERIFY2(QString::fromStdString(rec->info().warnings[0]).contains("give --width and --height"),
                 rec->info().warnings[0].c_str());
        writeInterleavedDump(f("four.bin"), {smoothFrame(512, 512, 1), smoothFrame(512, 512, 2),
                                             smoothFrame(512, 512, 3), smoothFrame(512, 512, 4)});
        rec = openRecording(f("four.bin"));
        QCOMPARE(rec->info().width, 512);
        QCOMPARE(rec->frameCount(), 4);
        // The user's size wins.
        OpenOptions o;
        o.width = o.height = 1024;
        QCOMPARE(openRecording(f("four.bin"), o)->frameCount(), 1);
    }

    void damageIsReported()
    {
        QByteArray bytes = test::readBytes(f("qmp.bin"));
        // A cut tail: the whole frames open, the tail is named with its frame and offset.
        test::writeBytes(f("cut.raw"), bytes.left(512 * 512 * 5 + 1000));
        OpenOptions o;
        o.format = Format::Interleaved;
        o.width = o.height = 512;
        const auto rec = openRecording(f("cut.raw"), o);
        QCOMPARE(rec->frameCount(), 1);
        QCOMPARE(rec->info().warnings.size(), std::size_t(1));
        const QString w = QString::fromStdString(rec->info().warnings[0]);
        QVERIFY2(w.contains("cut.raw") && w.contains("frame 1") && w.contains("offset 1310720") &&
                     w.contains("1000 trailing bytes"),
                 qPrintable(w));
        // Without the size, a cut file is no dump of a known size.
        ErrorCode code{};
        std::string e = errorOf([&] { OpenOptions forced;
            forced.format = Format::Interleaved;
            openRecording(f("cut.raw"), forced); }, &code);
        QCOMPARE(code, ErrorCode::InvalidInput);
        QVERIFY2(e.find("cut.raw") != std::string::npos && e.find("not a whole number of frames") != std::string::npos,
                 e.c_str());
        // Less than one frame of the given size.
        e = errorOf([&] { openRecording(f("small.bin"), o); }, &code);
        QCOMPARE(code, ErrorCode::InvalidInput);
        QVERIFY2(e.find("small.bin") != std::string::npos && e.find("needs 1310720") != std::string::npos, e.c_str());
        // An unknown packing.
        OpenOptions bad;
        bad.format = Format::Interleaved;
        bad.interleavedPacking = "9-9-9";
        e = errorOf([&] { openRecording(f("qmp.bin"), bad); }, &code);
        QCOMPARE(code, ErrorCode::Usage);
        QVERIFY2(e.find("16-8-16") != std::string::npos, e.c_str());
    }

    void realDumpsOpenWithTheirSeamUndone()
    {
        TOFMPI_REQUIRE_SHARED("data/real/adsd3500_interleaved/frame_mode2.bin");
        TOFMPI_REQUIRE_SHARED("data/real/adsd3500_interleaved/frame_mode3.bin");
        for (const char* name : {"data/real/adsd3500_interleaved/frame_mode2.bin",
                                 "data/real/adsd3500_interleaved/frame_mode3.bin"}) {
            const auto rec = openRecording(test::sharedPath(name));
            QCOMPARE(rec->info().format, Format::Interleaved);
            QCOMPARE(rec->frameCount(), 1);
            QCOMPARE(rec->info().width, 512);
            QCOMPARE(rec->info().height, 512);
            QCOMPARE(rec->info().camera.source, IntrinsicsSource::Preset);
            QVERIFY(rec->info().camera.sourceDetail.find("adsd3500-512") != std::string::npos);
            QCOMPARE(rec->info().camera.depthKind, DepthKind::Radial);
            const Frame fr = rec->readFrame(0);
            QVERIFY(!fr.confidence.empty() && !fr.ab.empty());
            // The stored AB has a seam between columns 31 and 32; undone, no column step stands out.
            OpenOptions asStored;
            asStored.abShiftPx = 0;
            const cv::Mat stored = openRecording(test::sharedPath(name), asStored)->readFrame(0).ab;
            const double seamStored = columnStep(stored, 31) / medianColumnStep(stored);
            const double seamUndone = columnStep(fr.ab, 31) / medianColumnStep(fr.ab);
            double worst = 0;
            for (int x = 0; x + 1 < fr.ab.cols; ++x)
                worst = std::max(worst, columnStep(fr.ab, x) / medianColumnStep(fr.ab));
            qInfo("%s: AB seam at 31|32 %.1f x the median column step as stored, %.1f undone (largest undone %.1f)",
                  name, seamStored, seamUndone, worst);
            QVERIFY(seamStored > 20);
            QVERIFY(seamUndone < 3);
            QVERIFY(worst < seamStored / 3);
        }
    }
};

QTEST_GUILESS_MAIN(TestInterleaved)
#include "test_interleaved.moc"
