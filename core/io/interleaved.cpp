// ADSD3500 interleaved dumps (layout: ../shared/reference/adi-formats-current.md, section 4):
// W x H pixels a frame, each pixel depth | confidence | AB packed little-endian in 3 to 5 bytes,
// frames concatenated, no header. The size comes from --width/--height or from the file size.

#include "io/interleaved.h"

#include "common/error.h"
#include "common/files.h"
#include "io/readers.h"

#include <QByteArray>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

namespace tofmpi {

std::string InterleavedPacking::name() const
{
    return std::to_string(depthBits) + "-" + std::to_string(confidenceBits) + "-" + std::to_string(abBits);
}

const std::vector<InterleavedPacking>& interleavedPackings()
{
    static const std::vector<InterleavedPacking> p = {{16, 8, 16}, {16, 0, 16}, {16, 8, 8},
                                                      {12, 4, 16}, {12, 4, 8},  {16, 8, 0}};
    return p;
}

std::string interleavedPackingNames()
{
    std::string s;
    for (const auto& p : interleavedPackings())
        s += (s.empty() ? "" : ", ") + p.name();
    return s;
}

InterleavedPacking parseInterleavedPacking(const std::string& name)
{
    std::string n = name;
    std::replace(n.begin(), n.end(), '/', '-');
    for (const auto& p : interleavedPackings())
        if (p.name() == n)
            return p;
    throwUsageError("unknown interleaved packing '" + name + "' (bits of depth-confidence-AB: " +
                    interleavedPackingNames() + ")");
}

bool abShiftOnByDefault(const InterleavedPacking& packing, int width, int height)
{
    return packing == InterleavedPacking{} && width == 512 && height == 512;
}

namespace {


struct Pixel {
    std::uint16_t depth, confidence, ab;
};

inline Pixel unpack(const std::uint8_t* b, const InterleavedPacking& p)
{
    Pixel px{std::uint16_t(b[0] | (b[1] << 8)), 0, 0};
    int next = 2;
    if (p.depthBits == 12) {
        px.confidence = std::uint16_t(b[1] >> 4);
        px.depth &= 0x0fff;
    } else if (p.confidenceBits == 8) {
        px.confidence = b[next++];
    }
    if (p.abBits == 16)
        px.ab = std::uint16_t(b[next] | (b[next + 1] << 8));
    else if (p.abBits == 8)
        px.ab = b[next];
    return px;
}

struct SizeChoice {
    int width = 0, height = 0;
    std::string note; ///< a warning when the size was ambiguous
};

/// The known sensor sizes the file holds a whole number of frames of (at least one).
std::vector<std::pair<int, int>> fittingSizes(std::uint64_t size, int bpp)
{
    std::vector<std::pair<int, int>> fits;
    for (const auto& [w, h] : detail::knownSensorSizes()) {
        const std::uint64_t fb = std::uint64_t(w) * std::uint64_t(h) * std::uint64_t(bpp);
        if (size >= fb && size % fb == 0)
            fits.push_back({w, h});
    }
    return fits;
}

SizeChoice chooseSize(const std::uint8_t* data, std::uint64_t size, int bpp)
{
    const auto fits = fittingSizes(size, bpp);
    SizeChoice c;
    if (fits.empty())
        return c;
    double best = 0;
    for (const auto& [w, h] : fits) {
        const double r = detail::depthColumnRoughness(data, w, h, bpp);
        if (c.width == 0 || r < best)
            c.width = w, c.height = h, best = r;
    }
    if (fits.size() > 1) {
        std::ostringstream os;
        os << size << " bytes fit frames of";
        for (const auto& [w, h] : fits)
            os << " " << w << "x" << h << " (" << size / (std::uint64_t(w) * h * bpp) << ")";
        os << "; chose " << c.width << "x" << c.height
           << ", whose depth is smoothest down the columns; give --width and --height to choose";
        c.note = os.str();
    }
    return c;
}

class InterleavedRecording final : public Recording {
public:
    InterleavedRecording(const std::string& path, const OpenOptions& options) : file_(path)
    {
        info_.path = path;
        info_.format = Format::Interleaved;
        info_.bytes = file_.size();
        packing_ = options.interleavedPacking.empty() ? InterleavedPacking{}
                                                      : parseInterleavedPacking(options.interleavedPacking);
        bpp_ = packing_.bytesPerPixel();
        int w = options.width, h = options.height;
        std::string sizeFrom = "--width and --height";
        if ((w > 0) != (h > 0))
            throwUsageError("give both --width and --height for an interleaved dump");
        if (w <= 0) {
            const SizeChoice c = chooseSize(file_.data(), file_.size(), bpp_);
            if (c.width == 0)
                throwInputError(path, std::to_string(file_.size()) +
                                          " bytes are not a whole number of frames of a known sensor size at " +
                                          std::to_string(bpp_) + " bytes a pixel (packing " + packing_.name() +
                                          "); give --width and --height (and --packing)");
            w = c.width;
            h = c.height;
            sizeFrom = "the file size";
            if (!c.note.empty())
                info_.warnings.push_back(path + ": " + c.note);
        }
        width_ = w;
        height_ = h;
        frameBytes_ = std::uint64_t(w) * std::uint64_t(h) * std::uint64_t(bpp_);
        info_.frames = int(std::min<std::uint64_t>(file_.size() / frameBytes_, 1u << 30));
        if (info_.frames == 0)
            throwInputError(path, "file has " + std::to_string(file_.size()) + " bytes; one " + std::to_string(w) +
                                      "x" + std::to_string(h) + " frame of packing " + packing_.name() + " needs " +
                                      std::to_string(frameBytes_));
        if (file_.size() % frameBytes_ != 0)
            info_.warnings.push_back(detail::frameContext(path, info_.frames, std::uint64_t(info_.frames) * frameBytes_) +
                                     ": " + std::to_string(file_.size() % frameBytes_) +
                                     " trailing bytes are not a whole frame (" + std::to_string(frameBytes_) +
                                     " bytes); ignored");
        abShift_ = options.abShiftPx >= 0 ? options.abShiftPx % w
                                          : (abShiftOnByDefault(packing_, w, h) ? kSampleDumpAbShiftPx : 0);
        info_.width = w;
        info_.height = h;
        info_.formatDetail = "ADSD3500 interleaved dump, packing " + packing_.name() + " (" +
                             std::to_string(bpp_) + " bytes a pixel)";
        info_.planes = {"depth"};
        if (packing_.confidenceBits)
            info_.planes.push_back("confidence");
        if (packing_.abBits)
            info_.planes.push_back("ab");
        info_.header["packing"] = packing_.name() + " bits of depth-confidence-AB";
        info_.header["bytes_per_pixel"] = std::to_string(bpp_);
        info_.header["frame_bytes"] = std::to_string(frameBytes_);
        info_.header["size_from"] = sizeFrom;
        if (packing_.abBits)
            info_.header["ab_shift_px"] =
                std::to_string(abShift_) + (abShift_ ? " (undone: AB[x] = stored AB[x + shift] along each row)"
                                                     : " (AB as stored)");
        if (packing_.depthBits == 12)
            info_.header["depth_bits"] = "12 (values as stored)";
        resolveCamera(options, std::nullopt, DepthKind::Radial);
    }

protected:
    Frame readFrameImpl(int index) const override
    {
        const std::uint64_t off = std::uint64_t(index) * frameBytes_;
        const std::uint8_t* src = file_.data() + off;
        Frame f;
        f.depth.create(height_, width_, CV_32FC1);
        if (packing_.confidenceBits)
            f.confidence.create(height_, width_, CV_32FC1);
        cv::Mat ab;
        if (packing_.abBits)
            ab.create(height_, width_, CV_16UC1);
        for (int v = 0; v < height_; ++v) {
            float* d = f.depth.ptr<float>(v);
            float* c = packing_.confidenceBits ? f.confidence.ptr<float>(v) : nullptr;
            std::uint16_t* a = packing_.abBits ? ab.ptr<std::uint16_t>(v) : nullptr;
            const std::uint8_t* row = src + std::size_t(v) * std::size_t(width_) * std::size_t(bpp_);
            for (int u = 0; u < width_; ++u) {
                const Pixel px = unpack(row + std::size_t(u) * std::size_t(bpp_), packing_);
                d[u] = float(px.depth);
                if (c)
                    c[u] = float(px.confidence);
                if (a) // undo the displacement: AB[x] = stored[x + shift] (mod W)
                    a[u >= abShift_ ? u - abShift_ : u + width_ - abShift_] = px.ab;
            }
        }
        f.ab = ab;
        f.meta.byteOffset = off;
        f.meta.sourceFile = info_.path;
        f.camera = info_.camera;
        return f;
    }

private:
    MappedFile file_;
    InterleavedPacking packing_;
    int bpp_ = 5, width_ = 0, height_ = 0, abShift_ = 0;
    std::uint64_t frameBytes_ = 0;
};

} // namespace

namespace detail {

double depthColumnRoughness(const std::uint8_t* data, int w, int h, int bpp)
{
    // Every 64th column of every 64th row: mean |step| down the column over the mean depth.
    double steps = 0, sum = 0;
    std::size_t n = 0;
    const int du = std::max(1, w / 64), dv = std::max(1, h / 64);
    for (int v = 0; v + 1 < h; v += dv)
        for (int u = 0; u < w; u += du) {
            const std::uint8_t* a = data + (std::size_t(v) * w + u) * bpp;
            const std::uint8_t* b = a + std::size_t(w) * bpp;
            const int da = a[0] | (a[1] << 8), db = b[0] | (b[1] << 8);
            if (da == 0 || db == 0)
                continue;
            steps += std::abs(da - db);
            sum += da;
            ++n;
        }
    return n >= 16 && sum > 0 ? steps / sum : 1e9;
}

bool probeInterleaved(const std::uint8_t* data, std::uint64_t size)
{
    // Only the ISP's default packing (5 bytes a pixel) is recognised; the others are forced
    // with --format interleaved --packing, their sizes being ambiguous among themselves.
    return data && !fittingSizes(size, InterleavedPacking{}.bytesPerPixel()).empty();
}

std::unique_ptr<Recording> openInterleaved(const std::string& path, const OpenOptions& options)
{
    return std::make_unique<InterleavedRecording>(path, options);
}

} // namespace detail

void writeInterleavedDump(const std::string& path, const std::vector<InterleavedFrame>& frames,
                          const InterleavedPacking& packing, int abShiftPx)
{
    if (frames.empty() || frames[0].depth.empty())
        throwUsageError("an interleaved dump needs at least one frame with depth");
    const int w = frames[0].depth.cols, h = frames[0].depth.rows, bpp = packing.bytesPerPixel();
    const int shift = ((abShiftPx % w) + w) % w;
    QByteArray bytes(qsizetype(std::size_t(w) * h * bpp * frames.size()), '\0');
    std::uint8_t* out = reinterpret_cast<std::uint8_t*>(bytes.data());
    for (const InterleavedFrame& fr : frames) {
        cv::Mat depth, conf, ab;
        fr.depth.convertTo(depth, CV_16U);
        if (!fr.confidence.empty())
            fr.confidence.convertTo(conf, CV_16U);
        if (!fr.ab.empty())
            fr.ab.convertTo(ab, CV_16U);
        for (const cv::Mat* m : {&depth, &conf, &ab})
            if (!m->empty() && (m->cols != w || m->rows != h))
                throwUsageError("interleaved dump: every plane must be " + std::to_string(w) + "x" + std::to_string(h));
        for (int v = 0; v < h; ++v)
            for (int u = 0; u < w; ++u, out += bpp) {
                const std::uint16_t d = depth.at<std::uint16_t>(v, u);
                const std::uint16_t c = conf.empty() ? 0 : conf.at<std::uint16_t>(v, u);
                // The stored AB at u is the true AB at u - shift (the reader undoes it).
                const int from = u >= shift ? u - shift : u + w - shift;
                const std::uint16_t a = ab.empty() ? 0 : ab.at<std::uint16_t>(v, from);
                int next = 2;
                if (packing.depthBits == 12) {
                    out[0] = std::uint8_t(d & 0xff);
                    out[1] = std::uint8_t(((d >> 8) & 0x0f) | ((c & 0x0f) << 4));
                } else {
                    out[0] = std::uint8_t(d & 0xff);
                    out[1] = std::uint8_t(d >> 8);
                    if (packing.confidenceBits == 8)
                        out[next++] = std::uint8_t(std::min<int>(c, 255));
                }
                if (packing.abBits == 16) {
                    out[next] = std::uint8_t(a & 0xff);
                    out[next + 1] = std::uint8_t(a >> 8);
                } else if (packing.abBits == 8) {
                    out[next] = std::uint8_t(std::min<int>(a, 255));
                }
            }
    }
    writeFileAtomically(path, bytes);
}

} // namespace tofmpi
