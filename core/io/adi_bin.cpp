#include "io/adi_bin.h"

#include "common/error.h"
#include "io/readers.h"

#include <opencv2/core.hpp>

#include <cstring>
#include <sstream>

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "readers assume a little-endian host");

namespace tofmpi {

std::uint64_t AdiBinMetadata::frameBytes() const
{
    const std::uint64_t px = std::uint64_t(width) * height;
    return kSize + px * ((bitsInDepth ? 2 : 0) + (bitsInAb ? 2 : 0) + (bitsInConfidence ? 4 : 0) +
                         (xyzEnabled ? 6 : 0));
}

std::string AdiBinMetadata::problem() const
{
    std::ostringstream os;
    if (width == 0 || height == 0 || width > 8192 || height > 8192)
        os << "implausible size " << width << "x" << height;
    else if (bitsInDepth > 16 || bitsInAb > 16 || bitsInConfidence > 16)
        os << "implausible bit depths (depth " << int(bitsInDepth) << ", AB " << int(bitsInAb)
           << ", confidence " << int(bitsInConfidence) << ")";
    else if (xyzEnabled > 1)
        os << "xyzEnabled flag is " << int(xyzEnabled) << " (expected 0 or 1)";
    else if (!bitsInDepth && !bitsInAb && !bitsInConfidence && !xyzEnabled)
        os << "metadata announces no plane at all";
    return os.str();
}

AdiBinMetadata AdiBinMetadata::parse(const std::uint8_t* b)
{
    AdiBinMetadata m;
    m.width = loadU16(b + 0);
    m.height = loadU16(b + 2);
    m.outputConfiguration = b[4];
    m.bitsInDepth = b[5];
    m.bitsInAb = b[6];
    m.bitsInConfidence = b[7];
    m.invalidPhaseValue = loadU16(b + 8);
    m.frequencyIndex = b[10];
    m.abFrequencyIndex = b[11];
    m.frameNumber = loadU32(b + 12);
    m.imagerMode = b[16];
    m.numberOfPhases = b[17];
    m.numberOfFrequencies = b[18];
    m.xyzEnabled = b[19];
    m.elapsedTimeFractional = loadU32(b + 20);
    m.elapsedTimeSeconds = loadU32(b + 24);
    m.sensorTemperature = loadI32(b + 28);
    m.laserTemperature = loadI32(b + 32);
    return m;
}

void AdiBinMetadata::serialize(std::uint8_t* b) const
{
    std::memset(b, 0, kSize);
    std::memcpy(b + 0, &width, 2);
    std::memcpy(b + 2, &height, 2);
    b[4] = outputConfiguration;
    b[5] = bitsInDepth;
    b[6] = bitsInAb;
    b[7] = bitsInConfidence;
    std::memcpy(b + 8, &invalidPhaseValue, 2);
    b[10] = frequencyIndex;
    b[11] = abFrequencyIndex;
    std::memcpy(b + 12, &frameNumber, 4);
    b[16] = imagerMode;
    b[17] = numberOfPhases;
    b[18] = numberOfFrequencies;
    b[19] = xyzEnabled;
    std::memcpy(b + 20, &elapsedTimeFractional, 4);
    std::memcpy(b + 24, &elapsedTimeSeconds, 4);
    std::memcpy(b + 28, &sensorTemperature, 4);
    std::memcpy(b + 32, &laserTemperature, 4);
}

void AdiBinMetadata::fillFrameMeta(FrameMeta& meta) const
{
    meta.frameNumber = frameNumber;
    meta.timestampS = elapsedTimeSeconds + elapsedTimeFractional / 4294967296.0;
    meta.hasTemperatures = true;
    meta.sensorTemperatureC = sensorTemperature;
    meta.laserTemperatureC = laserTemperature;
    meta.imagerMode = imagerMode;
}

namespace detail {

namespace {

struct IndexEntry {
    std::uint64_t offset;
    AdiBinMetadata meta;
};

class AdiBinRecording final : public Recording {
public:
    AdiBinRecording(const std::string& path, const OpenOptions& options) : file_(path)
    {
        info_.path = path;
        info_.format = Format::AdiBin;
        info_.formatDetail = "ToF SDK v5-v6 .bin (128-byte metadata per frame)";
        info_.bytes = file_.size();
        if (file_.size() == 0)
            throwInputError(path, "file is empty");
        buildIndex();
        const AdiBinMetadata& m0 = index_.front().meta;
        info_.frames = int(index_.size());
        info_.width = m0.width;
        info_.height = m0.height;
        if (m0.bitsInDepth)
            info_.planes.push_back("depth");
        if (m0.bitsInAb)
            info_.planes.push_back("ab");
        if (m0.bitsInConfidence)
            info_.planes.push_back("confidence");
        if (m0.xyzEnabled)
            info_.planes.push_back("xyz");
        info_.header["imager_mode"] = std::to_string(m0.imagerMode);
        info_.header["output_configuration"] = std::to_string(m0.outputConfiguration);
        info_.header["bits_depth_ab_confidence"] = std::to_string(m0.bitsInDepth) + "/" +
                                                   std::to_string(m0.bitsInAb) + "/" +
                                                   std::to_string(m0.bitsInConfidence);
        info_.header["frequencies"] = std::to_string(m0.numberOfFrequencies);
        info_.header["phases"] = std::to_string(m0.numberOfPhases);
        info_.header["frame_bytes"] = std::to_string(m0.frameBytes());
        // ADSD3500 depth is radial; the format stores no intrinsics.
        resolveCamera(options, std::nullopt, DepthKind::Radial);
        if (m0.xyzEnabled)
            refineCameraFromFrame(readFrameImpl(0), options);
    }

protected:
    Frame readFrameImpl(int index) const override
    {
        const IndexEntry& e = index_[std::size_t(index)];
        const AdiBinMetadata& m = e.meta;
        const int w = m.width, h = m.height;
        const std::size_t px = std::size_t(w) * h;
        const std::uint8_t* p = file_.data() + e.offset + AdiBinMetadata::kSize;
        Frame f;
        if (m.bitsInDepth) {
            cv::Mat raw(h, w, CV_16UC1);
            std::memcpy(raw.data, p, px * 2);
            raw.convertTo(f.depth, CV_32F);
            p += px * 2;
        } else {
            f.depth = cv::Mat::zeros(h, w, CV_32FC1);
        }
        if (m.bitsInAb) {
            f.ab.create(h, w, CV_16UC1);
            std::memcpy(f.ab.data, p, px * 2);
            p += px * 2;
        }
        if (m.bitsInConfidence) {
            f.confidence.create(h, w, CV_32FC1);
            std::memcpy(f.confidence.data, p, px * 4);
            p += px * 4;
        }
        if (m.xyzEnabled) {
            f.xyz.create(h, w, CV_16SC3);
            std::memcpy(f.xyz.data, p, px * 6);
        }
        m.fillFrameMeta(f.meta);
        f.meta.byteOffset = e.offset;
        f.meta.sourceFile = info_.path;
        f.camera = cameraFor(w, h);
        return f;
    }

private:
    void buildIndex()
    {
        const std::uint64_t size = file_.size();
        std::uint64_t offset = 0;
        int k = 0;
        bool sizeChanged = false;
        while (offset < size) {
            const std::uint64_t left = size - offset;
            std::string problem;
            if (left < AdiBinMetadata::kSize) {
                problem = "only " + std::to_string(left) + " bytes left, the metadata needs 128";
            } else {
                const AdiBinMetadata m = AdiBinMetadata::parse(file_.data() + offset);
                problem = m.problem();
                if (!problem.empty())
                    problem = "invalid metadata: " + problem;
                else if (m.frameBytes() > left)
                    problem = "truncated: the frame needs " + std::to_string(m.frameBytes()) +
                              " bytes, " + std::to_string(left) + " are left";
                if (problem.empty()) {
                    if (!index_.empty() && (m.width != index_.front().meta.width ||
                                            m.height != index_.front().meta.height))
                        sizeChanged = true;
                    index_.push_back({offset, m});
                    offset += m.frameBytes();
                    ++k;
                    continue;
                }
            }
            const std::string where = frameContext(info_.path, k, offset);
            if (index_.empty())
                throw Error(ErrorCode::InvalidInput, where + ": " + problem +
                                                         " (not a readable ToF SDK .bin)");
            info_.warnings.push_back(where + ": " + problem + "; opened the " +
                                     std::to_string(index_.size()) + " whole frames before it");
            break;
        }
        if (sizeChanged)
            info_.warnings.push_back("frame sizes change within the recording; each frame "
                                     "keeps its own size");
    }

    MappedFile file_;
    std::vector<IndexEntry> index_;
};

} // namespace

bool probeAdiBin(const std::uint8_t* d, std::uint64_t size)
{
    if (size < AdiBinMetadata::kSize)
        return false;
    const AdiBinMetadata m = AdiBinMetadata::parse(d);
    if (!m.problem().empty())
        return false;
    const auto isBits = [](std::uint8_t b) { return b == 0 || (b >= 8 && b <= 16); };
    if (!isBits(m.bitsInDepth) || !isBits(m.bitsInAb) || !isBits(m.bitsInConfidence))
        return false;
    if (size >= m.frameBytes() + AdiBinMetadata::kSize) {
        const AdiBinMetadata n = AdiBinMetadata::parse(d + m.frameBytes());
        if (n.width != m.width || n.height != m.height || !n.problem().empty())
            return false;
    }
    return true;
}

std::unique_ptr<Recording> openAdiBin(const std::string& path, const OpenOptions& options)
{
    return std::make_unique<AdiBinRecording>(path, options);
}

} // namespace detail
} // namespace tofmpi
