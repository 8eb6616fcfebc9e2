// Speed of the readers of current ADI and ROS recordings on 1,000-frame 1024x1024 files made in
// the run (in $TMPDIR, removed at the end): opening and indexing, reading any frame, against
// reading the whole file once (the baseline, in the same run).
//   bench_readers [--benchmark_filter=...]
// The ROS 1 bag, the rosbag2 .db3 and the MCAP file (2.1 GB of depth images each) are written
// whole. The .adcam and ROS .bin files
// (depth + AB, 4.2 GB each) are written sparse: its records are all there, their
// payloads are holes but for the first frames, so writing it costs seconds and no disk; a frame
// read from a hole costs what a frame in the page cache costs.

#include "common/memory.h"
#include "io/adcam.h"
#include "io/mcap.h"
#include "io/recording.h"
#include "io/ros_bin.h"
#include "io/ros_messages.h"
#include "support/ros1_bag_writer.h"
#include "support/ros2_db3_writer.h"

#include <QDir>

#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include <cstdio>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace tofmpi;

namespace {

constexpr int kFrames = 1000, kSide = 1024;

std::vector<std::string>& madeFiles()
{
    static std::vector<std::string> files;
    return files;
}

/// Depth and AB of a 1024x1024 frame with content (a ramp), as the first frames hold.
cv::Mat rampDepth(int k)
{
    cv::Mat d(kSide, kSide, CV_16UC1);
    for (int v = 0; v < kSide; ++v)
        for (int u = 0; u < kSide; ++u)
            d.at<std::uint16_t>(v, u) = std::uint16_t(900 + v + u / 4 + k);
    return d;
}

void openAndIndex(benchmark::State& state, const std::string& path)
{
    for (auto _ : state) {
        auto rec = openRecording(path);
        if (rec->frameCount() != kFrames)
            state.SkipWithError("wrong frame count");
        benchmark::DoNotOptimize(rec);
    }
}

void readRandomFrames(benchmark::State& state, const std::string& path)
{
    auto rec = openRecording(path);
    std::uint32_t x = 12345;
    for (auto _ : state) {
        x = x * 1103515245u + 12345u;
        Frame f = rec->readFrame(int((x >> 8) % kFrames));
        benchmark::DoNotOptimize(f.depth.data);
    }
}

const std::string& adcamFile()
{
    static const std::string path = [] {
        const std::string p = QDir::temp().filePath("tofmpi_bench_1000x1024.adcam").toStdString();
        AdcamHeader h;
        h.width = h.height = kSide;
        h.frameContent = {"depth", "ab", "metadata"};
        h.metadataInAb = 1;
        h.dealias.intrinsics[0] = h.dealias.intrinsics[1] = 505.f;
        h.dealias.intrinsics[2] = h.dealias.intrinsics[3] = 512.f;
        const std::vector<std::uint8_t> header = serializeAdcamHeader(h);
        std::FILE* f = std::fopen(p.c_str(), "wb");
        const std::uint32_t tag = kAdcamTag, hsz = std::uint32_t(header.size());
        const std::uint32_t payload = std::uint32_t(kSide) * kSide * 4;
        std::fwrite(&tag, 4, 1, f);
        std::fwrite(&hsz, 4, 1, f);
        std::fwrite(header.data(), 1, header.size(), f);
        const cv::Mat ab(kSide, kSide, CV_16UC1, cv::Scalar(300));
        for (int k = 0; k < kFrames; ++k) {
            std::fwrite(&tag, 4, 1, f);
            std::fwrite(&payload, 4, 1, f);
            if (k < 4) {
                const cv::Mat d = rampDepth(k);
                std::fwrite(d.data, 1, d.total() * 2, f);
                std::fwrite(ab.data, 1, ab.total() * 2, f);
            } else {
                std::fseek(f, long(payload), SEEK_CUR); // a hole
            }
        }
        std::fclose(f);
        // The file ends with the last frame's hole: extend it so the last record is whole.
        if (::truncate(p.c_str(), off_t(8 + hsz) + off_t(kFrames) * off_t(8 + payload)) != 0)
            std::perror("truncate");
        madeFiles().push_back(p);
        return p;
    }();
    return path;
}

void BM_AdcamOpenAndIndex(benchmark::State& state) { openAndIndex(state, adcamFile()); }
BENCHMARK(BM_AdcamOpenAndIndex)->Unit(benchmark::kMillisecond);

void BM_AdcamReadRandomFrame(benchmark::State& state) { readRandomFrames(state, adcamFile()); }
BENCHMARK(BM_AdcamReadRandomFrame)->Unit(benchmark::kMillisecond);

const std::string& rosBinFile()
{
    static const std::string path = [] {
        const std::string p = QDir::temp().filePath("tofmpi_bench_1000x1024_ros.bin").toStdString();
        RosBinHeader h;
        h.width = h.height = kSide;
        h.totalFrames = kFrames;
        h.K = {505, 0, 512, 0, 505, 512, 0, 0, 1};
        h.D = {-0.1, 0.01, 0, 0, 0, 0, 0, 0};
        const std::vector<std::uint8_t> header = rosBinHeaderBytes(h);
        std::FILE* f = std::fopen(p.c_str(), "wb");
        std::fwrite(header.data(), 1, header.size(), f);
        const std::size_t plane = std::size_t(kSide) * kSide * 2;
        const cv::Mat ab(kSide, kSide, CV_16UC1, cv::Scalar(300));
        for (int k = 0; k < kFrames; ++k) {
            const std::int64_t t = 1000000000LL + k;
            if (k < 4) {
                const cv::Mat d = rampDepth(k);
                std::fwrite(&t, 8, 1, f);
                std::fwrite(d.data, 1, plane, f);
                std::fwrite(&t, 8, 1, f);
                std::fwrite(ab.data, 1, plane, f);
            } else { // the stamps written (a pair must agree), the planes holes
                std::fwrite(&t, 8, 1, f);
                std::fseek(f, long(plane), SEEK_CUR);
                std::fwrite(&t, 8, 1, f);
                std::fseek(f, long(plane), SEEK_CUR);
            }
        }
        std::fclose(f);
        if (::truncate(p.c_str(), off_t(header.size()) + off_t(kFrames) * off_t(2 * (8 + plane))) != 0)
            std::perror("truncate");
        madeFiles().push_back(p);
        return p;
    }();
    return path;
}

void BM_RosBinOpenAndIndex(benchmark::State& state) { openAndIndex(state, rosBinFile()); }
BENCHMARK(BM_RosBinOpenAndIndex)->Unit(benchmark::kMillisecond);

void BM_RosBinReadRandomFrame(benchmark::State& state) { readRandomFrames(state, rosBinFile()); }
BENCHMARK(BM_RosBinReadRandomFrame)->Unit(benchmark::kMillisecond);

/// The messages of the bag, .db3 and .mcap files: 0 the CameraInfo, k > 0 depth image k - 1
/// (1024x1024 16UC1, 2 MB), in ROS 1 or CDR serialization.
test::Ros2Message cameraMessage(int k, RosEncoding enc = RosEncoding::Cdr)
{
    if (k == 0) {
        RosCameraInfo ci;
        ci.width = ci.height = kSide;
        ci.distortionModel = "rational_polynomial";
        ci.D = {-0.1, 0.01, 0, 0, 0, 0, 0, 0};
        ci.K = {505, 0, 512, 0, 505, 512, 0, 0, 1};
        return {"/cam1/camera_info", 1000000000LL, encodeRosCameraInfo(ci, enc)};
    }
    static const cv::Mat d = rampDepth(0);
    const std::int64_t t = 1000000000LL + std::int64_t(k - 1) * 33333333;
    return {"/cam1/depth_image", t, test::imageMessage(d, "16UC1", t, enc)};
}

/// The messages on the ADTF31xx driver's topics, uncompressed: a 2.1 GB bag written through
/// librosbag (the bag format has no holes).
const std::string& bagFile()
{
    static const std::string path = [] {
        const std::string p = QDir::temp().filePath("tofmpi_bench_1000x1024.bag").toStdString();
        test::Ros1BagWriter w(p);
        for (int k = 0; k <= kFrames; ++k) {
            const test::Ros2Message m = cameraMessage(k, RosEncoding::Ros1);
            w.write(m.topic, k == 0 ? "sensor_msgs/CameraInfo" : "sensor_msgs/Image", m.timeNs, m.data);
        }
        w.close();
        madeFiles().push_back(p);
        return p;
    }();
    return path;
}

void BM_BagOpenAndIndex(benchmark::State& state) { openAndIndex(state, bagFile()); }
BENCHMARK(BM_BagOpenAndIndex)->Unit(benchmark::kMillisecond);

void BM_BagReadRandomFrame(benchmark::State& state) { readRandomFrames(state, bagFile()); }
BENCHMARK(BM_BagReadRandomFrame)->Unit(benchmark::kMillisecond);

const std::string& db3File()
{
    static const std::string path = [] {
        const std::string p = QDir::temp().filePath("tofmpi_bench_1000x1024.db3").toStdString();
        std::vector<test::Ros2Message> all;
        for (int k = 0; k <= kFrames; ++k)
            all.push_back(cameraMessage(k));
        test::writeRos2Db3(p, all);
        madeFiles().push_back(p);
        return p;
    }();
    return path;
}

const std::string& mcapFile()
{
    static const std::string path = [] {
        const std::string p = QDir::temp().filePath("tofmpi_bench_1000x1024.mcap").toStdString();
        McapWriter w(p, McapCompression::None, 4 << 20);
        const std::uint16_t info = w.addChannel("/cam1/camera_info", "sensor_msgs/msg/CameraInfo");
        const std::uint16_t depth = w.addChannel("/cam1/depth_image", "sensor_msgs/msg/Image");
        for (int k = 0; k <= kFrames; ++k) { // one message at a time: the file is 2 GB
            const test::Ros2Message m = cameraMessage(k);
            w.write(k == 0 ? info : depth, std::uint64_t(m.timeNs), m.data);
        }
        w.close();
        madeFiles().push_back(p);
        return p;
    }();
    return path;
}

void BM_Db3OpenAndIndex(benchmark::State& state) { openAndIndex(state, db3File()); }
BENCHMARK(BM_Db3OpenAndIndex)->Unit(benchmark::kMillisecond);
void BM_Db3ReadRandomFrame(benchmark::State& state) { readRandomFrames(state, db3File()); }
BENCHMARK(BM_Db3ReadRandomFrame)->Unit(benchmark::kMillisecond);
void BM_McapOpenAndIndex(benchmark::State& state) { openAndIndex(state, mcapFile()); }
BENCHMARK(BM_McapOpenAndIndex)->Unit(benchmark::kMillisecond);
void BM_McapReadRandomFrame(benchmark::State& state) { readRandomFrames(state, mcapFile()); }
BENCHMARK(BM_McapReadRandomFrame)->Unit(benchmark::kMillisecond);

/// Baseline: every byte of the file read once, through a memory map (one touch a page).
void readWholeFile(benchmark::State& state, const std::string& path)
{
    for (auto _ : state) {
        const int fd = ::open(path.c_str(), O_RDONLY);
        struct stat st {};
        ::fstat(fd, &st);
        const auto* p = static_cast<const volatile std::uint8_t*>(
            ::mmap(nullptr, std::size_t(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0));
        std::uint64_t sum = 0;
        for (off_t i = 0; i < st.st_size; i += 4096)
            sum += p[i];
        benchmark::DoNotOptimize(sum);
        ::munmap(const_cast<std::uint8_t*>(p), std::size_t(st.st_size));
        ::close(fd);
    }
}

void BM_Baseline_AdcamReadWholeFile(benchmark::State& state)
{
    readWholeFile(state, adcamFile());
}
BENCHMARK(BM_Baseline_AdcamReadWholeFile)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_Baseline_BagReadWholeFile(benchmark::State& state)
{
    readWholeFile(state, bagFile());
}
BENCHMARK(BM_Baseline_BagReadWholeFile)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_Baseline_RosBinReadWholeFile(benchmark::State& state)
{
    readWholeFile(state, rosBinFile());
}
BENCHMARK(BM_Baseline_RosBinReadWholeFile)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_Baseline_Db3ReadWholeFile(benchmark::State& state)
{
    readWholeFile(state, db3File());
}
BENCHMARK(BM_Baseline_Db3ReadWholeFile)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_Baseline_McapReadWholeFile(benchmark::State& state)
{
    readWholeFile(state, mcapFile());
}
BENCHMARK(BM_Baseline_McapReadWholeFile)->Unit(benchmark::kMillisecond)->Iterations(2);

} // namespace

int main(int argc, char** argv)
{
    keepFreedFrameBuffers(); // as the tools do
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    for (const auto& f : madeFiles())
        std::remove(f.c_str());
    return 0;
}
