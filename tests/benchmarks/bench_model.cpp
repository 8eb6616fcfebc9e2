// Inference speed of the FPN correction model on a 640x480 frame with 2 threads (inference
// mode), backbone 18 and 101: the C++ model alone, and interleaved with the same network on the
// same weights in eager PyTorch (Python, app/tools/tofmpi-fpn.py bench), the baseline, run as it
// is and with glibc's malloc tunables set as the C++ tools set them (keepFreedFrameBuffers: big
// buffers kept instead of mapped and zeroed anew on every forward), and the C++ model in
// bfloat16 (--precision bf16) where the CPU has it natively.
//   bench_model [--benchmark_filter=...]    (set TOFMPI_BENCH_PYTHON=0 to skip the baseline)

#include "model/fpn.h"
#include "model/inference.h"
#include "model/model_file.h"

#include "common/memory.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QJsonDocument>
#include <QJsonObject>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>
#include <cstdlib>

using namespace tofmpi;

namespace {

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

void cppForward(benchmark::State& state)
{
    const int backbone = int(state.range(0));
    torch::set_num_threads(2);
    torch::manual_seed(1);
    Fpn model(FpnConfig{backbone});
    model->eval();
    const auto x = torch::rand({1, 3, 480, 640});
    torch::InferenceMode guard;
    model->forward(x); // warm-up
    for (auto _ : state)
        benchmark::DoNotOptimize(model->forward(x));
    state.SetLabel("C++ libtorch, 2 threads, 640x480");
}
BENCHMARK(cppForward)->Arg(18)->Arg(101)->Unit(benchmark::kMillisecond)->Iterations(5);

/// C++ and eager PyTorch on the same weights, interleaved: `rounds` times the median of 5 C++
/// forwards, then a Python process timing the median of 5 eager forwards (after a warm-up) on
/// the same state dict. Interleaving spreads the machine's drift over both; the counters hold
/// the medians over the rounds and their ratio (C++ / PyTorch: below 1 = C++ faster).
void interleavedSameWeights(benchmark::State& state)
{
    const int backbone = int(state.range(0));
    const int rounds = 5;
    if (const char* e = std::getenv("TOFMPI_BENCH_PYTHON"); e && std::string(e) == "0") {
        state.SkipWithError("TOFMPI_BENCH_PYTHON=0");
        return;
    }
    QTemporaryDir dir;
    QProcess make;
    make.start(TOFMPI_PYTHON, {TOFMPI_FPN_SCRIPT, "parity", dir.path(), "--backbone", QString::number(backbone),
                               "--width", "64", "--height", "64"});
    if (!make.waitForFinished(600000) || make.exitCode() != 0) {
        state.SkipWithError("python3-torch not available");
        return;
    }
    const QString weights = dir.filePath("state_dict.pth");
    torch::set_num_threads(2);
    Fpn model(FpnConfig{backbone});
    loadStateDict(model, weights.toStdString());
    model->eval();
    useChannelsLast(*model); // as CorrectionModel runs tofmpi models
    const auto x = torch::rand({1, 3, 480, 640}).contiguous(torch::MemoryFormat::ChannelsLast);
    const bool bf16 = cpuHasNativeBFloat16();
    Fpn low = bf16 ? bfloat16Copy(model) : Fpn(nullptr); // as --precision bf16 runs it
    std::vector<double> cpp, lows, py, pyTool;
    auto medianOf5 = [](auto&& f) {
        std::vector<double> t;
        for (int k = 0; k < 5; ++k) {
            const auto t0 = std::chrono::steady_clock::now();
            benchmark::DoNotOptimize(f());
            t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
        return median(t);
    };
    auto python = [&](bool toolAllocator) {
        QProcess p;
        if (toolAllocator) { // glibc's tunables as keepFreedFrameBuffers() sets them in the C++ tools
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert("MALLOC_MMAP_THRESHOLD_", "536870912");
            env.insert("MALLOC_TRIM_THRESHOLD_", "1073741824");
            p.setProcessEnvironment(env);
        }
        p.start(TOFMPI_PYTHON, {TOFMPI_FPN_SCRIPT, "bench", "--backbone", QString::number(backbone), "--weights",
                                weights, "--threads", "2", "--repeat", "5"});
        if (!p.waitForFinished(600000) || p.exitCode() != 0)
            return -1.0;
        return QJsonDocument::fromJson(p.readAllStandardOutput()).object()["median_ms"].toDouble();
    };
    for (auto _ : state) {
        torch::InferenceMode guard;
        model->forward(x); // warm-up
        if (bf16)
            low->forward(x);
        for (int r = 0; r < rounds; ++r) {
            cpp.push_back(medianOf5([&] { return model->forward(x); }));
            if (bf16)
                lows.push_back(medianOf5([&] { return low->forward(x); }));
            py.push_back(python(false));
            pyTool.push_back(python(true));
            if (py.back() < 0 || pyTool.back() < 0) {
                state.SkipWithError("the PyTorch baseline failed");
                return;
            }
            std::fprintf(stderr,
                         "resnet%d round %d: C++ %.1f ms, C++ bf16 %.1f ms, PyTorch eager %.1f ms, PyTorch eager with "
                         "the tools' allocator settings %.1f ms\n",
                         backbone, r, cpp.back(), bf16 ? lows.back() : 0.0, py.back(), pyTool.back());
        }
        state.SetIterationTime(median(cpp) / 1000.0);
    }
    state.counters["cpp_ms"] = median(cpp);
    state.counters["pytorch_ms"] = median(py);
    state.counters["cpp_over_pytorch"] = median(cpp) / median(py);
    state.counters["pytorch_tool_alloc_ms"] = median(pyTool);
    state.counters["cpp_over_pytorch_tool_alloc"] = median(cpp) / median(pyTool);
    if (bf16) {
        state.counters["cpp_bf16_ms"] = median(lows);
        state.counters["pytorch_over_cpp_bf16"] = median(py) / median(lows);
        state.counters["pytorch_tool_alloc_over_cpp_bf16"] = median(pyTool) / median(lows);
    }
    state.SetLabel("same weights, 640x480, 2 threads, medians of 5 interleaved rounds");
}
BENCHMARK(interleavedSameWeights)->Arg(18)->Arg(101)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1);

} // namespace

int main(int argc, char** argv)
{
    if (const char* e = std::getenv("TOFMPI_BENCH_MALLOPT"); !e || std::string(e) != "0")
        tofmpi::keepFreedFrameBuffers(); // as tofmpi-model and tofmpi-studio do
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
