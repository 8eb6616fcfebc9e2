#include "io/cloud_files.h"

#include "common/error.h"
#include "common/files.h"
#include "io/png_encode.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstring>
#include <sstream>

namespace tofmpi {

void writePly(const std::string& file, const PointCloud& cloud)
{
    const std::size_t n = cloud.validCount();
    std::ostringstream hdr;
    hdr << "ply\nformat binary_little_endian 1.0\ncomment written by tofmpi, metres\n"
        << "element vertex " << n << "\nproperty float x\nproperty float y\nproperty float z\n"
        << "end_header\n";
    QByteArray bytes = QByteArray::fromStdString(hdr.str());
    qsizetype at = bytes.size();
    bytes.resize(at + qsizetype(n * 12));
    for (const auto& p : cloud.points)
        if (PointCloud::isValid(p)) {
            std::memcpy(bytes.data() + at, p.data(), 12);
            at += 12;
        }
    writeFileAtomically(file, bytes);
}

void writeNpy(const std::string& file, const cv::Mat& a)
{
    if (a.empty() || !a.isContinuous())
        throwOutputError(file, "internal: array is empty or not continuous");
    const char* descr = nullptr;
    switch (a.depth()) {
    case CV_16U: descr = "<u2"; break;
    case CV_16S: descr = "<i2"; break;
    case CV_32F: descr = "<f4"; break;
    default: throwOutputError(file, "internal: unsupported element type for .npy");
    }
    std::ostringstream dict;
    dict << "{'descr': '" << descr << "', 'fortran_order': False, 'shape': (" << a.rows << ", "
         << a.cols;
    if (a.channels() > 1)
        dict << ", " << a.channels();
    dict << "), }";
    std::string header = dict.str();
    // Magic (6) + version (2) + header length (2) + header, padded with spaces to 64 bytes,
    // ending in a newline.
    const std::size_t total = 10 + header.size() + 1;
    header.append((64 - total % 64) % 64, ' ');
    header.push_back('\n');
    QByteArray bytes("\x93NUMPY\x01\x00", 8);
    const std::uint16_t len = std::uint16_t(header.size());
    bytes.append(char(len & 0xff));
    bytes.append(char(len >> 8));
    bytes.append(header.data(), qsizetype(header.size()));
    bytes.append(reinterpret_cast<const char*>(a.data), qsizetype(a.total() * a.elemSize()));
    writeFileAtomically(file, bytes);
}

cv::Mat depthToU16(const cv::Mat& depthMm)
{
    if (depthMm.type() != CV_32FC1) {
        cv::Mat out;
        depthMm.convertTo(out, CV_16U);
        return out;
    }
    cv::Mat out(depthMm.size(), CV_16UC1);
    for (int y = 0; y < depthMm.rows; ++y) {
        const float* src = depthMm.ptr<float>(y);
        std::uint16_t* dst = out.ptr<std::uint16_t>(y);
        int x = 0;
#if defined(__SSE2__)
        // Eight at a time, the same values: truncation of d + 0.5 clamped to 65535, 0 where
        // d <= 0 or NaN (_mm_min_ps gives the bound for NaN, the mask then zeroes it); 0..65535
        // packed to 16 bits with signed saturation around an offset of 32768.
        const __m128 half = _mm_set1_ps(0.5f), top = _mm_set1_ps(65535.f), zero = _mm_setzero_ps();
        const __m128i offset = _mm_set1_epi32(32768), flip = _mm_set1_epi16(std::int16_t(-32768));
        for (; x + 8 <= depthMm.cols; x += 8) {
            const __m128 a = _mm_loadu_ps(src + x), b = _mm_loadu_ps(src + x + 4);
            const __m128i ia = _mm_and_si128(_mm_cvttps_epi32(_mm_min_ps(_mm_add_ps(a, half), top)),
                                             _mm_castps_si128(_mm_cmpgt_ps(a, zero)));
            const __m128i ib = _mm_and_si128(_mm_cvttps_epi32(_mm_min_ps(_mm_add_ps(b, half), top)),
                                             _mm_castps_si128(_mm_cmpgt_ps(b, zero)));
            const __m128i packed =
                _mm_xor_si128(_mm_packs_epi32(_mm_sub_epi32(ia, offset), _mm_sub_epi32(ib, offset)), flip);
            _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + x), packed);
        }
#endif
        for (; x < depthMm.cols; ++x) {
            const float d = src[x]; // nearest mm; NaN and <= 0 give 0, saturating at 65535
            dst[x] = d > 0 ? (d < 65534.5f ? std::uint16_t(d + 0.5f) : std::uint16_t(65535)) : 0;
        }
    }
    return out;
}

void writeDepthPng(const std::string& file, const cv::Mat& depthMm)
{
    const cv::Mat u16 = depthMm.type() == CV_16UC1 ? depthMm : depthToU16(depthMm);
    writeFileAtomically(file, encodePng16(u16, file));
}

} // namespace tofmpi
