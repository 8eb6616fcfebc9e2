// `.adcam` recordings: the records are scanned at open time (8 bytes read per record from the
// memory-mapped file, never a frame), since the header's frame count stays 0 when recording was
// not stopped. Frame payloads: depth u16 @0, AB u16 @W*H*2, confidence @W*H*4, each read when the
// header lists it and the record holds it (older SDKs wrote half the buffer, network recordings a
// fixed W*H*8). Layout: ../shared/reference/adi-formats-current.md, section 1.

#include "io/adcam.h"

#include "common/error.h"
#include "common/files.h"
#include "io/readers.h"

#include <opencv2/core.hpp>

#include <cmath>
#include <cstring>
#include <sstream>

namespace tofmpi {

namespace detail {

namespace {

struct Record {
    std::uint64_t offset; ///< of the payload
    std::uint32_t size;
};

/// Whether float32 confidence is plausible: finite, non-negative, not tiny (u16 pairs read as
/// floats are mostly denormal or tiny), on a sample.
bool confidenceLooksFloat(const std::uint8_t* conf, std::size_t pixels)
{
    std::size_t ok = 0, n = 0;
    const std::size_t step = std::max<std::size_t>(1, pixels / 4096);
    for (std::size_t i = 0; i < pixels; i += step, ++n) {
        const float v = loadF32(conf + 4 * i);
        ok += (v == 0.0f || (std::isfinite(v) && v >= 1e-6f && v <= 1e7f)) ? 1 : 0;
    }
    return n > 0 && ok >= n * 95 / 100;
}

class AdcamRecording final : public Recording {
public:
    AdcamRecording(const std::string& path, const OpenOptions& options) : file_(path)
    {
        info_.path = path;
        info_.format = Format::Adcam;
        info_.bytes = file_.size();
        const std::uint8_t* b = file_.data();
        const std::uint64_t size = file_.size();
        if (size < 8 || loadU32(b) != kAdcamTag)
            throwInputError(path, "not an .adcam recording: it does not start with the record tag FFFFFFFF");
        const std::uint32_t hsz = loadU32(b + 4);
        if (8 + std::uint64_t(hsz) > size)
            throwInputError(path, "truncated: the header record at byte offset 8 needs " + std::to_string(hsz) +
                                      " bytes, the file has " + std::to_string(size - 8));
        header_ = parseAdcamHeader(b + 8, hsz, path);
        scanRecords(8 + std::uint64_t(hsz));
        decideGeometry();
        describe();
        const CameraModel cam = adcamCamera(header_, width_, height_, rotated_);
        std::optional<CameraModel> headerCamera;
        if (cam.valid())
            headerCamera = cam;
        else
            info_.warnings.push_back(path + ": the header holds no usable intrinsics (fx " +
                                     std::to_string(header_.dealias.intrinsics[0]) + "); using a preset");
        resolveCamera(options, headerCamera, DepthKind::Radial);
        // A header camera keeps its own distortion (resolveCamera keeps what it was given).
    }

protected:
    Frame readFrameImpl(int index) const override
    {
        const Record& r = records_[std::size_t(index)];
        const std::size_t px = std::size_t(width_) * std::size_t(height_);
        const std::uint8_t* p = file_.data() + r.offset;
        if (r.size < px * 2) {
            std::ostringstream os;
            os << "record of " << r.size << " bytes; a " << width_ << "x" << height_ << " depth plane needs " << px * 2;
            throwInputError(frameContext(info_.path, index, r.offset - 8), os.str());
        }
        Frame f;
        cv::Mat raw(height_, width_, CV_16UC1);
        std::memcpy(raw.data, p, px * 2);
        raw.convertTo(f.depth, CV_32F);
        if (header_.has("ab") && r.size >= px * 4) {
            f.ab.create(height_, width_, CV_16UC1);
            std::memcpy(f.ab.data, p + px * 2, px * 2);
            if (header_.metadataInAb && px * 2 >= kAdcamAbMetadataBytes) {
                // The ADSD3500 frame header, where the SDK keeps it; its pixels are no image.
                AdiBinMetadata::parse(f.ab.data).fillFrameMeta(f.meta);
                std::memset(f.ab.data, 0, kAdcamAbMetadataBytes);
            }
        }
        if (header_.has("conf") && r.size >= px * 8) {
            const std::uint8_t* c = p + px * 4;
            f.confidence.create(height_, width_, CV_32FC1);
            float* out = f.confidence.ptr<float>(0);
            if (confidenceFloat_)
                std::memcpy(out, c, px * 4);
            else // u16 per pixel in the first half, as the open-source depth compute writes it
                for (std::size_t i = 0; i < px; ++i)
                    out[i] = float(loadU16(c + 2 * i));
        }
        if (f.meta.frameNumber == 0 && !header_.metadataInAb)
            f.meta.frameNumber = std::uint32_t(index);
        f.meta.byteOffset = r.offset - 8;
        f.meta.sourceFile = info_.path;
        f.camera = info_.camera;
        return f;
    }

private:
    void scanRecords(std::uint64_t at)
    {
        const std::uint8_t* b = file_.data();
        const std::uint64_t size = file_.size();
        // Damage after whole frames: those frames open, with a warning; before the first: an error.
        auto damaged = [&](int frame, std::uint64_t offset, const std::string& problem) {
            const std::string where = "frame " + std::to_string(frame) + " at byte offset " + std::to_string(offset);
            if (frame == 0)
                throwInputError(info_.path, where + ": " + problem);
            info_.warnings.push_back(info_.path + ": " + where + ": " + problem + "; the " + std::to_string(frame) +
                                     " frames before it are read");
        };
        while (at < size) {
            const int frame = int(records_.size());
            if (size - at < 8) {
                damaged(frame, at, std::to_string(size - at) + " trailing bytes are not a whole record header");
                break;
            }
            const std::uint32_t tag = loadU32(b + at), n = loadU32(b + at + 4);
            if (tag != kAdcamTag) {
                std::ostringstream os;
                os << "record tag " << std::hex << std::uppercase << tag << " is not FFFFFFFF";
                damaged(frame, at, os.str());
                break;
            }
            if (n > size - at - 8) {
                damaged(frame, at, "truncated record (" + std::to_string(n) + " bytes announced, " +
                                       std::to_string(size - at - 8) + " left)");
                break;
            }
            records_.push_back({at + 8, n});
            at += 8 + std::uint64_t(n);
            if (records_.size() >= (1u << 30))
                break;
        }
        if (records_.empty())
            throwInputError(info_.path, "the recording holds no frame (only its header record)");
    }

    /// The stored frame size, turned or not, and the confidence encoding.
    void decideGeometry()
    {
        width_ = int(header_.width);
        height_ = int(header_.height);
        rotated_ = header_.rotationEnabled != 0; // H2/H3: the stored size is already swapped
        const std::size_t px = std::size_t(width_) * std::size_t(height_);
        if (!header_.hasRotationField() && width_ != height_ && records_[0].size >= px * 2) {
            // H0/H1 files from 2026-03 on may hold frames turned without a flag, the header's
            // size unturned (ADTF3066): the image tells.
            const std::uint8_t* d = file_.data() + records_[0].offset;
            if (depthColumnRoughness(d, height_, width_, 2) < 0.5 * depthColumnRoughness(d, width_, height_, 2)) {
                std::swap(width_, height_);
                rotated_ = true;
                info_.warnings.push_back(info_.path + ": the frames are stored turned 90 deg (" + std::to_string(width_) +
                                         " wide), though the " + std::to_string(header_.size) +
                                         "-byte header has no rotation flag; detected from the image");
            }
        }
        std::ostringstream bad;
        int badCount = 0;
        for (std::size_t k = 0; k < records_.size(); ++k)
            if (records_[k].size < px * 2) {
                if (++badCount <= 3)
                    bad << (badCount > 1 ? ", " : "") << "frame " << k << " at byte offset " << records_[k].offset - 8
                        << " (" << records_[k].size << " bytes)";
            }
        if (badCount)
            info_.warnings.push_back(info_.path + ": " + std::to_string(badCount) + " records too small for a " +
                                     std::to_string(width_) + "x" + std::to_string(height_) + " depth plane (" +
                                     std::to_string(px * 2) + " bytes): " + bad.str() +
                                     (badCount > 3 ? ", ..." : "") + "; reading them fails");
        const std::uint32_t first = records_[0].size;
        if (header_.has("conf") && first >= px * 8)
            confidenceFloat_ = confidenceLooksFloat(file_.data() + records_[0].offset + px * 4, px);
        const std::uint64_t full = px * (2 + (header_.has("ab") ? 2 : 0) + (header_.has("conf") ? 4 : 0));
        if (first < full && first >= px * 2)
            info_.warnings.push_back(
                info_.path + ": frame records of " + std::to_string(first) + " bytes, " + std::to_string(full) +
                " for the planes the header lists: only " +
                (first >= px * 4 && header_.has("ab") ? std::string("depth and AB are") : std::string("depth is")) +
                " read (SDKs before 2025-11-27 wrote half of each frame)");
    }

    void describe()
    {
        const AdcamHeader& h = header_;
        info_.frames = int(records_.size());
        info_.width = width_;
        info_.height = height_;
        const char* variant = h.size == kAdcamHeaderH1 ? "664-byte header (H0/H1)"
                              : h.size == kAdcamHeaderH2 ? "668-byte header with rotationEnabled (H2)"
                                                         : "832-byte header with the RGBD calibration (H3)";
        info_.formatDetail = std::string(".adcam, ") + variant;
        const std::size_t px = std::size_t(width_) * std::size_t(height_);
        info_.planes = {"depth"};
        if (h.has("ab") && records_[0].size >= px * 4)
            info_.planes.push_back("ab");
        if (h.has("conf") && records_[0].size >= px * 8)
            info_.planes.push_back("confidence");
        std::string content;
        for (const auto& c : h.frameContent)
            content += (content.empty() ? "" : ",") + c;
        info_.header["header_bytes"] = std::to_string(h.size);
        info_.header["frame_content"] = content;
        info_.header["mode"] = std::to_string(h.modeNumber);
        info_.header["frame_rate"] = std::to_string(h.frameRate);
        info_.header["frequencies_phases"] =
            std::to_string(h.numberOfFrequencies) + "/" + std::to_string(h.numberOfPhases) +
            (h.size == kAdcamHeaderH1 ? " (a header before 2026-03-04 has the phases in the first field)" : "");
        info_.header["base_resolution"] =
            std::to_string(h.baseResolutionWidth) + "x" + std::to_string(h.baseResolutionHeight);
        info_.header["metadata_in_ab"] = h.metadataInAb ? "yes (the first 64 AB pixels are masked)" : "no";
        info_.header["rotation"] = !h.hasRotationField() ? (rotated_ ? "turned 90 deg (detected)" : "none (no flag in this header)")
                                   : rotated_             ? "turned 90 deg clockwise (rotationEnabled)"
                                                          : "none";
        if (h.has("conf") && records_[0].size >= px * 8)
            info_.header["confidence_encoding"] = confidenceFloat_ ? "float32" : "u16 in the first half";
        info_.header["frames_in_header"] = std::to_string(h.numberOfFrames);
        if (h.numberOfFrames == 0)
            info_.header["frames_in_header"] += " (recording was not stopped; frames counted by scanning)";
        else if (h.numberOfFrames != records_.size())
            info_.warnings.push_back(info_.path + ": the header says " + std::to_string(h.numberOfFrames) +
                                     " frames, the file holds " + std::to_string(records_.size()));
        if (h.size == kAdcamHeaderH3)
            info_.header["rgbd_calibration"] = h.rgbdCalibrationValid ? "valid" : "absent";
    }

    MappedFile file_;
    AdcamHeader header_;
    std::vector<Record> records_;
    int width_ = 0, height_ = 0;
    bool rotated_ = false, confidenceFloat_ = true;
};

} // namespace

int probeAdcam(const std::uint8_t* data, std::uint64_t size)
{
    if (!data || size < 16 || loadU32(data) != kAdcamTag)
        return 0;
    const std::uint32_t hsz = loadU32(data + 4);
    if (loadU32(data + 12) != 1 || hsz < 64 || hsz > 4096) // formatVersion 1, a header-sized record
        return 0;
    // A header size of its own: still an .adcam, which the reader refuses by name.
    return hsz == kAdcamHeaderH1 || hsz == kAdcamHeaderH2 || hsz == kAdcamHeaderH3 ? 100 : 60;
}

std::unique_ptr<Recording> openAdcam(const std::string& path, const OpenOptions& options)
{
    return std::make_unique<AdcamRecording>(path, options);
}

} // namespace detail

} // namespace tofmpi
