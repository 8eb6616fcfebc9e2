// Speed of opening and indexing recordings, reading frames, depth -> cloud, and rendering a
// synthetic frame (the physical multipath model against the heuristic one, 640x480, all cores).
//   bench_io [--benchmark_filter=...]   (the 1,000-frame recording is written to $TMPDIR once)

#include "geometry/cloud.h"
#include "geometry/presets.h"
#include "io/adi_bin_writer.h"
#include "io/recording.h"
#include "synth/synth.h"

#include <QDir>

#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include <cstdio>

using namespace tofmpi;

namespace {

/// A 1,000-frame 512x512 depth + AB recording (about 525 MB), written once per run.
const std::string& bigRecording()
{
    static const std::string path = [] {
        const std::string p = QDir::temp().filePath("tofmpi_bench_1000x512.bin").toStdString();
        SynthParams sp;
        sp.width = sp.height = 512;
        sp.frames = 1;
        const SynthFrame f = renderSynthFrame(sp, 0);
        AdiBinWriter w(p);
        for (int k = 0; k < 1000; ++k) {
            AdiBinMetadata m;
            m.frameNumber = std::uint32_t(k + 1);
            w.writeFrame(m, f.depth, f.ab);
        }
        w.finish();
        return p;
    }();
    return path;
}

void BM_OpenAndIndex1000Frames(benchmark::State& state)
{
    const std::string& path = bigRecording();
    OpenOptions o;
    o.cameraPreset = "adsd3500-512";
    for (auto _ : state) {
        auto rec = openRecording(path, o);
        if (rec->frameCount() != 1000)
            state.SkipWithError("wrong frame count");
        benchmark::DoNotOptimize(rec);
    }
}
BENCHMARK(BM_OpenAndIndex1000Frames)->Unit(benchmark::kMillisecond);

// Baseline for the index: what opening costs when every frame is read once (a reader without
// an index that scans the whole file).
void BM_Baseline_ReadAllFrames(benchmark::State& state)
{
    OpenOptions o;
    o.cameraPreset = "adsd3500-512";
    auto rec = openRecording(bigRecording(), o);
    for (auto _ : state)
        for (int k = 0; k < rec->frameCount(); ++k) {
            Frame f = rec->readFrame(k);
            benchmark::DoNotOptimize(f.depth.data);
        }
}
BENCHMARK(BM_Baseline_ReadAllFrames)->Unit(benchmark::kMillisecond)->Iterations(3);

// Baseline for a frame read: seek + fread of the same bytes with stdio, no decoding.
void BM_Baseline_FreadFrameBytes(benchmark::State& state)
{
    std::FILE* f = std::fopen(bigRecording().c_str(), "rb");
    const std::size_t frame = 128 + 512 * 512 * 4;
    std::vector<char> buf(frame);
    std::uint32_t x = 12345;
    for (auto _ : state) {
        x = x * 1103515245u + 12345u;
        std::fseek(f, long((x >> 8) % 1000) * long(frame), SEEK_SET);
        benchmark::DoNotOptimize(std::fread(buf.data(), 1, frame, f));
    }
    std::fclose(f);
}
BENCHMARK(BM_Baseline_FreadFrameBytes)->Unit(benchmark::kMillisecond);

void BM_ReadRandomFrame(benchmark::State& state)
{
    OpenOptions o;
    o.cameraPreset = "adsd3500-512";
    auto rec = openRecording(bigRecording(), o);
    std::uint32_t x = 12345;
    for (auto _ : state) {
        x = x * 1103515245u + 12345u;
        Frame f = rec->readFrame(int((x >> 8) % 1000));
        benchmark::DoNotOptimize(f.depth.data);
    }
}
BENCHMARK(BM_ReadRandomFrame)->Unit(benchmark::kMillisecond);

void BM_DepthToCloud640x480(benchmark::State& state)
{
    SynthParams sp;
    sp.frames = 1;
    const SynthFrame f = renderSynthFrame(sp, 0);
    cv::Mat depth;
    f.depth.convertTo(depth, CV_32F);
    CameraModel cam = sp.camera();
    cam.depthKind = state.range(0) ? DepthKind::Radial : DepthKind::Z;
    const auto rays = rayTableFor(cam);
    for (auto _ : state) {
        PointCloud c = depthToCloud(depth, *rays);
        benchmark::DoNotOptimize(c.points.data());
    }
}
BENCHMARK(BM_DepthToCloud640x480)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Baseline: the straightforward per-pixel back-projection (double precision, divisions and, for
// radial depth, a square root per pixel) without the cached ray table.
void BM_Baseline_DepthToCloudNaive(benchmark::State& state)
{
    SynthParams sp;
    sp.frames = 1;
    const SynthFrame f = renderSynthFrame(sp, 0);
    cv::Mat depth;
    f.depth.convertTo(depth, CV_32F);
    const CameraModel cam = sp.camera();
    const bool radial = state.range(0) != 0;
    std::vector<Eigen::Vector3f> out(std::size_t(depth.total()));
    for (auto _ : state) {
        for (int v = 0; v < depth.rows; ++v)
            for (int u = 0; u < depth.cols; ++u) {
                const double d = depth.at<float>(v, u) * 1e-3;
                const double x = (u - cam.K.cx) / cam.K.fx, y = (v - cam.K.cy) / cam.K.fy;
                const double z = radial ? d / std::sqrt(1 + x * x + y * y) : d;
                out[std::size_t(v) * depth.cols + u] =
                    d > 0 ? Eigen::Vector3f(float(x * z), float(y * z), float(z))
                          : Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
            }
        benchmark::DoNotOptimize(out.data());
    }
}
BENCHMARK(BM_Baseline_DepthToCloudNaive)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// A 640x480 synthetic frame: Arg 0 the heuristic MPI (the baseline), 1 the one-bounce physical
/// simulation (default grids).
void BM_SynthFrame640x480(benchmark::State& state)
{
    SynthParams sp;
    sp.frames = 1;
    sp.mpiModel = state.range(0) ? MpiModel::Physical : MpiModel::Heuristic;
    for (auto _ : state) {
        const SynthFrame f = renderSynthFrame(sp, 0);
        benchmark::DoNotOptimize(f.depth.data);
    }
}
BENCHMARK(BM_SynthFrame640x480)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

int main(int argc, char** argv)
{
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    std::remove(QDir::temp().filePath("tofmpi_bench_1000x512.bin").toStdString().c_str());
    return 0;
}
