#include "io/png_encode.h"

#include "common/error.h"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstring>

namespace tofmpi {

namespace {
struct Sink {
    QByteArray* bytes;
    bool failed = false;
};

void writeBytes(png_structp png, png_bytep data, png_size_t size)
{
    auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
    if (sink->failed)
        return;
    sink->bytes->append(reinterpret_cast<const char*>(data), qsizetype(size));
}

void flushNothing(png_structp) {}

void onError(png_structp png, png_const_charp message)
{
    auto* text = static_cast<char*>(png_get_error_ptr(png));
    std::strncpy(text, message ? message : "libpng error", 255);
    text[255] = 0;
    png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}

/// C-style on purpose: libpng reports errors by longjmp, so nothing between setjmp and the
/// return may need a destructor.
bool encodeRows(const cv::Mat& image, Sink* sink, char* error)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, onError, onWarning);
    if (!png) {
        std::strcpy(error, "cannot create the PNG writer");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        std::strcpy(error, "cannot create the PNG header");
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    const bool rgb = image.channels() == 3;
    png_set_write_fn(png, sink, writeBytes, flushNothing);
    png_set_IHDR(png, info, png_uint_32(image.cols), png_uint_32(image.rows), 16,
                 rgb ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE,
                 PNG_FILTER_TYPE_BASE);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    png_set_compression_level(png, 1);
    png_set_compression_strategy(png, rgb ? Z_FILTERED : Z_HUFFMAN_ONLY);
    png_write_info(png, info);
    png_set_swap(png); // little-endian samples; PNG stores 16-bit big-endian
    if (rgb)
        png_set_bgr(png); // OpenCV's channel order, as cv::imwrite / cv::imread use it
    for (int r = 0; r < image.rows; ++r)
        png_write_row(png, const_cast<png_bytep>(image.ptr<png_byte>(r)));
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return true;
}
} // namespace

QByteArray encodePng16(const cv::Mat& image, const std::string& file)
{
    if (image.empty() || (image.type() != CV_16UC1 && image.type() != CV_16UC3))
        throwOutputError(file, "PNG encoding needs a 16-bit one- or three-channel image");
    QByteArray bytes;
    bytes.reserve(qsizetype(image.total() * image.elemSize() / 2));
    Sink sink{&bytes};
    char error[256] = "";
    if (!encodeRows(image, &sink, error))
        throwOutputError(file, std::string("PNG encoding failed: ") + error);
    return bytes;
}

} // namespace tofmpi
