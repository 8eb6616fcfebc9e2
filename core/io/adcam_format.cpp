// The `.adcam` header record (offlineparameter_struct) in its variants, and the camera it gives.
// Offsets: ../shared/reference/adi-formats-current.md, section 1.3 (x86-64 natural alignment).
// H2/H3 insert `rotationEnabled` after enableMetaDatainAB: every later field moves by 4.

#include "io/adcam.h"

#include "common/error.h"
#include "common/files.h"

#include <cstring>
#include <sstream>

namespace tofmpi {

namespace {

constexpr int kDealiasBytes = 88, kDetailBytes = 52, kMaxDetails = 8, kContentSlots = 6, kContentChars = 16;

std::string fixedString(const std::uint8_t* p, std::size_t n)
{
    std::size_t len = 0;
    while (len < n && p[len] != 0)
        ++len;
    std::string s(reinterpret_cast<const char*>(p), len);
    for (char& c : s)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e)
            c = '?';
    return s;
}

void putString(std::uint8_t* p, std::size_t n, const std::string& s)
{
    std::memcpy(p, s.data(), std::min(n - 1, s.size()));
}

template <typename T>
void store(std::uint8_t* p, T v)
{
    std::memcpy(p, &v, sizeof v);
}

/// Offsets of the fields after enableMetaDatainAB, for a variant.
struct Layout {
    int shift;
    int dealias() const { return 12 + shift; }
    int details() const { return 100 + shift; }
    int mode() const { return 116 + shift; }
    int detailsCount() const { return 244 + shift; }
    int dataDetails() const { return 248 + shift; }
};

} // namespace

bool AdcamHeader::has(const std::string& plane) const
{
    for (const auto& c : frameContent)
        if (c == plane)
            return true;
    return false;
}

AdcamHeader parseAdcamHeader(const std::uint8_t* b, std::uint32_t size, const std::string& file)
{
    if (size != kAdcamHeaderH1 && size != kAdcamHeaderH2 && size != kAdcamHeaderH3)
        throwInputError(file, "header record at byte offset 8 has " + std::to_string(size) +
                                  " bytes; the known .adcam headers have 664, 668 or 832");
    AdcamHeader h;
    h.size = size;
    const Layout l{size >= kAdcamHeaderH2 ? 4 : 0};
    h.numberOfFrames = loadU32(b + 0);
    h.formatVersion = loadU32(b + 4);
    if (h.formatVersion != 1)
        throwInputError(file, "header formatVersion is " + std::to_string(h.formatVersion) +
                                  " (byte offset 12); only 1 is known");
    h.frameRate = loadU16(b + 8);
    h.metadataInAb = loadU16(b + 10);
    if (l.shift)
        h.rotationEnabled = loadU32(b + 12);
    const std::uint8_t* d = b + l.dealias();
    h.dealias.nRows = loadI32(d + 0);
    h.dealias.nCols = loadI32(d + 4);
    h.dealias.nFreqs = d[8];
    h.dealias.rowBinFactor = d[9];
    h.dealias.colBinFactor = d[10];
    h.dealias.nOffsetRows = loadU16(d + 12);
    h.dealias.nOffsetCols = loadU16(d + 14);
    h.dealias.nSensorRows = loadU16(d + 16);
    h.dealias.nSensorCols = loadU16(d + 18);
    for (int i = 0; i < 3; ++i) {
        h.dealias.freqIndex[std::size_t(i)] = d[20 + i];
        h.dealias.freq[std::size_t(i)] = loadU16(d + 24 + 2 * i);
    }
    for (int i = 0; i < 14; ++i)
        h.dealias.intrinsics[std::size_t(i)] = loadF32(d + 32 + 4 * i);
    const std::uint8_t* det = b + l.details();
    h.mode = loadU32(det + 0);
    h.width = loadU32(det + 4);
    h.height = loadU32(det + 8);
    h.totalCaptures = loadU32(det + 12);
    const std::uint8_t* m = b + l.mode();
    h.modeNumber = m[0];
    for (int i = 0; i < kContentSlots; ++i) {
        const std::string c = fixedString(m + 1 + kContentChars * i, kContentChars);
        if (!c.empty())
            h.frameContent.push_back(c);
    }
    h.numberOfFrequencies = m[97];
    h.numberOfPhases = m[98];
    const std::uint8_t* ints = m + 100;
    h.pixelFormatIndex = loadI32(ints + 0);
    h.frameWidthInBytes = loadI32(ints + 4);
    h.frameHeightInBytes = loadI32(ints + 8);
    h.baseResolutionWidth = loadI32(ints + 12);
    h.baseResolutionHeight = loadI32(ints + 16);
    h.metadataSize = loadI32(ints + 20);
    h.isPcm = loadI32(ints + 24);
    const std::uint32_t count = loadU32(b + l.detailsCount());
    if (count > std::uint32_t(kMaxDetails))
        throwInputError(file, "header lists " + std::to_string(count) + " frame data details (byte offset " +
                                  std::to_string(8 + l.detailsCount()) + "); at most 8 fit");
    for (std::uint32_t i = 0; i < count; ++i) {
        const std::uint8_t* e = b + l.dataDetails() + kDetailBytes * int(i);
        AdcamDataDetail dd;
        dd.type = fixedString(e, 32);
        dd.width = loadU32(e + 32);
        dd.height = loadU32(e + 36);
        dd.subelementSize = loadU32(e + 40);
        dd.subelementsPerElement = loadU32(e + 44);
        dd.bytesCount = loadU32(e + 48);
        h.dataDetails.push_back(dd);
    }
    if (size == kAdcamHeaderH3) {
        h.rgbdCalibrationValid = loadU32(b + 668);
        for (int i = 0; i < 40; ++i)
            h.rgbdCalibration[std::size_t(i)] = loadF32(b + 672 + 4 * i);
    }
    if (h.width == 0 || h.height == 0 || h.width > 16384 || h.height > 16384) {
        std::ostringstream os;
        os << "header gives an implausible frame size " << h.width << "x" << h.height << " (byte offset "
           << 8 + l.details() + 4 << ")";
        throwInputError(file, os.str());
    }
    if (!h.has("depth"))
        throwInputError(file, "header's frame content (byte offset " + std::to_string(8 + l.mode() + 1) +
                                  ") lists no depth plane");
    if (h.rotationEnabled > 1)
        throwInputError(file, "header's rotationEnabled is " + std::to_string(h.rotationEnabled) +
                                  " (byte offset 20); expected 0 or 1");
    return h;
}

std::vector<std::uint8_t> serializeAdcamHeader(const AdcamHeader& h)
{
    std::vector<std::uint8_t> out(h.size, 0);
    std::uint8_t* b = out.data();
    const Layout l{h.size >= kAdcamHeaderH2 ? 4 : 0};
    store(b + 0, h.numberOfFrames);
    store(b + 4, h.formatVersion);
    store(b + 8, h.frameRate);
    store(b + 10, h.metadataInAb);
    if (l.shift)
        store(b + 12, h.rotationEnabled);
    std::uint8_t* d = b + l.dealias();
    store(d + 0, h.dealias.nRows);
    store(d + 4, h.dealias.nCols);
    d[8] = h.dealias.nFreqs;
    d[9] = h.dealias.rowBinFactor;
    d[10] = h.dealias.colBinFactor;
    store(d + 12, h.dealias.nOffsetRows);
    store(d + 14, h.dealias.nOffsetCols);
    store(d + 16, h.dealias.nSensorRows);
    store(d + 18, h.dealias.nSensorCols);
    for (int i = 0; i < 3; ++i) {
        d[20 + i] = h.dealias.freqIndex[std::size_t(i)];
        store(d + 24 + 2 * i, h.dealias.freq[std::size_t(i)]);
    }
    for (int i = 0; i < 14; ++i)
        store(d + 32 + 4 * i, h.dealias.intrinsics[std::size_t(i)]);
    std::uint8_t* det = b + l.details();
    store(det + 0, h.mode);
    store(det + 4, h.width);
    store(det + 8, h.height);
    store(det + 12, h.totalCaptures);
    std::uint8_t* m = b + l.mode();
    m[0] = h.modeNumber;
    for (std::size_t i = 0; i < h.frameContent.size() && i < std::size_t(kContentSlots); ++i)
        putString(m + 1 + kContentChars * i, kContentChars, h.frameContent[i]);
    m[97] = h.numberOfFrequencies;
    m[98] = h.numberOfPhases;
    std::uint8_t* ints = m + 100;
    for (int i = 0; i < 7; ++i) {
        const std::int32_t v[7] = {h.pixelFormatIndex,     h.frameWidthInBytes,    h.frameHeightInBytes,
                                   h.baseResolutionWidth, h.baseResolutionHeight, h.metadataSize, h.isPcm};
        store(ints + 4 * i, v[i]);
    }
    const std::uint32_t count = std::uint32_t(std::min<std::size_t>(h.dataDetails.size(), kMaxDetails));
    store(b + l.detailsCount(), count);
    for (std::uint32_t i = 0; i < count; ++i) {
        std::uint8_t* e = b + l.dataDetails() + kDetailBytes * int(i);
        const AdcamDataDetail& dd = h.dataDetails[i];
        putString(e, 32, dd.type);
        store(e + 32, dd.width);
        store(e + 36, dd.height);
        store(e + 40, dd.subelementSize);
        store(e + 44, dd.subelementsPerElement);
        store(e + 48, dd.bytesCount);
    }
    if (h.size == kAdcamHeaderH3) {
        store(b + 668, h.rgbdCalibrationValid);
        for (int i = 0; i < 40; ++i)
            store(b + 672 + 4 * i, h.rgbdCalibration[std::size_t(i)]);
    }
    return out;
}

CameraModel adcamCamera(const AdcamHeader& h, int storedWidth, int storedHeight, bool rotated)
{
    const auto& in = h.dealias.intrinsics;
    const double rb = std::max<int>(1, h.dealias.rowBinFactor), cb = std::max<int>(1, h.dealias.colBinFactor);
    // As the SDK's GenerateXYZTables: x by the row factor, y by the column factor (equal in
    // practice), then the crop of the binned sensor grid.
    const double fx = in[0] / rb, fy = in[1] / cb;
    const double cx = in[2] / rb - h.dealias.nOffsetCols, cy = in[3] / cb - h.dealias.nOffsetRows;
    double k[8] = {in[6], in[7], in[13], in[12], in[8], in[9], in[10], in[11]}; // k1 k2 p1 p2 k3..k6
    CameraModel c;
    c.width = storedWidth;
    c.height = storedHeight;
    c.depthKind = DepthKind::Radial;
    if (!rotated) {
        c.K = {fx, fy, cx, cy};
    } else {
        // Frames turned 90 deg clockwise: stored (u', v') = (H - 1 - v, u) of the sensor's (u, v),
        // H the sensor image's height (the stored width). Normalized x' = -y, y' = x: the focal
        // lengths swap, and the tangential terms become p1' = p2, p2' = -p1.
        c.K = {fy, fx, double(storedWidth - 1) - cy, cx};
        const double p1 = k[2], p2 = k[3];
        k[2] = p2;
        k[3] = -p1;
    }
    bool any = false;
    for (int i = 0; i < 8; ++i) {
        c.distortion.coeffs[std::size_t(i)] = k[i];
        any = any || k[i] != 0;
    }
    c.distortion.model = any ? DistortionModel::Rational : DistortionModel::None;
    std::ostringstream os;
    os << "the .adcam header's mode " << int(h.modeNumber) << " intrinsics (binning " << int(rb) << "x" << int(cb)
       << ", crop " << h.dealias.nOffsetCols << "," << h.dealias.nOffsetRows << (rotated ? ", turned with the frames" : "")
       << ")";
    c.sourceDetail = os.str();
    c.source = IntrinsicsSource::Header;
    return c;
}

} // namespace tofmpi
