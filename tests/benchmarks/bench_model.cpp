// Inference speed of the FPN correction model on a 640x480 frame with 2 threads (inference
// mode), backbone 18 and 101: the C++ model, and the same network in eager PyTorch (Python,
// app/tools/tofmpi-fpn.py bench) as the baseline measured in the same run.
//   bench_model [--benchmark_filter=...]    (set TOFMPI_BENCH_PYTHON=0 to skip the baseline)

#include "model/fpn.h"
#include "model/inference.h"

#include "common/memory.h"

#include <QProcess>
#include <QJsonDocument>
#include <QJsonObject>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>

using namespace tofmpi;

namespace {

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

void pythonEagerBaseline(benchmark::State& state)
{
    const int backbone = int(state.range(0));
    if (const char* e = std::getenv("TOFMPI_BENCH_PYTHON"); e && std::string(e) == "0") {
        state.SkipWithError("TOFMPI_BENCH_PYTHON=0");
        return;
    }
    for (auto _ : state) {
        QProcess py;
        py.start(TOFMPI_PYTHON, {TOFMPI_FPN_SCRIPT, "bench", "--backbone", QString::number(backbone), "--threads",
                                 "2", "--repeat", "5"});
        if (!py.waitForFinished(600000) || py.exitCode() != 0) {
            state.SkipWithError("python3-torch not available");
            return;
        }
        const QJsonObject o = QJsonDocument::fromJson(py.readAllStandardOutput()).object();
        state.SetIterationTime(o["median_ms"].toDouble() / 1000.0);
    }
    state.SetLabel("PyTorch eager (Python), 2 threads, 640x480, median of 5");
}
BENCHMARK(pythonEagerBaseline)->Arg(18)->Arg(101)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1);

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
