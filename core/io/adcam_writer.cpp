// Writes `.adcam` recordings as libaditof's recorder does (header record, a record per frame, the
// frame count patched at byte 8 when the recording stops), under a temporary name.

#include "io/adcam.h"

#include "common/error.h"
#include "common/files.h"

#include <cerrno>
#include <cstring>
#include <unistd.h>

namespace tofmpi {

AdcamWriter::AdcamWriter(const std::string& path, const AdcamHeader& header)
    : path_(path), tmp_(path + ".part" + std::to_string(::getpid())), header_(header)
{
    file_ = std::fopen(tmp_.c_str(), "wb");
    if (!file_)
        throwOutputError(path, std::string("cannot create: ") + std::strerror(errno));
    header_.numberOfFrames = 0; // as the recorder: patched when the recording stops
    const std::vector<std::uint8_t> payload = serializeAdcamHeader(header_);
    const std::uint32_t tag = kAdcamTag, size = std::uint32_t(payload.size());
    put(&tag, 4);
    put(&size, 4);
    put(payload.data(), payload.size());
}

AdcamWriter::~AdcamWriter()
{
    if (file_) {
        std::fclose(file_);
        std::remove(tmp_.c_str());
    }
}

void AdcamWriter::put(const void* data, std::size_t n)
{
    if (!file_)
        throwOutputError(path_, "writer already finished");
    if (n && std::fwrite(data, 1, n, file_) != n)
        throwOutputError(path_, std::string("write failed: ") + std::strerror(errno));
}

void AdcamWriter::writeRecord(std::uint32_t tag, std::uint32_t size, const void* payload, std::size_t payloadBytes)
{
    put(&tag, 4);
    put(&size, 4);
    put(payload, payloadBytes);
}

void AdcamWriter::writeFrame(const cv::Mat& depth, const cv::Mat& ab, const cv::Mat& confidence,
                             const AdiBinMetadata& meta, std::size_t recordBytes)
{
    const int w = int(header_.width), h = int(header_.height);
    const std::size_t px = std::size_t(w) * std::size_t(h);
    // The planes are the header's size, or turned (older headers do not say so).
    auto check = [&](const cv::Mat& m, const char* what) {
        if (!m.empty() && (!((m.cols == w && m.rows == h) || (m.cols == h && m.rows == w)) || !m.isContinuous()))
            throwUsageError(std::string(".adcam writer: the ") + what + " plane is not " + std::to_string(w) + "x" +
                            std::to_string(h));
    };
    check(depth, "depth");
    check(ab, "AB");
    check(confidence, "confidence");
    if (depth.type() != CV_16UC1 || (!ab.empty() && ab.type() != CV_16UC1) ||
        (!confidence.empty() && confidence.type() != CV_32FC1 && confidence.type() != CV_16UC1))
        throwUsageError(".adcam writer: depth and AB are CV_16UC1, confidence CV_32FC1 or CV_16UC1");
    std::vector<std::uint8_t> payload(px * (2 + (header_.has("ab") ? 2 : 0) + (header_.has("conf") ? 4 : 0)), 0);
    std::memcpy(payload.data(), depth.data, px * 2);
    std::size_t at = px * 2;
    if (header_.has("ab")) {
        if (!ab.empty())
            std::memcpy(payload.data() + at, ab.data, px * 2);
        if (header_.metadataInAb && px * 2 >= kAdcamAbMetadataBytes) {
            std::uint8_t block[AdiBinMetadata::kSize];
            meta.serialize(block);
            std::memcpy(payload.data() + at, block, kAdcamAbMetadataBytes);
        }
        at += px * 2;
    }
    if (header_.has("conf") && !confidence.empty()) // float32, or u16 in the first half
        std::memcpy(payload.data() + at, confidence.data, confidence.total() * confidence.elemSize());
    if (recordBytes > 0)
        payload.resize(recordBytes, 0);
    writeRecord(kAdcamTag, std::uint32_t(payload.size()), payload.data(), payload.size());
    ++frames_;
}

void AdcamWriter::close(bool patchCount)
{
    if (!file_)
        return;
    bool ok = true;
    if (patchCount) // absolute offset 8: the header's numberOfFrames
        ok = std::fseek(file_, 8, SEEK_SET) == 0 && std::fwrite(&frames_, 4, 1, file_) == 1;
    if (!ok) {
        std::fclose(file_);
        file_ = nullptr;
        std::remove(tmp_.c_str());
        throwOutputError(path_, std::string("cannot patch the frame count: ") + std::strerror(errno));
    }
    finishTemporaryFile(file_, tmp_, path_);
}

void AdcamWriter::finish()
{
    close(true);
}

void AdcamWriter::abandon()
{
    close(false);
}

} // namespace tofmpi
