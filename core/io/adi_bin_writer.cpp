#include "io/adi_bin_writer.h"

#include "common/error.h"
#include "common/files.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace tofmpi {

AdiBinWriter::AdiBinWriter(const std::string& path)
    : path_(path), tmp_(path + ".part" + std::to_string(::getpid()))
{
    file_ = std::fopen(tmp_.c_str(), "wb");
    if (!file_)
        throwOutputError(path, std::string("cannot create: ") + std::strerror(errno));
}

AdiBinWriter::~AdiBinWriter()
{
    if (file_) {
        std::fclose(file_);
        std::remove(tmp_.c_str());
    }
}

void AdiBinWriter::writeBytes(const void* data, std::size_t n)
{
    if (std::fwrite(data, 1, n, file_) != n)
        throwOutputError(path_, std::string("write failed: ") + std::strerror(errno));
}

void AdiBinWriter::writeFrame(AdiBinMetadata meta, const cv::Mat& depth, const cv::Mat& ab,
                              const cv::Mat& confidence, const cv::Mat& xyz)
{
    if (!file_)
        throwOutputError(path_, "writer already finished");
    const cv::Mat* planes[] = {&depth, &ab, &confidence, &xyz};
    const int types[] = {CV_16UC1, CV_16UC1, CV_32FC1, CV_16SC3};
    cv::Size size;
    for (int i = 0; i < 4; ++i) {
        if (planes[i]->empty())
            continue;
        if (planes[i]->type() != types[i] || !planes[i]->isContinuous())
            throwOutputError(path_, "internal: plane " + std::to_string(i) + " has the wrong type");
        if (size.area() == 0)
            size = planes[i]->size();
        else if (planes[i]->size() != size)
            throwOutputError(path_, "internal: planes of different sizes");
    }
    if (size.area() == 0 || size.width > 65535 || size.height > 65535)
        throwOutputError(path_, "internal: frame without planes or too large");
    meta.width = std::uint16_t(size.width);
    meta.height = std::uint16_t(size.height);
    meta.bitsInDepth = depth.empty() ? 0 : (meta.bitsInDepth ? meta.bitsInDepth : 16);
    meta.bitsInAb = ab.empty() ? 0 : (meta.bitsInAb ? meta.bitsInAb : 16);
    meta.bitsInConfidence = confidence.empty() ? 0 : (meta.bitsInConfidence ? meta.bitsInConfidence : 16);
    meta.xyzEnabled = xyz.empty() ? 0 : 1;
    std::uint8_t header[AdiBinMetadata::kSize];
    meta.serialize(header);
    writeBytes(header, sizeof header);
    for (const cv::Mat* p : planes)
        if (!p->empty())
            writeBytes(p->data, p->total() * p->elemSize());
    ++frames_;
}

void AdiBinWriter::finish()
{
    finishTemporaryFile(file_, tmp_, path_);
}

} // namespace tofmpi
