// Fuzz target of one recording reader (FUZZ_READER names it, see CMakeLists.txt): the input is
// the file; the reader opens it and reads up to 4 frames, whose pixels are all touched.
//   adi_bin, adcam, ros_bin, ros1_bag, ros2_bag (a .db3), mcap, aditof (the first byte picks A0, A0', A1a, A1b or the ToF viewer's .raw), fsf, raw (the first two bytes pick
//   the size and plane type), interleaved (three bytes pick the size, packing and AB shift),
//   png (a single PNG file), pcd, detect (format detection)

#include "fuzz_support.h"

#include "io/interleaved.h"
#include "io/recording.h"

#include <opencv2/core.hpp>

#include <cstring>

using namespace tofmpi;

namespace {
void touch(const Frame& f)
{
    volatile double sum = 0;
    for (const cv::Mat* m : {&f.depth, &f.ab, &f.confidence, &f.xyz, &f.points})
        if (!m->empty())
            sum = sum + cv::sum(*m)[0];
    (void)sum;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    OpenOptions o;
    const char* suffix = ".bin";
    const std::string reader = FUZZ_READER;
    if (reader == "adi_bin") {
        o.format = Format::AdiBin;
    } else if (reader == "ros1_bag") {
        o.format = Format::Ros1Bag;
        suffix = ".bag";
    } else if (reader == "ros2_bag") {
        o.format = Format::Ros2Bag;
        suffix = ".db3";
    } else if (reader == "mcap") {
        o.format = Format::Mcap;
        suffix = ".mcap";
    } else if (reader == "fsf") {
        o.format = Format::Fsf;
        suffix = ".fsf";
    } else if (reader == "ros_bin") {
        o.format = Format::RosBin;
    } else if (reader == "adcam") {
        o.format = Format::Adcam;
        suffix = ".adcam";
    } else if (reader == "aditof") {
        if (size < 1)
            return 0;
        const Format f[] = {Format::AditofA0, Format::AditofA0Depth, Format::AditofA1a, Format::AditofA1b,
                            Format::ViewerRaw};
        o.format = f[data[0] % 5];
        ++data;
        --size;
    } else if (reader == "raw") {
        if (size < 2)
            return 0;
        o.format = Format::RawPlane;
        o.width = 1 + data[0] % 64;
        o.height = 1 + data[1] % 64;
        const RawPlaneType t[] = {RawPlaneType::Depth, RawPlaneType::Ab, RawPlaneType::Confidence, RawPlaneType::Xyz};
        o.rawType = t[(data[0] >> 6) & 3];
        data += 2;
        size -= 2;
    } else if (reader == "interleaved") {
        if (size < 3)
            return 0;
        o.format = Format::Interleaved;
        o.width = 1 + data[0] % 64;
        o.height = 1 + data[1] % 64;
        const auto& packings = interleavedPackings();
        o.interleavedPacking = packings[(data[2] & 7) % packings.size()].name();
        o.abShiftPx = ((data[2] >> 3) & 15) == 15 ? -1 : (data[2] >> 3) & 15;
        if (data[2] & 0x80) // the size from the file
            o.width = o.height = 0;
        data += 3;
        size -= 3;
    } else if (reader == "png") {
        o.format = Format::PngFolder;
        suffix = ".png";
    } else if (reader == "pcd") {
        o.format = Format::Pcd;
        suffix = ".pcd";
    }
    const std::string path = fuzz::scratchFile(data, size, suffix);
    fuzz::onlyErrors([&] {
        const auto rec = openRecording(path, o);
        for (int i = 0; i < rec->frameCount() && i < 4; ++i)
            touch(rec->readFrame(i));
        if (rec->frameCount() > 4)
            touch(rec->readFrame(rec->frameCount() - 1));
    });
    return 0;
}
