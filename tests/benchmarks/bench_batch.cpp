// Speed of the batch commands end to end, as a batch job runs them: `tofmpi batch-gt` then
// `tofmpi export-dataset` on 1,000 synthetic 640x480 frames (ground truth, PNG encoding and
// writing included; the recording is written once to $TMPDIR before the timing). --jobs 2 runs
// first and --jobs 1 right after it, so their ratio is the speed-up of the second core.
// BM_QualityScanVsBatchGt: the studio's quality scan against batch-gt on the same frames.
//   bench_batch [--benchmark_filter=...]     TOFMPI_BENCH_FRAMES=N for another frame count

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QString>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace {

int frameCount()
{
    const char* n = std::getenv("TOFMPI_BENCH_FRAMES");
    return n ? std::max(1, std::atoi(n)) : 1000;
}

QString scratch() { return QDir::temp().filePath("tofmpi_bench_batch"); }

bool run(const QStringList& args)
{
    QProcess p;
    p.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    p.start(TOFMPI_CLI, args);
    return p.waitForFinished(-1) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
}

const QString& recording()
{
    static const QString path = [] {
        QDir(scratch()).removeRecursively();
        QDir().mkpath(scratch());
        const QString p = scratch() + "/room.bin";
        if (!run({"synth", "--out", p, "--frames", QString::number(frameCount()), "--quiet"}))
            std::fprintf(stderr, "bench_batch: tofmpi synth failed\n");
        return p;
    }();
    return path;
}

double seconds(std::chrono::steady_clock::time_point since)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

void BM_BatchGtThenExportDataset(benchmark::State& state)
{
    const QString jobs = QString::number(state.range(0));
    const QString rec = recording();
    double gtS = 0, exportS = 0;
    for (auto _ : state) {
        const QString gt = scratch() + "/gt", ds = scratch() + "/dataset";
        state.PauseTiming();
        QDir(gt).removeRecursively();
        QDir(ds).removeRecursively();
        state.ResumeTiming();
        auto t0 = std::chrono::steady_clock::now();
        if (!run({"batch-gt", rec, "--out", gt, "--jobs", jobs, "--quiet"})) {
            state.SkipWithError("tofmpi batch-gt failed");
            return;
        }
        gtS += seconds(t0);
        t0 = std::chrono::steady_clock::now();
        if (!run({"export-dataset", gt + "/room.bin.tofmpi.json", "--out", ds, "--jobs", jobs, "--quiet"})) {
            state.SkipWithError("tofmpi export-dataset failed");
            return;
        }
        exportS += seconds(t0);
    }
    const double n = double(frameCount()) * double(state.iterations());
    state.counters["frames_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
    state.counters["batch_gt_s"] = gtS / double(state.iterations());
    state.counters["export_s"] = exportS / double(state.iterations());
}
BENCHMARK(BM_BatchGtThenExportDataset)
    ->ArgName("jobs")
    ->Arg(2)
    ->Arg(1)
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);

/// The triage table's quality scan (`tofmpi review --rescan`, the function the studio runs on
/// its worker) against `batch-gt --no-cache` on the same frames, both with 2 threads, one after
/// the other in each iteration.
void BM_QualityScanVsBatchGt(benchmark::State& state)
{
    const QString rec = recording();
    double scanS = 0, gtS = 0;
    for (auto _ : state) {
        const QString gt = scratch() + "/gt-scan", project = scratch() + "/scan.tofmpi.json";
        state.PauseTiming();
        QDir(gt).removeRecursively();
        QFile::remove(project);
        state.ResumeTiming();
        auto t0 = std::chrono::steady_clock::now();
        if (!run({"batch-gt", rec, "--out", gt, "--jobs", "2", "--no-cache", "--quiet"})) {
            state.SkipWithError("tofmpi batch-gt failed");
            return;
        }
        gtS += seconds(t0);
        t0 = std::chrono::steady_clock::now();
        if (!run({"review", rec, "--project", project, "--rescan", "--jobs", "2", "--frames", "all"})) {
            state.SkipWithError("tofmpi review --rescan failed");
            return;
        }
        scanS += seconds(t0);
    }
    const double n = double(frameCount()) * double(state.iterations());
    state.counters["scan_frames_per_s"] = n / scanS;
    state.counters["batch_gt_frames_per_s"] = n / gtS;
    state.counters["scan_over_batch_gt_time"] = scanS / gtS;
}
BENCHMARK(BM_QualityScanVsBatchGt)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

} // namespace

BENCHMARK_MAIN();
