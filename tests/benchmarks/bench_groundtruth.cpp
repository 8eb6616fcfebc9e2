// Speed (and accuracy) of the ground-truth engine on four synthetic 640x480 frames, against the
// reference code's pipeline with PCL run in the same process:
//   bench_groundtruth [--benchmark_repetitions=5]
// and, without the pitch (the floor axis estimated from each frame), on ray-cast rooms of
// tests/support/scene.h at 640x480 (~300k points) and 1024x1024 (~1M points, the ADSD3100 /
// ADTF3175 megapixel mode): BM_GroundTruthAuto/W against BM_Baseline_ReferencePclScene/W (the
// reference pipeline, which cannot estimate the axis, told the true one) on the same frames, and
// the estimator alone (BM_FloorAxisEstimate/W).
// One thread: OpenCV's pool is limited to the calling thread. Accuracy (RMS of the ground-
// truth floor against the true floor, floor holes) is reported as benchmark counters.

#include "common/memory.h"
#include "groundtruth/floor_axis.h"
#include "groundtruth/groundtruth.h"
#include "support/scene.h"
#include "synth/synth.h"

#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include <map>


using namespace tofmpi;

namespace {

struct Scene {
    Frame frame;
    SynthFrame truth;
};

/// Four frames: pitch 16-22 deg, MPI 40-70 mm at the concave corners, 0.3 % noise.
const std::vector<Scene>& scenes()
{
    static const std::vector<Scene> s = [] {
        std::vector<Scene> out;
        const double pitch[4] = {16, 18, 20, 22}, mpi[4] = {40, 50, 60, 70};
        for (int k = 0; k < 4; ++k) {
            SynthParams p;
            p.frames = 1;
            p.pitchDeg = pitch[k];
            p.pitchSweepDeg = 0;
            p.yawSweepDeg = 0;
            p.mpiAmplitudeMm = mpi[k];
            p.seed = std::uint64_t(100 + k);
            Scene sc;
            sc.truth = renderSynthFrame(p, 0);
            sc.truth.depth.convertTo(sc.frame.depth, CV_32F);
            sc.frame.camera = p.camera();
            sc.frame.index = k;
            out.push_back(std::move(sc));
        }
        return out;
    }();
    return s;
}

GroundTruthParams params(bool reference)
{
    GroundTruthParams p = groundTruthPreset("paper");
    p.looseThresholdM = 0.10;
    p.tightThresholdM = 0.013;
    p.axis = axisFromPitch(20);
    p.axisSource = AxisSource::User; // the rig's pitch, told
    if (reference) { // the reference code's pipeline, same thresholds
        p.mode = GtMode::Reference;
        p.tightOnLooseInliers = false;
        p.projection = ProjectionMode::OrthogonalTruncating;
        p.maxIterations = 1000;
        p.probability = 0.99;
    }
    return p;
}

void run(benchmark::State& state, bool reference)
{
    const Scene& sc = scenes()[std::size_t(state.range(0))];
    const GroundTruthParams p = params(reference);
    GroundTruthResult r;
    for (auto _ : state) {
        r = computeGroundTruth(sc.frame, p);
        benchmark::DoNotOptimize(r.depth.data);
    }
    // Accuracy on the true floor pixels the method moved.
    double e2 = 0;
    std::size_t n = 0, floor = 0, holes = 0;
    for (int i = 0; i < int(sc.frame.depth.total()); ++i) {
        if (sc.truth.labels.at<std::uint16_t>(i) != LabelFloor || !(sc.frame.depth.at<float>(i) > 0))
            continue;
        ++floor;
        const std::uint16_t g = r.depth.at<std::uint16_t>(i);
        if (!g) {
            ++holes;
            continue;
        }
        if (r.floorMask.at<std::uint8_t>(i)) {
            const double e = g - sc.truth.trueDepthF.at<float>(i);
            e2 += e * e;
            ++n;
        }
    }
    state.counters["floor_rms_mm"] = n ? std::sqrt(e2 / double(n)) : 0;
    state.counters["floor_holes_pct"] = floor ? 100.0 * double(holes) / double(floor) : 0;
    state.counters["points"] = double(r.validPoints);
}

/// Two rooms per size, pitch 25 / 40 deg, roll 8 / -12 deg, a desk in the first, MPI 50 mm.
/// `level`: two rooms of a nearly level camera instead (pitch 0 / 6 deg, roll 10 / -6 deg, MPI
/// 60 mm), whose floor is held by the walls (refitted on all their points, and a second
/// refinement).
const std::vector<test::SceneFrame>& rooms(int width, bool level = false)
{
    static std::map<int, std::vector<test::SceneFrame>> cache;
    auto& v = cache[2 * width + int(level)];
    if (v.empty())
        for (int k = 0; k < 2; ++k) {
            test::SceneParams sp;
            sp.width = width;
            sp.height = width == 640 ? 480 : width;
            sp.pitchDeg = level ? (k ? 6 : 0) : (k ? 40 : 25);
            sp.rollDeg = level ? (k ? -6 : 10) : (k ? -12 : 8);
            sp.desks = k ? 0 : 1;
            if (level)
                sp.mpiAmplitudeMm = 60;
            sp.seed = std::uint64_t((level ? 310 : 300) + k);
            v.push_back(test::renderScene(sp));
        }
    return v;
}

Frame roomFrame(const test::SceneFrame& s)
{
    Frame f;
    f.index = 0;
    f.depth = s.depth;
    f.camera = s.camera;
    return f;
}

void runRooms(benchmark::State& state, bool reference, bool level = false)
{
    const auto& frames = rooms(int(state.range(0)), level);
    std::vector<Frame> in;
    for (const auto& s : frames)
        in.push_back(roomFrame(s));
    GroundTruthParams p = params(reference);
    std::vector<GroundTruthParams> per(in.size(), p);
    for (std::size_t k = 0; k < in.size(); ++k) {
        per[k].axisSource = reference ? AxisSource::User : AxisSource::Auto;
        per[k].axis = frames[k].floorNormal;
    }
    std::size_t k = 0;
    double pitchErr = 0;
    int walls = 0;
    for (auto _ : state) {
        const GroundTruthResult r = computeGroundTruth(in[k], per[k]);
        benchmark::DoNotOptimize(r.depth.data);
        walls = std::max(walls, r.axis.walls);
        double tp = 0, tr = 0;
        pitchRollOfAxis(frames[k].floorNormal, tp, tr);
        pitchErr = std::max(pitchErr, std::max(std::abs(r.axis.pitchDeg - tp), std::abs(r.axis.rollDeg - tr)));
        k = (k + 1) % in.size();
    }
    state.counters["points"] = double(cv::countNonZero(in[0].depth));
    if (!reference) {
        state.counters["axis_err_deg"] = pitchErr;
        state.counters["walls"] = walls;
    }
}

void BM_FloorAxisEstimate(benchmark::State& state)
{
    const auto& frames = rooms(int(state.range(0)));
    std::vector<PointSet> pts;
    for (const auto& s : frames)
        pts.push_back(PointSet::fromFrame(roomFrame(s)));
    std::size_t k = 0;
    for (auto _ : state) {
        const FloorEstimate e = estimateFloor(pts[k]);
        benchmark::DoNotOptimize(e.axis);
        k = (k + 1) % pts.size();
    }
}

void BM_GroundTruthAuto(benchmark::State& state) { runRooms(state, false); }
void BM_Baseline_ReferencePclScene(benchmark::State& state) { runRooms(state, true); }
void BM_GroundTruthAutoLevel(benchmark::State& state) { runRooms(state, false, true); }
void BM_Baseline_ReferencePclLevel(benchmark::State& state) { runRooms(state, true, true); }

BENCHMARK(BM_FloorAxisEstimate)->Arg(640)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GroundTruthAuto)->Arg(640)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Baseline_ReferencePclScene)->Arg(640)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GroundTruthAutoLevel)->Arg(640)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Baseline_ReferencePclLevel)->Arg(640)->Arg(1024)->Unit(benchmark::kMillisecond);

/// A physically simulated 640x480 room (floor 0.35, walls 0.7, pitch 18 deg): the physical
/// mode against the robust mode on the same frame (BM_PhysicalRoom/0 robust, /1 physical).
void BM_PhysicalRoom(benchmark::State& state)
{
    static const Frame frame = [] {
        SynthParams p;
        p.frames = 1;
        p.pitchDeg = 18;
        p.pitchSweepDeg = 0;
        p.yawSweepDeg = 0;
        p.mpiModel = MpiModel::Physical;
        p.seed = 31;
        const SynthFrame sf = renderSynthFrame(p, 0);
        Frame f;
        sf.depth.convertTo(f.depth, CV_32F);
        f.ab = sf.ab.clone();
        f.camera = p.camera();
        f.index = 0;
        return f;
    }();
    GroundTruthParams gp = groundTruthPreset("paper");
    gp.looseThresholdM = 0.10;
    gp.axis = axisFromPitch(18);
    gp.axisSource = AxisSource::User;
    gp.mode = state.range(0) == 1 ? GtMode::Physical : GtMode::Robust;
    for (auto _ : state) {
        const GroundTruthResult r = computeGroundTruth(frame, gp);
        benchmark::DoNotOptimize(r.depth.data);
    }
}
BENCHMARK(BM_PhysicalRoom)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

void BM_GroundTruthRobust(benchmark::State& state) { run(state, false); }
void BM_Baseline_ReferencePcl(benchmark::State& state) { run(state, true); }

BENCHMARK(BM_GroundTruthRobust)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Baseline_ReferencePcl)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv)
{
    cv::setNumThreads(1);
    keepFreedFrameBuffers(); // as the tools do
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
